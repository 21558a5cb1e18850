add_executable(strand strand/main.cpp strand/scenario_commands.cpp strand/plugins_command.cpp strand/plot_command.cpp
  strand/modes_command.cpp strand/stability_command.cpp
  strand/sweep_command.cpp strand/bench_command.cpp)
target_link_libraries(strand PRIVATE strand::core CLI11::CLI11 strand_warnings)
target_compile_definitions(strand PRIVATE STRAND_VERSION="${PROJECT_VERSION}")  # strand --version
set_target_properties(strand PROPERTIES BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/../lib")
# The built-in plugins are loaded at run time, never linked: build them with the program.
add_dependencies(strand strand_all_plugins)

# `strand sweep --mpi` with Open MPI and Boost.MPI (Debian: libopenmpi-dev openmpi-bin
# libboost-mpi-dev). Optional: without them the rest builds and --mpi says it is missing.
option(STRAND_USE_MPI "Build strand sweep --mpi when MPI and Boost.MPI are found" ON)
set(STRAND_WITH_MPI OFF)
if(STRAND_USE_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
  find_package(Boost 1.74 QUIET COMPONENTS mpi serialization)
  if(MPI_CXX_FOUND AND TARGET Boost::mpi)
    set(STRAND_WITH_MPI ON)
  endif()
endif()
if(STRAND_WITH_MPI)
  target_sources(strand PRIVATE strand/sweep_mpi.cpp)
  target_compile_definitions(strand PRIVATE STRAND_WITH_MPI)
  target_link_libraries(strand PRIVATE Boost::mpi Boost::serialization MPI::MPI_CXX)
  message(STATUS "strand sweep --mpi: with MPI (${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "strand sweep --mpi: not built (MPI or Boost.MPI not found, or STRAND_USE_MPI=OFF)")
endif()
set(STRAND_WITH_MPI ${STRAND_WITH_MPI} PARENT_SCOPE)  # the MPI test needs it
