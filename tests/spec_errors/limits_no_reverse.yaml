# expect: 11:6: error: limits.v: expected lo < 0 < hi (the input must be able to stop and reverse), got [0, 1]
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
limits:
  v: [0, 1]
