# Runs scole-sim on a valid scenario with -o and checks the results files:
#   exit code 0; a report on stdout; DIR/summary.json and DIR/modes.csv and nothing else (no
#   temporary files); with Python, summary.json parses and has the documented keys
#   (check_summary.py).
# Usage: cmake -DSIM=<scole-sim> -DCONFIG=<scenario.yaml> -DWORK=<scratch dir>
#              -DENVIRONMENT=space|laboratory [-DPYTHON=<python3> -DCHECKER=check_summary.py]
#              -P check_smoke.cmake
cmake_minimum_required(VERSION 3.20)  # new policies: "@WORK@" stays literal (CMP0053)
foreach(v SIM CONFIG WORK ENVIRONMENT)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "check_smoke.cmake: -D${v}=... is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(out_dir "${WORK}/out")
execute_process(COMMAND "${SIM}" "${CONFIG}" -o "${out_dir}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "${CONFIG}: exit code '${rc}', expected 0\n--- stderr:\n${err}")
endif()
if(NOT DEFINED KIND)
  set(KIND modal)
endif()
if(KIND STREQUAL "simulation")
  set(report_regex "equations, [0-9]+ DOFs")
  set(expected_files "history.csv;summary.json")
  file(READ "${CONFIG}" config_text)
  if(config_text MATCHES "\n  eigenvalues_at:")  # the frozen eigenvalues of the run
    set(expected_files "eigen-history.csv;history.csv;summary.json")
  endif()
  set(table history.csv)
  set(CHECKER "${CHECKER_SIMULATION}")
else()
  set(report_regex "Natural frequencies")
  set(expected_files "modes.csv;summary.json")
  set(table modes.csv)
endif()
if(NOT out MATCHES "${report_regex}")
  message(FATAL_ERROR "${CONFIG}: no report on stdout\n--- stdout:\n${out}")
endif()
if(NOT err STREQUAL "")
  message(FATAL_ERROR "${CONFIG}: a successful run printed on stderr:\n${err}")
endif()

file(GLOB written RELATIVE "${out_dir}" "${out_dir}/*" "${out_dir}/.*")
list(SORT written)
if(NOT written STREQUAL "${expected_files}")
  message(FATAL_ERROR "${CONFIG}: ${out_dir} holds '${written}', expected exactly ${expected_files}")
endif()
foreach(f ${expected_files})
  file(SIZE "${out_dir}/${f}" size)
  if(size EQUAL 0)
    message(FATAL_ERROR "${CONFIG}: ${f} is empty")
  endif()
endforeach()

if(DEFINED PYTHON AND NOT PYTHON STREQUAL "")
  execute_process(COMMAND "${PYTHON}" "${CHECKER}" "${out_dir}/summary.json" "${out_dir}/${table}"
                          "${ENVIRONMENT}"
                  RESULT_VARIABLE prc OUTPUT_VARIABLE pout ERROR_VARIABLE perr)
  if(NOT prc STREQUAL "0")
    message(FATAL_ERROR "${CONFIG}: the results files do not check out:\n${pout}${perr}")
  endif()
else()
  message(STATUS "python3 not found: summary.json was not parsed")
endif()
file(REMOVE_RECURSE "${WORK}")
