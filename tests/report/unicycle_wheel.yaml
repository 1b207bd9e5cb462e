# A unicycle driven through its wheel of radius r (a spec not among the
# examples, as a new user writes one): the report's browser test runs every
# method on it, from two initial conditions, and sweeps 100 starts.
name: unicycle_wheel
title: Unicycle driven through a wheel of radius r
states: [x, y, theta]
inputs: [omega, u2]
parameters: {r: 0.25}
dynamics:
  x: r*cos(theta)*omega
  y: r*sin(theta)*omega
  theta: u2
domain:
  theta: [-1.2, 1.2]
chained_form:
  generator: x
  chains: [y]
simulation:
  t_final: 15
  initial_conditions:
    - [1, -0.5, 0.4]
    - [-0.6, 0.8, -0.3]
  sweep:
    samples: 100
    box: {x: [-1, 1], y: [-1, 1], theta: [-0.5, 0.5]}
report:
  plane: [x, y, theta]
  units: {x: m, y: m, theta: rad, t: s, omega: rad/s, u2: rad/s}
