# expect: 2:1: error: name: missing required key 'name'
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
