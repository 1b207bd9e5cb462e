# Four-wheel car from its two rolling constraints (spec-format section 1;
# thesis sec. 4.3.5.1): rear and front wheels do not slip sideways.
name: car_constraints
title: Four-wheel car from its Pfaffian constraints
order: 1
states: [x, y, theta, phi]
parameters: {l: 1.0}
constraints:
  - sin(theta)*x_dot - cos(theta)*y_dot
  - sin(theta+phi)*x_dot - cos(theta+phi)*y_dot - l*cos(phi)*theta_dot
