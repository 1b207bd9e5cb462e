# expect: 8:11: error: controller.method: method 'mccloskey-murray' does not apply: three-state single chains only (n = 4); no verified formula for n > 3
name: mcm_too_long
states: [x1, x2, x3, x4]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}
chained_form: {coordinates: [x1, x2, x3, x4]}
controller:
  method: mccloskey-murray
