# expect: 10:12: error: simulation.t_final: the number '1e1000000' is outside the range of a double (about 2.2e-308 to 1.8e308)
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
simulation:
  t_final: 1e1000000
  step: 1e-3
