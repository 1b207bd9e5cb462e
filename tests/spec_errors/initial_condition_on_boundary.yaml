# expect: 15:14: error: simulation.initial_conditions[0][2]: theta = -1 is outside the domain of theta, the open interval (-1, 1)
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
domain:
  theta: [-1, 1]
simulation:
  t_final: 20
  step: 1e-3
  initial_conditions:
    - [0, 0, -1]
