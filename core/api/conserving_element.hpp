#pragma once
// Optional interface of an element for energy–momentum conserving time stepping: a stored
// energy W(d) and an algorithmic internal force P_alg(d0, d1) over a step d0 → d1 that makes
// the discrete energy balance exact and keeps the momenta. An element type implements it
// beside strand::Element; the System finds it with conserving_element().
//
// The step increment Δq is d1 − d0 with the increment of every plane rotation (a DOF named
// rz) taken as τ(Δθ) = 2 tan(Δθ/2) (the Cayley form of the rotation; τ = Δθ + Δθ³/12 + …).
// The scheme  M (v1 − v0)/Δt = F_mid − P_alg,  Δq/Δt = (v0 + v1)/2  then gives
//   kinetic + stored energy:  ΔK + ΔW = Δqᵀ F_mid                (exact, from property 1)
//   linear momentum:          Δp = Δt Σ F_mid                    (from property 2)
//   angular momentum (plane): ΔL = Δt Σ (x_mid × F_mid + moments) (from property 3)
// A rigid rotation by α moves the nodes by exactly τ(α) times the midpoint's infinitesimal
// rotation, which is what lets 1 and 3 hold together without upsetting the forces.
#include <span>

#include "core/api/element.hpp"

namespace strand {

class ConservingElement {
 public:
  // Defined in core/api/conserving_element.cpp: the key function puts the vtable and the type
  // info in the core library, so that core code finds the interface on objects made by plugins.
  virtual ~ConservingElement();

  /// P_alg(d0, d1) into p (n) and, when k is not empty, its exact tangent ∂P_alg/∂d1
  /// (column-major n×n, every entry written). Local vectors as in ElementEvaluation::d. It
  /// satisfies, for every d0, d1:
  ///   1. P_alg · Δq = W(d1) − W(d0), Δq as above                     (energy)
  ///   2. zero resultant force                                          (linear momentum)
  ///   3. zero moment about the origin with the nodes at the midpoint
  ///      configuration X + (d0 + d1)/2                                 (angular momentum)
  ///   4. P_alg(d, d) = P(d), the element's internal force               (consistency)
  virtual void algorithmic_force(std::span<const double> d0, std::span<const double> d1,
                                 std::span<double> p, std::span<double> k) const = 0;

  /// The stored (strain) energy W(d), whose gradient is the internal force P(d).
  virtual double strain_energy(std::span<const double> d) const = 0;
};

/// The element's conserving interface, or nullptr when its type has none.
const ConservingElement* conserving_element(const Element& element);

}  // namespace strand
