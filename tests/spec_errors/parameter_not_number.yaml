# expect: 5:17: error: parameters.l: unknown name 'long' (expected a number (constants and pi only))
name: car
states: [x, y]
inputs: [u1, u2]
parameters: {l: long}
dynamics: {x: u1, y: u2}
