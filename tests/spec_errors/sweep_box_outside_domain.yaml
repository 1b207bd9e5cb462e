# expect: 15:30: error: simulation.sweep.box.theta: the box [-1, 0.5] is not inside the domain of theta, the open interval (-1, 1)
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
  sweep:
    box: {x: [-1, 1], theta: [-1, 0.5]}
