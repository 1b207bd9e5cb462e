# g1 = (1, 0), g2 = (0, x^7): on x = 0 the rank is 1 up to depth 7 and 2 at
# depth 8 (ad_g1^7 g2 = (0, 7!)). L_g1 x = 1: x = 0 is not invariant, so no
# proof of failure; the default bound n + 4 = 6 leaves it undecided.
name: deep_factor_x7
title: Rank restored on x = 0 only at depth 8
order: 1
states: [x, y]
inputs: [u1, u2]
dynamics:
  x: u1
  y: x^7*u2
domain:
  x: [-1, 1]
