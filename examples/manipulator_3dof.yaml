# 3-DOF planar manipulator with a passive revolute third joint
# (thesis sec. 5.3.4, eq. (5.18)-(5.20); chained form (5.23), (5.24)).
# Inputs u1, u2 are the thesis' xi1 = x'', xi2 = y'' (joint-3 accelerations).
# lambda = d + I/(m d) with Table 5.1 (m = 1, I = 5/6, d = 0.5): 13/6.
# Chained coordinates (5.23) as printed: y1 = x + lambda cos(theta),
# y2 = tan(theta), y3 = y + lambda sin(theta); target y1'' = v1, y2'' = v2,
# y3'' = y2 v1 (5.24). Domain |theta| < pi/2 (tan, sec in (5.21)-(5.23)).
# Initial conditions (q, q') of Figs. 5.2, 5.3 (and 5.7).
name: manipulator_3dof
title: 3-DOF manipulator with a passive joint (second order)
order: 2
states: [x, y, theta]
inputs: [u1, u2]
parameters: {lambda: 2.1666666666666667}
dynamics:
  x: u1
  y: u2
  theta: sin(theta)/lambda*u1 - cos(theta)/lambda*u2
domain:
  theta: [-pi/2, pi/2]
chained_form:
  coordinates: [x + lambda*cos(theta), tan(theta), y + lambda*sin(theta)]
simulation:
  t_final: 20
  step: 1e-3
  initial_conditions:
    - [-2, 2, -pi/3, 0, 0, 0]
    - [0, 0, pi/6, 0, 0, 0]
  success_radius: 1e-2
