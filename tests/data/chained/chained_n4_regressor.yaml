# n = 4 chained form with regressor perturbations d = Phi(x) theta on both
# chained inputs (the estimated theta is the simulation's secret).
name: chained_n4_regressor
states: [x1, x2, x3, x4]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}
chained_form: {coordinates: [x1, x2, x3, x4]}
perturbations:
  - {input: v1, regressor: 1 + 0.5*sin(t), theta: 0.15}
  - {input: v2, regressor: cos(t) + 0.3*x2, theta: -0.2}
