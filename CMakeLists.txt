cmake_minimum_required(VERSION 3.20)
project(scole-sim VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Maneuvering flexible spacecraft (Meirovitch & Quinn 1987)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SCOLE_BUILD_TESTS "Build the unit tests" ON)
option(SCOLE_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(SCOLE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SCOLE_WERROR "Treat warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ScoleDependencies)
include(ScoleWarnings)

add_subdirectory(src)
add_subdirectory(apps)
if(SCOLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SCOLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
