# expect: 5:17: error: parameters.l: the number '1e400' is outside the range of a double (about 2.2e-308 to 1.8e308)
name: unicycle
states: [x, y, theta]
inputs: [v, w]
parameters: {l: 1e400}
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
