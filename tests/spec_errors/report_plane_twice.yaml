# expect: 10:14: error: report.plane[1]: 'x' is named twice (expected distinct states)
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1
  theta: u2
report:
  plane: [x, x]
