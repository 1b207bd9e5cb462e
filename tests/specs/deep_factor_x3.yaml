# g1 = (1, 0), g2 = (0, x^3): det[g1, g2] = x^3. ad_g1^k g2 = (0, 3!/(3-k)! x^(3-k)),
# every other bracket is 0, so on x = 0 the rank is 1 up to depth 3 and 2 at
# depth 4 (ad_g1^3 g2 = (0, 6)): beyond the default depth n = 2, within n + 4 = 6.
name: deep_factor_x3
title: Rank restored on x = 0 at depth 4
order: 1
states: [x, y]
inputs: [u1, u2]
dynamics:
  x: u1
  y: x^3*u2
domain:
  x: [-1, 1]
