# The only code that includes assimp: reading centerlines and writing meshes. A static
# library linked privately into strand_core; its headers expose no assimp type.
add_library(strand_geometry_io STATIC centerline_file.cpp child_process.cpp mesh_export.cpp)
set_target_properties(strand_geometry_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(strand_geometry_io PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
target_compile_features(strand_geometry_io PUBLIC cxx_std_20)
target_link_libraries(strand_geometry_io PUBLIC Eigen3::Eigen PRIVATE assimp::assimp strand_warnings)
