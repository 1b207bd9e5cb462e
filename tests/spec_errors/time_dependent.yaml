# expect: 7:6: error: dynamics.y: the dynamics must not depend on t (time-varying models are not supported; use perturbations)
name: car
states: [x, y]
inputs: [u1, u2]
dynamics:
  x: u1
  y: sin(t)*u2
