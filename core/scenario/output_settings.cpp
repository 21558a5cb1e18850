#include "core/scenario/output_settings.hpp"

#include <algorithm>

#include "core/geometry/mesh_export.hpp"

namespace strand {

namespace {

void frame_keys(ParamSchema& s) {
  s.integer("every", "write every k-th accepted step, the initial and the last state (default 1)").at_least(1).optional();
  s.real_list("times", "write the first state at or after each of these times (instead of every)").optional();
}

FrameSelection frame_selection(const Params& p) {
  if (p.has("every") && p.has("times")) throw p.error("times", "give every or times, not both");
  FrameSelection s;
  if (p.has("every")) s.every = static_cast<int>(p.integer("every"));
  if (p.has("times")) {
    s.times = p.real_list("times");
    for (double t : s.times)
      if (t < 0.0) throw p.error("times", "times must be >= 0");
    std::sort(s.times.begin(), s.times.end());
  }
  return s;
}

}  // namespace

ParamSchema vtk_output_schema() {
  ParamSchema s;
  frame_keys(s);
  return s;
}

ParamSchema geometry_output_schema() {
  ParamSchema s;
  s.choice("format", geometry::export_format_names(), "file format (gltf2: one file with every frame, animated)")
      .defaults_to(std::string("gltf2"));
  s.real("radius", "radius of the tube drawn around each beam's deformed centerline").positive();
  s.integer("segments", "vertices around the tube").at_least(3).at_most(256).defaults_to(12L);
  frame_keys(s);
  return s;
}

VtkOutputSettings vtk_output_settings(const Params& p) { return {frame_selection(p)}; }

GeometryOutputSettings geometry_output_settings(const Params& p) {
  GeometryOutputSettings g;
  g.format = p.text("format");
  g.radius = p.real("radius");
  g.segments = static_cast<int>(p.integer("segments"));
  g.frames = frame_selection(p);
  return g;
}

}  // namespace strand
