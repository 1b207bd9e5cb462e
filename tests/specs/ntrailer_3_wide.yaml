name: ntrailer_3_wide
title: Car-like tractor with 3 on-axle trailers
order: 1
states: [x, y, phi, theta0, theta1, theta2, theta3]
inputs: [u1, u2]
parameters: {L: 1.0, d1: 1.0, d2: 1.0, d3: 1.0}
dynamics:
  x: cos(theta3)*cos(theta2 - theta3)*cos(theta1 - theta2)*cos(theta0 - theta1)*u1
  y: sin(theta3)*cos(theta2 - theta3)*cos(theta1 - theta2)*cos(theta0 - theta1)*u1
  phi: u2
  theta0: tan(phi)/L*u1
  theta1: sin(theta0 - theta1)/d1*u1
  theta2: sin(theta1 - theta2)/d2*cos(theta0 - theta1)*u1
  theta3: sin(theta2 - theta3)/d3*cos(theta1 - theta2)*cos(theta0 - theta1)*u1
domain:
  phi: [-1.2, 1.2]
  theta3: [-0.7, 0.7]
  theta0: [-1.2, 1.2]
  theta1: [-0.7, 0.7]
  theta2: [-0.7, 0.7]
