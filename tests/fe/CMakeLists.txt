# tests/fe: closed-form element and assembly tests (no external reference data).
scole_test(fe_closed_form_test closed_form_test.cpp)  # frequencies, convergence, modal solver
scole_test(fe_element_test element_test.cpp)          # statics, null spaces, mass, reductions
