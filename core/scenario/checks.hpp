#pragma once
// Checks a scenario carries against independent values (an exact solution, a published
// number): `strand run` evaluates them on the recorded probes, prints the comparison and
// stores it in run.json.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace strand {

struct CheckSpec {
  enum class At { end, max, min, max_abs, time };
  std::string name;
  std::string probe;       ///< probe name (a column of probes.csv)
  std::size_t column = 0;  ///< index in a recorded row (0 is t)
  At at = At::end;
  double time = 0.0;       ///< for At::time: the record nearest this time
  double expected = 0.0;
  double abs_tolerance = std::numeric_limits<double>::infinity();
  double rel_tolerance = std::numeric_limits<double>::infinity();
  std::string source;      ///< where the expected value comes from
};

struct CheckResult {
  const CheckSpec* spec = nullptr;
  double value = 0.0;
  double abs_error = 0.0;
  double rel_error = 0.0;
  bool passed = false;
};

/// Follows the recorded rows and reduces each check's probe as it asks.
class CheckTracker {
 public:
  explicit CheckTracker(const std::vector<CheckSpec>& specs);
  void observe(const std::vector<double>& row);
  std::vector<CheckResult> results() const;
  /// The running reductions, for checkpoints (kValuesPerCheck per check), and back.
  std::vector<double> save_state() const;
  /// Throws strand::Error when the state does not fit these checks.
  void restore_state(const std::vector<double>& state);
  static constexpr std::size_t kValuesPerCheck = 7;

 private:
  struct Running {
    double last = 0.0, max = -std::numeric_limits<double>::infinity(),
           min = std::numeric_limits<double>::infinity(), max_abs = 0.0, at_time = 0.0,
           time_distance = std::numeric_limits<double>::infinity();
    bool seen = false;
  };
  const std::vector<CheckSpec>& specs_;
  std::vector<Running> running_;
};

/// One line per check: "check NAME: PROBE at END = v, expected e (abs err, rel err) PASS".
std::string format_check(const CheckResult& r);

}  // namespace strand
