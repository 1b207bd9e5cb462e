# expect: 5:17: error: parameters.l: 'sqrt(-1)' has a complex value (e.g. sqrt of a negative number); expected real expressions
name: unicycle
states: [x, y, theta]
inputs: [v, w]
parameters: {l: sqrt(-1)}
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
