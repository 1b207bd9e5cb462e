# expect: 2:1: error: inputs: missing required key 'inputs' (a list of names)
name: car
states: [x, y]
dynamics: {x: u1, y: u2}
