# expect: 7:6: error: dynamics.y: 'sqrt(-1)*x*v' has a complex value (e.g. sqrt of a negative number); expected real expressions
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sqrt(-1)*x*v
  theta: w
