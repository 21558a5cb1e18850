add_library(strand_core SHARED
  error.cpp
  source_location.cpp
  params.cpp
  scenario_document.cpp
  registry.cpp
  plugin_loader.cpp
  model.cpp
  assembler.cpp
  system.cpp
  scenario.cpp
  run_driver.cpp
  output.cpp
  run_job.cpp
  checks.cpp
  checkpoint.cpp
  interrupt.cpp
  modal_analysis.cpp
  stability.cpp
  sweep.cpp
  linalg/linear_solver.cpp
  linalg/klu_solver.cpp
  linalg/banded_lu_solver.cpp
  linalg/umfpack_solver.cpp
  linalg/cholmod_solver.cpp
  linalg/eigen_sparselu_solver.cpp
  linalg/dense_lu_solver.cpp
  element_results.cpp
  conserving_element.cpp
  geometry_sets.cpp
  frame_output.cpp
  vtk_output.cpp
  geometry_output.cpp
  progress.cpp
  geometry/polyline_mesh.cpp
  geometry/tube.cpp
)
# assimp stays inside strand_geometry_io (reading centerlines, writing meshes).
add_subdirectory(geometry)
add_library(strand::core ALIAS strand_core)
# Headers include each other as "core/...": from the source root in the tree, from
# <prefix>/include/strand once installed.
target_include_directories(strand_core PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<INSTALL_INTERFACE:include/strand>)
target_compile_features(strand_core PUBLIC cxx_std_20)
target_link_libraries(strand_core
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Boost::headers
  PRIVATE SuiteSparse::SuiteSparse Boost::filesystem strand_geometry_io ${CMAKE_DL_LIBS} strand_warnings)
set_target_properties(strand_core PROPERTIES OUTPUT_NAME strand_core EXPORT_NAME core)  # strand::core when installed
# Element evaluation and assembly on several threads (run.threads). Optional: without OpenMP
# (e.g. clang without libomp) the same colored order runs on one thread.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  target_link_libraries(strand_core PRIVATE OpenMP::OpenMP_CXX)
  target_compile_definitions(strand_core PRIVATE STRAND_HAVE_OPENMP)
else()
  message(STATUS "OpenMP not found: run.threads > 1 will assemble on one thread")
endif()
