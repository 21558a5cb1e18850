#include "core/frame_output.hpp"

#include <algorithm>

#include "core/geometry/mesh_export.hpp"
#include "core/geometry_output.hpp"
#include "core/vtk_output.hpp"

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

bool FrameSchedule::due(int steps, double t) {
  bool frame = false;
  if (selection_.times.empty()) {
    frame = steps % selection_.every == 0;
  } else {
    const double slack = 1e-9 * std::max(1.0, std::abs(t));
    while (next_time_ < selection_.times.size() && selection_.times[next_time_] <= t + slack) {
      frame = true;
      ++next_time_;
    }
  }
  seen_any_ = true;
  last_was_frame_ = frame;
  return frame;
}

nlohmann::json FrameSchedule::save_state() const {
  return {{"next_time", next_time_}, {"seen_any", seen_any_}, {"last_was_frame", last_was_frame_}};
}

void FrameSchedule::restore_state(const nlohmann::json& state) {
  next_time_ = state.at("next_time").get<std::size_t>();
  seen_any_ = state.at("seen_any").get<bool>();
  last_was_frame_ = state.at("last_was_frame").get<bool>();
}

nlohmann::json FrameWriter::save_state() const { return {{"schedule", schedule_.save_state()}, {"frames", save_frames()}}; }

void FrameWriter::restore_state(const nlohmann::json& state) {
  schedule_.restore_state(state.at("schedule"));
  restore_frames(state.at("frames"));
}

void FrameWriter::observe(System& system, const State& state, int steps) {
  if (schedule_.due(steps, state.t)) write_frame(system, state);
}

void FrameWriter::finish(System& system, const State& last) {
  if (schedule_.last_missing()) write_frame(system, last);
  close();
}

std::vector<std::unique_ptr<FrameWriter>> make_frame_writers(const Scenario& scenario,
                                                             const std::filesystem::path& out_dir) {
  std::vector<std::unique_ptr<FrameWriter>> writers;
  if (scenario.output.vtk)
    writers.push_back(std::make_unique<VtkWriter>(scenario.model, out_dir / "vtk", *scenario.output.vtk));
  if (scenario.output.geometry)
    writers.push_back(std::make_unique<GeometryWriter>(scenario.model, out_dir / "geometry", *scenario.output.geometry));
  return writers;
}

}  // namespace strand
