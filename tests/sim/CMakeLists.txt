# tests/sim: the pictures of a run (MakePictures, pictures.hpp) and the scenario's output:
# section. Suites are named sim_* (`ctest -R sim_`). Under the sanitizers, tests/render's
# lsan.supp silences the leaks inside OSMesa, PLplot's driver loader and fontconfig.
set(lsan "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
scole_test(sim_pictures_test pictures_test.cpp ENVIRONMENT ${lsan})
scole_test(sim_format_test format_test.cpp)
scole_test(sim_build_cache_test build_cache_test.cpp)
scole_test(sim_prescribed_drive_test prescribed_drive_test.cpp)
scole_test(sim_mode_clusters_test mode_clusters_test.cpp)
scole_test(sim_sensors_test sensors_test.cpp)
target_include_directories(sim_sensors_test PRIVATE ${PROJECT_SOURCE_DIR}/src)  # sim/jobs/probes.hpp
scole_test(sim_residual_test residual_test.cpp)
