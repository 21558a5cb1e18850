strand_add_test(test_cli SOURCES test_cli.cpp)
add_dependencies(test_cli strand)
strand_add_test(test_sweep SOURCES test_sweep.cpp)
add_dependencies(test_sweep strand)
if(STRAND_WITH_MPI)  # the 2-rank test runs mpirun
  target_compile_definitions(test_sweep PRIVATE STRAND_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
strand_add_test(test_restart SOURCES test_restart.cpp LIBRARIES strand_core)
add_dependencies(test_restart strand)
