# expect: 7:3: error: domain.phi: 'phi' is not a state (expected one of: x, y)
name: car
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
domain:
  phi: [-1, 1]
