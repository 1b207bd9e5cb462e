# expect: 13:21: error: simulation.sweep.parameters.r: expected both mean and sd (a normal draw)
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
    parameters: {r: {mean: 0.25}}
