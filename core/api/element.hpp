#pragma once
// An element: a constant mass matrix and an internal force with its exact tangent, computed
// from plain buffers. An element never sees the model, the DOF map or the sparse matrix,
// so it can be unit-tested on its own.
#include <span>

namespace strand {

/// Where an element records that it cannot evaluate a state (a length gone through zero, a
/// material law outside its range). Expected numerical failure is a status: the host treats
/// the state like one whose residual is infinite (a line search backs off from it, a step
/// that ends there is cut), never as a NaN in the equations.
struct Refusal {
  const char* reason = nullptr;  ///< why, when refused: a string that outlives the call (a literal)
};

/// Buffers for one element evaluation. n = nodes × DOFs per node, in node-major order
/// (all DOFs of node 0, then node 1, ...), DOFs in the order the element type declares.
struct ElementEvaluation {
  std::span<const double> d;  ///< displacements from the reference configuration (n)
  std::span<const double> v;  ///< velocities (n)
  std::span<double> p;        ///< out: internal force P (n), sign: M a + P = F
  std::span<double> k;        ///< out: ∂P/∂d, column-major n×n; empty when not wanted
  std::span<double> c;        ///< out: ∂P/∂v, column-major n×n; empty when not wanted
                              ///< or when the element is not velocity dependent
  Refusal* refusal = nullptr;  ///< the host's record of a refusal (see refuse())

  /// Refuses the state: p, k and c may then hold anything. reason must outlive the call.
  void refuse(const char* reason) const {
    if (refusal != nullptr) refusal->reason = reason;
  }
};

class Element {
 public:
  virtual ~Element() = default;
  /// Writes every entry of the constant mass matrix (column-major n×n).
  virtual void mass(std::span<double> m) const = 0;
  /// Fills p and, when requested, the exact tangents k and c (every entry written); or, for a
  /// state the element cannot evaluate, calls e.refuse(reason).
  virtual void evaluate(const ElementEvaluation& e) const = 0;
  /// True when P depends on the velocities (dampers); the host then asks for c.
  virtual bool velocity_dependent() const { return false; }
};

}  // namespace strand
