# A cart on a horizontal track (roller) tied to a fixed wall by a spring (k = 100, m = 1,
# ω = 10 rad/s), pushed by a force that rises to F = 2 with a time constant τ = 0.5, and
# integrated by backward Euler: the load (nodal_load), its history (exponential_rise), the
# constraint (roller) and the integrator (backward_euler) come from the example plugin in
# ../build; the spring and the mass are strand's own (spring_mass). example.yaml uses the
# example's element and controller. Run it as example.yaml is run:
#   strand run every_kind.yaml --allow-plugin ../build --out out
#
# Independent values:
# - at t = 1, the scheme's own recurrence written out (with f_n = F (1 − e^(−t_n/τ))):
#     a_n = (f_n − k (d_{n−1} + Δt v_{n−1})) / (m + Δt² k),  v_n = v_{n−1} + Δt a_n,  d_n = d_{n−1} + Δt v_n,
#   from rest, 20 steps of Δt = 0.05: d = 0.017432492569500486 (the exact motion of the
#   continuous model differs: backward Euler is first order);
# - at t = 20, the static answer F/k = 0.02: each step multiplies the free vibration by
#   1/√(1 + ω²Δt²) = 0.894 (0.894^400 = 4e-20) and the load's lag has decayed as e^(−40).
format_version: 1
description: cart on a spring under a rising push, backward Euler (example plugin's load, function, constraint, integrator)
plugins:
  paths: [../build]
model:
  nodes:
    - {name: wall, x: 0, y: 0}
    - {name: cart, x: 1, y: 0}
  element_sets:
    - name: spring
      type: linear_spring
      k: 100
      connectivity: [[wall, cart]]
    - name: mass
      type: point_mass
      m: 1
      connectivity: [[cart]]
constraints:
  - {type: fixed, node: wall}
  - {type: roller, node: cart, across: uy}
loads:
  - type: nodal_load
    name: push
    node: cart
    dof: ux
    value: 2.0
    history: {type: exponential_rise, tau: 0.5}
integrator:
  type: backward_euler
  tolerance: 1.0e-10
run:
  t_end: 20.0
  dt: 0.05
output:
  probes:
    - {name: cart_ux, node: cart, dof: ux}
    - {name: cart_velocity, node: cart, dof: ux, quantity: velocity}
    - {name: F, signal: push.F}
checks:
  - name: cart_at_t1
    probe: cart_ux
    at: time
    time: 1.0
    expected: 0.017432492569500486
    rel_tolerance: 1.0e-12
    source: "backward Euler's recurrence for m a + k d = F (1 − exp(−t/τ)), 20 steps (see the comment above)"
  - name: static_deflection
    probe: cart_ux
    at: end
    expected: 0.02
    rel_tolerance: 1.0e-12
    source: "F/k once the vibration and the load's lag have died out"
  - name: at_rest
    probe: cart_velocity
    at: end
    expected: 0.0
    abs_tolerance: 1.0e-12
    source: "the motion has decayed by 4e-20; Newton stops at 1e-13 of the forces (~4e-13), leaving Δt times that"
  - name: full_load
    probe: F
    at: end
    expected: 2.0
    rel_tolerance: 1.0e-15
    source: "F (1 − exp(−40))"
