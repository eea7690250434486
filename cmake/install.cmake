# install() and export() rules: `cmake --install` lays out lib/, include/ and
# lib/cmake/tread/ (tread-config.cmake, tread-config-version.cmake, tread-targets.cmake), so a
# consumer's find_package(tread) gives it tread::tread. The build tree exports the same targets,
# so tread_DIR=<build dir> works without installing. Skipped for the Python wheel (SKBUILD),
# which ships only the module, and when TREAD_INSTALL is off (the default when another project
# builds tread with add_subdirectory or FetchContent).
if(NOT TREAD_INSTALL OR SKBUILD)
  return()
endif()

include(CMakePackageConfigHelpers)
set(tread_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/tread)

install(TARGETS tread EXPORT tread-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/tread DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/tread/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tread)
install(EXPORT tread-targets NAMESPACE tread:: DESTINATION ${tread_cmake_dir})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/tread-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tread-config.cmake INSTALL_DESTINATION ${tread_cmake_dir})
# 0.x: a minor release may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tread-config-version.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tread-config.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/tread-config-version.cmake DESTINATION ${tread_cmake_dir})

export(EXPORT tread-targets NAMESPACE tread:: FILE ${CMAKE_CURRENT_BINARY_DIR}/tread-targets.cmake)
