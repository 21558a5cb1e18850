# expect: {file}:16:13 integrator: expected a map with the key 'type' (a integrator type: energy_momentum, generalized_alpha, hht, newmark, static)
format_version: 1
description: the integrator written as a scalar (found by tests/fuzz, yaml-cpp threw its own exception, which aborted)
model:
  element_sets:
    - name: beam
      type: svq_beam2d
      line: {from: [0, 0], to: [1, 0], elements: 4}
      E: 10000
      G: 12000
      A: 1
      I: 0.1
      rho: 1
constraints:
  - {type: fixed, node: beam.start}
integrator: newmark
run: {t_end: 1, dt: 0.1}
