# Car-like tractor with one on-axle trailer (../shared/bench/make_ntrailer.py 1):
# (x, y) and theta1 are the trailer's position and heading, theta0 the
# tractor's heading, phi the steering angle; L = d1 = 1. Chained form from
# generator x and chain end y (z = x, ..., tan(theta1), y), valid where the
# cosines of phi, theta1 and theta0 - theta1 do not vanish; the domain keeps
# |theta0|, |theta1| < 0.7 and |phi| < 1.2.
#
# The sigma-process plans each pre-phase (docs/synthesis.md): it predicts the
# spec's pre-phase, then forward, backward, and far forward and backward ones
# on the model and runs the first that stays in the domain. From most starts
# of the box that is "far forward" (x(t0) to x = +10, straightening the chain
# with poles -20/travel): reversing a trailer with a hitch angle near 1 leaves
# the domain. 198 of the box's 200 starts converge, 1992 of 2000.
name: car_trailer
title: Car-like tractor with one on-axle trailer
order: 1
states: [x, y, phi, theta0, theta1]
inputs: [u1, u2]
parameters: {L: 1.0, d1: 1.0}
dynamics:
  x: cos(theta1)*cos(theta0 - theta1)*u1
  y: sin(theta1)*cos(theta0 - theta1)*u1
  phi: u2
  theta0: tan(phi)/L*u1
  theta1: sin(theta0 - theta1)/d1*u1
domain:
  phi: [-1.2, 1.2]
  theta1: [-0.7, 0.7]
  theta0: [-0.7, 0.7]
chained_form:
  generator: x
  chains: [y]
controller:
  method: sigma-process
simulation:
  t_final: 30
  initial_conditions:
    - [1, -0.5, 0.2, 0.3, -0.2]
    - [-0.8, 0.6, -0.3, -0.4, 0.45]
  sweep:
    samples: 200
    box: {x: [-1, 1], y: [-1, 1], phi: [-0.5, 0.5], theta0: [-0.5, 0.5], theta1: [-0.5, 0.5]}
report:
  plane: [x, y, theta1]
  units: {x: m, y: m, phi: rad, theta0: rad, theta1: rad, t: s}
