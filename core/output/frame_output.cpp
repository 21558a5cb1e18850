#include "core/output/frame_output.hpp"

#include <algorithm>

#include "core/output/geometry_output.hpp"
#include "core/output/vtk_output.hpp"

namespace strand {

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

nlohmann::json FrameOutput::save_state() const {
  return {{"schedule", schedule_.save_state()}, {"frames", writer_->save_frames()}};
}

void FrameOutput::restore_state(const nlohmann::json& state) {
  schedule_.restore_state(state.at("schedule"));
  writer_->restore_frames(state.at("frames"));
}

void FrameOutput::observe(System& system, const State& state, int steps) {
  if (schedule_.due(steps, state.t)) writer_->write_frame(system, state);
}

void FrameOutput::finish(System& system, const State& last) {
  if (schedule_.last_missing()) writer_->write_frame(system, last);
  writer_->close();
}

std::vector<FrameOutput> make_frame_outputs(const Scenario& scenario, const std::filesystem::path& out_dir) {
  std::vector<FrameOutput> outputs;
  if (const auto& vtk = scenario.output.vtk)
    outputs.emplace_back(vtk->frames, std::make_unique<VtkWriter>(scenario.model, out_dir / "vtk"));
  if (const auto& geometry = scenario.output.geometry)
    outputs.emplace_back(geometry->frames,
                         std::make_unique<GeometryWriter>(scenario.model, out_dir / "geometry", *geometry));
  return outputs;
}

}  // namespace strand
