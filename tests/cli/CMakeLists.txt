# tests/cli: the scole-sim program as a user runs it.
#   cli_invalid.<name>    every data/configs/invalid/<name>.yaml fails cleanly (check_invalid.cmake)
#   cli_smoke.<name>      every data/configs/*.yaml (and the docs' SI examples) runs and writes
#                         summary.json + modes.csv (check_smoke.cmake, check_summary.py)
#   cli_<option>          --help, --version, bad command lines (check_args.cmake)
# The file lists are globbed at configure time (CONFIGURE_DEPENDS re-globs on a new file).

set(cli_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(cli_work ${CMAKE_CURRENT_BINARY_DIR}/work)   # scratch; each test wipes its own subdirectory
set(sim $<TARGET_FILE:scole-sim>)
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  set(cli_python ${Python3_EXECUTABLE})
else()
  set(cli_python "")
  message(STATUS "tests/cli: python3 not found; the smoke tests will not parse summary.json")
endif()

# --- failure paths: one test per invalid scenario ---------------------------------------------
file(GLOB invalid_configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/configs/invalid/*.yaml)
list(LENGTH invalid_configs n_invalid)
if(n_invalid LESS 24)
  message(SEND_ERROR "tests/cli: only ${n_invalid} scenarios in data/configs/invalid/ (24 or more expected)")
endif()
foreach(config IN LISTS invalid_configs)
  get_filename_component(name ${config} NAME_WE)
  add_test(NAME cli_invalid.${name}
           COMMAND ${CMAKE_COMMAND} -DSIM=${sim} -DCONFIG=${config} -DWORK=${cli_work}/invalid.${name}
                   -P ${cli_dir}/check_invalid.cmake)
  set_tests_properties(cli_invalid.${name} PROPERTIES LABELS "cli;invalid" TIMEOUT 150)
endforeach()

add_test(NAME cli_invalid_models_all_used
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${cli_dir}/check_models_used.cmake)
set_tests_properties(cli_invalid_models_all_used PROPERTIES LABELS "cli;invalid")

# --- smoke tests: every shipped scenario runs and writes its results --------------------------
file(GLOB smoke_configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/configs/*.yaml
     ${cli_dir}/data/*-space.yaml ${cli_dir}/data/*-lab.yaml)
foreach(config IN LISTS smoke_configs)
  get_filename_component(name ${config} NAME_WE)
  file(READ ${config} text)
  if(text MATCHES "type:[ \t]*laboratory")
    set(env laboratory)
  else()
    set(env space)
  endif()
  if(text MATCHES "\nsimulation:")
    set(kind simulation)
  else()
    set(kind modal)
  endif()
  add_test(NAME cli_smoke.${name}
           COMMAND ${CMAKE_COMMAND} -DSIM=${sim} -DCONFIG=${config} -DWORK=${cli_work}/smoke.${name}
                   -DENVIRONMENT=${env} -DPYTHON=${cli_python} -DCHECKER=${cli_dir}/check_summary.py
                   -DKIND=${kind} -DCHECKER_SIMULATION=${cli_dir}/check_simulation.py
                   -P ${cli_dir}/check_smoke.cmake)
  set_tests_properties(cli_smoke.${name} PROPERTIES LABELS "cli;smoke" TIMEOUT 300)
endforeach()

# --- the command line itself ------------------------------------------------------------------
# cli_args(<name> RC <code> ARGS <a|b|...> [STDOUT <regex>] [STDERR <regex>] [TOUCH <file>]
#          [UNCHANGED <dir>]); '@WORK@' in ARGS/TOUCH/UNCHANGED is the test's scratch directory.
function(cli_args name)
  cmake_parse_arguments(A "" "RC;ARGS;STDOUT;STDERR;TOUCH;UNCHANGED" "" ${ARGN})
  set(defs -DSIM=${sim} -DRC=${A_RC} "-DARGS=${A_ARGS}" -DWORK=${cli_work}/${name})
  if(DEFINED A_STDOUT)
    list(APPEND defs "-DSTDOUT_REGEX=${A_STDOUT}")
  endif()
  if(DEFINED A_STDERR)
    list(APPEND defs "-DSTDERR_REGEX=${A_STDERR}")
  endif()
  if(DEFINED A_TOUCH)
    list(APPEND defs "-DTOUCH=${A_TOUCH}" "-DUNCHANGED=${A_UNCHANGED}")
  endif()
  add_test(NAME cli_${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${cli_dir}/check_args.cmake)
  set_tests_properties(cli_${name} PROPERTIES LABELS "cli;args" TIMEOUT 300)
endfunction()

set(space_config ${PROJECT_SOURCE_DIR}/data/configs/scole-space.yaml)
set(bad_config ${PROJECT_SOURCE_DIR}/data/configs/invalid/modes-count-zero.yaml)
cli_args(help RC 0 ARGS --help STDOUT "^usage: scole-sim CONFIG\\.yaml \\[-o DIR\\]")
cli_args(help_short RC 0 ARGS -h STDOUT "^usage: scole-sim CONFIG\\.yaml")
string(REPLACE "." "\\." version_regex "${PROJECT_VERSION}")
cli_args(version RC 0 ARGS --version STDOUT "^scole-sim ${version_regex}[\r\n]+$")
cli_args(unknown_option RC 1 ARGS --frobnicate STDERR "unknown option '--frobnicate'.*usage:")
cli_args(unknown_option_after_config RC 1 ARGS "${space_config}|--fast" STDERR "unknown option '--fast'")
cli_args(no_argument RC 1 ARGS "" STDERR "^usage: scole-sim")
cli_args(o_without_directory RC 1 ARGS "${space_config}|-o" STDERR "-o needs a directory")
cli_args(two_configs RC 1 ARGS "${space_config}|${space_config}" STDERR "more than one config file")
cli_args(config_file_missing RC 1 ARGS "@WORK@/no-such.yaml" STDERR "^scole-sim: error: .*no-such\\.yaml: cannot open file")
cli_args(quiet RC 0 ARGS "${space_config}|--quiet" STDOUT "^$")
# -o naming an existing file: a clean bad-input error, and the file is left alone.
cli_args(output_is_a_file RC 1 ARGS "${space_config}|-o|@WORK@/taken/file" STDERR "cannot create the output directory"
         TOUCH "@WORK@/taken/file" UNCHANGED "@WORK@/taken")
# A failing run leaves an existing output directory exactly as it was.
cli_args(failure_keeps_old_outputs RC 1 ARGS "${bad_config}|-o|@WORK@/out" STDERR "^scole-sim: error: "
         TOUCH "@WORK@/out/summary.json" UNCHANGED "@WORK@/out")

# The validity guard: the paper's 180-degree roll with shuttle-only actuation leaves the
# small-motion range (Sec. VIII).
cli_args(validity_warning_roll180 RC 0 ARGS "${PROJECT_SOURCE_DIR}/data/configs/scole-roll180.yaml"
         STDOUT "warning: the elastic motion leaves the small-motion range")

# --- the paper's qualitative results on actuation (30-degree roll, translation) ---------------
if(cli_python)
  add_test(NAME cli_actuation_schemes
           COMMAND ${cli_python} ${cli_dir}/check_actuation.py ${sim} ${PROJECT_SOURCE_DIR}/data/configs
                   ${cli_work}/actuation)
  set_tests_properties(cli_actuation_schemes PROPERTIES LABELS "cli" TIMEOUT 300)
endif()
