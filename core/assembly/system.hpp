#pragma once
// The discrete equations M a + P(d, v) = F(t, d, v) in equation space, as integrators see
// them: forces at a state and the Newton matrix with the integrator's coefficients,
// assembled into storage reused at every call, and the linear solver that factors it.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/assembly/assembler.hpp"
#include "core/assembly/band_assembly.hpp"
#include "core/assembly/energies.hpp"
#include "core/api/conserving_element.hpp"
#include "core/api/equations.hpp"
#include "core/linalg/linear_solver.hpp"
#include "core/model/model.hpp"

namespace strand {

class System final : public Equations {
 public:
  /// solver: a linear solver name ("auto", "klu", ...); threads: how many threads evaluate
  /// and assemble the elements (sets of 2048 elements or more; the sums are then taken in
  /// color order, Assembler::element_order: bitwise equal for every threads >= 2, equal to
  /// threads = 1 up to round-off).
  System(Model& model, const std::string& solver, int threads = 1);
  /// Changes how many threads evaluate and assemble the elements (as the constructor's threads),
  /// e.g. to compare thread counts on one System and so on the same memory.
  void set_threads(int threads);
  int threads() const { return threads_; }

  int size() const override { return dofs_.equation_count(); }
  const Model& model() const { return model_; }
  const DofMap& dofs() const { return dofs_; }
  /// The constant mass matrix (equation space): with band assembly its nonzero entries alone,
  /// otherwise on the Newton matrix's pattern. Integrators use subtract_mass_times().
  const SparseMatrix& mass_matrix() const;
  /// r −= M a.
  void subtract_mass_times(const Vector& a, Vector& r) const override;

  /// force = F(t, d, v) − P(d, v), or with accelerations a: F − P − M a (a Newmark residual in
  /// one pass: with band assembly on one thread the inertia is taken column by column as the
  /// band columns are started). With coefficients, also assembles jacobian().
  void evaluate(double t, const Vector& d, const Vector& v, Vector& force,
                const MatrixCoefficients* coefficients = nullptr, const Vector* accelerations = nullptr) override;
  /// A round-off yardstick for force: the norm of the sums of |contributions| per equation
  /// from the last evaluate() (held with force_roundoff(): from the last one before the hold).
  /// A residual below ~1e-13 of it cannot be resolved further.
  double force_magnitude() const override { return force_magnitude_norm_; }
  /// The round-off of the internal forces from the last evaluate() that assembled the tangent:
  /// the norm over the equations of ε Σ_b |∂p_a/∂d_b|·h_b, h_b the element's size for a
  /// translation and 1 for a rotation — the force a relative error ε of the element's geometry
  /// makes (strains are measured from 1: ε·EA near rest, where Σ|p| is small, and growing like
  /// √n with the number of equations). Newton uses it to tell a residual it cannot reduce.
  double force_roundoff() const override { return force_roundoff_norm_; }
  /// While held, evaluate() keeps force_roundoff() and force_magnitude() as they are instead of
  /// measuring them again (the sums over every element's tangent and forces are a tenth of an
  /// evaluation and three passes over the equations): a Newton iteration measures them at its
  /// predictor and holds them for the iterates of the step, whose forces and tangents differ
  /// from the predictor's by the step's increment (the yardsticks are orders of magnitude).
  void hold_force_roundoff(bool hold) override { roundoff_held_ = hold; }
  double reference_extent() const override;
  std::string_view refusal() const override { return refusal_; }

  /// The Newton matrix of the last evaluate() with coefficients. When the System assembles
  /// straight into the banded solver's band (assembles_in_band()), this is a copy of the band
  /// made on each call, every band entry stored (zeros included), for analyses and tests; it
  /// throws strand::Error once factorize() has overwritten the band with its factors.
  const SparseMatrix& jacobian() const;
  /// True when the Newton matrix is assembled in the banded solver's band, not in a compressed
  /// matrix: the solver is "banded" (asked for, or chosen by "auto") and every element's
  /// entries lie in its band (a controller's far entries, such as a root torque from the tip's
  /// motion, go to the border's slots of the solver). Saves the compressed matrix, its slot map
  /// and the copy into the band.
  bool assembles_in_band() const { return band_ != nullptr; }
  /// Numeric factorization of jacobian(); false when singular. With band assembly, each
  /// factorization needs an evaluate() with coefficients before it (Error otherwise).
  bool factorize() override;
  /// x = J⁻¹ b with the last factorization. With band assembly the Newton matrix and its factors
  /// share the band: an evaluate() with coefficients after factorize() overwrites the factors,
  /// and solve() then throws strand::Error (an integrator that solves with the old factors after
  /// a new evaluation, as a natural-monotonicity line search does, evaluates without them).
  void solve(const Vector& b, Vector& x) override;
  /// factorize() and then solve(b, x), in one pass over the band with band assembly (its
  /// forward substitution runs with the elimination); x is unspecified when false.
  bool factorize_and_solve(const Vector& b, Vector& x) override;
  /// Solves M x = b (initial accelerations); false when M is singular.
  bool solve_mass(const Vector& b, Vector& x) override;
  const LinearSolver& solver() const { return *solver_; }

  /// Initial state from the model's initial conditions (a zero).
  State initial_state() const;
  /// Sets the time of the prescribed motions (evaluate() does it too).
  void set_time(double t);
  /// A DOF's value: from an equation-space vector when free, else its prescribed value
  /// (derivative 0: displacement, 1: velocity, 2: acceleration; zero for fixed DOFs).
  double dof_value(const Vector& eq_values, DofId dof, int derivative = 0) const {
    const int e = dofs_.equation(dof);
    if (e >= 0) return eq_values[e];
    return eliminated(derivative == 0 ? eliminated_d_ : derivative == 1 ? eliminated_v_ : eliminated_a_, dof);
  }

  // --- energy–momentum stepping: every element a ConservingElement ------------------------

  /// The midpoint-rule forces of a step (t0, d0) → (t1, d1):
  ///   force = F(t_m, d_m, v_m) − P_alg(d0, d1) − M_fp (v_p(t1) − v_p(t0))/Δt
  /// with Δt = t1 − t0, t_m = (t0 + t1)/2, d_m = (d0 + d1)/2, v_m = (d1 − d0)/Δt. The elements
  /// see prescribed DOFs at t0 and t1, controllers and loads their midpoint values. With
  /// coefficients, also assembles
  ///   J = mass·M D + stiffness·(∂P_alg/∂d1 − ½ ∂F/∂d) − damping·∂F/∂v,
  /// D = ∂Δq/∂d1 (diagonal: 1, or 1 + tan²(Δθ/2) for rotations), which is −∂R/∂d1 for the
  /// residual R = force − mass·M Δq + … and {mass, 1/Δt, 1}. Throws strand::Error when an
  /// element set's type is not a ConservingElement.
  void evaluate_algorithmic(double t0, double t1, const Vector& d0, const Vector& d1, Vector& force,
                            const MatrixCoefficients* coefficients = nullptr) override;
  /// The step increment Δq of core/api/conserving_element.hpp: d1 − d0, with 2 tan(Δθ/2) for the
  /// equations of rotations (DOFs named rz).
  void algorithmic_increment(const Vector& d0, const Vector& d1, Vector& dq) const override;
  /// Throws strand::Error naming the first element set (and its type) whose elements are not
  /// ConservingElements, or are velocity dependent; `needed_by` says who asks.
  void require_conserving_elements(std::string_view needed_by) const override;

  // --- energy and momenta of a state, over every DOF (prescribed ones at their motion at t) -

  /// Kinetic energy ½ vᵀ M v.
  double kinetic_energy(double t, const Vector& v) override;
  /// Stored energy Σ W_e(d) of the elements (ConservingElement::strain_energy).
  double strain_energy(double t, const Vector& d) override;
  using Momenta = strand::Momenta;
  Momenta momenta(double t, const Vector& d, const Vector& v);

  /// Signals of force provider c at a state (out sized to its signal_names()).
  void signals(std::size_t c, double t, const Vector& d, const Vector& v, std::span<double> out);
  /// Tells every controller a step was accepted (running integrals).
  void accept_step(double t, const Vector& d, const Vector& v, double dt);
  /// Internal states of all controllers (for checkpoints), and their restoration.
  std::vector<std::vector<double>> save_controller_states() const;
  /// Throws strand::Error (naming the controller) when a state does not fit it.
  void restore_controller_states(const std::vector<std::vector<double>>& states);
  /// The linear solver's state carried between factorizations (LinearSolver::save_state).
  std::vector<double> save_solver_state() const { return solver_->save_state(); }
  /// Analyses the Newton matrix's pattern when not done yet, then restores the solver's state.
  void restore_solver_state(std::span<const double> state);

 private:
  // Below this many elements in a set, one thread assembles it (a parallel region costs a few µs).
  static constexpr std::size_t kParallelMinElements = 2048;
  struct ElementScratch {
    std::vector<double> d, v, p, k, c, m;
    std::vector<int> eq;        // the element's equations (-1: fixed), looked up once per element
    std::vector<double> d_end;  // d1 of an energy–momentum step
    std::vector<double> row_sums;  // add_stiffness_magnitude's
    BandAssembly::ColumnCursor columns;  // band assembly on threads: the block's own columns
    Refusal refusal;                     // what the element just evaluated said
    std::ptrdiff_t refused = -1;         // the first element of this evaluate() that refused, or −1
    const char* refused_reason = nullptr;
  };
  struct ForceScratch {
    std::vector<int> acts_eq, senses_eq;
    std::vector<double> d, v, f, df_dd, df_dv, signals;
  };
  /// visit(set, element, its DOFs, its mass matrix) for every element, in order.
  template <class Visit>
  void visit_element_masses(Visit&& visit);
  void assemble_mass();
  void add_prescribed_inertia(Vector& force) const;
  void add_force_provider(std::size_t c, double t, const Vector& d, const Vector& v, Vector& force,
                          const MatrixCoefficients* coefficients);
  void gather(std::size_t c, const Vector& d, const Vector& v, ForceScratch& s) const;
  /// Adds the internal forces (and, with coefficients, tangents) of element set s, color by color.
  void add_element_set(std::size_t s, const Vector& d, const Vector& v, Vector& force,
                       const MatrixCoefficients* coefficients);
  void add_element(std::size_t s, std::size_t e, ElementScratch& x, const Vector& d, const Vector& v,
                   Vector& force, const MatrixCoefficients* coefficients);
  /// Adds ε Σ_b |k_ab|·h_b of element e of set s (its equations x.eq, its tangent x.k) to the
  /// per-equation round-off (force_roundoff()).
  void add_stiffness_magnitude(std::size_t s, std::size_t e, ElementScratch& x);
  /// x = 0 and ||x||, on the assembly threads for large x (the same bits for any threads ≥ 2).
  void zero(Vector& x) const;
  double norm(const Vector& x);
  /// The Newton matrix's values = mass·M (every entry written), the start of an assembly.
  void start_jacobian(double mass);
  void set_step_motions(double t0, double t1);
  /// Every DOF's value (derivative 0) or rate (1) at the current time, fixed DOFs zero.
  void all_dof_values(const Vector& eq_values, int derivative, Vector& out) const;
  /// Forgets the elements' refusals of the last evaluate(); after one, describes the first
  /// refusal, if any (the lowest element of the first set, whatever the threads), in refusal_.
  void clear_refusals();
  void describe_refusal();
  /// Whether some element set is assembled on several threads.
  bool assembles_in_parallel() const;
  void begin_block_columns(std::size_t s, int block, bool start, BandAssembly::ColumnCursor& x) const;
  /// Adds stiffness·k + damping·c (c may be null) of element e of set s, whose equations are eq,
  /// to the Newton matrix (the band, or the compressed matrix through the element's slots).
  void add_element_matrix(std::size_t s, std::size_t e, std::span<const int> eq, const double* k, const double* c,
                          double stiffness, double damping);
  double eliminated(const std::vector<double>& values, DofId dof) const {
    const int p = prescribed_of_dof_[static_cast<std::size_t>(dof)];
    return p < 0 ? 0.0 : values[static_cast<std::size_t>(p)];
  }

  Model& model_;
  DofMap dofs_;
  Assembler assembler_;
  // The Newton matrix and the mass matrix (equation space). With band assembly the Newton
  // matrix lives in the banded solver's band (band_) and jacobian_ stays empty.
  SparseMatrix jacobian_;
  SparseMatrix mass_;
  std::unique_ptr<LinearSolver> solver_;
  std::unique_ptr<BandAssembly> band_;  // assembles_in_band()
  bool analyzed_ = false;
  bool threaded_band_ = false;  // band assembly with a set on threads: blocks start their columns
  int threads_ = 1;
  // Eliminated DOFs: values at the current time (zero unless prescribed), and the mass
  // coupling of free rows to prescribed columns, for the inertia −M_fp a_p(t).
  // (Per prescribed motion, in model order: prescribed_of_dof_ maps a DOF to its motion, −1 when
  // it has none; a fixed DOF's value is zero.)
  std::vector<double> eliminated_d_, eliminated_v_, eliminated_a_;
  std::vector<int> prescribed_of_dof_;
  SparseMatrix prescribed_mass_;  // equations × prescribed motions
  Vector prescribed_accel_;
  double time_ = 0.0;
  std::vector<ElementScratch> element_scratch_;  // per element set
  std::vector<std::vector<ElementScratch>> thread_scratch_;  // [thread − 1][set]
  std::vector<ForceScratch> force_scratch_;      // per force provider
  // The round-off yardsticks: per equation, and their norms; whether held (hold_force_roundoff)
  // and what this evaluate() measures.
  Vector force_magnitude_;
  double force_magnitude_norm_ = 0.0;
  Vector force_roundoff_;
  double force_roundoff_norm_ = 0.0;
  bool roundoff_held_ = false;
  bool measure_roundoff_ = false;  // this evaluate() sums the yardstick (coefficients, not held)
  bool measure_magnitude_ = true;  // this evaluate() sums force_magnitude_ (not held)
  std::vector<double> norm_chunks_;  // norm()'s partial sums, sized on first use
  std::string refusal_;  // refusal(): empty when every element evaluated the last state
  // Per element set: the length scale of each local DOF per element (element size for
  // translations, 1 for rotations), for the round-off yardstick.
  std::vector<std::vector<double>> element_size_;   // per set, per element
  std::vector<std::vector<char>> local_rotation_;   // per set, per local DOF
  // Energy–momentum steps: eliminated DOFs at the step's start and end, the conserving
  // interface of every element (nullptr when its type has none), the midpoint state.
  std::vector<double> eliminated_d0_, eliminated_d1_;
  std::vector<std::vector<const ConservingElement*>> conserving_;  // per set, per element
  Vector d_mid_, v_mid_;
  std::vector<char> rotation_equation_;  // per equation: its DOF is a rotation (rz)
  // Energies and momenta for output, and their work vectors over every DOF.
  Energies energies_;
  Vector all_d_, all_v_;
};

}  // namespace strand
