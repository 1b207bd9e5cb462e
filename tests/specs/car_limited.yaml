# Front-steered four-wheel car (thesis sec. 4.3.5.1, eq. (4.21); constraints
# of sec. 3.3.1 / 4.3.5.1). Rear-axle position (x, y), heading theta, steering phi.
# Chained form (4.22) from generator x and chain end y; the tool derives
# z = (x, tan(phi)/(l cos^3 theta), tan(theta), y). The printed input map of
# 4.3.5.1 is wrong (errata); it is not copied.
# Initial condition: the thesis gives (1, -2, pi/6, -pi/4) "of state" for the
# car (Fig. 4.5) while its controller runs on the chained form; it does not say
# in which coordinates. The angle-valued entries read as (x, y, theta, phi),
# so it is used here in original coordinates.
name: car_limited
title: Front-steered four-wheel car (rear-axle position)
order: 1
states: [x, y, theta, phi]
inputs: [u1, u2]
parameters: {l: 1.0}
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1
  theta: tan(phi)/l*u1
  phi: u2
domain:
  theta: [-pi/2, pi/2]
  phi: [-pi/2, pi/2]
chained_form:
  generator: x
  chains: [y]
simulation:
  t_final: 20
  step: 1e-3
  initial_conditions:
    - [1, -2, pi/6, -pi/4]
  success_radius: 1e-2
  sweep:
    samples: 1000
    seed: 1
    box: {x: [-2, 2], y: [-2, 2], theta: [-1, 1], phi: [-1, 1]}
# the car with actuators bounded to |u1| <= 1 (speed), u2 in [-1, 2] (steering
# rate; asymmetric on purpose): the sigma-process is time-scaled to them
limits:
  u1: [-1, 1]
  u2: [-1, 2]
