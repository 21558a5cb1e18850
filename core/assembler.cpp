#include "core/assembler.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

#include "core/error.hpp"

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

// Greedy coloring of a set's elements by shared free equations (see element_order()). Up to
// 64 colors are tracked by a bit mask per equation; an element that finds all 64 taken (a node
// shared by more than 64 elements) goes into a last group that is assembled serially.
void color_elements(const ElementSet& set, const DofMap& dofs, std::vector<int>& order, std::vector<int>& begin) {
  constexpr int kMaxColors = Assembler::kUncoloredGroup;
  std::vector<std::uint64_t> used(static_cast<std::size_t>(dofs.equation_count()), 0);
  std::vector<int> color(set.elements.size());
  int colors = 0;
  for (std::size_t e = 0; e < set.elements.size(); ++e) {
    std::uint64_t taken = 0;
    for (DofId d : set.element_dofs(e))
      if (const int eq = dofs.equation(d); eq >= 0) taken |= used[static_cast<std::size_t>(eq)];
    const int c = taken == ~std::uint64_t{0} ? kMaxColors : std::countr_one(taken);
    color[e] = c;
    colors = std::max(colors, c + 1);
    if (c == kMaxColors) continue;
    for (DofId d : set.element_dofs(e))
      if (const int eq = dofs.equation(d); eq >= 0) used[static_cast<std::size_t>(eq)] |= std::uint64_t{1} << c;
  }
  begin.assign(static_cast<std::size_t>(colors) + 1, 0);
  for (int c : color) ++begin[static_cast<std::size_t>(c) + 1];
  for (int c = 0; c < colors; ++c) begin[c + 1] += begin[c];
  order.resize(set.elements.size());
  std::vector<int> next(begin.begin(), begin.end() - 1);
  for (std::size_t e = 0; e < set.elements.size(); ++e) order[static_cast<std::size_t>(next[color[e]]++)] = static_cast<int>(e);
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
    color_elements(set, dofs, element_order_.emplace_back(), color_begin_.emplace_back());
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
