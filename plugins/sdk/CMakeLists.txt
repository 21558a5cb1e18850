# strand::testing: checks any plugin author can run (sdk/testing.hpp), and a GoogleTest
# adapter (sdk/gtest.hpp). Installed with the core; see docs/writing-plugins.md.
add_library(strand_testing STATIC
  src/random_states.cpp
  src/tangent_checks.cpp
  src/rigid_body_check.cpp
  src/schema_check.cpp
  src/builtin_plugins.cpp)
add_library(strand::testing ALIAS strand_testing)
# Included as "sdk/...": from include/ here, from <prefix>/include/strand once installed.
target_include_directories(strand_testing PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:include/strand>)
target_link_libraries(strand_testing PUBLIC strand::core)
# The warning flags only, not a link dependency that the installed package would have to carry.
target_compile_options(strand_testing PRIVATE $<TARGET_PROPERTY:strand_warnings,INTERFACE_COMPILE_OPTIONS>)
set_target_properties(strand_testing PROPERTIES EXPORT_NAME testing POSITION_INDEPENDENT_CODE ON)

if(STRAND_BUILD_TESTS)
  strand_add_test(test_sdk_checks SOURCES test/test_sdk_checks.cpp test/test_host_keys.cpp LIBRARIES strand_testing strand_spring_mass)
endif()
