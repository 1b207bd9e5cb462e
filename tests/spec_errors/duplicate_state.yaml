# expect: 3:13: error: states[1]: name 'x' is declared twice
name: car
states: [x, x]
inputs: [u1, u2]
dynamics: {x: u1}
