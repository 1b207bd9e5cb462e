# expect: 7:10: error: dynamics.y: unknown name 'q' (expected a state, derivative, input or parameter name declared in the spec, or t)
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta)*u1
  y: sin(q)*u1
  theta: u2
