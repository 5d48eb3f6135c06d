# scole_target_warnings(<target>): the project's warning set, private to the target.
add_library(scole_warnings INTERFACE)
target_compile_options(scole_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(SCOLE_WERROR)
  target_compile_options(scole_warnings INTERFACE -Werror)
endif()
add_library(scole_sanitize INTERFACE)
# SCOLE_FUZZ (fuzz/CMakeLists.txt): libFuzzer needs clang. It implies SCOLE_SANITIZE, so one
# build serves ctest under ASan + UBSan and the fuzzers.
if(SCOLE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SCOLE_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: configure a fresh "
                      "build directory with -DCMAKE_CXX_COMPILER=clang++-14 (Debian: scripts/install-deps.sh "
                      "--fuzz), as scripts/fuzz.sh does")
endif()
if(SCOLE_SANITIZE)
  target_compile_options(scole_sanitize INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(scole_sanitize INTERFACE -fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")  # Eigen's blocks of empty matrices: cmake/ubsan-ignorelist.txt
    target_compile_options(scole_sanitize INTERFACE -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/cmake/ubsan-ignorelist.txt)
  endif()
endif()
function(scole_target_warnings tgt)
  target_link_libraries(${tgt} PRIVATE $<BUILD_INTERFACE:scole_warnings> $<BUILD_INTERFACE:scole_sanitize>)
endfunction()
