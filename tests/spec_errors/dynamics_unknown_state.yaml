# expect: 7:3: error: dynamics.z: 'z' is not a state (expected one of: x, y)
name: car
states: [x, y]
inputs: [u1, u2]
dynamics:
  x: u1
  z: u2
