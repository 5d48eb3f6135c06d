# The CVODE layer: our compiled serial-vector arithmetic against the library's (bit-identical).
scole_test(integrate_vector_ops_test compiled_vector_ops_test.cpp)
target_include_directories(integrate_vector_ops_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(integrate_vector_ops_test PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial
                      SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint)
