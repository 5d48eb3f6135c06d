# The package.consumer test: installs this build into a fresh prefix, then configures, builds
# and runs tests/package/consumer against it. cmake -P with
#   BUILD_DIR (this build), WORK_DIR (scratch, emptied first), CONSUMER_DIR, BUILD_TYPE,
#   CXX_COMPILER, optional LAUNCHER (ccache) and SANITIZE_FLAGS (a sanitized build's libraries
#   need the sanitizer runtime in the consumer too).
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "package test: ${what} failed (${rc}):\n${out}")
  endif()
  message(STATUS "package test: ${what}: ok")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --config ${BUILD_TYPE})
foreach(f lib/cmake/scole/scoleConfig.cmake lib/cmake/scole/scoleConfigVersion.cmake
          include/scole/version.hpp include/scole/model/modes.hpp share/scole/models/scole.yaml)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "package test: ${f} not installed")
  endif()
endforeach()

set(configure_args -S ${CONSUMER_DIR} -B ${consumer_build} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
if(LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
if(SANITIZE_FLAGS)
  list(APPEND configure_args "-DCMAKE_CXX_FLAGS=${SANITIZE_FLAGS}"
       "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZE_FLAGS}")
endif()
run("configure the consumer" ${CMAKE_COMMAND} ${configure_args})
run("build the consumer" ${CMAKE_COMMAND} --build ${consumer_build} --config ${BUILD_TYPE})
run("run the consumer" ${consumer_build}/scole-consumer)
message(STATUS "${last_output}")
