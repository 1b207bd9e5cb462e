# expect: 10:9: error: limits: expected a mapping, got a list
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
limits: [v, w]
