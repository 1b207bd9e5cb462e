# expect: 8:7: error: simulation.initial_conditions[0]: expected 2 numbers (x, y), got 3
name: car
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
simulation:
  initial_conditions:
    - [1, 2, 3]
