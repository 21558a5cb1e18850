# Slewing of a very flexible beam, open loop (Eischen, Silverberg & Wang, Fig. 2):
# α1 = α2 = β_c = 0, so the root torque is the rigid-beam torque M0 = I_m θ0''.
# The note's data: L = 10, E = 10 000, G = 12 000, A = 1, I = 1/10, ρ = 1, ten elements,
# Newmark trapezoidal rule with Δt = 0.3 and a Newton tolerance of 1e-8.
format_version: 1
description: slewing note, open-loop 90° slew in T = 5 (Fig. 2)
model:
  element_sets:
    - name: beam
      type: svq_beam2d
      line: {from: [0, 0], to: [10, 0], elements: 10}
      E: 10000
      G: 12000
      A: 1
      I: 0.1
      rho: 1
      shear_factor: 1
      mass: consistent
constraints:
  - {type: fixed, node: beam.start, dofs: [ux, uy]}   # the hinge: the root rotates freely
controllers:
  - type: shadow_beam
    name: slew
    root: beam.start
    tip: beam.end
    beam: beam                 # I_m = m L²/3 from this element set (Eq. 11)
    alpha1: 0.0
    alpha2: 0.0
    beta_c: 0.0
    path: {type: rest_to_rest_quintic, theta_start: 0, theta_end: 1.5707963267948966, t_end: 5}
integrator:
  type: newmark
  beta: 0.25
  gamma: 0.5
  tolerance: 1.0e-8
  # Newton starts each step from a(0) = a_(n-1) instead of the note's a(0) = 0: the same
  # steps to the tolerance, in half the iterations once the unresolved modes ring after the
  # maneuver (docs/architecture.md, "Predictors"). predictor: zero is the note's Eqs. 15-16.
  predictor: two_step
run:
  t_end: 30
  dt: 0.3
output:
  probes:
    - {signal: slew.theta1}
    - {signal: slew.theta}
    - {signal: slew.theta0}
    - {signal: slew.u1}
    - {signal: slew.u2}
    - {signal: slew.u}
    - {signal: slew.v}
    - {signal: slew.M}
    - {signal: slew.M0}
    - {signal: slew.Mc}
    - {signal: slew.fuel}
# What `strand sweep` reports of each run: the fuel ∫|M| dt at the end, and the transverse
# tip deflection v across the shadow beam, whose peaks show whether the vibration after the maneuver grows.
sweep:
  final: [fuel]
  peak: v
