add_library(strand_core SHARED
  api/conserving_element.cpp api/element_results.cpp api/error.cpp api/params.cpp api/source_location.cpp
  plugin/plugin_loader.cpp plugin/registry.cpp
  model/model.cpp
  linalg/banded_lu_solver.cpp linalg/cholmod_solver.cpp linalg/dense_lu_solver.cpp linalg/eigen_sparselu_solver.cpp linalg/klu_solver.cpp linalg/linear_solver.cpp linalg/umfpack_solver.cpp
  assembly/assembler.cpp assembly/band_assembly.cpp assembly/energies.cpp assembly/system.cpp assembly/system_elements.cpp assembly/system_energy_momentum.cpp
  scenario/checks.cpp scenario/output_settings.cpp scenario/geometry_sets.cpp scenario/scenario.cpp scenario/scenario_schemas.cpp scenario/sweep_settings.cpp scenario/scenario_document.cpp
  output/double_bits.cpp output/frame_output.cpp output/geometry_output.cpp output/result_files.cpp output/vtk_output.cpp
  run/checkpoint.cpp run/interrupt.cpp run/progress.cpp run/run_driver.cpp run/run_job.cpp run/tangent_check.cpp
  analysis/modal_analysis.cpp analysis/stability.cpp analysis/sweep.cpp
  geometry/polyline_mesh.cpp geometry/tube.cpp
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
