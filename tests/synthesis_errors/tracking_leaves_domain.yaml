# expect: 14:3: error: reference.outputs: the reference state leaves the domain at t = 7.0525 (theta = 1.5 outside (-1.5, 1.5)): not admissible (x_d = Phi^-1(z_d(t)) must stay inside it on [0, t_final])
name: car_parabola
states: [x, y, theta, phi]
inputs: [u1, u2]
parameters: {l: 1}
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1
  theta: tan(phi)/l*u1
  phi: u2
domain: {theta: [-1.5, 1.5], phi: [-1.5, 1.5]}
chained_form: {generator: x, chains: [y]}
reference:
  outputs: {x: "t", y: "t^2"}
simulation: {t_final: 10}
