find_package(GTest REQUIRED)
include(GoogleTest)
function(scole_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE scole::scole GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SCOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  scole_target_warnings(${name})
  gtest_discover_tests(${name} NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(fe)     # closed-form element and assembly tests
add_subdirectory(model)  # SCOLE against the paper, statics, linearisation
add_subdirectory(io)     # strict YAML, results files
add_subdirectory(cli)    # the scole-sim program: smoke tests and failure paths
add_subdirectory(dynamics)  # equations of motion, integrals, CVODE
add_subdirectory(maneuver)  # maneuver planning
