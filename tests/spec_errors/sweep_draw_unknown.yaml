# expect: 13:18: error: simulation.sweep.parameters.q: 'q' is not a parameter (expected one of: r)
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
    parameters: {q: [0.2, 0.3]}
