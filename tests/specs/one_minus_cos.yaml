# g1 = (1, 0), g2 = (0, 1 - cos(x)): det = 1 - cos(x), zero on x = 0 in |x| < 1.
# There L_g1 h = sin(x) vanishes too, but only because dh = sin(x) dx does: the
# line x = 0 is not invariant (g1 crosses it). [g1, g2] = (0, sin x) and
# [g1, [g1, g2]] = (0, cos x) = (0, 1) at x = 0: the rank is 2 at depth 3.
name: one_minus_cos
title: A factor whose differential vanishes on its zero set
order: 1
states: [x, y]
inputs: [u1, u2]
dynamics:
  x: u1
  y: (1 - cos(x))*u2
domain:
  x: [-1, 1]
