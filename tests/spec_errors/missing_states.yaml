# expect: 2:1: error: states: missing required key 'states' (a list of names)
name: car
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
