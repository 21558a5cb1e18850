# The plugin SDK as an outside author meets it, and the guide that teaches it (label "sdk"):
#   ctest --preset release -L sdk
# sdk_install_and_build_example installs this build to a temporary prefix, compiles every
# installed header on its own (installed_headers/), builds plugins/example against the prefix
# with a fresh cmake, runs the example's tests and its two scenarios. It needs the whole build
# (cmake --install copies every installed target); it compiles some 40 files, hence the
# generous timeout on a shared machine.
add_test(NAME sdk_install_and_build_example
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build_example.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work
                 ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER}
                 "-DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                 "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}" "-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}"
                 "-DCMAKE_EXE_LINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 "-DCMAKE_MODULE_LINKER_FLAGS=${CMAKE_MODULE_LINKER_FLAGS}")
set_tests_properties(sdk_install_and_build_example PROPERTIES LABELS sdk TIMEOUT 900)

# docs/writing-plugins.md shows the example's files; it must equal what scripts/render-docs makes.
add_test(NAME sdk_writing_plugins_doc_is_up_to_date
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DDOC=docs/writing-plugins.md -DCHECK=ON
                 -P ${CMAKE_SOURCE_DIR}/scripts/render-docs.cmake)
set_tests_properties(sdk_writing_plugins_doc_is_up_to_date PROPERTIES LABELS "sdk;docs")
