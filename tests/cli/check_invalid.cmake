# Runs scole-sim on one scenario that must be rejected, and checks that it fails cleanly:
#   exit code 1; stderr "scole-sim: error: ..." containing the file's `# expect:` substring and a
#   file:line location (`.yaml:<line>:`); nothing on stdout; the -o directory holds only
#   error.json (and its manifest.json, docs/results.md "Guarantees"), status input_error (no
#   result file).
# Usage: cmake -DSIM=<scole-sim> -DCONFIG=<scenario.yaml> -DWORK=<scratch dir> -P check_invalid.cmake
cmake_minimum_required(VERSION 3.20)  # new policies: "@WORK@" stays literal (CMP0053)
foreach(v SIM CONFIG WORK)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "check_invalid.cmake: -D${v}=... is required")
  endif()
endforeach()

# The first line says what the error message must contain. Read it with file(READ): the
# substring may contain ';', which file(STRINGS) would treat as a list separator.
file(READ "${CONFIG}" head LIMIT 4096)
if(NOT head MATCHES "^# expect: ([^\r\n]+)")
  message(FATAL_ERROR "${CONFIG}: the first line must be '# expect: <substring of the error message>'")
endif()
string(STRIP "${CMAKE_MATCH_1}" expect)

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(out_dir "${WORK}/out")

execute_process(COMMAND "${SIM}" "${CONFIG}" -o "${out_dir}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)

set(problems "")
if(NOT rc STREQUAL "1")
  string(APPEND problems "\n  exit code is '${rc}', expected 1 (bad input)")
endif()
if(NOT err MATCHES "^scole-sim: error: ")
  string(APPEND problems "\n  stderr does not start with 'scole-sim: error: '")
endif()
string(FIND "${err}" "${expect}" at)
if(at EQUAL -1)
  string(APPEND problems "\n  stderr does not contain the expected text: ${expect}")
endif()
if(NOT err MATCHES "\\.yaml:[0-9]+:")
  string(APPEND problems "\n  stderr names no file:line location (no '.yaml:<line>:')")
endif()
if(NOT out STREQUAL "")
  string(APPEND problems "\n  something was printed on stdout")
endif()
file(GLOB written RELATIVE "${out_dir}" "${out_dir}/*" "${out_dir}/.*")
list(SORT written)
if(NOT written STREQUAL "error.json;manifest.json")
  string(APPEND problems "\n  ${out_dir} holds '${written}', expected only error.json and manifest.json")
else()
  file(READ "${out_dir}/error.json" error_json)
  if(NOT error_json MATCHES "\"status\": \"input_error\"")
    string(APPEND problems "\n  error.json does not say input_error:\n${error_json}")
  endif()
endif()

if(problems)
  message(FATAL_ERROR "${CONFIG}:${problems}\n--- stderr:\n${err}\n--- stdout:\n${out}")
endif()
file(REMOVE_RECURSE "${WORK}")
