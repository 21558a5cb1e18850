# The L frame from an OBJ centerline (a path relative to the working directory: scripts/fuzz
# runs from the checkout's root), so the scenario fuzzer reaches the geometry element sets.
format_version: 1
description: L-shaped frame from an OBJ centerline under a suddenly applied tip force
model:
  element_sets:
    - name: column
      type: svq_beam2d
      geometry: {file: tests/fuzz/corpus/geometry-obj/l_frame.obj, group: column, element_size: 0.25}
      E: 1.0e4
      G: 4.0e3
      A: 1.0e-2
      I: 2.0e-4
      rho: 1.0
    - name: girder          # its first node is column's last: the corner is shared
      type: svq_beam2d
      geometry: {file: tests/fuzz/corpus/geometry-obj/l_frame.obj, group: girder, element_size: 0.25}
      E: 1.0e4
      G: 4.0e3
      A: 1.0e-2
      I: 2.0e-4
      rho: 1.0
constraints:
  - {type: fixed, node: base}                 # clamp: ux, uy, rz
loads:
  - type: nodal_force
    name: tip_load
    node: tip
    dof: uy
    value: -0.1
    history: {type: linear_ramp, t1: 0.5}
integrator: {type: newmark, beta: 0.25, gamma: 0.5, tolerance: 1.0e-8}
run: {t_end: 6.0, dt: 0.02}
output:
  probes:
    - {name: tip_uy, node: tip, dof: uy}
