# expect: {file}:8:24 model.element_sets[0].geometry.file: {dir}/geometry/infinite_coordinate.obj: group 'bar' has a point with a coordinate that is not a finite number
format_version: 1
description: a bar meshed from an OBJ centerline
model:
  element_sets:
    - name: beam
      type: svq_beam2d
      geometry: {file: geometry/infinite_coordinate.obj, element_size: 0.5}
      E: 10000
      G: 12000
      A: 1
      I: 0.1
      rho: 1
constraints:
  - {type: fixed, node: beam.start}
integrator: {type: newmark}
run: {t_end: 1, dt: 0.1}
