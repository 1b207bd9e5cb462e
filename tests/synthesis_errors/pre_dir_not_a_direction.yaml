# expect: 11:20: error: controller.gains.pre_dir: expected 0, 1 or -1
name: pre_dir_bad
states: [x1, x2, x3]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1}
chained_form:
  generator: x1
  chains: [x3]
controller:
  method: sigma-process
  gains: {pre_dir: 2}
