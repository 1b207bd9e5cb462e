# expect: 8:11: error: controller.method: method 'sigma-process-p' does not apply: order p >= 2 only (use sigma-process for first order)
name: method_does_not_apply
states: [x1, x2, x3, x4]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}
chained_form: {coordinates: [x1, x2, x3, x4]}
controller:
  method: sigma-process-p
