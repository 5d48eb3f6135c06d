# tests/sweep: expanding sweep files, the table, the results' wire format (scole::sweep).
scole_test(sweep_test sweep_test.cpp)
