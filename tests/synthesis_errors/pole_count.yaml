# expect: 9:10: error: controller.poles: expected 3 poles (one per chain state), got 2
name: pole_count
states: [x1, x2, x3, x4]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}
chained_form: {coordinates: [x1, x2, x3, x4]}
controller:
  method: sigma-process
  poles: [-1, -2]
