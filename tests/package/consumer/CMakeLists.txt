# A project outside scole-sim that uses the installed package, as a user's would:
#   cmake -S tests/package/consumer -B B -DCMAKE_PREFIX_PATH=<install prefix> && cmake --build B
# Run by the package.consumer test (tests/package/run_consumer.cmake) against a fresh install.
cmake_minimum_required(VERSION 3.20)
project(scole-consumer LANGUAGES CXX)

find_package(scole 0.1 REQUIRED)

add_executable(scole-consumer main.cpp)
target_compile_features(scole-consumer PRIVATE cxx_std_20)
target_link_libraries(scole-consumer PRIVATE scole::scole)
target_compile_definitions(scole-consumer PRIVATE SCOLE_MODEL_FILE="${scole_DATA_DIR}/models/scole.yaml")
