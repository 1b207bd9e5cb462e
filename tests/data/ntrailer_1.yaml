name: ntrailer_1
title: Car-like tractor with 1 on-axle trailers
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
