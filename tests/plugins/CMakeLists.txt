# Deliberately broken plugins for the loader tests, in their own directory (and bad_tangent,
# a well-formed plugin with a wrong element tangent, for run.check_tangents).
function(strand_add_test_plugin name)
  add_library(strand_plugin_${name} MODULE ${name}.cpp)
  target_link_libraries(strand_plugin_${name} PRIVATE strand::core)
  set_target_properties(strand_plugin_${name} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/plugins
                        BUILD_RPATH "$ORIGIN/../../lib")
  set_property(GLOBAL APPEND PROPERTY STRAND_PLUGINS strand_plugin_${name})
endfunction()
foreach(p good bad_abi bad_signature no_abi no_entry throwing duplicate bad_tangent)
  strand_add_test_plugin(${p})
endforeach()

# The same plugins seen through the strand command (strand plugins / validate / run).
strand_add_test(test_plugins_command SOURCES test_plugins_command.cpp)
add_dependencies(test_plugins_command strand)
