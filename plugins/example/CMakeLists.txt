# An outside strand plugin: its own project, built against an installed strand.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<strand install prefix>
#   cmake --build build && ctest --test-dir build
#   STRAND_PLUGIN_PATH=build <prefix>/bin/strand plugins
cmake_minimum_required(VERSION 3.25)
project(strand_example_plugin VERSION 1.0.0 LANGUAGES CXX)

find_package(strand 0.1 REQUIRED)

# The code, as a static library that the plugin and the unit tests both link.
strand_add_kernel_library(example_kernel SOURCES src/hinge_spring.cpp src/hinge_pd.cpp src/nodal_load.cpp
                          src/roller.cpp src/exponential_rise.cpp src/backward_euler.cpp)
target_include_directories(example_kernel PUBLIC src)

# The plugin: build/strand_plugin_example.so.
strand_add_plugin(example SOURCES src/register.cpp LIBRARIES example_kernel)

option(BUILD_TESTING "Build the unit tests" ON)
if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(example_tests test/test_hinge_spring.cpp test/test_hinge_pd.cpp test/test_nodal_load.cpp
                 test/test_roller.cpp test/test_exponential_rise.cpp test/test_backward_euler.cpp test/test_plugin.cpp)
  target_link_libraries(example_tests PRIVATE example_kernel strand::testing GTest::gtest_main strand_warnings)
  # test_plugin.cpp loads the plugin itself, as strand does.
  target_compile_definitions(example_tests PRIVATE EXAMPLE_PLUGIN_FILE="$<TARGET_FILE:strand_plugin_example>")
  add_dependencies(example_tests strand_plugin_example)
  gtest_discover_tests(example_tests)
endif()
