#include "core/scenario/checks.hpp"

#include <cmath>
#include <sstream>

#include "core/api/error.hpp"

namespace strand {

CheckTracker::CheckTracker(const std::vector<CheckSpec>& specs) : specs_(specs), running_(specs.size()) {}

void CheckTracker::observe(const std::vector<double>& row) {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const double x = row[specs_[i].column];
    Running& r = running_[i];
    r.seen = true;
    r.last = x;
    r.max = std::max(r.max, x);
    r.min = std::min(r.min, x);
    r.max_abs = std::max(r.max_abs, std::abs(x));
    const double distance = std::abs(row[0] - specs_[i].time);
    if (distance < r.time_distance) {
      r.time_distance = distance;
      r.at_time = x;
    }
  }
}

std::vector<CheckResult> CheckTracker::results() const {
  std::vector<CheckResult> out;
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const CheckSpec& s = specs_[i];
    const Running& r = running_[i];
    CheckResult c;
    c.spec = &s;
    switch (s.at) {
      case CheckSpec::At::end: c.value = r.last; break;
      case CheckSpec::At::max: c.value = r.max; break;
      case CheckSpec::At::min: c.value = r.min; break;
      case CheckSpec::At::max_abs: c.value = r.max_abs; break;
      case CheckSpec::At::time: c.value = r.at_time; break;
    }
    c.abs_error = std::abs(c.value - s.expected);
    c.rel_error = s.expected != 0.0 ? c.abs_error / std::abs(s.expected) : c.abs_error;
    c.passed = r.seen && std::isfinite(c.value) && c.abs_error <= s.abs_tolerance && c.rel_error <= s.rel_tolerance;
    out.push_back(c);
  }
  return out;
}

std::vector<double> CheckTracker::save_state() const {
  std::vector<double> out;
  for (const Running& r : running_)
    out.insert(out.end(), {r.last, r.max, r.min, r.max_abs, r.at_time, r.time_distance, r.seen ? 1.0 : 0.0});
  return out;
}

void CheckTracker::restore_state(const std::vector<double>& state) {
  if (state.size() != kValuesPerCheck * running_.size())
    throw Error("the saved check state holds " + std::to_string(state.size()) + " values, expected " +
                std::to_string(kValuesPerCheck * running_.size()));
  for (std::size_t i = 0; i < running_.size(); ++i) {
    const double* x = state.data() + kValuesPerCheck * i;
    running_[i] = {x[0], x[1], x[2], x[3], x[4], x[5], x[6] != 0.0};
  }
}

std::string format_check(const CheckResult& r) {
  static const char* at_names[] = {"end", "max", "min", "max |.|", "t="};
  const CheckSpec& s = *r.spec;
  std::ostringstream o;
  o.precision(8);
  o << "check " << s.name << ": " << s.probe << " at " << at_names[static_cast<int>(s.at)];
  if (s.at == CheckSpec::At::time) o << s.time;
  o << " = " << r.value << ", expected " << s.expected;
  o.precision(3);
  o << " (abs err " << r.abs_error << ", rel err " << r.rel_error << ") " << (r.passed ? "PASS" : "FAIL");
  if (!s.source.empty()) o << " [" << s.source << "]";
  return o.str();
}

}  // namespace strand
