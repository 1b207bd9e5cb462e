# expect: 11:6: error: limits.v: expected a list, got '1'
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
limits:
  v: 1
