# The unit circle h = x^2 + y^2 - 1 = 0 is invariant: g1 = (-y, x) rotates
# along it (L_g1 h = 0) and g2 = h*(x, y) vanishes on it (L_g2 h = 2 h (x^2 + y^2)).
# det[g1, g2] = -h (x^2 + y^2). h cannot be solved for one state (degree 2), so the
# proof is the exact division of L_g2 h by h. LARC fails on the domain.
name: invariant_circle
title: Fields tangent to the unit circle
order: 1
states: [x, y]
inputs: [u1, u2]
dynamics:
  x: -y*u1 + (x^2 + y^2 - 1)*x*u2
  y: x*u1 + (x^2 + y^2 - 1)*y*u2
domain:
  x: [-2, 2]
  y: [-2, 2]
