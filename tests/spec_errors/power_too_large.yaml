# expect: 10:14: error: simulation.t_final: the power in '10^(10^10)' is too large to compute exactly (about 4e+10 bits; the limit is 100000)
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
simulation:
  t_final: 10^(10^10)
  step: 1e-3
