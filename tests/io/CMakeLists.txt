# tests/io: strict YAML reading (io::LoadModel, the config archives, InputError messages) and the results writers
# (io::Json, io::AtomicOutputs), rigid parts from URDF. Suites are named io_* so that
# `ctest -R io_` selects them.
scole_test(io_model_file_test model_file_test.cpp)
scole_test(io_input_error_test input_error_test.cpp)
scole_test(io_json_test json_test.cpp)
scole_test(io_atomic_outputs_test atomic_outputs_test.cpp)
scole_test(io_urdf_test urdf_test.cpp)
if(SCOLE_HAVE_HDF5)
  scole_test(io_hdf5_test hdf5_test.cpp)
  target_link_libraries(io_hdf5_test PRIVATE HDF5::HDF5)
endif()
scole_test(io_config_override_test config_override_test.cpp)
scole_test(io_yaml_archive_test yaml_archive_test.cpp)
scole_test(io_hostile_input_test hostile_input_test.cpp)
scole_test(io_csv_test csv_test.cpp)
