# The four-wheel car of examples/four_wheel_car.yaml in another input basis:
# speed u1 + u2, steering rate u2. Both input fields move the generator x
# (L_g1 x = L_g2 x = cos(theta)); the chained form exists for any input basis
# (Murray & Sastry 1993): g1 drives, g2' = g2 - g1 = d/dphi annihilates dx,
# and the coordinates are the car's, z = (x, tan(phi)/(l cos^3 theta), tan(theta), y).
name: four_wheel_car_recombined
title: Four-wheel car with recombined inputs (u1 + u2 drives, u2 steers)
order: 1
states: [x, y, theta, phi]
inputs: [u1, u2]
parameters: {l: 1.0}
dynamics:
  x: cos(theta)*(u1 + u2)
  y: sin(theta)*(u1 + u2)
  theta: tan(phi)/l*(u1 + u2)
  phi: u2
domain:
  theta: [-pi/2, pi/2]
  phi: [-pi/2, pi/2]
chained_form:
  generator: x
  chains: [y]
