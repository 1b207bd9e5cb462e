# expect: 7:6: error: dynamics.y: 'sin(theta)*u1^2' is not affine in the inputs (it has a term nonlinear in u1); expected f(x) + sum g_i(x) u_i
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1^2
  theta: u2
