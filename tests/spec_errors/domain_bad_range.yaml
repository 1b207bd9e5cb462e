# expect: 7:6: error: domain.x: expected lo < hi, got [1, -1]
name: car
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
domain:
  x: [1, -1]
