#include "core/assembler.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>

namespace strand {

namespace {

// Rows of each column, gathered from every coupled pair of free equations.
class ColumnRows {
 public:
  explicit ColumnRows(int n) : rows_(n) {}
  void couple(std::span<const int> row_eqs, std::span<const int> col_eqs) {
    for (int c : col_eqs) {
      if (c < 0) continue;
      for (int r : row_eqs)
        if (r >= 0) rows_[c].push_back(r);
    }
  }
  SparseMatrix compress() {
    const int n = static_cast<int>(rows_.size());
    SparseMatrix m(n, n);
    std::vector<int> counts(n);
    for (int c = 0; c < n; ++c) {
      auto& r = rows_[c];
      r.push_back(c);  // keep the diagonal so every pivot has a slot
      std::sort(r.begin(), r.end());
      r.erase(std::unique(r.begin(), r.end()), r.end());
      counts[c] = static_cast<int>(r.size());
    }
    m.reserve(counts);
    for (int c = 0; c < n; ++c) {
      for (int r : rows_[c]) m.insert(r, c) = 0.0;
      std::vector<int>().swap(rows_[c]);
    }
    m.makeCompressed();
    return m;
  }

 private:
  std::vector<std::vector<int>> rows_;
};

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

}  // namespace

Assembler::Assembler(const Model& model, const DofMap& dofs) {
  ColumnRows columns(dofs.equation_count());
  for (const auto& set : model.element_sets)
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      const auto eqs = equations(dofs, set.element_dofs(e));
      columns.couple(eqs, eqs);
    }
  for (const auto& f : model.forces) {
    const Coupling& c = f.controller->coupling();
    columns.couple(equations(dofs, c.acts_on), equations(dofs, c.senses));
  }
  pattern_ = columns.compress();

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
