# The CVODE layer: our compiled vector and dense-matrix arithmetic against the library's
# (bit-identical).
foreach(t vector dense)
  scole_test(integrate_${t}_ops_test compiled_${t}_ops_test.cpp)
  target_include_directories(integrate_${t}_ops_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(integrate_${t}_ops_test PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial
                        SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint)
endforeach()
# The step bounds (breakpoints as stop times, the step capped while a forcing acts).
scole_test(integrate_step_bounds_test step_bounds_test.cpp)
