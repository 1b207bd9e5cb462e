# expect: 13:44: error: simulation.sweep.parameters.r.max: unknown key 'max' (expected one of: mean, sd)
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
    parameters: {r: {mean: 0.25, sd: 0.01, max: 1}}
