find_package(GTest REQUIRED)
include(GoogleTest)
# scole_test(<name> <sources...> [ENVIRONMENT <VAR=value>]): one GoogleTest executable, each
# test case a CTest test (run with the environment entry, if given).
function(scole_test name)
  cmake_parse_arguments(T "" "ENVIRONMENT" "" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE scole::scole GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SCOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  scole_target_warnings(${name})
  set(props)
  if(T_ENVIRONMENT)
    set(props PROPERTIES ENVIRONMENT "${T_ENVIRONMENT}")
  endif()
  gtest_discover_tests(${name} NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60 ${props})
endfunction()

add_subdirectory(fe)     # closed-form element and assembly tests
add_subdirectory(model)  # SCOLE against the paper, statics, linearisation
add_subdirectory(io)     # strict YAML, results files
add_subdirectory(cli)    # the scole-sim program: smoke tests and failure paths
add_subdirectory(integrate) # the CVODE layer
add_subdirectory(dynamics)  # equations of motion, integrals, CVODE
add_subdirectory(maneuver)  # maneuver planning
add_subdirectory(render)    # scene, OSMesa renderer, mesh files, plots, VTK series
add_subdirectory(sim)       # the pictures of a run, the scenario's output: section
add_subdirectory(sweep)     # sweep files, the sweep table
add_subdirectory(golden)    # byte-identical outputs of every bundled scenario
add_subdirectory(package)   # the installed package, used by a project outside this tree
add_subdirectory(layering)  # #include edges against the README's module table; no outside paths
