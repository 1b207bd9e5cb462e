# expect: 10:14: error: report.units.x: expected a unit (text such as m, rad or m/s), got a list
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1
  theta: u2
report:
  units: {x: [m]}
