# expect: {file}:13:7 a map key must be a plain name (got a map as a key)
# Found by the scenario fuzzer: YAML's complex key "? ..." made yaml-cpp throw from a key read.
format_version: 1
description: a complex key in an element set
model:
  element_sets:
    - name: beam
      type: svq_beam2d
      line: {from: [0, 0], to: [10, 0], elements: 10}
      E: 10000
      G: 12000
      A: 1
  ?   mass: consistent
integrator: {type: newmark}
run: {t_end: 1, dt: 0.1}
