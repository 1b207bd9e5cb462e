# expect: 7:12: error: perturbations[0].input: 'w1' is not an input (expected v1..v2 or one of: u1, u2)
name: car
states: [x, y]
inputs: [u1, u2]
dynamics: {x: u1, y: u2}
perturbations:
  - input: w1
    expr: sin(t)
