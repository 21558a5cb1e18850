// libFuzzer harness for the centerline import of `geometry:` element sets
// (strand::geometry::read_centerline_file, then the polyline meshing the scenario loader does
// with it). One binary per file format: STRAND_FUZZ_EXTENSION (e.g. "obj") names the file
// the input bytes are written to, so assimp picks its reader by the extension as it does for
// a scenario's file. Bad input must end in the reader's std::runtime_error or the mesher's
// std::invalid_argument, never in a crash, a hang, an abort or an unbounded allocation.
// assimp reads in a child process (core/geometry/child_process.hpp): its crashes, hangs and
// huge allocations on hostile files are read errors in this process, and what the fuzzer
// checks is that they stay so. Coverage guidance comes from the parent's code (decoding the
// child's answer, welding, chaining, meshing); the child's counters die with it, and assimp,
// the system library, is not instrumented anyway.
// Run: scripts/fuzz (bounded time, from tests/fuzz/corpus/geometry-<extension>).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry/centerline_file.hpp"
#include "core/geometry/polyline_mesh.hpp"

#ifndef STRAND_FUZZ_EXTENSION
#error "define STRAND_FUZZ_EXTENSION, the file extension the input is read as (obj, gltf, ...)"
#endif

namespace {

namespace fs = std::filesystem;

// One file per process, rewritten for each input; removed at exit.
struct InputFile {
  fs::path dir = fs::temp_directory_path() / ("strand-fuzz-geometry-" + std::to_string(::getpid()));
  fs::path path = dir / ("input." STRAND_FUZZ_EXTENSION);
  InputFile() { fs::create_directories(dir); }
  ~InputFile() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  void write(const std::uint8_t* data, std::size_t size) const {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
};

// What geometry_set_nodes does with a group: the vertices in the x-y plane, meshed into
// two- and three-node elements of about an eighth of the file's size.
void mesh_group(const strand::geometry::CenterlineFile& file, const strand::geometry::LineGroup& group) {
  std::vector<Eigen::Vector2d> plane;
  for (const auto& v : group.vertices) plane.emplace_back(v.x(), v.y());
  const double element_size = 1e6 * file.tolerance / 8;
  for (int nodes_per_element : {2, 3}) {
    try {
      strand::geometry::mesh_polylines(plane, group.polylines, element_size, nodes_per_element);
    } catch (const std::invalid_argument&) {
      // e.g. a segment of zero length once projected on the plane
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const InputFile input;
  input.write(data, size);
  try {
    // A reader taking 5 s is a hang (libFuzzer's -timeout is 10 s); 1 GiB is far more than
    // an input of 8 KiB can honestly need.
    const strand::geometry::ChildLimits limits{5.0, std::size_t{1} << 30};
    const strand::geometry::CenterlineFile file = strand::geometry::read_centerline_file(input.path, limits);
    for (const auto& group : file.groups) mesh_group(file, group);
  } catch (const std::runtime_error&) {
    // The expected outcome for bad input: "FILE: cannot read ..." or "FILE: no line primitives".
  }
  return 0;
}
