# expect: 6:12: error: dynamics.x: unexpected non-ASCII character in 'cos(théta)*v' (names are ASCII letters, digits and '_')
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(théta)*v
  y: sin(theta)*v
  theta: w
