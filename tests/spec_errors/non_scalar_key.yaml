# expect: 5:14: error: parameters: expected a name as a key, got a list
name: unicycle
states: [x, y, theta]
inputs: [v, w]
parameters: {[l]: 1}
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
