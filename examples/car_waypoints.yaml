# The front-steered car (thesis sec. 4.3.5.1, l = 1) following a path through
# waypoints instead of parking: the flat outputs x (the chained form's
# generator) and y (its chain end) are given at five knots; nhgen joins them by
# quintic Hermite pieces in x (Catmull-Rom slopes), runs x at speed 1, derives
# the reference state and feed-forward by flatness, and tracks it with the
# chained-form tracking law (beyond-chained note §3.5: max|theta_d| = 0.753,
# max|phi_d| = 0.889, and the tracking errors below are the note's).
# Past the last knot the reference goes straight on at y = 0.
name: car_waypoints
title: Front-steered car following waypoints
states: [x, y, theta, phi]
inputs: [u1, u2]
parameters: {l: 1}
dynamics:
  x: cos(theta)*u1
  y: sin(theta)*u1
  theta: tan(phi)/l*u1
  phi: u2
domain:
  theta: [-1.5707963267948966, 1.5707963267948966]
  phi: [-1.5707963267948966, 1.5707963267948966]
chained_form:
  generator: x
  chains: [y]
reference:
  waypoints:
    x: [0, 2, 4, 6, 8]
    y: [0, 1, 0, 1, 0]
  speed: 1
simulation:
  t_final: 12
  initial_conditions:
    - [0, 0.3, 0.2, 0]
