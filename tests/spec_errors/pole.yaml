# expect: 7:6: error: dynamics.y: cannot evaluate 'tan(pi/2)*v': tan_eval(): simple pole
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: tan(pi/2)*v
  theta: w
