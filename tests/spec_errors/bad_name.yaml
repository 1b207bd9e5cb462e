# expect: 2:7: error: name: 'FourWheelCar' is not a valid system name (expected [a-z][a-z0-9_]*)
name: FourWheelCar
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
