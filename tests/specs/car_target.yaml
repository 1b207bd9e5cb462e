# The car parked at a pose away from the origin with its chained-form law: the
# sigma-process re-centred at simulation.target (the group translation of the
# chained coordinates that vanishes there). A steering angle of 0.2 at the
# target: the car ends on a turn, not straight.
name: car_target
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
simulation:
  t_final: 20
  target: {x: 2, y: 1, theta: 0.4, phi: 0.2}
  initial_conditions:
    - [0, 0, 0, 0]
    - [1, -2, 0.5235987755982989, -0.7853981633974483]
