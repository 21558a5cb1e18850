# Results people can look at: ParaView (VTK) files, geometry import and export through
# assimp, progress, the scenario-format doc and the mesh-to-ParaView tutorial.
find_package(tinyxml2 REQUIRED)  # reads the .vtu and .pvd files back
strand_add_test(test_output
  SOURCES test_vtk_output.cpp test_geometry_import.cpp test_geometry_export.cpp test_progress.cpp
          test_scenario_format_doc.cpp test_plot.cpp test_child_process.cpp
  LIBRARIES strand_svq_beam2d tinyxml2::tinyxml2 assimp::assimp)
add_dependencies(test_output strand)

# Every command of docs/tutorial-mesh-to-paraview.md, run in a scratch folder.
add_test(NAME tutorial_mesh_to_paraview
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_tutorial.sh ${CMAKE_SOURCE_DIR}/docs/tutorial-mesh-to-paraview.md
                 ${CMAKE_SOURCE_DIR} $<TARGET_FILE_DIR:strand>)
