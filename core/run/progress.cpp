#include "core/run/progress.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace strand {

namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  else std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  return buffer;
}

std::string number(double v, const char* format) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

}  // namespace

ProgressReporter::ProgressReporter(Style style, std::ostream& out, double t_end, Clock clock)
    : style_(style), out_(out), t_end_(t_end), clock_(clock ? std::move(clock) : Clock(steady_seconds)),
      started_(clock_()) {}

nlohmann::json ProgressReporter::snapshot(const RunReport& so_far, double t, double now) const {
  const double elapsed = now - started_;
  nlohmann::json j;
  j["event"] = "progress";
  j["t"] = t;
  j["t_end"] = t_end_;
  j["fraction"] = t_end_ > 0.0 ? t / t_end_ : 1.0;
  j["steps"] = so_far.steps;
  j["newton_iterations"] = so_far.newton_iterations;
  j["step_cuts"] = so_far.cuts.size();
  j["elapsed_s"] = elapsed;
  // Rates from the run so far; unknown (null) until some time has passed.
  if (elapsed > 0.0 && so_far.steps > 0) j["steps_per_s"] = so_far.steps / elapsed;
  else j["steps_per_s"] = nullptr;
  if (elapsed > 0.0 && t > 0.0) j["remaining_s"] = (t_end_ - t) * elapsed / t;
  else j["remaining_s"] = nullptr;
  return j;
}

std::string ProgressReporter::line_of(const nlohmann::json& s) {
  const double rate = s["steps_per_s"].is_null() ? NAN : s["steps_per_s"].get<double>();
  const double left = s["remaining_s"].is_null() ? NAN : s["remaining_s"].get<double>();
  return "t = " + number(s["t"].get<double>(), "%.6g") + " / " + number(s["t_end"].get<double>(), "%.6g") + " (" +
         number(100.0 * s["fraction"].get<double>(), "%.0f") + "%)  " + std::to_string(s["steps"].get<long>()) +
         " steps  " + std::to_string(s["newton_iterations"].get<long>()) + " Newton iterations  " +
         (std::isfinite(rate) ? number(rate, "%.3g") : std::string("?")) + " steps/s  " + clock_text(left) + " left";
}

void ProgressReporter::emit(const nlohmann::json& s) {
  if (style_ == Style::json_lines) {
    out_ << s.dump() << '\n';
  } else {
    out_ << "\r\033[K" << line_of(s);  // carriage return, clear to the end of the line
    line_shown_ = true;
  }
  out_.flush();
}

void ProgressReporter::on_step(const RunReport& so_far, double t) {
  const double now = clock_();
  if (now - last_update_ < min_interval) return;
  last_update_ = now;
  emit(snapshot(so_far, t, now));
}

void ProgressReporter::finish(const RunReport& report) {
  nlohmann::json s = snapshot(report, report.t_reached, clock_());
  if (style_ == Style::json_lines) {
    s["event"] = "end";
    s["status"] = report.completed ? "completed" : report.interrupted ? "interrupted" : "failed";
    s["remaining_s"] = report.completed ? nlohmann::json(0.0) : nlohmann::json(nullptr);
    out_ << s.dump() << '\n';
  } else if (line_shown_) {
    out_ << "\r\033[K";
  }
  out_.flush();
}

}  // namespace strand
