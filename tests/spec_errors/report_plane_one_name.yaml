# expect: 10:10: error: report.plane: expected [x, y] or [x, y, heading] (state names), got 1 name
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1
  theta: u2
report:
  plane: [x]
