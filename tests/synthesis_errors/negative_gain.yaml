# expect: 9:14: error: controller.gains.k: must be > 0, got -1
name: negative_gain
states: [x1, x2, x3, x4]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}
chained_form: {coordinates: [x1, x2, x3, x4]}
controller:
  method: sigma-process
  gains: {k: -1}
