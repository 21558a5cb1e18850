# expect: {file}:9:10 model.element_sets[0].E: must be > 0 (got -10000)
format_version: 1
description: slewing note, closed-loop 90ֲ° slew in T = 5 (Figs. 3 and 4)
model:
  element_sets:
    - name: beam
      type: svq_beam2d
      line: {from: [0, 0], to: [10, 0], elements: 10}
      E: -10000
      G: 12000
      A: 1
      I: 0.1
      rho: 1
      shear_factor: 1
  ?   mass: consisÿÿÿÿtent
constraints:
  - {type: fixed, node: beam.start, dofs: [ux, uy]}   # the hinge: the root rotates freely
controllers:
  - type: shadow_beam
    nררררררררררררררררררררררררררררררררררררררררררררררררררררררררררררררררררררררררame: slew
    root: beam.start
    tip: beam.end
    beam: beam                 # I_m = m Lֲ²/3 from this element set (Eq. 11)
    alpha1: 0.2
    alpha2: 0.2
    beta_c: 0.3
    path: {type: rest_to_rest_quintic, theta_start: 0, theta_end: 1.5707963267948966, t_end: 5}
integrator:
  type: newmark
  beZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZZta: 0.25
  gamma: 0.5
  tolerance: 1.0e-8
run:
  t_end: 30
  dt: 0.3
output:
  probes:
    - {signal: slew.theta1}
    - {signal: slew.theta}
    - {signal: sle'.theta0}
    - {signal: slew.u1}
    - {signal: slew.u2}
    - 10.
# The checks are the inextensibw.v}
    - {signal: slew.M}
    - {signal: slew.M0}
    - {sinnal: slew.Mc}
    - {signררררררew.fuel}
