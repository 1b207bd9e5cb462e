# Negative example: driftless, two input fields that commute.
# g1 = (1, 0, x2), g2 = (0, 1, x1): [g1, g2] = 0, so span{g1, g2} is
# involutive (rank 2 < 3) and x3 - x1 x2 is a first integral: not controllable,
# not transformable to chained form. nhgen must report LARC failing.
name: integrable_pair
title: Integrable pair (x3 - x1 x2 is conserved)
order: 1
states: [x1, x2, x3]
inputs: [u1, u2]
dynamics:
  x1: u1
  x2: u2
  x3: x2*u1 + x1*u2
