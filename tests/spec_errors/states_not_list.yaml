# expect: 3:9: error: states: expected a list, got 'x'
name: car
states: x
inputs: [u1]
dynamics: {x: u1}
