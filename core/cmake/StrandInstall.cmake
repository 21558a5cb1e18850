# What `cmake --install <build> --prefix P` puts under P:
#
#   bin/strand                          the command (RPATH $ORIGIN/../lib)
#   lib/libstrand_core.so               the core library
#   lib/libstrand_testing.a             the SDK test helpers (strand::testing)
#   lib/strand/plugins/*.so             the built-in plugins (by strand_add_plugin; RPATH $ORIGIN/../..)
#   include/strand/core/api/*.hpp       what a plugin implements and calls (elements, controllers,
#                                       integrators and the equations they see, parameters, errors)
#   include/strand/core/plugin/*.hpp    registration, the ABI record, the loader
#   include/strand/sdk/*.hpp            the SDK test-helper headers, included as "sdk/..."
#   lib/cmake/strand/                   the CMake package: find_package(strand) gives strand::core,
#                                       strand::testing and strand_add_plugin()
include(CMakePackageConfigHelpers)

set(STRAND_PACKAGE_DIR lib/cmake/strand)

install(TARGETS strand RUNTIME DESTINATION bin)
install(TARGETS strand_core strand_testing EXPORT strandTargets
        LIBRARY DESTINATION lib
        ARCHIVE DESTINATION lib)

# The SDK is core/api and core/plugin: nothing in them includes the rest of core
# (tests/architecture/check_layers.py), and each compiles on its own (tests/sdk).
foreach(folder api plugin)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/${folder}/ DESTINATION include/strand/core/${folder}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/plugins/sdk/include/sdk DESTINATION include/strand
        FILES_MATCHING PATTERN "*.hpp")

install(EXPORT strandTargets NAMESPACE strand:: DESTINATION ${STRAND_PACKAGE_DIR} FILE strandTargets.cmake)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/strandConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/package/strandConfig.cmake
                              INSTALL_DESTINATION ${STRAND_PACKAGE_DIR})
# 0.x: a new minor version may change the plugin interfaces (the loader's ABI check refuses
# a mismatched plugin anyway).
write_basic_package_version_file(${CMAKE_BINARY_DIR}/package/strandConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/package/strandConfig.cmake
              ${CMAKE_BINARY_DIR}/package/strandConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/StrandPlugin.cmake
        DESTINATION ${STRAND_PACKAGE_DIR})
