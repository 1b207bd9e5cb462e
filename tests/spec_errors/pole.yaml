# expect: 7:6: error: dynamics.y: tan() has a pole at its argument in 'tan(pi/2)*v'
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: tan(pi/2)*v
  theta: w
