# expect: {file}:8:24 model.element_sets[0].geometry.file: {dir}/geometry/assimp_ply_reader_hangs.ply: the centerline file must be OBJ (.obj) or glTF 2 (.gltf, .glb), not '.ply'
format_version: 1
description: a PLY centerline (assimp reads no lines from PLY; its reader hangs on this file, found by tests/fuzz)
model:
  element_sets:
    - name: beam
      type: svq_beam2d
      geometry: {file: geometry/assimp_ply_reader_hangs.ply, element_size: 0.5}
      E: 10000
      G: 12000
      A: 1
      I: 0.1
      rho: 1
constraints:
  - {type: fixed, node: beam.start}
integrator: {type: newmark}
run: {t_end: 1, dt: 0.1}
