# expect: 10:17: error: report.units.speed: 'speed' is not a state, an input or t (expected one of: x, y, theta, u1, u2, t)
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1
  theta: u2
report:
  units: {x: m, speed: m/s}
