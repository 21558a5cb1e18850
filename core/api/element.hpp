#pragma once
// An element: a constant mass matrix and an internal force with its exact tangent, computed
// from plain buffers. An element never sees the model, the DOF map or the sparse matrix,
// so it can be unit-tested on its own.
#include <span>

namespace strand {

/// Buffers for one element evaluation. n = nodes × DOFs per node, in node-major order
/// (all DOFs of node 0, then node 1, ...), DOFs in the order the element type declares.
struct ElementEvaluation {
  std::span<const double> d;  ///< displacements from the reference configuration (n)
  std::span<const double> v;  ///< velocities (n)
  std::span<double> p;        ///< out: internal force P (n), sign: M a + P = F
  std::span<double> k;        ///< out: ∂P/∂d, column-major n×n; empty when not wanted
  std::span<double> c;        ///< out: ∂P/∂v, column-major n×n; empty when not wanted
                              ///< or when the element is not velocity dependent
};

class Element {
 public:
  virtual ~Element() = default;
  /// Writes every entry of the constant mass matrix (column-major n×n).
  virtual void mass(std::span<double> m) const = 0;
  /// Fills p and, when requested, the exact tangents k and c (every entry written).
  virtual void evaluate(const ElementEvaluation& e) const = 0;
  /// True when P depends on the velocities (dampers); the host then asks for c.
  virtual bool velocity_dependent() const { return false; }
};

}  // namespace strand
