#pragma once
// The sparsity pattern of the equation-space matrices, built once from element connectivity
// plus the couplings controllers declare, and the precomputed map from every element's and
// controller's local matrix entries to value slots, so that assembly allocates nothing.
#include <span>
#include <vector>

#include "core/model.hpp"

namespace strand {

class Assembler {
 public:
  Assembler(const Model& model, const DofMap& dofs);

  /// A compressed matrix with the full pattern and zero values.
  const SparseMatrix& pattern() const { return pattern_; }
  /// Hands the pattern over into `into` (pattern() is empty afterwards): a large model keeps
  /// one copy less. (Eigen 3.4's SparseMatrix has no move assignment: swap, not move.)
  void take_pattern(SparseMatrix& into) {
    into.swap(pattern_);
    SparseMatrix().swap(pattern_);
  }
  /// Value slots of element e of set s: column-major n×n, -1 where a row or column is fixed.
  std::span<const int> element_slots(std::size_t set, std::size_t e) const {
    const std::size_t n2 = element_block_[set];
    return {element_slots_[set].data() + e * n2, n2};
  }
  /// Value slots of force provider c: column-major acts×senses, -1 where fixed.
  std::span<const int> force_slots(std::size_t c) const { return force_slots_[c]; }

  /// The elements of set s in assembly order, grouped by color: no two elements of one color
  /// share a free equation, so a color's elements may be assembled concurrently. Color k is
  /// element_order(s)[color_begin(s)[k] .. color_begin(s)[k + 1]). Greedy coloring in element
  /// order (a chain gets two colors: even and odd elements).
  std::span<const int> element_order(std::size_t set) const { return element_order_[set]; }
  std::span<const int> color_begin(std::size_t set) const { return color_begin_[set]; }
  /// Index of the last group, for elements that found all 64 colors taken (a node shared by
  /// more than 64 elements): its elements may share equations and are assembled serially.
  static constexpr int kUncoloredGroup = 64;

 private:
  SparseMatrix pattern_;
  std::vector<std::size_t> element_block_;
  std::vector<std::vector<int>> element_slots_;
  std::vector<std::vector<int>> force_slots_;
  std::vector<std::vector<int>> element_order_;
  std::vector<std::vector<int>> color_begin_;
};

}  // namespace strand
