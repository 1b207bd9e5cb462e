# expect: 7:21: error: controller.switching.type: expected 'sign', 'saturation' or 'super-twisting', got 'smooth'
name: car
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
controller:
  switching: {type: smooth}
