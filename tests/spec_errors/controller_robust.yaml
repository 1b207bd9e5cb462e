# expect: 7:11: error: controller.robust: expected 'none' or 'ism', got 'maybe'
name: car
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
controller:
  robust: maybe
