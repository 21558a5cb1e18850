# The benchmark suite (docs/benchmarks.md, scripts/bench): Google Benchmark kernels, and the
# `bench`-labelled tests that run it briefly and check what it reports (never a time).
find_package(benchmark REQUIRED)

add_executable(strand_bench_kernels kernels.cpp)
target_include_directories(strand_bench_kernels PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(strand_bench_kernels PRIVATE strand::core benchmark::benchmark strand_warnings)
add_dependencies(strand_bench_kernels strand_all_plugins)

add_executable(test_bench test_bench.cpp)
target_link_libraries(test_bench PRIVATE strand_test_support GTest::gtest_main strand_warnings)
target_compile_definitions(test_bench PRIVATE
  STRAND_BENCH_KERNELS="$<TARGET_FILE:strand_bench_kernels>")
set_target_properties(test_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_dependencies(test_bench strand strand_bench_kernels strand_all_plugins)
gtest_discover_tests(test_bench WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS bench)
