# expect: 3:8: error: order: expected an integer in [1, 6], got 0
name: car
order: 0
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
