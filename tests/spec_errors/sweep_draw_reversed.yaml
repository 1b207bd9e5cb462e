# expect: 13:21: error: simulation.sweep.parameters.r: expected lo < hi, got [0.3, 0.2]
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
    parameters: {r: [0.3, 0.2]}
