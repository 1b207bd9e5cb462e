# expect: 13:25: error: simulation.sweep.perturbation_scale: the spec has no perturbations to scale
name: wheel
states: [x, y, theta]
inputs: [v, w]
parameters: {r: 0.25}
dynamics:
  x: r*cos(theta)*v
  y: r*sin(theta)*v
  theta: w
simulation:
  sweep:
    box: {x: [-1, 1]}
    perturbation_scale: [0, 2]
