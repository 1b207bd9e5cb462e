# expect: 8:10: error: dynamics.theta: 'w*1e300*1e300' has a constant outside the range of a double (about 2.2e-308 to 1.8e308)
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w*1e300*1e300
