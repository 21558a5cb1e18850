# Every header an installed strand ships compiles on its own: one translation unit per header
# under <prefix>/include/strand (core/api, core/plugin, sdk), which includes that header and
# nothing else (twice, so a missing include guard fails too), compiled with the installed
# package's usage requirements alone (strand::core, strand::testing: C++20, the include
# directory, Eigen, yaml-cpp, nlohmann_json, Boost) and strand's warning flags.
#
#   cmake -S tests/sdk/installed_headers -B B -DCMAKE_PREFIX_PATH=<prefix> -DCMAKE_COMPILE_WARNING_AS_ERROR=ON
#   cmake --build B
#
# tests/sdk/install_and_build_example.sh runs it against a fresh install. A header that
# needs one that is not installed, or that leans on what its includer included first, fails.
cmake_minimum_required(VERSION 3.25)
project(strand_installed_headers LANGUAGES CXX)

find_package(strand 0.1 REQUIRED)
find_package(GTest REQUIRED)  # sdk/gtest.hpp is the GoogleTest adapter

# <prefix>/lib/cmake/strand -> <prefix>/include/strand
cmake_path(GET strand_DIR PARENT_PATH lib_cmake)
cmake_path(GET lib_cmake PARENT_PATH lib)
cmake_path(GET lib PARENT_PATH prefix)
set(include_root ${prefix}/include/strand)

set(sources "")
foreach(folder core/api core/plugin sdk)
  file(GLOB headers RELATIVE ${include_root} ${include_root}/${folder}/*.hpp)
  if(NOT headers)
    message(FATAL_ERROR "no headers installed in ${include_root}/${folder}")
  endif()
  list(LENGTH headers count)
  message(STATUS "${folder}: ${count} headers")
  foreach(header IN LISTS headers)
    string(MAKE_C_IDENTIFIER ${header} stem)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/tu/${stem}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT "#include \"${header}\"\n#include \"${header}\"\n")
    list(APPEND sources ${source})
  endforeach()
endforeach()

add_library(installed_headers OBJECT ${sources})
target_link_libraries(installed_headers PRIVATE strand::core strand::testing GTest::gtest strand_warnings)
