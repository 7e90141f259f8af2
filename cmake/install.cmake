# `cmake --install`: the core library, its headers and a CMake package
# (find_package(cadseg [COMPONENTS synth step brep]) -> cadseg::cadseg,
# cadseg::synth, cadseg::step, cadseg::brep), plus the `cadseg` tool.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(CADSEG_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cadseg)

install(TARGETS cadseg EXPORT cadsegTargets FILE_SET HEADERS)
install(EXPORT cadsegTargets NAMESPACE cadseg:: DESTINATION ${CADSEG_CMAKE_DIR})
install(TARGETS cadseg_synth EXPORT cadseg-synthTargets FILE_SET HEADERS)
install(EXPORT cadseg-synthTargets NAMESPACE cadseg:: DESTINATION ${CADSEG_CMAKE_DIR})
if(TARGET cadseg_step)
  install(TARGETS cadseg_step EXPORT cadseg-stepTargets FILE_SET HEADERS)
  install(EXPORT cadseg-stepTargets NAMESPACE cadseg:: DESTINATION ${CADSEG_CMAKE_DIR})
endif()
if(TARGET cadseg_brep)
  install(TARGETS cadseg_brep EXPORT cadseg-brepTargets FILE_SET HEADERS)
  install(EXPORT cadseg-brepTargets NAMESPACE cadseg:: DESTINATION ${CADSEG_CMAKE_DIR})
endif()
install(TARGETS cadseg_cli)
# The STEP verbs' helper (apps/cli/CMakeLists.txt), found by `cadseg` there.
if(TARGET cadseg_occt)
  install(TARGETS cadseg_occt DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/cadseg)
endif()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cadsegConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cadsegConfig.cmake INSTALL_DESTINATION ${CADSEG_CMAKE_DIR})
# 0.x: a minor version may break the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cadsegConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cadsegConfig.cmake ${PROJECT_BINARY_DIR}/cadsegConfigVersion.cmake
        DESTINATION ${CADSEG_CMAKE_DIR})
