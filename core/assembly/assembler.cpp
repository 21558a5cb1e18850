#include "core/assembly/assembler.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

#include "core/api/error.hpp"

namespace strand {

namespace {

// The pattern from every coupled pair of free equations, in two passes over the couplings
// (count, then fill one flat array) so that building it allocates a few large arrays rather
// than a vector per column, which would stay in the process's heap after they are freed.
// for_each_coupling(visit) calls visit(row_equations, column_equations) for each coupling.
template <class ForEachCoupling>
SparseMatrix build_pattern(int n, ForEachCoupling&& for_each_coupling) {
  std::vector<long long> begin(static_cast<std::size_t>(n) + 1, 0);
  for (int c = 0; c < n; ++c) begin[static_cast<std::size_t>(c) + 1] = 1;  // the diagonal: every pivot has a slot
  for_each_coupling([&](std::span<const int> rows, std::span<const int> cols) {
    const long long free_rows = std::count_if(rows.begin(), rows.end(), [](int r) { return r >= 0; });
    for (int c : cols)
      if (c >= 0) begin[static_cast<std::size_t>(c) + 1] += free_rows;
  });
  for (int c = 0; c < n; ++c) begin[static_cast<std::size_t>(c) + 1] += begin[static_cast<std::size_t>(c)];
  std::vector<int> candidates(static_cast<std::size_t>(begin.back()));
  std::vector<long long> next(begin.begin(), begin.end() - 1);
  for (int c = 0; c < n; ++c) candidates[static_cast<std::size_t>(next[static_cast<std::size_t>(c)]++)] = c;
  for_each_coupling([&](std::span<const int> rows, std::span<const int> cols) {
    for (int c : cols)
      if (c >= 0)
        for (int r : rows)
          if (r >= 0) candidates[static_cast<std::size_t>(next[static_cast<std::size_t>(c)]++)] = r;
  });
  // Sort and deduplicate each column in place, compacting the columns to the front.
  long long kept = 0;
  std::vector<int> outer(static_cast<std::size_t>(n) + 1, 0);
  for (int c = 0; c < n; ++c) {
    const auto first = candidates.begin() + begin[static_cast<std::size_t>(c)];
    const auto last = candidates.begin() + begin[static_cast<std::size_t>(c) + 1];
    std::sort(first, last);
    const auto unique_end = std::unique(first, last);
    kept = std::copy(first, unique_end, candidates.begin() + kept) - candidates.begin();
    if (kept > std::numeric_limits<int>::max()) throw Error("the Newton matrix has more than 2^31 nonzeros");
    outer[static_cast<std::size_t>(c) + 1] = static_cast<int>(kept);
  }
  SparseMatrix m(n, n);
  m.resizeNonZeros(static_cast<Eigen::Index>(kept));
  std::copy(outer.begin(), outer.end(), m.outerIndexPtr());
  std::copy(candidates.begin(), candidates.begin() + kept, m.innerIndexPtr());
  std::fill(m.valuePtr(), m.valuePtr() + kept, 0.0);
  return m;
}

int slot_of(const SparseMatrix& m, int row, int col) {
  if (row < 0 || col < 0) return -1;
  const int* begin = m.innerIndexPtr() + m.outerIndexPtr()[col];
  const int* end = m.innerIndexPtr() + m.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  return static_cast<int>(it - m.innerIndexPtr());
}

std::vector<int> equations(const DofMap& map, std::span<const DofId> dofs) {
  std::vector<int> eqs(dofs.size());
  for (std::size_t i = 0; i < dofs.size(); ++i) eqs[i] = map.equation(dofs[i]);
  return eqs;
}

// The coloring of a set: element_order, block_begin, color_blocks of Assembler.
struct Coloring {
  std::vector<int> order, block_begin, color_blocks;
  int uncolored = 0;  // elements in the serial group
  int colors = 0;
};

// Greedy coloring of a set's blocks of `block_size` consecutive elements by shared free
// equations (see element_order()). Up to 64 colors are tracked by a bit mask per equation; a
// block that finds all 64 taken goes into a last group that is assembled serially.
Coloring color_blocks(const ElementSet& set, const DofMap& dofs, int block_size) {
  constexpr int kMaxColors = Assembler::kUncoloredGroup;
  const int elements = static_cast<int>(set.elements.size());
  const int blocks = (elements + block_size - 1) / block_size;
  std::vector<std::uint64_t> used(static_cast<std::size_t>(dofs.equation_count()), 0);
  std::vector<int> color(static_cast<std::size_t>(blocks));
  Coloring out;
  const auto each_equation = [&](int block, auto&& f) {
    for (int e = block * block_size; e < std::min(elements, (block + 1) * block_size); ++e)
      for (DofId d : set.element_dofs(static_cast<std::size_t>(e)))
        if (const int eq = dofs.equation(d); eq >= 0) f(static_cast<std::size_t>(eq));
  };
  for (int k = 0; k < blocks; ++k) {
    std::uint64_t taken = 0;
    each_equation(k, [&](std::size_t eq) { taken |= used[eq]; });
    const int c = taken == ~std::uint64_t{0} ? kMaxColors : std::countr_one(taken);
    color[static_cast<std::size_t>(k)] = c;
    out.colors = std::max(out.colors, c + 1);
    if (c == kMaxColors) {
      out.uncolored += std::min(elements, (k + 1) * block_size) - k * block_size;
      continue;
    }
    each_equation(k, [&](std::size_t eq) { used[eq] |= std::uint64_t{1} << c; });
  }
  // Blocks by color (stable: element order within a color), elements by block.
  std::vector<int> by_color;
  out.color_blocks.assign(static_cast<std::size_t>(out.colors) + 1, 0);
  for (int c : color) ++out.color_blocks[static_cast<std::size_t>(c) + 1];
  for (int c = 0; c < out.colors; ++c) out.color_blocks[c + 1] += out.color_blocks[c];
  by_color.resize(static_cast<std::size_t>(blocks));
  std::vector<int> next(out.color_blocks.begin(), out.color_blocks.end() - 1);
  for (int k = 0; k < blocks; ++k) by_color[static_cast<std::size_t>(next[color[k]]++)] = k;
  out.block_begin.push_back(0);
  for (int k : by_color) {
    for (int e = k * block_size; e < std::min(elements, (k + 1) * block_size); ++e) out.order.push_back(e);
    out.block_begin.push_back(static_cast<int>(out.order.size()));
  }
  return out;
}

// Blocks of kBlockElements, unless a badly numbered mesh makes its blocks need many colors or
// leaves many elements uncolored: then single elements, which color like the mesh itself.
Coloring color_elements(const ElementSet& set, const DofMap& dofs) {
  Coloring blocks = color_blocks(set, dofs, Assembler::kBlockElements);
  const bool blocks_serve = blocks.colors <= 8 && 16 * blocks.uncolored <= static_cast<int>(set.elements.size());
  return blocks_serve ? blocks : color_blocks(set, dofs, 1);
}

// Every element's equations with themselves, every controller's acts_on with its senses.
SparseMatrix coupled_pattern(const Model& model, const DofMap& dofs) {
  return build_pattern(dofs.equation_count(), [&](auto&& visit) {
    std::vector<int> eqs;
    for (const auto& set : model.element_sets)
      for (std::size_t e = 0; e < set.elements.size(); ++e) {
        eqs.clear();
        for (DofId d : set.element_dofs(e)) eqs.push_back(dofs.equation(d));
        visit(std::span<const int>(eqs), std::span<const int>(eqs));
      }
    for (const auto& f : model.forces) {
      const Coupling& c = f.controller->coupling();
      const auto rows = equations(dofs, c.acts_on), cols = equations(dofs, c.senses);
      visit(std::span<const int>(rows), std::span<const int>(cols));
    }
  });
}

}  // namespace

Assembler::Assembler(const Model& model, const DofMap& dofs) : pattern_(coupled_pattern(model, dofs)) {
  for (const auto& set : model.element_sets) {
    Coloring coloring = color_elements(set, dofs);
    element_order_.push_back(std::move(coloring.order));
    block_begin_.push_back(std::move(coloring.block_begin));
    color_blocks_.push_back(std::move(coloring.color_blocks));
  }
}

void Assembler::map_slots(const Model& model, const DofMap& dofs) {
  element_block_.clear();
  element_slots_.clear();
  force_slots_.clear();
  for (const auto& set : model.element_sets) {
    const std::size_t n = set.dofs_per_element;
    element_block_.push_back(n * n);
    std::vector<int> slots(n * n * set.elements.size());
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      const auto eqs = equations(dofs, set.element_dofs(e));
      for (std::size_t b = 0; b < n; ++b)
        for (std::size_t a = 0; a < n; ++a)
          slots[e * n * n + b * n + a] = eqs[a] >= 0 && eqs[b] >= 0 ? slot_of(pattern_, eqs[a], eqs[b]) : -1;
    }
    element_slots_.push_back(std::move(slots));
  }
  for (const auto& f : model.forces) {
    const Coupling& c = f.controller->coupling();
    const auto rows = equations(dofs, c.acts_on);
    const auto cols = equations(dofs, c.senses);
    std::vector<int> slots(rows.size() * cols.size());
    for (std::size_t b = 0; b < cols.size(); ++b)
      for (std::size_t a = 0; a < rows.size(); ++a)
        slots[b * rows.size() + a] = rows[a] >= 0 && cols[b] >= 0 ? slot_of(pattern_, rows[a], cols[b]) : -1;
    force_slots_.push_back(std::move(slots));
  }
}

}  // namespace strand
