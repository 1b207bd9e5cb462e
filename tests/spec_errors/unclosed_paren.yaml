# expect: 6:9: error: dynamics.x: unclosed '(' in 'cos(theta*u1'
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta*u1
  y: sin(theta)*u1
  theta: u2
