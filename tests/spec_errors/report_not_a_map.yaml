# expect: 9:9: error: report: expected a mapping, got a list
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1
  theta: u2
report: [x, y]
