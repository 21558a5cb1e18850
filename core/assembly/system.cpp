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

System::System(Model& model, const std::string& solver, int threads)
    : model_(model), dofs_(model), assembler_(model, dofs_), energies_(model) {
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
  rotation_equation_.resize(size());
  for (int e = 0; e < size(); ++e) rotation_equation_[e] = model_.dof_name(dofs_.dof(e)) == "rz";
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

void System::evaluate(double t, const Vector& d, const Vector& v, Vector& force,
                      const MatrixCoefficients* coefficients, const Vector* accelerations) {
  set_time(t);
  clear_refusals();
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
  describe_refusal();  // refusal() stays empty unless an element refused the state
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

// --- energy and momenta -------------------------------------------------------------------------

void System::all_dof_values(const Vector& eq_values, int derivative, Vector& out) const {
  for (DofId d = 0; d < model_.dof_count(); ++d) out[d] = dof_value(eq_values, d, derivative);
}

double System::kinetic_energy(double t, const Vector& v) {
  set_time(t);
  all_v_.resize(model_.dof_count());
  all_dof_values(v, 1, all_v_);
  return energies_.kinetic(all_v_);
}

Momenta System::momenta(double t, const Vector& d, const Vector& v) {
  set_time(t);
  all_d_.resize(model_.dof_count());
  all_v_.resize(model_.dof_count());
  all_dof_values(d, 0, all_d_);
  all_dof_values(v, 1, all_v_);
  return energies_.momenta(all_d_, all_v_);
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
