// The sparse assembler against a dense reference on random meshes: forces, Newton matrix with
// arbitrary coefficients, mass, controller couplings, fixed DOFs.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

#include "core/assembly/assembler.hpp"
#include "core/api/error.hpp"
#include "core/linalg/banded_lu_solver.hpp"
#include "core/assembly/system.hpp"

namespace strand {
namespace {

// An element with random constant nonsymmetric K and C and SPD M: P = K d + C v.
class RandomLinearElement final : public Element {
 public:
  RandomLinearElement(int n, std::mt19937& rng) : n_(n), k_(n, n), c_(n, n), m_(n, n) {
    std::uniform_real_distribution<double> u(-1, 1);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        k_(i, j) = u(rng);
        c_(i, j) = u(rng);
      }
    Matrix b(n, n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) b(i, j) = u(rng);
    m_ = b.transpose() * b + Matrix::Identity(n, n);
  }
  void mass(std::span<double> m) const override { Eigen::Map<Matrix>(m.data(), n_, n_) = m_; }
  void evaluate(const ElementEvaluation& e) const override {
    Eigen::Map<const Vector> d(e.d.data(), n_), v(e.v.data(), n_);
    Eigen::Map<Vector>(e.p.data(), n_) = k_ * d + c_ * v;
    if (!e.k.empty()) Eigen::Map<Matrix>(e.k.data(), n_, n_) = k_;
    if (!e.c.empty()) Eigen::Map<Matrix>(e.c.data(), n_, n_) = c_;
  }
  bool velocity_dependent() const override { return true; }
  const Matrix& k() const { return k_; }
  const Matrix& c() const { return c_; }
  const Matrix& m() const { return m_; }

 private:
  int n_;
  Matrix k_, c_, m_;
};

// A controller with F = A d_s + B v_s on random acts/senses DOFs.
class RandomLinearController final : public Controller {
 public:
  RandomLinearController(std::vector<DofId> acts, std::vector<DofId> senses, std::mt19937& rng)
      : a_(acts.size(), senses.size()), b_(acts.size(), senses.size()) {
    coupling_.acts_on = std::move(acts);
    coupling_.senses = std::move(senses);
    std::uniform_real_distribution<double> u(-1, 1);
    for (Eigen::Index j = 0; j < a_.cols(); ++j)
      for (Eigen::Index i = 0; i < a_.rows(); ++i) {
        a_(i, j) = u(rng);
        b_(i, j) = u(rng);
      }
  }
  const Coupling& coupling() const override { return coupling_; }
  const std::vector<std::string>& signal_names() const override { return names_; }
  void evaluate(const ControllerEvaluation& e) const override {
    const auto ns = static_cast<Eigen::Index>(e.d.size());
    Eigen::Map<const Vector> d(e.d.data(), ns), v(e.v.data(), ns);
    Eigen::Map<Vector>(e.f.data(), a_.rows()) = a_ * d + b_ * v;
    if (!e.df_dd.empty()) Eigen::Map<Matrix>(e.df_dd.data(), a_.rows(), a_.cols()) = a_;
    if (!e.df_dv.empty()) Eigen::Map<Matrix>(e.df_dv.data(), b_.rows(), b_.cols()) = b_;
  }
  Matrix a_, b_;

 private:
  Coupling coupling_;
  std::vector<std::string> names_;
};

struct DenseReference {
  Matrix k, c, m;  // over all DOFs: K = ∂P/∂d − ∂F/∂d, C = ∂P/∂v − ∂F/∂v
};

// solver: "klu" assembles a compressed matrix; "banded" assembles into the band when the
// random mesh's pattern is a narrow band, else (a border) the compressed matrix too.
// Returns whether the System assembled into the band.
bool run_random_mesh(unsigned seed, const std::string& solver) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, 1 << 30);
  Model model;
  const int nodes = 3 + pick(rng) % 12;
  for (int i = 0; i < nodes; ++i) model.add_node("n" + std::to_string(i), {double(i), 0.0});
  const std::vector<std::string> dof_names = {"ux", "uy", "rz"};
  const int sets = 1 + pick(rng) % 3;
  for (int s = 0; s < sets; ++s) {
    ElementSet set;
    set.name = "set" + std::to_string(s);
    set.nodes_per_element = 1 + pick(rng) % 3;
    set.node_dofs.assign(dof_names.begin(), dof_names.begin() + 1 + pick(rng) % 3);
    set.dofs_per_element = set.nodes_per_element * static_cast<int>(set.node_dofs.size());
    set.velocity_dependent = true;
    const int count = 1 + pick(rng) % 8;
    for (int e = 0; e < count; ++e) {
      std::vector<int> chosen;
      while (static_cast<int>(chosen.size()) < set.nodes_per_element) {
        const int n = pick(rng) % nodes;
        if (std::find(chosen.begin(), chosen.end(), n) == chosen.end()) chosen.push_back(n);
      }
      for (int n : chosen) {
        set.nodes.push_back(n);
        for (const auto& name : set.node_dofs) set.dofs.push_back(model.dof(n, name));
      }
      set.elements.emplace_back(std::make_unique<RandomLinearElement>(set.dofs_per_element, rng), nullptr);
    }
    model.element_sets.push_back(std::move(set));
  }
  const int ndof = model.dof_count();
  for (int c = 0; c < 2; ++c) {
    std::vector<DofId> acts{pick(rng) % ndof}, senses{pick(rng) % ndof, pick(rng) % ndof};
    if (senses[0] == senses[1]) senses.pop_back();
    model.forces.push_back({"c" + std::to_string(c), "test", false,
                            PluginPtr<Controller>(std::make_unique<RandomLinearController>(acts, senses, rng), nullptr)});
  }
  for (DofId d = 0; d < ndof; ++d) model.fixed[d] = pick(rng) % 4 == 0;
  if (std::all_of(model.fixed.begin(), model.fixed.end(), [](bool f) { return f; })) model.fixed[0] = false;

  // Dense reference over all DOFs.
  DenseReference ref{Matrix::Zero(ndof, ndof), Matrix::Zero(ndof, ndof), Matrix::Zero(ndof, ndof)};
  for (const auto& set : model.element_sets)
    for (std::size_t e = 0; e < set.elements.size(); ++e) {
      const auto& el = static_cast<const RandomLinearElement&>(*set.elements[e]);
      const auto dofs = set.element_dofs(e);
      for (std::size_t a = 0; a < dofs.size(); ++a)
        for (std::size_t b = 0; b < dofs.size(); ++b) {
          ref.k(dofs[a], dofs[b]) += el.k()(a, b);
          ref.c(dofs[a], dofs[b]) += el.c()(a, b);
          ref.m(dofs[a], dofs[b]) += el.m()(a, b);
        }
    }
  for (const auto& f : model.forces) {
    const auto& c = static_cast<const RandomLinearController&>(*f.controller);
    for (std::size_t a = 0; a < c.coupling().acts_on.size(); ++a)
      for (std::size_t b = 0; b < c.coupling().senses.size(); ++b) {
        ref.k(c.coupling().acts_on[a], c.coupling().senses[b]) -= c.a_(a, b);
        ref.c(c.coupling().acts_on[a], c.coupling().senses[b]) -= c.b_(a, b);
      }
  }

  System system(model, solver);
  const DofMap& map = system.dofs();
  const int n = system.size();
  std::uniform_real_distribution<double> u(-1, 1);
  Vector d(n), v(n), full_d = Vector::Zero(ndof), full_v = Vector::Zero(ndof);
  for (int i = 0; i < n; ++i) {
    d[i] = full_d[map.dof(i)] = u(rng);
    v[i] = full_v[map.dof(i)] = u(rng);
  }
  const MatrixCoefficients coef{u(rng), u(rng), u(rng)};
  Vector force;
  system.evaluate(0.0, d, v, force, &coef);
  const Vector full_force = -(ref.k * full_d + ref.c * full_v);  // F − P for linear P and F
  const Matrix full_j = coef.mass * ref.m + coef.damping * ref.c + coef.stiffness * ref.k;
  const Matrix j = Matrix(system.jacobian());
  const Matrix m = Matrix(system.mass_matrix());
  for (int r = 0; r < n; ++r) {
    EXPECT_NEAR(force[r], full_force[map.dof(r)], 1e-12) << "seed " << seed;
    for (int c = 0; c < n; ++c) {
      EXPECT_NEAR(j(r, c), full_j(map.dof(r), map.dof(c)), 1e-12) << "seed " << seed << " at " << r << "," << c;
      EXPECT_NEAR(m(r, c), ref.m(map.dof(r), map.dof(c)), 1e-12) << "seed " << seed;
    }
  }
  // Assembling again reuses the same storage (the compressed matrix's, or the band) and gives
  // the same values.
  const double* values = system.jacobian().valuePtr();
  system.evaluate(0.0, d, v, force, &coef);
  if (!system.assembles_in_band()) {
    EXPECT_EQ(values, system.jacobian().valuePtr());
  }
  EXPECT_TRUE((Matrix(system.jacobian()) - j).isZero(0.0));
  return system.assembles_in_band();
}

TEST(Assembly, EqualsDenseReferenceOnRandomMeshes) {
  for (unsigned seed = 1; seed <= 40; ++seed) run_random_mesh(seed, "klu");
}

TEST(Assembly, EqualsDenseReferenceOnRandomMeshesInTheBandedSolversStorage) {
  int in_band = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) in_band += run_random_mesh(seed, "banded") ? 1 : 0;
  EXPECT_GT(in_band, 10) << "most small random meshes have a narrow enough band";
}

}  // namespace
}  // namespace strand

namespace strand {
namespace {

// An empty set of 2-node elements with 3 DOFs a node.
ElementSet plane_element_set(const std::string& name) {
  ElementSet set;
  set.name = name;
  set.nodes_per_element = 2;
  set.node_dofs = {"ux", "uy", "rz"};
  set.dofs_per_element = 6;
  set.velocity_dependent = true;
  return set;
}

// Adds a random linear element on nodes a and b to the set.
void add_random_element(Model& model, ElementSet& set, int a, int b, std::mt19937& rng) {
  for (int n : {a, b}) {
    set.nodes.push_back(n);
    for (const auto& name : set.node_dofs) set.dofs.push_back(model.dof(n, name));
  }
  set.elements.emplace_back(std::make_unique<RandomLinearElement>(6, rng), nullptr);
}

// A chain of `count` random linear elements (3 DOFs per node, nodes i and i+1), plus random
// elements that join node 0 to far-apart nodes, so the coloring meets a node shared by many
// elements: after the chain in the numbering, or interleaved with it (one every count/far_links
// elements), which puts node 0 into more than 64 blocks.
Model random_chain(int count, unsigned seed, int far_links, bool interleaved = false) {
  std::mt19937 rng(seed);
  Model model;
  for (int i = 0; i <= count; ++i) model.add_node("n" + std::to_string(i), {double(i), 0.0});
  ElementSet set = plane_element_set("chain");
  std::uniform_int_distribution<int> node(0, count);
  const int every = far_links > 0 ? count / far_links : 0;
  int chain = 0, far = 0;
  for (int e = 0; e < count + far_links; ++e) {
    const bool far_link = far < far_links && (interleaved ? e % (every + 1) == every : chain == count);
    const int a = far_link ? 0 : chain;  // the far links all start at node 0: > 64 share it
    const int b = far_link ? std::max(2, node(rng)) : chain + 1;
    (far_link ? far : chain)++;
    add_random_element(model, set, a, b, rng);
  }
  model.element_sets.push_back(std::move(set));
  return model;
}

// `pieces` separate chains of `each` random linear elements, numbered one after the other:
// with each = Assembler::kBlockElements every block is a chain of its own, shares no node with
// any other, and all blocks take one color, so the threads assemble neighbouring columns.
Model separate_chains(int pieces, int each, unsigned seed) {
  std::mt19937 rng(seed);
  Model model;
  ElementSet set = plane_element_set("pieces");
  for (int p = 0; p < pieces; ++p) {
    const int first = static_cast<int>(model.nodes.size());
    for (int i = 0; i <= each; ++i) model.add_node("p" + std::to_string(p) + "n" + std::to_string(i), {double(i), double(p)});
    for (int e = 0; e < each; ++e) add_random_element(model, set, first + e, first + e + 1, rng);
  }
  model.element_sets.push_back(std::move(set));
  return model;
}

TEST(Assembly, ColorsShareNoEquationAndCoverEveryElementOnce) {
  struct Case {
    int far_links;
    bool interleaved;
  };
  for (const Case k : {Case{0, false}, Case{100, false}, Case{100, true}}) {
    Model model = random_chain(5000, 3u, k.far_links, k.interleaved);
    const DofMap dofs(model);
    const Assembler assembler(model, dofs);
    const auto order = assembler.element_order(0);
    const auto blocks = assembler.block_begin(0);
    const auto colors = assembler.color_blocks(0);
    std::vector<int> seen(model.element_sets[0].elements.size(), 0);
    for (int e : order) ++seen[static_cast<std::size_t>(e)];
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; }));
    ASSERT_EQ(blocks.back(), static_cast<int>(order.size()));
    ASSERT_EQ(colors.back(), static_cast<int>(blocks.size()) - 1);
    for (std::size_t c = 0; c + 1 < colors.size(); ++c) {
      if (static_cast<int>(c) == Assembler::kUncoloredGroup) continue;  // serial by design
      std::vector<int> owner(static_cast<std::size_t>(dofs.equation_count()), -1);  // block using an equation
      for (int b = colors[c]; b < colors[c + 1]; ++b)
        for (int i = blocks[b]; i < blocks[b + 1]; ++i)
          for (DofId d : model.element_sets[0].element_dofs(static_cast<std::size_t>(order[i]))) {
            const int eq = dofs.equation(d);
            if (eq < 0) continue;
            int& o = owner[static_cast<std::size_t>(eq)];
            EXPECT_TRUE(o == -1 || o == b) << "color " << c << ": blocks " << o << " and " << b << " share equation " << eq;
            o = b;
          }
    }
    const int largest_block = [&] {
      int m = 0;
      for (std::size_t b = 0; b + 1 < blocks.size(); ++b) m = std::max(m, blocks[b + 1] - blocks[b]);
      return m;
    }();
    if (!k.interleaved) {
      EXPECT_EQ(largest_block, Assembler::kBlockElements);
      if (k.far_links == 0) {
        EXPECT_EQ(colors.size(), 3u) << "a chain takes two colors";
      }
    } else {
      // Node 0 in ~100 blocks: too many colors for blocks, so single elements, of which the
      // 100 on node 0 fill 64 colors and the serial group.
      EXPECT_EQ(largest_block, 1);
      EXPECT_EQ(static_cast<int>(colors.size()), Assembler::kUncoloredGroup + 2) << "node 0 is shared by > 64";
    }
  }
}

TEST(Assembly, ThreadCountChangesNoBitAboveOneThreadAndOnlyRoundOffAgainstOne) {
  // 5000 elements (> the 2048 from which a set is assembled in parallel), 100 of them on
  // node 0: in blocks, and interleaved, which makes single elements and a serial group.
  for (const bool interleaved : {false, true}) {
    Model model = random_chain(5000, 4u, 100, interleaved);
    std::mt19937 rng(9u);
    std::uniform_real_distribution<double> u(-1, 1);
    const MatrixCoefficients coef{0.7, 0.3, 1.9};
    std::vector<Vector> forces;
    std::vector<std::vector<double>> values;
    Vector d, v;
    for (int threads : {1, 2, 3}) {
      System system(model, "klu", threads);
      if (d.size() == 0) {
        d.resize(system.size());
        v.resize(system.size());
        for (int i = 0; i < system.size(); ++i) d[i] = u(rng), v[i] = u(rng);
      }
      Vector force;
      system.evaluate(0.0, d, v, force, &coef);
      forces.push_back(force);
      values.emplace_back(system.jacobian().valuePtr(), system.jacobian().valuePtr() + system.jacobian().nonZeros());
    }
    EXPECT_TRUE(forces[1] == forces[2]);
    EXPECT_TRUE(values[1] == values[2]);
    EXPECT_LT((forces[0] - forces[1]).lpNorm<Eigen::Infinity>(), 1e-12 * forces[0].lpNorm<Eigen::Infinity>());
    double worst = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < values[0].size(); ++i) {
      worst = std::max(worst, std::abs(values[0][i] - values[1][i]));
      largest = std::max(largest, std::abs(values[0][i]));
    }
    EXPECT_LT(worst, 1e-12 * largest);
  }
}

}  // namespace
}  // namespace strand

namespace strand {
namespace {

// Band assembly against the compressed matrix on a chain (a narrow band): the same forces and
// matrix to the bit, on one thread and on two (a set of 3000 elements is assembled in parallel),
// and the same solution as the banded solver factoring the compressed matrix.
TEST(BandAssembly, GivesTheCompressedMatrixsValuesAndSolutionToTheBit) {
  // 3000 elements: a band the cache holds; 8000: a band of 3 MiB, streamed (BandedLuSolver::
  // band_streamed), which threads assemble block by block in a cached copy.
  for (const int elements : {3000, 8000})
  for (int threads : {1, 2, 3}) {  // on threads, each block starts the band columns it reaches first
    SCOPED_TRACE("elements = " + std::to_string(elements) + ", threads = " + std::to_string(threads));
    Model model = random_chain(elements, 5u, 0);
    std::mt19937 rng(2u);
    std::uniform_real_distribution<double> u(-1, 1);
    const MatrixCoefficients coef{0.7, 0.3, 1.9};
    System compressed(model, "klu", threads), band(model, "banded", threads);
    ASSERT_FALSE(compressed.assembles_in_band());
    ASSERT_TRUE(band.assembles_in_band());
    const int n = band.size();
    Vector d(n), v(n), force_compressed, force_band;
    for (int i = 0; i < n; ++i) d[i] = u(rng), v[i] = u(rng);
    compressed.evaluate(0.0, d, v, force_compressed, &coef);
    band.evaluate(0.0, d, v, force_band, &coef);
    EXPECT_TRUE(force_band == force_compressed);
    EXPECT_EQ(band.force_roundoff(), compressed.force_roundoff());
    const SparseMatrix difference = band.jacobian() - compressed.jacobian();
    EXPECT_EQ(difference.cwiseAbs().sum(), 0.0);

    BandedLuSolver reference;
    reference.analyze(compressed.jacobian());
    ASSERT_TRUE(reference.factorize(compressed.jacobian()));
    ASSERT_TRUE(band.factorize());
    const Vector b = Vector::LinSpaced(n, -1.0, 2.0);
    Vector x_reference, x_band;
    reference.solve(b, x_reference);
    band.solve(b, x_band);
    EXPECT_TRUE(x_band == x_reference);
    // The forward substitution run with the elimination gives the same bits.
    band.evaluate(0.0, d, v, force_band, &coef);
    Vector x_fused;
    ASSERT_TRUE(band.factorize_and_solve(b, x_fused));
    EXPECT_TRUE(x_fused == x_reference);
    EXPECT_NO_THROW(band.solve(b, x_band));  // the factors stay for further solves
    EXPECT_TRUE(x_band == x_reference);
  }
}

// Blocks of one color whose columns adjoin (separate chains, one a block): each thread starts
// only its own blocks' columns, and the band matches the compressed matrix to the bit.
TEST(BandAssembly, AdjoiningBlocksOfOneColorStartOnlyTheirOwnColumns) {
  for (const int pieces : {20, 64}) {  // 20: a band the cache holds; 64: a streamed one
    Model model = separate_chains(pieces, Assembler::kBlockElements, 7u);
    const MatrixCoefficients coef{0.7, 0.3, 1.9};
    for (int threads : {2, 3}) {
      SCOPED_TRACE("pieces = " + std::to_string(pieces) + ", threads = " + std::to_string(threads));
      System compressed(model, "klu", threads), band(model, "banded", threads);
      ASSERT_TRUE(band.assembles_in_band());
      const int n = band.size();
      const Vector d = Vector::LinSpaced(n, -0.5, 0.5), v = Vector::LinSpaced(n, 0.3, -0.2);
      Vector force_compressed, force_band;
      for (int repeat = 0; repeat < 3; ++repeat) {  // the threads' interleaving differs from call to call
        compressed.evaluate(0.0, d, v, force_compressed, &coef);
        band.evaluate(0.0, d, v, force_band, &coef);
        EXPECT_TRUE(force_band == force_compressed);
        const SparseMatrix difference = band.jacobian() - compressed.jacobian();
        EXPECT_EQ(difference.cwiseAbs().sum(), 0.0);
      }
    }
  }
}

// set_threads on a built System gives, to the bit, what a System built for that many threads
// gives (band assembly of a streamed band, and the compressed matrix).
TEST(BandAssembly, SetThreadsMatchesASystemBuiltForThatManyThreads) {
  Model model = random_chain(8000, 6u, 0);
  const MatrixCoefficients coef{0.7, 0.3, 1.9};
  for (const std::string solver : {"banded", "klu"}) {
    SCOPED_TRACE(solver);
    System changed(model, solver, 2);
    const int n = changed.size();
    const Vector d = Vector::LinSpaced(n, -0.3, 0.4), v = Vector::LinSpaced(n, 0.2, -0.1);
    for (int threads : {1, 3, 2, 1}) {
      SCOPED_TRACE("threads = " + std::to_string(threads));
      System built(model, solver, threads);
      changed.set_threads(threads);
      EXPECT_EQ(changed.threads(), threads);
      Vector force_changed, force_built;
      changed.evaluate(0.0, d, v, force_changed, &coef);
      built.evaluate(0.0, d, v, force_built, &coef);
      EXPECT_TRUE(force_changed == force_built);
      const SparseMatrix difference = changed.jacobian() - built.jacobian();
      EXPECT_EQ(difference.cwiseAbs().sum(), 0.0);
    }
  }
  System system(model, "banded", 1);
  EXPECT_THROW(system.set_threads(0), Error);
}

// A chain whose root rotation (equation 2) a controller drives from the tip's motion, as the
// slewing controller does: a band with that one border equation. The band, with the
// controller's far entries in the border's slots, holds the compressed matrix's values to the
// bit, and factors to KLU's solution to round-off.
TEST(BandAssembly, TakesAControllersFarEntriesIntoTheBorder) {
  Model model = random_chain(300, 8u, 0);
  std::mt19937 rng(4u);
  const DofId root = model.dof(0, "rz");
  const std::vector<DofId> tip = {model.dof(300, "ux"), model.dof(300, "uy"), model.dof(300, "rz")};
  model.forces.push_back({"root", "test", false,
                          PluginPtr<Controller>(std::make_unique<RandomLinearController>(std::vector<DofId>{root},
                                                                                         std::vector<DofId>{root, tip[0], tip[1], tip[2]}, rng),
                                                nullptr)});
  const MatrixCoefficients coef{1.0, 0.3, 0.2};
  System compressed(model, "klu"), band(model, "banded");
  ASSERT_TRUE(band.assembles_in_band());
  const auto& banded = dynamic_cast<const BandedLuSolver&>(band.solver());
  ASSERT_EQ(banded.border().size(), 1u);
  EXPECT_EQ(band.dofs().dof(banded.border()[0]), root);
  const int n = band.size();
  std::uniform_real_distribution<double> u(-1, 1);
  Vector d(n), v(n), force_compressed, force_band;
  for (int i = 0; i < n; ++i) d[i] = u(rng), v[i] = u(rng);
  compressed.evaluate(0.0, d, v, force_compressed, &coef);
  band.evaluate(0.0, d, v, force_band, &coef);
  EXPECT_TRUE(force_band == force_compressed);
  const SparseMatrix difference = band.jacobian() - compressed.jacobian();
  EXPECT_EQ(difference.cwiseAbs().sum(), 0.0);
  const Vector b = Vector::LinSpaced(n, -1.0, 2.0);
  Vector x_klu, x_band;
  ASSERT_TRUE(compressed.factorize_and_solve(b, x_klu));
  ASSERT_TRUE(band.factorize_and_solve(b, x_band));
  EXPECT_LT((x_band - x_klu).norm(), 1e-11 * x_klu.norm());
  // Assembled again, the far slots start from zero: the same matrix, not twice the controller.
  band.evaluate(0.0, d, v, force_band, &coef);
  EXPECT_EQ((band.jacobian() - compressed.jacobian()).cwiseAbs().sum(), 0.0);
}

// The round-off yardstick is measured by an evaluate() with the tangent, unless held: then it
// keeps the value measured before (Newton holds its predictor's). The random elements are
// linear, so the yardstick is the same at every state: holding is seen before the first
// measurement, which a held evaluation does not make.
TEST(ForceRoundoff, IsMeasuredWithTheTangentUnlessHeld) {
  Model model = random_chain(40, 9u, 0);
  const MatrixCoefficients coef{1.0, 0.1, 0.01};
  for (const char* solver : {"klu", "banded"}) {
    SCOPED_TRACE(solver);
    System system(model, solver);
    const int n = system.size();
    const Vector d = Vector::Constant(n, 0.1), v = Vector::Zero(n);
    Vector force;
    system.hold_force_roundoff(true);
    system.evaluate(0.0, d, v, force, &coef);
    EXPECT_EQ(system.force_roundoff(), 0.0);
    system.hold_force_roundoff(false);
    system.evaluate(0.0, d, v, force);  // without the tangent: not measured either
    EXPECT_EQ(system.force_roundoff(), 0.0);
    system.evaluate(0.0, d, v, force, &coef);
    const double measured = system.force_roundoff();
    EXPECT_GT(measured, 0.0);
    system.hold_force_roundoff(true);
    system.evaluate(0.0, d, v, force, &coef);
    EXPECT_EQ(system.force_roundoff(), measured);
  }
}

// With accelerations, evaluate() takes the inertia in the same pass: F − P − M a as
// subtract_mass_times gives it, to round-off (the sums are taken in another order).
TEST(BandAssembly, TakesTheInertiaWithTheMassBand) {
  Model model = random_chain(400, 7u, 0);
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> u(-1, 1);
  const MatrixCoefficients coef{1.0, 0.05, 0.01};
  for (const char* solver : {"klu", "banded"}) {
    SCOPED_TRACE(solver);
    System system(model, solver);
    const int n = system.size();
    Vector d(n), v(n), a(n), with_inertia, force;
    for (int i = 0; i < n; ++i) d[i] = u(rng), v[i] = u(rng), a[i] = u(rng);
    system.evaluate(0.0, d, v, with_inertia, &coef, &a);
    system.evaluate(0.0, d, v, force, &coef);
    const Vector reference = force - Matrix(system.mass_matrix()) * a;
    EXPECT_LT((with_inertia - reference).lpNorm<Eigen::Infinity>(), 1e-12 * reference.lpNorm<Eigen::Infinity>());
    system.evaluate(0.0, d, v, with_inertia, nullptr, &a);  // forces alone, with the inertia
    EXPECT_LT((with_inertia - reference).lpNorm<Eigen::Infinity>(), 1e-12 * reference.lpNorm<Eigen::Infinity>());
  }
}

// The band holds the matrix or its factors: what would read the wrong one is an error.
TEST(BandAssembly, RefusesToFactorTwiceOrToSolveWithOverwrittenFactors) {
  Model model = random_chain(50, 6u, 0);
  System system(model, "banded");
  ASSERT_TRUE(system.assembles_in_band());
  const int n = system.size();
  const Vector d = Vector::Constant(n, 0.1), v = Vector::Zero(n), b = Vector::Ones(n);
  const MatrixCoefficients coef{1.0, 0.1, 0.01};
  Vector force, x;
  EXPECT_THROW(system.jacobian(), Error);  // nothing assembled yet
  EXPECT_THROW(system.factorize(), Error);
  system.evaluate(0.0, d, v, force, &coef);
  EXPECT_NO_THROW(system.jacobian());
  ASSERT_TRUE(system.factorize());
  EXPECT_NO_THROW(system.solve(b, x));
  EXPECT_THROW(system.jacobian(), Error);    // the band holds the factors now
  EXPECT_THROW(system.factorize(), Error);   // and they are not a matrix to factor again
  system.evaluate(0.0, d, v, force);         // forces alone leave the factors alone
  EXPECT_NO_THROW(system.solve(b, x));
  system.evaluate(0.0, d, v, force, &coef);  // a new matrix over the factors
  EXPECT_THROW(system.solve(b, x), Error);
  ASSERT_TRUE(system.factorize());
  EXPECT_NO_THROW(system.solve(b, x));
}

}  // namespace
}  // namespace strand
