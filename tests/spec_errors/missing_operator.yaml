# expect: 6:8: error: dynamics.x: expected an operator before 'theta' in '2 theta*u1'
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: 2 theta*u1
  y: sin(theta)*u1
  theta: u2
