# expect: 7:7: error: dynamics.y: division by zero in 'v/(1-1)'
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: v/(1-1)
  theta: w
