# One library per module; lower modules never link higher ones:
#   core <- math <- fe <- model <- io <- sim <- sweep ; model <- maneuver <- sim;
#   model, integrate <- dynamics <- sim ; scole::scole is the umbrella.
#   render (scene, OSMesa renderer, plots, VTK series) depends on core only; sim draws its
#   pictures with it (sim/pictures.cpp: no render type in sim's headers, hence private).
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in
               ${PROJECT_BINARY_DIR}/include/scole/version.hpp @ONLY)

# scole_module(<name> SOURCES ... DEPS ... PRIVATE_DEPS ...): the static library scole_<name>,
# known as scole::<name> in this build and in the installed package (cmake/ScoleInstall.cmake).
# Its private headers (src/<name>/*.hpp) are included file-relative: no module sees another's.
function(scole_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(scole_${name} STATIC ${M_SOURCES})
  add_library(scole::${name} ALIAS scole_${name})
  set_target_properties(scole_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY SCOLE_MODULE_TARGETS scole_${name})
  target_include_directories(scole_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(scole_${name} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  scole_target_warnings(scole_${name})
endfunction()

scole_module(core SOURCES core/error.cpp core/units.cpp core/input_file.cpp DEPS Eigen3::Eigen)
scole_module(fe SOURCES fe/beam_element.cpp fe/mesh.cpp fe/assembly.cpp fe/modal.cpp
             DEPS scole::core)
target_include_directories(scole_fe SYSTEM PRIVATE ${SCOLE_SPECTRA_INCLUDE})
scole_module(integrate SOURCES integrate/cvode_integrator.cpp integrate/compiled_vector_ops.cpp
                                integrate/compiled_dense_ops.cpp
             DEPS scole::core PRIVATE_DEPS SUNDIALS::cvode SUNDIALS::nvecserial
                  SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint)
# Bit-identical to the library's vector and dense-matrix arithmetic: no contractions into FMAs.
set_source_files_properties(integrate/compiled_vector_ops.cpp integrate/compiled_dense_ops.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
scole_module(model SOURCES model/spacecraft.cpp model/statics.cpp model/modes.cpp model/member_loads.cpp
             DEPS scole::fe)
scole_module(dynamics SOURCES dynamics/inertia_integrals.cpp dynamics/flexible_body.cpp dynamics/nonlinear_free.cpp dynamics/nonlinear_prescribed.cpp dynamics/nonlinear_lab.cpp dynamics/linearize.cpp dynamics/first_order.cpp
             DEPS scole::model scole::integrate)
scole_module(maneuver SOURCES maneuver/profile.cpp maneuver/actuation.cpp maneuver/maneuver_config.cpp
             DEPS scole::model)
scole_module(io SOURCES io/yaml_reader.cpp io/config_node.cpp io/yaml_archive.cpp io/config_override.cpp io/csv.cpp io/hdf5_results.cpp io/model_file.cpp io/urdf_reader.cpp io/json.cpp
                        io/atomic_outputs.cpp io/sha256.cpp
             DEPS scole::model PRIVATE_DEPS yaml-cpp::yaml-cpp urdfdom::urdfdom_model console_bridge::console_bridge
                          OpenSSL::Crypto)
scole_module(sim SOURCES sim/scenario/scenario_file.cpp sim/run_case.cpp sim/build_cache.cpp
                         sim/jobs/plan.cpp sim/jobs/record.cpp sim/jobs/linearised.cpp
                         sim/jobs/run_nonlinear.cpp sim/jobs/run_linear.cpp sim/jobs/analyses.cpp
                         sim/jobs/summarise.cpp sim/jobs/residual.cpp sim/jobs/simulation_job.cpp sim/jobs/modal_job.cpp sim/jobs/probes.cpp
                         sim/pictures/pictures.cpp sim/pictures/pictures_config.cpp sim/pictures/picture_plots.cpp
             DEPS scole::io scole::dynamics scole::maneuver
             PRIVATE_DEPS scole::render)
if(SCOLE_HAVE_HDF5)
  target_link_libraries(scole_io PRIVATE HDF5::HDF5)
  target_compile_definitions(scole_io PRIVATE SCOLE_HAVE_HDF5)
endif()
# sweep: parameter sweeps over a scenario (threads; MPI ranks when built with MPI).
scole_module(sweep SOURCES sweep/sweep_file.cpp sweep/sweep_runner.cpp sweep/communicator.cpp
             DEPS scole::sim PRIVATE_DEPS Threads::Threads)
if(SCOLE_HAVE_MPI)
  target_link_libraries(scole_sweep PRIVATE MPI::MPI_CXX)
  target_compile_definitions(scole_sweep PRIVATE SCOLE_HAVE_MPI)
endif()
scole_module(render SOURCES render/scene.cpp render/image.cpp render/renderer.cpp render/text.cpp
                            render/mesh_file.cpp render/plot.cpp render/vtk_series.cpp
             DEPS scole::core
             PRIVATE_DEPS PkgConfig::OSMESA PkgConfig::STB Freetype::Freetype assimp::assimp
                          PkgConfig::PLPLOTCXX PkgConfig::PLPLOT)

add_library(scole_scole INTERFACE)
add_library(scole::scole ALIAS scole_scole)
set_target_properties(scole_scole PROPERTIES EXPORT_NAME scole)
target_link_libraries(scole_scole INTERFACE scole::sweep scole::sim scole::dynamics scole::integrate scole::maneuver
                      scole::render)
