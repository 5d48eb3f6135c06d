# tests/golden: what scole-sim writes for every bundled scenario, byte for byte (timings and
# paths aside), against tests/golden/outputs.sha256 (check_golden.py says what is normalised).
#   golden.run.<name>     data/configs/<name>.yaml and the docs' SI examples, run with -o
#   golden.print.<name>   their --print-config
#   golden.sweep.<name>   data/sweeps/<name>.yaml with -j 2
# A change that is meant to change outputs re-records them (check_golden.py --update, through
# tests/golden/record.sh) in the same commit, with the reason.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "tests/golden: python3 not found; the golden-output tests are not built")
  return()
endif()
set(golden_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(golden_work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(GLOB golden_configs CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/data/configs/*.yaml ${PROJECT_SOURCE_DIR}/tests/cli/data/*-space.yaml
     ${PROJECT_SOURCE_DIR}/tests/cli/data/*-lab.yaml)
file(GLOB golden_sweeps CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/data/sweeps/*.yaml)
set(golden_cases "")
foreach(config IN LISTS golden_configs)
  list(APPEND golden_cases run:${config} print:${config})
endforeach()
foreach(sweep IN LISTS golden_sweeps)
  list(APPEND golden_cases sweep:${sweep})
endforeach()
foreach(case IN LISTS golden_cases)
  string(REGEX REPLACE "^([a-z]+):.*/([^/]+)\\.yaml$" "\\1.\\2" name ${case})
  add_test(NAME golden.${name}
           COMMAND ${Python3_EXECUTABLE} ${golden_dir}/check_golden.py --sim $<TARGET_FILE:scole-sim>
                   --repo ${PROJECT_SOURCE_DIR} --work ${golden_work}/${name}
                   --manifest ${golden_dir}/outputs.sha256 ${case})
  set_tests_properties(golden.${name} PROPERTIES LABELS "golden" TIMEOUT 600)
endforeach()
