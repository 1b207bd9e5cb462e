# expect: 10:13: error: perturbations[0].input: 'v99999999999999999999' is not an input (expected v1..v2 or one of: v, w)
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
perturbations:
  - {input: v99999999999999999999, expr: 0.1}
