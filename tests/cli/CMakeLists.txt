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
  cmake_parse_arguments(A "" "RC;ARGS;STDOUT;STDERR;TOUCH;UNCHANGED;ALSO" "" ${ARGN})
  set(defs -DSIM=${sim} -DRC=${A_RC} "-DARGS=${A_ARGS}" -DWORK=${cli_work}/${name})
  if(DEFINED A_STDOUT)
    list(APPEND defs "-DSTDOUT_REGEX=${A_STDOUT}")
  endif()
  if(DEFINED A_STDERR)
    list(APPEND defs "-DSTDERR_REGEX=${A_STDERR}")
  endif()
  if(DEFINED A_TOUCH)
    list(APPEND defs "-DTOUCH=${A_TOUCH}" "-DUNCHANGED=${A_UNCHANGED}" "-DALSO=${A_ALSO}")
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
cli_args(output_is_a_file RC 1 ARGS "${space_config}|-o|@WORK@/taken/file" STDERR "the output path exists and is not a directory"
         TOUCH "@WORK@/taken/file" UNCHANGED "@WORK@/taken")
# A directory of someone's files (here a summary.json not written by scole-sim: no manifest) is
# never replaced, even by error.json. That a failure keeps an earlier run's result beside
# error.json: cli_atomic_outputs (check_atomic.py) and io_AtomicOutputs.
cli_args(foreign_output_dir_refused RC 1 ARGS "${bad_config}|-o|@WORK@/out"
         STDERR "^scole-sim: error: .*not a scole-sim result directory"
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
  add_test(NAME cli_spinup_three_equations
           COMMAND ${cli_python} ${cli_dir}/check_spinup.py ${sim} ${PROJECT_SOURCE_DIR}/data/configs/krb-spinup.yaml
                   ${cli_work}/spinup)
  set_tests_properties(cli_spinup_three_equations PROPERTIES LABELS "cli" TIMEOUT 600)
  # --set model.KEY and sweeps over model keys (issue 14)
  add_test(NAME cli_model_overrides
           COMMAND ${cli_python} ${cli_dir}/check_model_overrides.py ${sim} ${PROJECT_SOURCE_DIR}/tests/cli/data
                   ${cli_work}/model_overrides)
  set_tests_properties(cli_model_overrides PROPERTIES LABELS "cli" TIMEOUT 300)
  # Member loads in a run against the rigid-boom closed forms (issue 14)
  add_test(NAME cli_member_loads
           COMMAND ${cli_python} ${cli_dir}/check_loads.py ${sim} ${PROJECT_SOURCE_DIR}/data/configs/hub-slew45.yaml
                   ${cli_work}/member_loads)
  set_tests_properties(cli_member_loads PROPERTIES LABELS "cli" TIMEOUT 1200)  # 14 s; 300 s under ASan
  # The solver never steps over the maneuver; run sizes refused before the run (issue 15)
  add_test(NAME cli_step_bounds
           COMMAND ${cli_python} ${cli_dir}/check_step_bounds.py ${sim} ${PROJECT_SOURCE_DIR}/data/configs
                   ${cli_work}/step_bounds)
  set_tests_properties(cli_step_bounds PROPERTIES LABELS "cli" TIMEOUT 1200)
  # A model too large: refused before the build, or (memory limited) exit 1, never a signal (issue 15)
  add_test(NAME cli_too_large
           COMMAND ${cli_python} ${cli_dir}/check_too_large.py ${sim} ${PROJECT_SOURCE_DIR}/data/configs
                   ${cli_work}/too_large)
  set_tests_properties(cli_too_large PROPERTIES LABELS "cli" TIMEOUT 900 SKIP_RETURN_CODE 77)
  # A scheme name with a comma, a quote and a line break: history.csv stays RFC 4180 (issue 15)
  add_test(NAME cli_csv_names
           COMMAND ${cli_python} ${cli_dir}/check_csv_names.py ${sim} ${PROJECT_SOURCE_DIR}/data/configs
                   ${cli_work}/csv_names)
  set_tests_properties(cli_csv_names PROPERTIES LABELS "cli" TIMEOUT 300)
endif()

# --- --set, --print-config, error.json, signals, sweeps (issue 5) -----------------------------
cli_args(help_sweep RC 0 ARGS --help STDOUT "scole-sim sweep SWEEP\\.yaml \\[-o DIR\\] \\[-j N\\] \\[--resume\\]")
# modes.preload is the laboratory's (an error in space); the `initial` state the nonlinear equations'.
set(lab_config ${PROJECT_SOURCE_DIR}/data/configs/scole-lab.yaml)
cli_args(set_ok RC 0 ARGS "${lab_config}|--set|modes.count=7|--set|modes.preload=false|--print-config"
         STDOUT "modes:\n  count: 7\n  preload: false")
cli_args(set_creates_map RC 0 ARGS "${PROJECT_SOURCE_DIR}/data/configs/scole-roll30.yaml|--set|simulation.equations=nonlinear|--set|simulation.initial.mode_amplitude=0.5|--print-config"
         STDOUT "mode_amplitude: 0.5")
cli_args(set_runs RC 0 ARGS "${space_config}|--set|modes.count=7|-q|-o|@WORK@/out")
cli_args(set_unknown_key RC 1 ARGS "${space_config}|--set|modes.cont=7"
         STDERR "^scole-sim: error: --set modes.cont=7: key 'modes.cont': unknown key \\(got 'cont'; allowed: count, preload")
cli_args(set_bad_value RC 1 ARGS "${space_config}|--set|modes.count=0"
         STDERR "^scole-sim: error: --set modes.count=0: key 'modes.count': out of range \\(got '0'; allowed: an integer from 1 to 500\\)")
cli_args(set_wrong_type RC 1 ARGS "${lab_config}|--set|modes.preload=yes"
         STDERR "^scole-sim: error: --set modes.preload=yes: key 'modes.preload': expected a boolean")
cli_args(set_no_equals RC 1 ARGS "${space_config}|--set|modes.count" STDERR "--set modes.count: expected key.path=value")
cli_args(set_bad_path RC 1 ARGS "${space_config}|--set|modes..count=3" STDERR "key 'modes..count': malformed key path")
cli_args(set_through_scalar RC 1 ARGS "${space_config}|--set|environment.type.x=1" STDERR "'environment.type' is not a map")
# Model keys (issue 14): checked as in the model file, the error naming the override.
cli_args(set_model_bad_value RC 1 ARGS "${space_config}|--set|model.sections.mast.EI=0"
         STDERR "^scole-sim: error: --set model.sections.mast.EI=0: key 'sections.mast.EI': must be positive")
cli_args(set_model_unknown_key RC 1 ARGS "${space_config}|--set|model.sectionz.mast.EI=1"
         STDERR "^scole-sim: error: --set model.sectionz.mast.EI=1: key 'sectionz': unknown key")
cli_args(set_model_index RC 1 ARGS "${space_config}|--set|model[0]=x"
         STDERR "key 'model\\[0\\]': the model is a file: its keys are set as model.KEY")
cli_args(set_bad_index RC 1 ARGS "${PROJECT_SOURCE_DIR}/data/configs/scole-roll30-table.yaml|--set|maneuver.table[9][1]=3"
         STDERR "key 'maneuver.table\\[9\\]\\[1\\]': list index out of range")
cli_args(set_missing RC 1 ARGS "${space_config}|--set" STDERR "--set needs KEY.PATH=VALUE")
cli_args(print_config_bad RC 1 ARGS "${bad_config}|--print-config" STDERR "key 'modes.count': out of range")
cli_args(sweep_without_file RC 1 ARGS "sweep|-j|2" STDERR "sweep needs a sweep file")
cli_args(sweep_bad_jobs RC 1 ARGS "sweep|x.yaml|-j|0|-o|@WORK@" STDERR "-j needs a number of jobs")
set(bundled_sweep ${PROJECT_SOURCE_DIR}/data/sweeps/roll30-mmax-actuation.yaml)
cli_args(sweep_set_ok RC 0 ARGS "sweep|${bundled_sweep}|-j|2|-o|@WORK@/s|--set|simulation.output_step=0.05"
         STDOUT "^sweep: 10 cases: 1 input_error, 9 ok; table ")
cli_args(sweep_set_bad_key RC 0 ARGS "sweep|${bundled_sweep}|-o|@WORK@/s|--set|simulation.output_stp=0.05"
         STDOUT "^sweep: 10 cases: 10 input_error; table ")
cli_args(sweep_set_malformed RC 1 ARGS "sweep|${bundled_sweep}|-o|@WORK@/s|--set|simulation.output_stp"
         STDERR "--set simulation.output_stp: expected key.path=value")
cli_args(sweep_file_missing RC 1 ARGS "sweep|@WORK@/none.yaml|-o|@WORK@/out" STDERR "none\\.yaml: cannot open file")

cli_args(hdf5_without_o RC 1 ARGS "${space_config}|--hdf5" STDERR "--hdf5 needs -o DIR")

# The checks below are Python scripts (tests/cli/check_*.py).
if(NOT cli_python)
  message(STATUS "tests/cli: python3 not found; the --print-config, error.json, signal, sweep and HDF5 tests are not built")
  return()
endif()

# The printed config, run again, gives the same summary.json (timings and file names apart).
foreach(config data/configs/scole-roll30.yaml data/configs/scole-lab.yaml data/configs/scole-roll30-table.yaml
               data/configs/free-tumble.yaml data/configs/scole-lab-slew.yaml tests/cli/data/hanging-si-lab.yaml
               data/configs/scole-roll30-actuators.yaml data/configs/scole-roll30-sampled.yaml
               data/configs/scole-translate.yaml data/configs/scole-space.yaml)
  get_filename_component(name ${config} NAME_WE)
  add_test(NAME cli_print_config_roundtrip.${name}
           COMMAND ${cli_python} ${cli_dir}/check_roundtrip.py ${sim} ${PROJECT_SOURCE_DIR}/${config}
                   ${cli_work}/roundtrip.${name})
  set_tests_properties(cli_print_config_roundtrip.${name} PROPERTIES LABELS "cli;config" TIMEOUT 300)
endforeach()

# error.json: bad input (exit 1) and a numerical failure (exit 2: the RHS overflows at t = 0).
add_test(NAME cli_error_json_input
         COMMAND ${cli_python} ${cli_dir}/check_error_json.py ${sim} ${cli_work}/error_json_input input_error ${bad_config})
add_test(NAME cli_error_json_numerical
         COMMAND ${cli_python} ${cli_dir}/check_error_json.py ${sim} ${cli_work}/error_json_numerical numerical_failure
                 ${PROJECT_SOURCE_DIR}/data/configs/free-tumble.yaml --set simulation.initial.mode_amplitude=1e200)
add_test(NAME cli_error_json_set
         COMMAND ${cli_python} ${cli_dir}/check_error_json.py ${sim} ${cli_work}/error_json_set input_error
                 ${space_config} --set modes.count=0)

# SIGTERM / SIGINT in the middle of a 25-s orbit run, and of a sweep of such runs.
set(long_run ${PROJECT_SOURCE_DIR}/data/configs/scole-orbit.yaml --set simulation.duration=6000)
add_test(NAME cli_sigterm COMMAND ${cli_python} ${cli_dir}/check_sigterm.py ${sim} ${cli_work}/sigterm TERM ${long_run})
add_test(NAME cli_sigint COMMAND ${cli_python} ${cli_dir}/check_sigterm.py ${sim} ${cli_work}/sigint INT ${long_run})
add_test(NAME cli_sigterm_sweep COMMAND ${cli_python} ${cli_dir}/check_sigterm.py ${sim} ${cli_work}/sigterm_sweep TERM
                                        sweep ${cli_dir}/data/sweep-long.yaml -j 2)

# The progress of an orbit run of 600 simulated seconds (about 6 s in a Release build, six times
# the second after which progress shows; about 75 s under the sanitizers, run twice within the
# timeout): sparse plain lines on stderr (not a terminal), none with --quiet.
add_test(NAME cli_progress COMMAND ${cli_python} ${cli_dir}/check_progress.py ${sim} ${cli_work}/progress
                                   ${PROJECT_SOURCE_DIR}/data/configs/scole-orbit.yaml --set simulation.duration=600)
set_tests_properties(cli_progress PROPERTIES LABELS "cli;progress" TIMEOUT 300)

# Sweeps: the bundled one (a broken case recorded, the sweep goes on; --resume), a seeded
# random one, and the bundled one under two MPI ranks against -j 2.
add_test(NAME cli_sweep_bundled
         COMMAND ${cli_python} ${cli_dir}/check_sweep.py ${sim} ${cli_work}/sweep_bundled
                 ${PROJECT_SOURCE_DIR}/data/sweeps/roll30-mmax-actuation.yaml ok,ok,ok,ok,ok,ok,ok,ok,ok,input_error)
add_test(NAME cli_sweep_random
         COMMAND ${cli_python} ${cli_dir}/check_sweep.py ${sim} ${cli_work}/sweep_random
                 ${cli_dir}/data/sweep-random.yaml ok,ok,ok,ok,ok,ok,ok)
set_tests_properties(cli_error_json_input cli_error_json_numerical cli_error_json_set cli_sigterm cli_sigint
                     cli_sigterm_sweep cli_sweep_bundled cli_sweep_random PROPERTIES LABELS "cli;sweep" TIMEOUT 300)
if(SCOLE_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli_sweep_mpi
           COMMAND ${cli_python} ${cli_dir}/check_sweep.py ${sim} ${cli_work}/sweep_mpi
                   ${PROJECT_SOURCE_DIR}/data/sweeps/roll30-mmax-actuation.yaml ok,ok,ok,ok,ok,ok,ok,ok,ok,input_error
                   --mpi ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2)
  # OpenMPI never frees what MPI_Init allocates: LeakSanitizer (SCOLE_SANITIZE, .ci/run) would
  # fail every rank at exit; the leak check stays on for everything else.
  set_tests_properties(cli_sweep_mpi PROPERTIES LABELS "cli;sweep;mpi" TIMEOUT 300
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
else()
  message(STATUS "tests/cli: no MPI: cli_sweep_mpi is not built")
endif()

# Whole or not at all (issue 15): SIGKILL at each stage of the commit (SCOLE_SIM_FAULT), stale
# staging, planted symlinks, bad -o, sweep --resume after each kind of damage.
add_test(NAME cli_atomic_outputs
         COMMAND ${cli_python} ${cli_dir}/check_atomic.py ${sim} ${cli_dir}/data ${cli_work}/atomic)
set_tests_properties(cli_atomic_outputs PROPERTIES LABELS "cli;sweep" TIMEOUT 600)

# Runs that never lose a result; --set KEY=null; the traps' warnings; neutral names (issue 14).
add_test(NAME cli_robust
         COMMAND ${cli_python} ${cli_dir}/check_robust.py ${sim} ${PROJECT_SOURCE_DIR}/data/configs ${cli_dir}/data
                 ${cli_work}/robust)
set_tests_properties(cli_robust PROPERTIES LABELS "cli" TIMEOUT 300)

# Hostile and extreme input (issue 15): FIFOs, /dev/zero, huge numbers and strings, deep URDF,
# 2^70 sweep cases, a second YAML document, a quoted sweep value: exit 1 promptly, never a signal.
add_test(NAME cli_hostile COMMAND ${cli_python} ${cli_dir}/check_hostile.py ${sim} ${cli_work}/hostile)
set_tests_properties(cli_hostile PROPERTIES LABELS "cli" TIMEOUT 300)

# --hdf5: results.h5 beside the CSVs (its content: tests/io/hdf5_test.cpp).
if(SCOLE_HAVE_HDF5)
  add_test(NAME cli_hdf5
           COMMAND ${cli_python} ${cli_dir}/check_hdf5.py ${sim} ${cli_work}/hdf5
                   ${PROJECT_SOURCE_DIR}/data/configs/scole-roll30.yaml)
  set_tests_properties(cli_hdf5 PROPERTIES LABELS "cli;hdf5" TIMEOUT 300)
  # The same from the scenario's output section (no plots: the same four files).
  add_test(NAME cli_hdf5_config_key
           COMMAND ${cli_python} ${cli_dir}/check_hdf5.py ${sim} ${cli_work}/hdf5_key
                   ${PROJECT_SOURCE_DIR}/data/configs/scole-roll30.yaml
                   --set output.hdf5=true --set output.plots=false)
  set_tests_properties(cli_hdf5_config_key PROPERTIES LABELS "cli;hdf5" TIMEOUT 300)
endif()
