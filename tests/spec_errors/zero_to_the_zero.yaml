# expect: 7:7: error: dynamics.y: 0^0 is undefined in '0^(1/2-1/2)*v'
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: 0^(1/2-1/2)*v
  theta: w
