# Negative example: one Pfaffian constraint that is integrable but not exact.
# omega = y dx - x dy: d omega = -2 dx^dy != 0 (not exact), omega ^ d omega = 0
# (Frobenius: integrable); omega / y^2 = d(x/y), so x/y is conserved.
# Admissible fields: (x, y, 0), (0, 0, 1), commuting: rank 2 < 3 (holonomic).
name: integrable_constraint
title: Integrable Pfaffian constraint y dx - x dy = 0
order: 1
states: [x, y, z]
constraints:
  - y*x_dot - x*y_dot
