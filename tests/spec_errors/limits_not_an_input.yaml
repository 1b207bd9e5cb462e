# expect: 12:3: error: limits.s: 's' is not an input (expected one of: v, w)
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
limits:
  v: [-1, 1]
  s: [-1, 1]
