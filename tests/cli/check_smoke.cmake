# Runs scole-sim on a valid scenario with -o and checks the results files:
#   exit code 0; a report on stdout; DIR/summary.json, modes.csv, mode-shapes.csv and
#   effective-mass.csv (a modal run) and nothing else (no
#   temporary files) but, with an output: section, the mode pictures (modes.png, mode-*.png,
#   PNG files); with Python, summary.json parses and has the documented keys (check_summary.py).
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
  set(expected_files "history.csv;manifest.json;summary.json")  # manifest.json: results.md "Guarantees"
  file(READ "${CONFIG}" config_text)
  if(config_text MATCHES "\n  eigenvalues_at:")  # the frozen eigenvalues of the run
    list(APPEND expected_files eigen-history.csv)
  endif()
  if(config_text MATCHES "type: space" AND config_text MATCHES "\nmaneuver:" AND
     NOT config_text MATCHES "motion: translation")  # a rotation in free space: Fig. 7's forces
    list(APPEND expected_files force-distribution.csv)
  endif()
  list(SORT expected_files)
  set(table history.csv)
  set(CHECKER "${CHECKER_SIMULATION}")
else()
  set(report_regex "Natural frequencies")
  set(expected_files "effective-mass.csv;manifest.json;mode-shapes.csv;modes.csv;summary.json")
  set(table modes.csv)
  file(READ "${CONFIG}" config_text)
endif()
if(NOT out MATCHES "${report_regex}")
  message(FATAL_ERROR "${CONFIG}: no report on stdout\n--- stdout:\n${out}")
endif()
# Runs longer than a second print sparse progress lines on stderr (not a terminal), and the
# run's notes (summary.json `notes`: a mode count raised to a whole cluster); nothing else.
string(REGEX REPLACE "(^|\n)run: +[0-9]+ % [^\n]*" "" err_rest "${err}")
string(REGEX REPLACE "(^|\n)scole-sim: note: [^\n]*" "" err_rest "${err_rest}")
string(STRIP "${err_rest}" err_rest)
if(NOT err_rest STREQUAL "")
  message(FATAL_ERROR "${CONFIG}: a successful run printed on stderr:\n${err}")
endif()

file(GLOB written RELATIVE "${out_dir}" "${out_dir}/*" "${out_dir}/.*")
list(SORT written)
if(KIND STREQUAL "simulation" AND config_text MATCHES "\n  export_matrices_at:")
  # M, G, K_S, K_NS, F* per export time, each a Matrix Market file
  file(GLOB mtx RELATIVE "${out_dir}" "${out_dir}/matrices-t*.mtx")
  list(LENGTH mtx n_mtx)
  math(EXPR rest "${n_mtx} % 5")
  if(n_mtx EQUAL 0 OR NOT rest EQUAL 0)
    message(FATAL_ERROR "${CONFIG}: ${n_mtx} matrices-t*.mtx files, expected 5 per export time")
  endif()
  foreach(f ${mtx})
    file(STRINGS "${out_dir}/${f}" first LIMIT_COUNT 1)
    if(NOT first MATCHES "^%%MatrixMarket matrix array real general")
      message(FATAL_ERROR "${CONFIG}: ${f} is not a Matrix Market array file: '${first}'")
    endif()
    list(REMOVE_ITEM written ${f})
  endforeach()
endif()
if(config_text MATCHES "\noutput:")
  # the pictures of the output: section (tests/sim checks their content). A simulation: PNG
  # files and ParaView series. A modal run: the mode shapes, mode-<k>.png (mode-<k>-3d.png
  # with frames) and the composite modes.png, which must be there.
  if(KIND STREQUAL "simulation")
    file(GLOB pictures RELATIVE "${out_dir}" "${out_dir}/*.png" "${out_dir}/*.pvd" "${out_dir}/*.vtp")
  else()
    file(GLOB pictures RELATIVE "${out_dir}" "${out_dir}/mode-*.png" "${out_dir}/modes.png")
    list(LENGTH pictures n_pictures)
    if(NOT EXISTS "${out_dir}/modes.png" OR n_pictures LESS 2)
      message(FATAL_ERROR "${CONFIG}: an output: section, but not modes.png and mode-<k>.png: '${pictures}'")
    endif()
  endif()
  foreach(f ${pictures})
    file(READ "${out_dir}/${f}" magic LIMIT 4 HEX)
    if(f MATCHES "[.]png$" AND NOT magic STREQUAL "89504e47")
      message(FATAL_ERROR "${CONFIG}: ${f} is not a PNG file")
    endif()
    list(REMOVE_ITEM written ${f})
  endforeach()
endif()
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
