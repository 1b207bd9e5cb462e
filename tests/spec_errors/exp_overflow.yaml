# expect: 5:17: error: parameters.l: exp() of 1000 is outside the range of a double in 'exp(1000)'
name: unicycle
states: [x, y, theta]
inputs: [v, w]
parameters: {l: exp(1000)}
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
