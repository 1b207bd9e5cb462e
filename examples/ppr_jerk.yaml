# Planar PPR manipulator under the zero transverse jerk constraint
# (thesis sec. 6.1.1, eq. (6.3)-(6.7), fields of (6.11)), third order.
# Deviations from the printed text:
# - (6.7) is printed with second derivatives (x'' = u1, theta'' = u2,
#   y'' = tan(theta) u1), but the thesis calls it third order, its state is
#   (q, q', q'') and its fields g1 = d/dx'' + tan(theta) d/dy'', g2 = d/dtheta''
#   act on the accelerations: it is x''' = u1, theta''' = u2,
#   y''' = tan(theta) u1.
# - (6.7) is not the chained form in q = (x, theta, y) itself: y''' - theta x'''
#   = (tan(theta) - theta) u1. The chained coordinates are (x, tan(theta), y):
#   y''' = tan(theta) x''' = y2 y1''' exactly, and (tan theta)''' = sec^2(theta)
#   u2 + (terms in theta', theta'') is an invertible input map for |theta| < pi/2.
# Domain |theta| < pi/2 (the thesis' manifold M). State order (x, theta, y) as
# in the thesis; initial conditions (q, q', q'') of Figs. 6.2-6.5.
name: ppr_jerk
title: Planar PPR manipulator with zero transverse jerk (third order)
order: 3
states: [x, theta, y]
inputs: [u1, u2]
dynamics:
  x: u1
  theta: u2
  y: tan(theta)*u1
domain:
  theta: [-pi/2, pi/2]
chained_form:
  coordinates: [x, tan(theta), y]
simulation:
  t_final: 20
  step: 1e-3
  initial_conditions:
    - [3, pi/4, -2, 2, -pi/3, 3, 1, pi/5, 2]
    - [1, pi/4, -1, 0, 0, 0, 0, 0, 0]
  success_radius: 1e-2
