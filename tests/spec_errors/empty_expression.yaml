# expect: 7:7: error: dynamics.y: expected an expression, got an empty string
name: car
states: [x, y]
inputs: [u1, u2]
dynamics:
  x: u1
  y: ""
