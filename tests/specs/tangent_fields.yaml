# Both fields vanish on x = 0 and are tangent to it: g1 = (x, 0), g2 = (0, x).
# det[g1, g2] = x^2; L_g1 x = x and L_g2 x = 0 vanish on x = 0, so every bracket
# is tangent to the line x = 0 (in fact zero there): the rank there is 0 < 2 and
# no motion leaves it. LARC fails on the domain, with that proof.
name: tangent_fields
title: Fields tangent to (and vanishing on) x = 0
order: 1
states: [x, y]
inputs: [u1, u2]
dynamics:
  x: x*u1
  y: x*u2
domain:
  x: [-1, 1]
