# expect: 10:26: error: controller.gains.mu: must be > lambda (deviations from the mode decay faster than the mode)
name: mu_below_lambda
order: 2
states: [y1, y2, y3]
inputs: [u1, u2]
dynamics: {y1: u1, y2: u2, y3: y2*u1}
chained_form: {coordinates: [y1, y2, y3]}
controller:
  method: sigma-process-p
  gains: {lambda: 2, mu: 1}
