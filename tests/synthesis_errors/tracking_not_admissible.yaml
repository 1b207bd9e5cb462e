# expect: 12:17: error: reference.outputs.x: the generator's velocity d/dt x(t) = cos(t/2) changes sign near t = 3.1425: the reference is not admissible for chained-form tracking (it needs one sign, away from zero, on [0, t_final]; a reference that stops or reverses needs a stabilizer or point-to-point steering there)
name: car_reverses
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
domain: {theta: [-1.5, 1.5]}
chained_form: {generator: x, chains: [y]}
reference:
  outputs: {x: "2*sin(0.5*t)", y: "0"}
simulation: {t_final: 10}
