# expect: 7:9: error: simulation.step: expected a positive number, got -1e-3
name: car
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
simulation:
  step: -1e-3
