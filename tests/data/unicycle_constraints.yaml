# Unicycle (rolling disk): the no-side-slip constraint, the same Pfaffian form
# as the car's rear-wheel constraint (thesis sec. 4.3.5.1). Nonholonomic:
# omega ^ d omega = -dx^dy^dtheta != 0; admissible fields (cos, sin, 0), (0, 0, 1).
name: unicycle_constraints
title: Unicycle from its rolling constraint
order: 1
states: [x, y, theta]
constraints:
  - sin(theta)*x_dot - cos(theta)*y_dot
