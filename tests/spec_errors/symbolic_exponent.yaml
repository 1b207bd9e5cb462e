# expect: 7:12: error: dynamics.y: the exponent 1000000 is larger than 1000 in magnitude in 'v/(1+x^1000000)'
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: v/(1+x^1000000)
  theta: w
