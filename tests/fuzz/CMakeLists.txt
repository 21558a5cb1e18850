# libFuzzer harnesses (clang only: the `fuzz` preset). Each is a plain executable run by
# scripts/fuzz for a bounded time.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  return()
endif()
function(strand_add_fuzzer name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

strand_add_fuzzer(fuzz_scenario_loader fuzz_scenario_loader.cpp strand::core)
target_include_directories(fuzz_scenario_loader PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(fuzz_scenario_loader strand_all_plugins)

# The centerline import and its meshing (polyline_mesh.cpp, otherwise in strand_core), one
# binary per format: assimp picks its reader by the extension.
set(STRAND_FUZZ_GEOMETRY_FORMATS obj gltf glb)
foreach(format IN LISTS STRAND_FUZZ_GEOMETRY_FORMATS)
  strand_add_fuzzer(fuzz_geometry_${format} fuzz_geometry_import.cpp strand_geometry_io)
  target_sources(fuzz_geometry_${format} PRIVATE ${CMAKE_SOURCE_DIR}/core/geometry/polyline_mesh.cpp)
  target_compile_definitions(fuzz_geometry_${format} PRIVATE STRAND_FUZZ_EXTENSION="${format}")
endforeach()
add_custom_target(strand_fuzzers)
add_dependencies(strand_fuzzers fuzz_scenario_loader)
foreach(format IN LISTS STRAND_FUZZ_GEOMETRY_FORMATS)
  add_dependencies(strand_fuzzers fuzz_geometry_${format})
endforeach()
