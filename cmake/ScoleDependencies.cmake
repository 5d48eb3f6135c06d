# Third-party packages (Debian 12 names, CMake targets and their pitfalls: docs/building.md).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
# Spectra (header-only, libspectra-dev): sparse shift-invert Lanczos for the lowest modes.
find_path(SCOLE_SPECTRA_INCLUDE Spectra/SymGEigsShiftSolver.h REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense
             sunnonlinsolfixedpoint)
# urdfdom 3.0 (liburdfdom-dev): rigid parts of a model from a URDF file. No version in
# find_package (its config has none). urdfdom_model brings console_bridge and tinyxml, which
# src/io/urdf_reader.cpp uses directly (to capture urdfdom's log, to locate XML errors).
find_package(urdfdom REQUIRED)
# render: OSMesa (software off-screen GL; do not also link libGL), PLplot's C++ binding (its
# CMake config is broken on Debian 12: pkg-config), stb (PNG; implementation in libstb.so),
# FreeType (labels), assimp (mesh files).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PLPLOTCXX REQUIRED IMPORTED_TARGET plplot-c++)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)   # plsexit, plsabort: C library
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(Freetype REQUIRED)
find_package(assimp 5.2 REQUIRED)
# OpenSSL's libcrypto (libssl-dev): SHA-256 of the result manifests (io/sha256.cpp only).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# Threads (sweep worker pool).
find_package(Threads REQUIRED)
# OpenMPI (libopenmpi-dev, openmpi-bin): optional; with it `mpiexec -n N scole-sim sweep ...`
# spreads a sweep's cases over the ranks. SCOLE_MPI=OFF builds without it.
option(SCOLE_MPI "Build MPI support for sweeps if MPI is found" ON)
set(SCOLE_HAVE_MPI OFF)
if(SCOLE_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(SCOLE_HAVE_MPI ON)
    message(STATUS "scole-sim: MPI ${MPI_CXX_VERSION} found: sweeps run across mpiexec ranks")
  else()
    message(STATUS "scole-sim: MPI not found: sweeps run on threads of one process only")
  endif()
else()
  message(STATUS "scole-sim: SCOLE_MPI=OFF: sweeps run on threads of one process only")
endif()
# HDF5 (libhdf5-dev; serial, C API through the CXX component's target): optional
# `--hdf5` output, one results.h5 per run. SCOLE_HDF5=OFF builds without it.
option(SCOLE_HDF5 "Build the --hdf5 output if HDF5 is found" ON)
set(SCOLE_HAVE_HDF5 OFF)
if(SCOLE_HDF5)
  find_package(HDF5 COMPONENTS CXX)
  if(HDF5_FOUND AND TARGET HDF5::HDF5)
    set(SCOLE_HAVE_HDF5 ON)
    message(STATUS "scole-sim: HDF5 ${HDF5_VERSION} found: --hdf5 writes results.h5")
  else()
    message(STATUS "scole-sim: HDF5 not found: no --hdf5 output")
  endif()
endif()
