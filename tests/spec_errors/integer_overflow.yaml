# expect: 3:8: error: order: expected an integer in [1, 6], got 99999999999999999999
name: unicycle
order: 99999999999999999999
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
