# A vertical rolling disk (wheel radius r, mass m unused by the kinematics):
# position (x, y), heading theta, wheel angle phi; inputs w (rolling rate) and
# s (turning rate). Names r and m must survive the emitted code. Chained form
# from generator theta and chain end x cos(theta) + y sin(theta) - r phi.
name: rolling_disk
title: Rolling disk with wheel radius r
order: 1
states: [x, y, theta, phi]
inputs: [w, s]
parameters: {r: 0.3, m: 2.0}
dynamics:
  x: r*cos(theta)*w
  y: r*sin(theta)*w
  theta: s
  phi: w
domain:
  theta: [-pi/2, pi/2]
chained_form:
  generator: theta
  chains: [x*cos(theta) + y*sin(theta) - r*phi]
simulation:
  t_final: 20
  step: 1e-3
  initial_conditions:
    - [0.5, -0.4, 0.3, 0.2]
  success_radius: 5e-2
  sweep:
    samples: 50
    seed: 3
    box: {x: [-1, 1], y: [-1, 1], theta: [-0.5, 0.5], phi: [-1, 1]}
