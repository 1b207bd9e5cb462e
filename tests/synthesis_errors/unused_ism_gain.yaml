# expect: 11:15: error: controller.gains.k1: not used by the ISM wrapper with sign switching and no regressor perturbation
name: unused_ism_gain
states: [x1, x2, x3, x4]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}
chained_form: {coordinates: [x1, x2, x3, x4]}
controller:
  method: sigma-process
  robust: ism
  switching: {type: sign}
  gains: {k1: 2}
