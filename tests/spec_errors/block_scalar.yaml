# expect: 3:8: error: order: expected an integer, got '1\n'
name: unicycle
order: |
  1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
