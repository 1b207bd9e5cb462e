# expect: 7:6: error: dynamics.y: function 'atan2' takes 2 arguments, got 1
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: atan2(x)*v
  theta: w
