# expect: 10:3: error: report.colours: unknown key 'colours' (expected one of: plane, units)
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1
  theta: u2
report:
  colours: {x: red}
