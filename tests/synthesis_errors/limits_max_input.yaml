# expect: 11:22: error: controller.gains.max_input: 1 exceeds what the spec's limits allow every input in both directions (0.5)
name: brockett
states: [x1, x2, x3]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x1*u2 - x2*u1}
limits:
  u1: [-2, 2]
  u2: [-3, 0.5]
controller:
  method: ls-steering
  gains: {max_input: 1}
