#include "core/assembly/system.hpp"

#include <algorithm>
#include <type_traits>
#include <exception>
#include <cmath>
#include <limits>
#include <string>

#include "core/api/error.hpp"

#ifdef STRAND_HAVE_OPENMP
#include <omp.h>
#endif

namespace strand {

namespace {

// Below this many elements in a set, one thread assembles it (a parallel region costs a few µs).
constexpr std::size_t kParallelMinElements = 2048;

}  // namespace

System::System(Model& model, const std::string& solver, int threads)
    : model_(model), dofs_(model), assembler_(model, dofs_) {
  if (threads < 1) throw Error("System: threads must be at least 1 (got " + std::to_string(threads) + ")");
  // The banded solver (asked for, or "auto" on a narrow band) is analysed here: without a
  // border, its band takes the Newton matrix as it is assembled (assembles_in_band()), and the
  // pattern then serves the mass matrix alone.
  const std::string chosen = resolved_linear_solver_name(solver, assembler_.pattern(), false);
  if (chosen == "banded") {
    auto banded = std::make_unique<BandedLuSolver>();
    banded->analyze(assembler_.pattern());
    analyzed_ = true;
    if (banded->band_assembly_possible() && BandAssembly::elements_fit(*banded, model_, dofs_))
      band_ = std::make_unique<BandAssembly>(*banded, mass_, size());
    solver_ = std::move(banded);
  } else {
    solver_ = make_linear_solver(chosen, size(), false);
  }
  if (band_ != nullptr) {
    // Positions in the band are computed: no slots; the mass matrix keeps its nonzero entries
    // alone (assemble_mass), after the pattern is freed.
    SparseMatrix analysed;
    assembler_.take_pattern(analysed);
    SparseMatrix().swap(analysed);
  } else {
    assembler_.map_slots(model_, dofs_);
    mass_ = assembler_.pattern();
    assembler_.take_pattern(jacobian_);
  }
  for (const auto& set : model_.element_sets) {
    const std::size_t n = set.dofs_per_element;
    ElementScratch s;
    s.d.resize(n);
    s.v.resize(n);
    s.p.resize(n);
    s.k.resize(n * n);
    s.c.resize(set.velocity_dependent ? n * n : 0);
    s.m.resize(n * n);
    s.d_end.resize(n);
    s.eq.resize(n);
    s.row_sums.resize(n);
    element_scratch_.push_back(std::move(s));
    std::vector<const ConservingElement*> conserving;
    for (const auto& e : set.elements) conserving.push_back(conserving_element(*e));
    conserving_.push_back(std::move(conserving));
  }
  for (const auto& f : model_.forces) {
    const Coupling& c = f.controller->coupling();
    ForceScratch s;
    for (DofId d : c.acts_on) s.acts_eq.push_back(dofs_.equation(d));
    for (DofId d : c.senses) s.senses_eq.push_back(dofs_.equation(d));
    s.d.resize(c.senses.size());
    s.v.resize(c.senses.size());
    s.f.resize(c.acts_on.size());
    s.df_dd.resize(c.acts_on.size() * c.senses.size());
    s.df_dv.resize(c.acts_on.size() * c.senses.size());
    s.signals.resize(f.controller->signal_names().size());
    force_scratch_.push_back(std::move(s));
  }
  force_magnitude_ = Vector::Zero(size());
  force_roundoff_ = Vector::Zero(size());
  prescribed_of_dof_.assign(model_.dof_count(), -1);
  for (std::size_t i = 0; i < model_.prescribed.size(); ++i) prescribed_of_dof_[model_.prescribed[i].dof] = static_cast<int>(i);
  for (auto* values : {&eliminated_d_, &eliminated_v_, &eliminated_a_, &eliminated_d0_, &eliminated_d1_})
    values->assign(model_.prescribed.size(), 0.0);
  prescribed_accel_ = Vector::Zero(static_cast<Eigen::Index>(model_.prescribed.size()));
  dof_axis_.resize(model_.dof_count());
  for (DofId d = 0; d < model_.dof_count(); ++d) {
    const std::string& name = model_.dof_name(d);
    dof_axis_[d] = name == "ux" ? 0 : name == "uy" ? 1 : name == "rz" ? 2 : -1;
  }
  rotation_equation_.resize(size());
  for (int e = 0; e < size(); ++e) rotation_equation_[e] = dof_axis_[dofs_.dof(e)] == 2;
  for (const auto& set : model_.element_sets) {
    std::vector<double> sizes(set.elements.size(), 0.0);
    const std::size_t per = static_cast<std::size_t>(set.nodes_per_element);
    for (std::size_t e = 0; e < set.elements.size(); ++e)
      for (std::size_t a = 0; a < per; ++a)
        for (std::size_t b = a + 1; b < per; ++b)
          sizes[e] = std::max(sizes[e], (model_.nodes[set.nodes[e * per + a]].position - model_.nodes[set.nodes[e * per + b]].position).norm());
    element_size_.push_back(std::move(sizes));
    std::vector<char> rotation(static_cast<std::size_t>(set.dofs_per_element), 0);
    for (std::size_t a = 0; a < rotation.size() && !set.node_dofs.empty(); ++a) rotation[a] = set.node_dofs[a % set.node_dofs.size()] == "rz";
    local_rotation_.push_back(std::move(rotation));
  }
  assemble_mass();
  set_threads(threads);
  time_ = std::numeric_limits<double>::quiet_NaN();  // force the first set_time to evaluate
  set_time(0.0);
}

void System::set_time(double t) {
  if (t == time_) return;
  time_ = t;
  for (std::size_t i = 0; i < model_.prescribed.size(); ++i) {
    const auto& p = model_.prescribed[i];
    const TimeValue x = p.motion->evaluate(t);
    eliminated_d_[i] = x.value;
    eliminated_v_[i] = x.rate;
    eliminated_a_[i] = x.accel;
    prescribed_accel_[static_cast<Eigen::Index>(i)] = x.accel;
  }
}

void System::add_prescribed_inertia(Vector& force) const {
  if (model_.prescribed.empty()) return;
  force.noalias() -= prescribed_mass_ * prescribed_accel_;
}

template <class Visit>
void System::visit_element_masses(Visit&& visit) {
  for (std::size_t s = 0; s < model_.element_sets.size(); ++s) {
    const auto& set = model_.element_sets[s];
    auto& m = element_scratch_[s].m;
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      set.elements[e]->mass(m);
      visit(s, e, set.element_dofs(e), std::span<const double>(m));
    }
  }
}

void System::assemble_mass() {
  std::vector<int> prescribed_index(model_.dof_count(), -1);
  for (std::size_t i = 0; i < model_.prescribed.size(); ++i) prescribed_index[model_.prescribed[i].dof] = static_cast<int>(i);
  std::vector<Eigen::Triplet<double>> coupling;  // M_fp entries
  if (band_ != nullptr) {
    // The nonzero entries of the element mass matrices alone (a beam's consistent mass couples
    // a node's DOFs to the same DOF of its neighbours only: 3 of the band's 11 entries a
    // column): room for every contribution of a column, then the duplicates summed in place.
    Eigen::VectorXi contributions = Eigen::VectorXi::Zero(size());
    visit_element_masses([&](std::size_t, std::size_t, std::span<const DofId> dofs, std::span<const double> m) {
      const std::size_t n = dofs.size();
      for (std::size_t b = 0; b < n; ++b) {
        const int column = dofs_.equation(dofs[b]);
        if (column < 0) continue;
        for (std::size_t a = 0; a < n; ++a)
          if (dofs_.equation(dofs[a]) >= 0 && m[b * n + a] != 0.0) ++contributions[column];
      }
    });
    mass_.resize(size(), size());
    mass_.reserve(contributions);
  }
  double* values = mass_.valuePtr();
  visit_element_masses([&](std::size_t s, std::size_t e, std::span<const DofId> dofs, std::span<const double> m) {
    const std::size_t n = dofs.size();
    if (band_ != nullptr) {
      for (std::size_t b = 0; b < n; ++b)
        for (std::size_t a = 0; a < n; ++a) {
          const int row = dofs_.equation(dofs[a]), column = dofs_.equation(dofs[b]);
          if (row >= 0 && column >= 0 && m[b * n + a] != 0.0) mass_.coeffRef(row, column) += m[b * n + a];
        }
    } else {
      const auto slots = assembler_.element_slots(s, e);
      for (std::size_t i = 0; i < slots.size(); ++i)
        if (slots[i] >= 0) values[slots[i]] += m[i];
    }
    if (model_.prescribed.empty()) return;
    for (std::size_t b = 0; b < n; ++b) {
      const int column = prescribed_index[dofs[b]];
      if (column < 0) continue;
      for (std::size_t a = 0; a < n; ++a) {
        const int row = dofs_.equation(dofs[a]);
        if (row >= 0 && m[b * n + a] != 0.0) coupling.emplace_back(row, column, m[b * n + a]);
      }
    }
  });
  if (band_ != nullptr) mass_.makeCompressed();
  prescribed_mass_.resize(size(), static_cast<Eigen::Index>(model_.prescribed.size()));
  prescribed_mass_.setFromTriplets(coupling.begin(), coupling.end());
}

void System::set_threads(int threads) {
  if (threads < 1) throw Error("System: threads must be at least 1 (got " + std::to_string(threads) + ")");
#ifdef STRAND_HAVE_OPENMP
  threads_ = threads;
#else
  threads_ = 1;  // built without OpenMP: the colored order is kept, on one thread
#endif
  thread_scratch_.assign(static_cast<std::size_t>(threads_ - 1), element_scratch_);
  threaded_band_ = band_ != nullptr && assembles_in_parallel();
  if (threaded_band_ && !band_->planned()) band_->plan_column_starts(model_, dofs_, assembler_, kParallelMinElements);
}

// The mass matrix over every DOF, for energies and momenta only: built on first use, since on a
// large model it costs as much memory as the Newton matrix.
void System::build_full_mass() {
  if (full_mass_built_) return;
  std::vector<Eigen::Triplet<double>> full;
  visit_element_masses([&](std::size_t, std::size_t, std::span<const DofId> dofs, std::span<const double> m) {
    const std::size_t n = dofs.size();
    for (std::size_t b = 0; b < n; ++b)
      for (std::size_t a = 0; a < n; ++a)
        if (m[b * n + a] != 0.0) full.emplace_back(dofs[a], dofs[b], m[b * n + a]);
  });
  full_mass_.resize(model_.dof_count(), model_.dof_count());
  full_mass_.setFromTriplets(full.begin(), full.end());
  for (Vector* w : {&all_d_, &all_v_, &all_momentum_}) w->setZero(model_.dof_count());
  full_mass_built_ = true;
}

void System::start_jacobian(double mass) {
  if (band_ != nullptr) {
    band_->start_all(mass, threads_);
    return;
  }
  double* values = jacobian_.valuePtr();
  const double* m = mass_.valuePtr();
  const Eigen::Index count = jacobian_.nonZeros();
  if (mass == 0.0) {
    std::fill(values, values + count, 0.0);
    return;
  }
#pragma omp parallel for num_threads(threads_) if (threads_ > 1 && count > 65536) schedule(static)
  for (Eigen::Index i = 0; i < count; ++i) values[i] = mass * m[i];
}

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
  ElementEvaluation eval{x.d, x.v, x.p, {}, {}};
  if (coefficients) {
    eval.k = x.k;
    if (set.velocity_dependent) eval.c = x.c;
  }
  set.elements[e]->evaluate(eval);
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

void System::evaluate(double t, const Vector& d, const Vector& v, Vector& force,
                      const MatrixCoefficients* coefficients, const Vector* accelerations) {
  set_time(t);
  if (force.size() != size()) force.resize(size());
  zero(force);
  measure_magnitude_ = !roundoff_held_;
  if (measure_magnitude_) zero(force_magnitude_);
  bool inertia_taken = false;
  measure_roundoff_ = coefficients != nullptr && !roundoff_held_;
  if (measure_roundoff_) zero(force_roundoff_);
  if (coefficients) {
    if (band_ != nullptr) {
      // Band columns started as the elements first reach them, on one thread with the inertia;
      // on threads by each block (BandAssembly::plan_column_starts), the inertia after.
      band_->begin(coefficients->mass, accelerations, &force, threaded_band_);
      inertia_taken = !threaded_band_ && accelerations != nullptr;
    } else {
      start_jacobian(coefficients->mass);
    }
  }
  for (std::size_t s = 0; s < model_.element_sets.size(); ++s) add_element_set(s, d, v, force, coefficients);
  if (band_ != nullptr && coefficients) band_->finish_elements(threaded_band_);
  for (std::size_t c = 0; c < model_.forces.size(); ++c) add_force_provider(c, t, d, v, force, coefficients);
  add_prescribed_inertia(force);
  if (accelerations != nullptr && !inertia_taken) subtract_mass_times(*accelerations, force);
  if (measure_magnitude_) force_magnitude_norm_ = norm(force_magnitude_);
  if (measure_roundoff_) force_roundoff_norm_ = norm(force_roundoff_);
}

// On threads ≥ 2, large vectors are cleared and their norms summed by the threads too (else a
// tenth of a threaded evaluation at 10^6 elements). The norm adds fixed chunks' sums in chunk
// order: the same bits for any number of threads ≥ 2 (threads = 1 keeps Eigen's norm).
namespace {
constexpr Eigen::Index kChunk = 1 << 14;
}  // namespace

void System::zero(Vector& x) const {
  const Eigen::Index count = x.size();
  if (threads_ == 1 || count < 4 * kChunk) {
    x.setZero();
    return;
  }
  double* p = x.data();
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Eigen::Index i = 0; i < count; ++i) p[i] = 0.0;
}

double System::norm(const Vector& x) {
  const Eigen::Index count = x.size();
  if (threads_ == 1 || count < 4 * kChunk) return x.norm();
  const Eigen::Index chunks = (count + kChunk - 1) / kChunk;
  norm_chunks_.resize(static_cast<std::size_t>(chunks));
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (Eigen::Index c = 0; c < chunks; ++c)
    norm_chunks_[static_cast<std::size_t>(c)] = x.segment(c * kChunk, std::min(kChunk, count - c * kChunk)).squaredNorm();
  double total = 0.0;
  for (double sum : norm_chunks_) total += sum;
  return std::sqrt(total);
}

void System::gather(std::size_t c, const Vector& d, const Vector& v, ForceScratch& s) const {
  const auto& senses = model_.forces[c].controller->coupling().senses;
  for (std::size_t j = 0; j < s.senses_eq.size(); ++j) {
    const int eq = s.senses_eq[j];
    s.d[j] = eq >= 0 ? d[eq] : eliminated(eliminated_d_, senses[j]);
    s.v[j] = eq >= 0 ? v[eq] : eliminated(eliminated_v_, senses[j]);
  }
}

void System::add_force_provider(std::size_t c, double t, const Vector& d, const Vector& v,
                                Vector& force, const MatrixCoefficients* coefficients) {
  auto& s = force_scratch_[c];
  gather(c, d, v, s);
  ControllerEvaluation eval{t, s.d, s.v, s.f, {}, {}, {}};
  if (coefficients) {
    eval.df_dd = s.df_dd;
    eval.df_dv = s.df_dv;
  }
  model_.forces[c].controller->evaluate(eval);
  for (std::size_t a = 0; a < s.acts_eq.size(); ++a) {
    const int eq = s.acts_eq[a];
    if (eq < 0) continue;
    force[eq] += s.f[a];
    if (measure_magnitude_) force_magnitude_[eq] += std::abs(s.f[a]);
  }
  if (!coefficients) return;
  if (band_ != nullptr) {  // a controller's far entries (a tip sensed at the root) go to the border's slots
    const std::size_t acts = s.acts_eq.size();
    for (std::size_t b = 0; b < s.senses_eq.size(); ++b)
      for (std::size_t a = 0; a < acts; ++a) {
        const int row = s.acts_eq[a], column = s.senses_eq[b];
        if (row < 0 || column < 0) continue;
        double* entry = band_->entry(row, column);
        if (entry == nullptr)  // the pattern holds every coupling entry: this would be a System bug
          throw Error("System: controller '" + model_.forces[c].name + "' couples equations " + std::to_string(row) +
                      " and " + std::to_string(column) + ", outside the analysed pattern");
        *entry -= coefficients->stiffness * s.df_dd[b * acts + a] + coefficients->damping * s.df_dv[b * acts + a];
      }
    return;
  }
  double* values = jacobian_.valuePtr();
  const auto slots = assembler_.force_slots(c);
  for (std::size_t i = 0; i < slots.size(); ++i)
    if (slots[i] >= 0)
      values[slots[i]] -= coefficients->stiffness * s.df_dd[i] + coefficients->damping * s.df_dv[i];
}

const SparseMatrix& System::jacobian() const {
  return band_ != nullptr ? band_->compressed() : jacobian_;
}

const SparseMatrix& System::mass_matrix() const {
  return mass_;
}

void System::subtract_mass_times(const Vector& a, Vector& r) const { r.noalias() -= mass_ * a; }

bool System::factorize() {
  if (band_ != nullptr) return band_->factorize(nullptr, nullptr);
  if (!analyzed_) {
    solver_->analyze(jacobian_);
    analyzed_ = true;
  }
  return solver_->factorize(jacobian_);
}

bool System::factorize_and_solve(const Vector& b, Vector& x) {
  if (band_ != nullptr) return band_->factorize(&b, &x);
  if (!factorize()) return false;
  solve(b, x);
  return true;
}

void System::solve(const Vector& b, Vector& x) {
  if (band_ != nullptr) band_->require_factors();
  solver_->solve(b, x);
}

bool System::solve_mass(const Vector& b, Vector& x) {
  if (band_ != nullptr) {  // M in the Newton matrix's band: no second band for the start
    start_jacobian(1.0);
    if (!factorize()) return false;
    solve(b, x);
    return true;
  }
  // Needed once per start (the initial accelerations): factored here and released, so that
  // its factors do not add to the memory of the Newton matrix's for the whole run.
  auto solver = make_linear_solver("auto", mass_, true);
  solver->analyze(mass_);
  if (!solver->factorize(mass_)) return false;
  solver->solve(b, x);
  return true;
}

double System::reference_extent() const {
  double extent = 0.0;
  for (const auto& node : model_.nodes) extent = std::max(extent, node.position.lpNorm<Eigen::Infinity>());
  return extent;
}

State System::initial_state() const {
  State s;
  s.d = Vector::Zero(size());
  s.v = Vector::Zero(size());
  s.a = Vector::Zero(size());
  for (int e = 0; e < size(); ++e) {
    s.d[e] = model_.initial_d[dofs_.dof(e)];
    s.v[e] = model_.initial_v[dofs_.dof(e)];
  }
  return s;
}

void System::signals(std::size_t c, double t, const Vector& d, const Vector& v, std::span<double> out) {
  set_time(t);
  auto& s = force_scratch_[c];
  gather(c, d, v, s);
  model_.forces[c].controller->evaluate(ControllerEvaluation{t, s.d, s.v, s.f, {}, {}, out});
}

void System::accept_step(double t, const Vector& d, const Vector& v, double dt) {
  set_time(t);
  for (std::size_t c = 0; c < model_.forces.size(); ++c) {
    auto& s = force_scratch_[c];
    gather(c, d, v, s);
    model_.forces[c].controller->accept_step(ControllerEvaluation{t, s.d, s.v, s.f, {}, {}, {}}, dt);
  }
}

// --- energy–momentum stepping ------------------------------------------------------------------

void System::require_conserving_elements(std::string_view needed_by) const {
  for (std::size_t s = 0; s < model_.element_sets.size(); ++s) {
    const auto& set = model_.element_sets[s];
    const bool conserving = std::all_of(conserving_[s].begin(), conserving_[s].end(),
                                        [](const ConservingElement* e) { return e != nullptr; });
    if (!conserving || set.velocity_dependent)
      throw Error(std::string(needed_by) + " needs every element to be a ConservingElement (a stored energy and an " +
                  "algorithmic internal force, core/api/conserving_element.hpp) without velocity dependence; element set '" +
                  set.name + "' of type '" + set.type + "' " +
                  (conserving ? "is velocity dependent" : "does not implement it"));
  }
}

// Eliminated DOFs over the step: values at t0 and t1 for the elements; for the controllers
// and the inertia of the free DOFs the midpoint value, the chord rate and the mean acceleration
// (v_p(t1) − v_p(t0))/Δt. The cached time is cleared: the next set_time() recomputes.
void System::set_step_motions(double t0, double t1) {
  const double dt = t1 - t0;
  for (std::size_t i = 0; i < model_.prescribed.size(); ++i) {
    const auto& p = model_.prescribed[i];
    const TimeValue x0 = p.motion->evaluate(t0), x1 = p.motion->evaluate(t1);
    eliminated_d0_[i] = x0.value;
    eliminated_d1_[i] = x1.value;
    eliminated_d_[i] = 0.5 * (x0.value + x1.value);
    eliminated_v_[i] = (x1.value - x0.value) / dt;
    eliminated_a_[i] = (x1.rate - x0.rate) / dt;
    prescribed_accel_[static_cast<Eigen::Index>(i)] = eliminated_a_[i];
  }
  time_ = std::numeric_limits<double>::quiet_NaN();
}

void System::evaluate_algorithmic(double t0, double t1, const Vector& d0, const Vector& d1, Vector& force,
                                  const MatrixCoefficients* coefficients) {
  require_conserving_elements("System::evaluate_algorithmic");
  set_step_motions(t0, t1);
  force.setZero(size());
  force_magnitude_.setZero();
  measure_magnitude_ = true;  // always measured here (add_force_provider adds to it)
  if (coefficients) {
    force_roundoff_.setZero();
    start_jacobian(0.0);
  }

  for (std::size_t s = 0; s < model_.element_sets.size(); ++s) {
    const auto& set = model_.element_sets[s];
    auto& x = element_scratch_[s];
    const std::size_t n = set.dofs_per_element;
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      const auto element_dofs = set.element_dofs(e);
      for (std::size_t a = 0; a < n; ++a) {
        const DofId dof = element_dofs[a];
        const int eq = x.eq[a] = dofs_.equation(dof);
        x.d[a] = eq >= 0 ? d0[eq] : eliminated(eliminated_d0_, dof);
        x.d_end[a] = eq >= 0 ? d1[eq] : eliminated(eliminated_d1_, dof);
      }
      conserving_[s][e]->algorithmic_force(x.d, x.d_end, x.p, coefficients ? std::span<double>(x.k) : std::span<double>());
      for (std::size_t a = 0; a < n; ++a) {
        const int eq = x.eq[a];
        if (eq < 0) continue;
        force[eq] -= x.p[a];
        force_magnitude_[eq] += std::abs(x.p[a]);
      }
      if (!coefficients) continue;
      add_stiffness_magnitude(s, e, x);
      add_element_matrix(s, e, x.eq, x.k.data(), nullptr, coefficients->stiffness, 0.0);
    }
  }
  // Controllers and loads at the midpoint: ∂F_m/∂d1 = ½ ∂F/∂d + (1/Δt) ∂F/∂v.
  d_mid_ = 0.5 * (d0 + d1);
  v_mid_ = (d1 - d0) / (t1 - t0);
  const double t_mid = 0.5 * (t0 + t1);
  const MatrixCoefficients at_midpoint = coefficients ? MatrixCoefficients{0.0, coefficients->damping, 0.5 * coefficients->stiffness}
                                                      : MatrixCoefficients{};
  for (std::size_t c = 0; c < model_.forces.size(); ++c)
    add_force_provider(c, t_mid, d_mid_, v_mid_, force, coefficients ? &at_midpoint : nullptr);
  add_prescribed_inertia(force);
  if (coefficients && coefficients->mass != 0.0) {
    // mass·M D: column j scaled by ∂Δq_j/∂d1_j (1 + tan²(Δθ/2) for rotations).
    // The compressed Newton matrix has the mass matrix's pattern: the same value index; the
    // band the mass band's rows below its fill rows.
    for (int j = 0; j < size(); ++j) {
      double scale = coefficients->mass;
      if (rotation_equation_[j]) {
        const double t = std::tan(0.5 * (d1[j] - d0[j]));
        scale *= 1.0 + t * t;
      }
      if (band_ != nullptr) {
        band_->add_mass_column(j, scale);
        continue;
      }
      const double* m = mass_.valuePtr();
      double* values = jacobian_.valuePtr();
      for (int i = mass_.outerIndexPtr()[j]; i < mass_.outerIndexPtr()[j + 1]; ++i) values[i] += scale * m[i];
    }
  }
  force_magnitude_norm_ = force_magnitude_.norm();
  if (coefficients) force_roundoff_norm_ = force_roundoff_.norm();
}

void System::algorithmic_increment(const Vector& d0, const Vector& d1, Vector& dq) const {
  dq = d1 - d0;
  for (int e = 0; e < size(); ++e)
    if (rotation_equation_[e]) dq[e] = 2.0 * std::tan(0.5 * dq[e]);
}

// --- energy and momenta -------------------------------------------------------------------------

void System::all_dof_values(const Vector& eq_values, int derivative, Vector& out) const {
  for (DofId d = 0; d < model_.dof_count(); ++d) out[d] = dof_value(eq_values, d, derivative);
}

double System::kinetic_energy(double t, const Vector& v) {
  set_time(t);
  build_full_mass();
  all_dof_values(v, 1, all_v_);
  all_momentum_.noalias() = full_mass_ * all_v_;
  return 0.5 * all_v_.dot(all_momentum_);
}

double System::strain_energy(double t, const Vector& d) {
  require_conserving_elements("the strain energy");
  set_time(t);
  double energy = 0.0;
  for (std::size_t s = 0; s < model_.element_sets.size(); ++s) {
    const auto& set = model_.element_sets[s];
    auto& x = element_scratch_[s];
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      const auto element_dofs = set.element_dofs(e);
      for (std::size_t a = 0; a < element_dofs.size(); ++a) x.d[a] = dof_value(d, element_dofs[a], 0);
      energy += conserving_[s][e]->strain_energy(x.d);
    }
  }
  return energy;
}

System::Momenta System::momenta(double t, const Vector& d, const Vector& v) {
  set_time(t);
  build_full_mass();
  all_dof_values(d, 0, all_d_);
  all_dof_values(v, 1, all_v_);
  all_momentum_.noalias() = full_mass_ * all_v_;  // (M v) per DOF
  Momenta out;
  for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
    Eigen::Vector2d x = model_.nodes[i].position, p = Eigen::Vector2d::Zero();
    for (const auto& [name, dof] : model_.nodes[i].dofs) {
      const int axis = dof_axis_[dof];
      if (axis == 2) out.angular += all_momentum_[dof];
      if (axis != 0 && axis != 1) continue;
      x[axis] += all_d_[dof];
      p[axis] = all_momentum_[dof];
    }
    out.linear += p;
    out.angular += x.x() * p.y() - x.y() * p.x();
  }
  return out;
}

std::vector<std::vector<double>> System::save_controller_states() const {
  std::vector<std::vector<double>> states;
  for (const auto& f : model_.forces) states.push_back(f.controller->save_state());
  return states;
}

void System::restore_controller_states(const std::vector<std::vector<double>>& states) {
  if (states.size() != model_.forces.size())
    throw Error("the saved state has " + std::to_string(states.size()) + " controllers/loads, the model " +
                std::to_string(model_.forces.size()));
  for (std::size_t c = 0; c < states.size(); ++c) {
    try {
      model_.forces[c].controller->restore_state(states[c]);
    } catch (const std::exception& e) {  // plugins may throw their own types
      throw Error("controller " + std::to_string(c) + " (" + model_.forces[c].name + "): " + e.what());
    }
  }
}

void System::restore_solver_state(std::span<const double> state) {
  if (state.empty() && !analyzed_) return;  // nothing was factored yet
  if (!analyzed_) {
    solver_->analyze(jacobian_);
    analyzed_ = true;
  }
  solver_->restore_state(jacobian_, state);
}

}  // namespace strand
