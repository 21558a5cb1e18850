# expect: {file}:8:17 model.element_sets[0].geometry: {dir}/geometry/bar.obj: group 'bar': the element size gives more than 10000000 elements; choose a larger element_size
format_version: 1
description: a bar meshed from an OBJ centerline
model:
  element_sets:
    - name: beam
      type: svq_beam2d
      geometry: {file: geometry/bar.obj, element_size: 1.0e-12}
      E: 10000
      G: 12000
      A: 1
      I: 0.1
      rho: 1
constraints:
  - {type: fixed, node: beam.start}
integrator: {type: newmark}
run: {t_end: 1, dt: 0.1}
