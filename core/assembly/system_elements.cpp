// The System's element loop: each element's DOFs gathered, the element evaluated, its force
// and tangent scattered into the equations and the Newton matrix (the band or the compressed
// matrix) — in element order on one thread, color by color on several (Assembler).
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <type_traits>

#include "core/assembly/system.hpp"

#ifdef STRAND_HAVE_OPENMP
#include <omp.h>
#endif

namespace strand {

bool System::assembles_in_parallel() const {
  if (threads_ == 1) return false;
  return std::any_of(model_.element_sets.begin(), model_.element_sets.end(),
                     [](const ElementSet& set) { return set.elements.size() >= kParallelMinElements; });
}

void System::add_stiffness_magnitude(std::size_t s, std::size_t e, ElementScratch& x) {
  const std::size_t n = x.eq.size();
  const double h = element_size_[s][e];
  const auto& rotation = local_rotation_[s];
  // Row sums Σ_b |k_ab|·h_b taken column by column (k is column-major), each in the order of b.
  double* sum = x.row_sums.data();
  const auto add_row_sums = [&](auto size) {  // size: n, a compile-time constant where common
    std::fill_n(sum, size, 0.0);
    for (std::size_t b = 0; b < size; ++b) {
      const double weight = rotation[b] ? 1.0 : h;
      const double* kb = x.k.data() + b * size;
      for (std::size_t a = 0; a < size; ++a) sum[a] += std::abs(kb[a]) * weight;
    }
  };
  if (n == 6)  // a plane beam of two nodes
    add_row_sums(std::integral_constant<std::size_t, 6>{});
  else
    add_row_sums(n);
  for (std::size_t a = 0; a < n; ++a)
    if (x.eq[a] >= 0) force_roundoff_[x.eq[a]] += std::numeric_limits<double>::epsilon() * sum[a];
}

void System::add_element(std::size_t s, std::size_t e, ElementScratch& x, const Vector& d, const Vector& v,
                         Vector& force, const MatrixCoefficients* coefficients) {
  const auto& set = model_.element_sets[s];
  const std::size_t n = set.dofs_per_element;
  const auto element_dofs = set.element_dofs(e);
  // Raw pointers: through the vectors the compiler reloads every data pointer after each store.
  const double* d_values = d.data();
  const double* v_values = v.data();
  int* eqs = x.eq.data();
  double* xd = x.d.data();
  double* xv = x.v.data();
  for (std::size_t a = 0; a < n; ++a) {
    const DofId dof = element_dofs[a];
    const int eq = eqs[a] = dofs_.equation(dof);
    xd[a] = eq >= 0 ? d_values[eq] : eliminated(eliminated_d_, dof);
    xv[a] = eq >= 0 ? v_values[eq] : eliminated(eliminated_v_, dof);
  }
  ElementEvaluation eval{x.d, x.v, x.p, {}, {}, &x.refusal};
  if (coefficients) {
    eval.k = x.k;
    if (set.velocity_dependent) eval.c = x.c;
  }
  set.elements[e]->evaluate(eval);
  if (x.refusal.reason != nullptr) [[unlikely]] {
    if (x.refused < 0) {
      x.refused = static_cast<std::ptrdiff_t>(e);
      x.refused_reason = x.refusal.reason;
    }
    x.refusal.reason = nullptr;
  }
  double* f = force.data();
  double* magnitude = force_magnitude_.data();
  const double* xp = x.p.data();
  for (std::size_t a = 0; a < n; ++a) {
    const int eq = eqs[a];
    if (eq < 0) continue;
    f[eq] -= xp[a];
    if (measure_magnitude_) magnitude[eq] += std::abs(xp[a]);
  }
  if (!coefficients) return;
  if (x.columns.active()) {  // band assembly on threads: this block's columns up to the element's
    int top = eqs[0];
    for (std::size_t a = 1; a < n; ++a) top = std::max(top, eqs[a]);
    band_->start_own_columns(x.columns, top);
  }
  if (measure_roundoff_) add_stiffness_magnitude(s, e, x);
  add_element_matrix(s, e, x.eq, x.k.data(), set.velocity_dependent ? x.c.data() : nullptr, coefficients->stiffness,
                     coefficients->damping);
}

void System::add_element_matrix(std::size_t s, std::size_t e, std::span<const int> eq, const double* k, const double* c,
                                double stiffness, double damping) {
  if (band_ != nullptr) {
    band_->add_element_matrix(eq, k, c, stiffness, damping);
    return;
  }
  const std::size_t n = eq.size();
  double* values = jacobian_.valuePtr();
  const auto slots = assembler_.element_slots(s, e);
  if (c != nullptr) {
    for (std::size_t i = 0; i < n * n; ++i)
      if (slots[i] >= 0) values[slots[i]] += stiffness * k[i] + damping * c[i];
  } else {
    for (std::size_t i = 0; i < n * n; ++i)
      if (slots[i] >= 0) values[slots[i]] += stiffness * k[i];
  }
}

namespace {

// How many elements ahead the assembly (serial, and each threaded block) prefetches an
// element's object, and how many of its first cache lines (a plane beam's object: some 170 bytes).
constexpr std::size_t kPrefetchElements = 8;
constexpr int kPrefetchObjectLines = 3;

void prefetch_object(const void* object) {
  const char* bytes = static_cast<const char*>(object);
  for (int line = 0; line < kPrefetchObjectLines; ++line) __builtin_prefetch(bytes + 64 * line);
}

}  // namespace

// Points a block's cursor at its own band columns, or, without `start`, at none (which also
// clears what a block an exception left unfinished would start).
void System::begin_block_columns(std::size_t s, int block, bool start, BandAssembly::ColumnCursor& x) const {
  if (start)
    band_->begin_block(s, block, x);
  else
    x = {};
}

void System::add_element_set(std::size_t s, const Vector& d, const Vector& v, Vector& force,
                             const MatrixCoefficients* coefficients) {
  const auto order = assembler_.element_order(s);
  const bool start_columns = threaded_band_ && coefficients != nullptr;
  if (threads_ == 1 || order.size() < kParallelMinElements) {
    // Element order: one thread gives bitwise the results of the serial code before threads.
    ElementScratch& x = element_scratch_[s];
    begin_block_columns(s, 0, start_columns, x.columns);
    const std::size_t count = model_.element_sets[s].elements.size();
    const auto& elements = model_.element_sets[s].elements;
    for (std::size_t e = 0; e < count; ++e) {
      // Each element is an object of its own on the heap, among the model's other allocations:
      // no prefetcher follows them, and a million of them miss the cache one by one.
      if (e + kPrefetchElements < count) prefetch_object(elements[e + kPrefetchElements].get());
      add_element(s, e, x, d, v, force, coefficients);
    }
    if (start_columns) band_->start_own_columns(x.columns, size());
    return;
  }
#ifdef STRAND_HAVE_OPENMP
  // No two elements of a color touch the same equation, so a color's elements run on any
  // thread and every matrix and force entry receives its contributions in color order,
  // whatever the number of threads: results are bitwise the same for every threads >= 2
  // (they differ from threads = 1, which adds in element order, in the last bits).
  const auto block_begin = assembler_.block_begin(s);
  const auto color_blocks = assembler_.color_blocks(s);
  const auto& elements = model_.element_sets[s].elements;
  const int colors = static_cast<int>(color_blocks.size()) - 1;
  std::exception_ptr failure;
#pragma omp parallel num_threads(threads_)
  {
    const int thread = omp_get_thread_num();
    ElementScratch& x = thread == 0 ? element_scratch_[s] : thread_scratch_[static_cast<std::size_t>(thread - 1)][s];
    const auto guarded = [&](int first_block, int last_block) {  // blocks [first, last), in order
      try {
        for (int b = first_block; b < last_block; ++b) {
          begin_block_columns(s, b, start_columns, x.columns);
          for (int i = block_begin[b]; i < block_begin[b + 1]; ++i) {
            if (i + static_cast<int>(kPrefetchElements) < block_begin[b + 1])  // as on one thread
              prefetch_object(elements[static_cast<std::size_t>(order[i + static_cast<int>(kPrefetchElements)])].get());
            add_element(s, static_cast<std::size_t>(order[i]), x, d, v, force, coefficients);
          }
          if (start_columns) band_->start_own_columns(x.columns, size());  // none left, unless no element reached them
        }
      } catch (...) {
#pragma omp critical(strand_assembly_failure)
        if (!failure) failure = std::current_exception();
      }
    };
    for (int c = 0; c < colors; ++c) {
      if (c == Assembler::kUncoloredGroup) {  // its blocks may share equations: one thread
#pragma omp single
        guarded(color_blocks[c], color_blocks[c + 1]);
        continue;
      }
#pragma omp for schedule(static)
      for (int k = color_blocks[c]; k < color_blocks[c + 1]; ++k) guarded(k, k + 1);
    }
  }
  if (failure) std::rethrow_exception(failure);
#endif
}

void System::clear_refusals() {
  refusal_.clear();
  for (ElementScratch& x : element_scratch_) x.refused = -1;
  for (auto& scratch : thread_scratch_)
    for (ElementScratch& x : scratch) x.refused = -1;
}

void System::describe_refusal() {
  for (std::size_t s = 0; s < element_scratch_.size(); ++s) {
    const ElementScratch* first = &element_scratch_[s];
    for (const auto& scratch : thread_scratch_)
      if (scratch[s].refused >= 0 && (first->refused < 0 || scratch[s].refused < first->refused)) first = &scratch[s];
    if (first->refused < 0) continue;
    const ElementSet& set = model_.element_sets[s];
    refusal_ = "element " + std::to_string(first->refused) + " of element set '" + set.name + "' (type '" + set.type +
               "') cannot evaluate the state: " + first->refused_reason;
    return;
  }
}

}  // namespace strand
