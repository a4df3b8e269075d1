# Install rules and the exported CMake package: downstream projects call
#   find_package(zipit CONFIG REQUIRED)  and link  zipit::zipit  (everything) or single stages:
#   zipit::mesh, zipit::decompose, zipit::atlas, zipit::param, zipit::spiral, zipit::ribbon,
#   zipit::unfold, zipit::plan. zipit_openmp_hook is not installed (see the top-level
#   CMakeLists.txt).
include(CMakePackageConfigHelpers)

set(ZIPIT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/zipit)

get_property(zipit_modules GLOBAL PROPERTY ZIPIT_MODULES)
install(TARGETS ${zipit_modules} zipit EXPORT zipitTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/zipit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET zipit_cli)
  install(TARGETS zipit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(EXPORT zipitTargets NAMESPACE zipit:: DESTINATION ${ZIPIT_CMAKE_DIR})
configure_package_config_file(cmake/zipitConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/zipitConfig.cmake INSTALL_DESTINATION ${ZIPIT_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/zipitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/zipitConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/zipitConfigVersion.cmake
        DESTINATION ${ZIPIT_CMAKE_DIR})
