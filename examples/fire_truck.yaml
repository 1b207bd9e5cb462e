# Fire truck (thesis sec. 4.2.6.2, eq. (4.13); same fields in (4.23)).
# States (x1..x6) = (x, phi0, phi1, theta0, theta1, y), l0 = l1 = 1 as printed:
# the lengths are already substituted in the printed fields, so there are no
# parameters. Y1, Y2, Y3 are copied as printed in (4.13) (they are the model).
# Domain: the thesis' manifold |x2|, |x3|, |x4| < pi/2.
# Notes (no change to the fields, see docs/examples.md):
# - The printed brackets are wrong in two entries ([Y1,Y3] and [Y1,[Y1,Y2]],
#   errata); the basis determinant also vanishes where cos(x4 - x5) = 0,
#   which the stated manifold does not exclude.
# - The chained-form map of sec. 4.3.5.2 indexes the states differently from
#   this model and does not transform it (checked); no chained_form is given.
# - Initial condition: first half of the thesis' twelve numbers
#   (0.9,-0.7,0.8,-0.6,0.5,-0.4, -0.9,...) = plant state (errata). The Method-2
#   condition (1, 2, -pi/4, pi/4, pi/3, -pi/3) of sec. 4.3.5.2 has |x2| = 2 >
#   pi/2, outside the manifold in this indexing, and is not used.
name: fire_truck
title: Fire truck (tiller truck), l0 = l1 = 1
order: 1
states: [x1, x2, x3, x4, x5, x6]
inputs: [u1, u2, u3]
dynamics:
  x1: u1
  x2: u2
  x3: u3
  x4: tan(x2)*sec(x4)*u1
  x5: -sin(x3 - x4 + x5)*sec(x3)*sec(x4)*u1
  x6: tan(x4)*u1
domain:
  x2: [-pi/2, pi/2]
  x3: [-pi/2, pi/2]
  x4: [-pi/2, pi/2]
# The thesis uses Method-1 here (name thesis-extended to reproduce it: it does
# not converge). The default sigma-process converges from this start in 7.6 s:
# its pre-phase straightens the chains along x1 (with the heads held, as it
# once did, it left the chart, x3 -> pi/2, at t = 0.63 s); ls-steering by name
# converges in 8.2 s at about 30 times the effort (docs/synthesis.md).
# The sweep box: +-0.5 on the angles, +-1 on the positions x1 and x6.
simulation:
  t_final: 20
  step: 1e-3
  initial_conditions:
    - [0.9, -0.7, 0.8, -0.6, 0.5, -0.4]
  success_radius: 1e-2
  sweep:
    samples: 200
    box: {x1: [-1, 1], x2: [-0.5, 0.5], x3: [-0.5, 0.5], x4: [-0.5, 0.5], x5: [-0.5, 0.5], x6: [-1, 1]}
# Chained form (4.24): generator x1, chains ending in x5 (theta1) and x6 (y).
# The thesis' printed map of 4.3.5.2 indexes the states differently and fails on
# this model (docs/examples.md); nhgen builds the chains from these ends instead.
# It is singular where cos(x4 - x5) = 0, which the thesis' manifold does not exclude.
chained_form:
  generator: x1
  chains: [x5, x6]
