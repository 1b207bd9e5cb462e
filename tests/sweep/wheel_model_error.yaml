# A unicycle driven through its wheel (radius r, known only to +-20 %) and
# pushed sideways by a gust on its turn rate: the sweep measures how often
# the controller, designed for r = 0.25 and no gust, still converges when the
# plant's r is drawn uniformly from [0.2, 0.3] and the gust's amplitude from a
# normal law (mean 1, sd 0.3). A spec not among the examples, as a user writes one.
name: wheel_model_error
title: Unicycle with an uncertain wheel radius and a gust
states: [x, y, theta]
inputs: [omega, u2]
parameters: {r: 0.25, b: 0.5}
dynamics:
  x: r*cos(theta)*omega
  y: r*sin(theta)*omega
  theta: r/b*u2
domain:
  theta: [-1.2, 1.2]
chained_form:
  generator: x
  chains: [y]
perturbations:
  - input: u2
    expr: 0.05*sin(3*t)*exp(-t)
    bound: 0.1
controller:
  method: sigma-process
  robust: none
simulation:
  t_final: 15
  initial_conditions:
    - [1, -0.5, 0.4]
  sweep:
    samples: 64
    seed: 7
    box: {x: [-1, 1], y: [-1, 1], theta: [-0.5, 0.5]}
    parameters: {r: [0.2, 0.3]}
    perturbation_scale: {mean: 1, sd: 0.3}
