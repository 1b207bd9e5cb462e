# expect: 10:9: error: limits: expected a range [lo, hi] for at least one input
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
limits: {}
