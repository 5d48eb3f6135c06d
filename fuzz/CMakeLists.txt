# libFuzzer harnesses of the input readers (SCOLE_FUZZ=ON; clang only; fuzz/README.md,
# scripts/fuzz.sh). The whole build has ASan + UBSan (SCOLE_FUZZ implies SCOLE_SANITIZE);
# libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link: edge counters, comparison
# tracing) goes only into the readers' sources, so the numerics the tests of the same build
# run keep the sanitizers' speed, and the harnesses alone link libFuzzer (-fsanitize=fuzzer).
set(SCOLE_FUZZ_INSTRUMENT -fsanitize=fuzzer-no-link)
target_compile_options(scole_io PRIVATE ${SCOLE_FUZZ_INSTRUMENT})  # YAML, model file, URDF, --set
set(reader_sources core/error.cpp core/units.cpp sim/scenario/scenario_file.cpp sim/pictures/pictures_config.cpp
                   sweep/sweep_file.cpp maneuver/maneuver_config.cpp maneuver/actuation.cpp)
list(TRANSFORM reader_sources PREPEND ${PROJECT_SOURCE_DIR}/src/)
set_property(SOURCE ${reader_sources} DIRECTORY ${PROJECT_SOURCE_DIR}/src APPEND PROPERTY COMPILE_OPTIONS ${SCOLE_FUZZ_INSTRUMENT})

set(SCOLE_FUZZERS fuzz_model fuzz_scenario fuzz_sweep fuzz_urdf fuzz_set)
foreach(name IN LISTS SCOLE_FUZZERS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE scole::scole)
  target_compile_definitions(${name} PRIVATE SCOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE ${SCOLE_FUZZ_INSTRUMENT})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  scole_target_warnings(${name})
endforeach()
# `cmake --build B --target fuzzers`: the harnesses and only the libraries they need.
add_custom_target(fuzzers DEPENDS ${SCOLE_FUZZERS})
