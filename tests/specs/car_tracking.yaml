# The car (l = 1) following the flat outputs x(t) = t, y(t) = 0.5 sin(0.5 t):
# the reference chained state and feed-forward come from flatness, the law is
# the chained-form tracking law (chained-tracking), and every norm is the error
# to the reference state x_d(t) at the same time.
name: car_tracking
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
  outputs: {x: "t", y: "0.5*sin(0.5*t)"}
simulation:
  t_final: 30
  initial_conditions:
    - [0, 0.3, 0.2, 0]
    - [-0.5, -0.5, 0.5, 0.3]
