# The unicycle with y' = E(theta) v, E = exp nested 10 deep (fuzz/findings.md F2
# found it at 50; 10 already overflows CLN at every sampled theta in [-3.4, 3.4]).
# g1 = (cos theta, E, 0), g2 = (0, 0, 1), [g1, g2] = (sin theta, -E'(theta), 0):
# det(g1, g2, [g1, g2]) = -(E' cos theta + E sin theta), not identically zero,
# so the rank is 3 generically (LARC holds). But E overflows any floating-point
# range at every real point, so sampled evidence cannot be had: the honest
# answers are "undecided" or a work limit (exit 4), never "fails", never exit 3.
name: exp_tower_unicycle
title: Unicycle with a tower of 10 exponentials
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: exp(exp(exp(exp(exp(exp(exp(exp(exp(exp(theta))))))))))*v
  theta: w
