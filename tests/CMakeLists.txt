# Test tiers: unit tests per core concern and per plugin (in the plugin's own test/ folder),
# validation against analytic and published values, plugin-loading tests, CLI end to end.
configure_file(support/test_paths.hpp.in ${CMAKE_BINARY_DIR}/generated/test_paths.hpp @ONLY)

add_library(strand_test_support STATIC support/test_support.cpp)
target_include_directories(strand_test_support PUBLIC ${CMAKE_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(strand_test_support PUBLIC strand::core GTest::gtest)


add_subdirectory(plugins)
add_subdirectory(core)
add_subdirectory(validation)
add_subdirectory(cli)
add_subdirectory(output)
add_subdirectory(input_errors)
add_subdirectory(fuzz)
add_subdirectory(sdk)
add_subdirectory(bench)

# core's folders include one another in one direction only (docs/architecture.md).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME architecture.core_layers
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py ${PROJECT_SOURCE_DIR})
