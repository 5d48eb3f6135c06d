# tests/render: the scene, the OSMesa renderer (pixels), mesh files, plots, VTK series.
# Suites are named render_* so that `ctest -R render` selects them. Under the sanitizers,
# lsan.supp silences leaks inside OSMesa, PLplot's driver loader and fontconfig (see there).
set(lsan "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
scole_test(render_scene_test scene_test.cpp)
scole_test(render_renderer_test renderer_test.cpp ENVIRONMENT ${lsan})
scole_test(render_mesh_file_test mesh_file_test.cpp)
scole_test(render_plot_test plot_test.cpp ENVIRONMENT ${lsan})
scole_test(render_vtk_series_test vtk_series_test.cpp)
