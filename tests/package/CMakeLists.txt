# package.consumer: cmake --install into a scratch prefix, then a project outside this tree
# finds it (find_package(scole)), links scole::scole and computes the SCOLE free-free modes.
set(_sanitize_flags "")
if(SCOLE_SANITIZE)
  set(_sanitize_flags "-fsanitize=address,undefined")
endif()
add_test(NAME package.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-test
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DBUILD_TYPE=$<CONFIG>
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -DSANITIZE_FLAGS=${_sanitize_flags}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(package.consumer PROPERTIES TIMEOUT 300 LABELS package)
