#pragma once
// Flat lists of doubles for Integrator::save_state / restore_state: scalars and vectors one
// after the other, read back in the same order with the length checked.
#include <span>
#include <string>
#include <vector>

#include "core/api/error.hpp"
#include "core/api/types.hpp"

namespace strand {

struct SavedVectors {
  std::vector<double> values;
  SavedVectors& scalar(double x) {
    values.push_back(x);
    return *this;
  }
  SavedVectors& vector(const Vector& v) {
    values.insert(values.end(), v.data(), v.data() + v.size());
    return *this;
  }
};

class SavedVectorsReader {
 public:
  /// Throws strand::Error naming `who` unless state holds exactly `expected` values.
  SavedVectorsReader(const std::string& who, std::span<const double> state, std::size_t expected) : state_(state) {
    if (state.size() != expected)
      throw Error(who + ": the saved integrator state holds " + std::to_string(state.size()) + " values, expected " +
                  std::to_string(expected) + " (a checkpoint of another model?)");
  }
  double scalar() { return state_[next_++]; }
  void vector(Vector& out, Eigen::Index size) {
    out = Eigen::Map<const Vector>(state_.data() + next_, size);
    next_ += static_cast<std::size_t>(size);
  }

 private:
  std::span<const double> state_;
  std::size_t next_ = 0;
};

}  // namespace strand
