# cmake --install: the public headers (include/scole/**, the generated version.hpp), the module
# libraries, scole-sim (apps/), the bundled data (share/scole/) and the package configuration
# (lib/cmake/scole/): find_package(scole) then gives scole::core ... scole::scole.
include(CMakePackageConfigHelpers)

set(SCOLE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/scole)
set(SCOLE_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/scole)

get_property(_scole_modules GLOBAL PROPERTY SCOLE_MODULE_TARGETS)
install(TARGETS ${_scole_modules} scole_scole EXPORT scoleTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/scole DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/scole/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/scole)
# Models, scenarios, sweeps and reference values keep their relative layout (a config names its
# model as ../models/...); the invalid/ examples are test inputs, not data.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/models ${PROJECT_SOURCE_DIR}/data/configs
                  ${PROJECT_SOURCE_DIR}/data/sweeps ${PROJECT_SOURCE_DIR}/data/reference
        DESTINATION ${SCOLE_INSTALL_DATADIR}
        PATTERN invalid EXCLUDE)

install(EXPORT scoleTargets NAMESPACE scole:: DESTINATION ${SCOLE_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/scoleConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/scoleConfig.cmake
                              INSTALL_DESTINATION ${SCOLE_INSTALL_CMAKEDIR}
                              PATH_VARS SCOLE_INSTALL_DATADIR)
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/scoleConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/scoleConfig.cmake ${PROJECT_BINARY_DIR}/scoleConfigVersion.cmake
        DESTINATION ${SCOLE_INSTALL_CMAKEDIR})
