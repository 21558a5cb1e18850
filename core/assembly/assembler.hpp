#pragma once
// The sparsity pattern of the equation-space matrices, built once from element connectivity
// plus the couplings controllers declare, and the precomputed map from every element's and
// controller's local matrix entries to value slots, so that assembly allocates nothing.
#include <span>
#include <vector>

#include "core/model/model.hpp"

namespace strand {

class Assembler {
 public:
  /// The pattern and the coloring; the value slots only with map_slots().
  Assembler(const Model& model, const DofMap& dofs);
  /// Maps every element's and controller's local entries to value slots of pattern() (before
  /// take_pattern). A System that assembles straight into a band computes positions instead,
  /// and never calls it.
  void map_slots(const Model& model, const DofMap& dofs);

  /// A compressed matrix with the full pattern and zero values.
  const SparseMatrix& pattern() const { return pattern_; }
  /// Hands the pattern over into `into` (pattern() is empty afterwards): a large model keeps
  /// one copy less. (Eigen 3.4's SparseMatrix has no move assignment: swap, not move.)
  void take_pattern(SparseMatrix& into) {
    into.swap(pattern_);
    SparseMatrix().swap(pattern_);
  }
  /// Value slots of element e of set s (after map_slots): column-major n×n, -1 where a row or
  /// column is fixed.
  std::span<const int> element_slots(std::size_t set, std::size_t e) const {
    const std::size_t n2 = element_block_[set];
    return {element_slots_[set].data() + e * n2, n2};
  }
  /// Value slots of force provider c (after map_slots): column-major acts×senses, -1 where fixed.
  std::span<const int> force_slots(std::size_t c) const { return force_slots_[c]; }

  /// The elements of set s in assembly order, grouped by color and, within a color, into
  /// blocks of consecutive elements: no two blocks of one color share a free equation, so a
  /// color's blocks may be assembled concurrently, each by one thread in element order.
  /// Block k is element_order(s)[block_begin(s)[k] .. block_begin(s)[k + 1]); color c is blocks
  /// color_blocks(s)[c] .. color_blocks(s)[c + 1]. Greedy coloring of blocks of
  /// kBlockElements in element order (a chain gets two colors: even and odd blocks), or of
  /// single elements when the blocks of a badly numbered mesh would need too many colors.
  std::span<const int> element_order(std::size_t set) const { return element_order_[set]; }
  std::span<const int> block_begin(std::size_t set) const { return block_begin_[set]; }
  std::span<const int> color_blocks(std::size_t set) const { return color_blocks_[set]; }
  /// Index of the last group, for blocks that found all 64 colors taken (a node shared by
  /// more than 64 blocks): its blocks may share equations and are assembled serially.
  static constexpr int kUncoloredGroup = 64;
  /// Elements a block: enough that a thread streams through its own part of the matrix,
  /// few enough that a set of 2048 elements still has blocks for two threads to share.
  static constexpr int kBlockElements = 128;

 private:
  SparseMatrix pattern_;
  std::vector<std::size_t> element_block_;
  std::vector<std::vector<int>> element_slots_;
  std::vector<std::vector<int>> force_slots_;
  std::vector<std::vector<int>> element_order_;
  std::vector<std::vector<int>> block_begin_;
  std::vector<std::vector<int>> color_blocks_;
};

}  // namespace strand
