# expect: 13:17: error: simulation.sweep.parameters: expected at least one parameter to draw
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
    parameters: {}
