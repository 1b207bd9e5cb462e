# Underactuated surface vessel, six states (Pettersen & Egeland 1996;
# Reyhanoglu 1997): earth-fixed position (x, y), heading psi, body-frame
# surge, sway and yaw velocities (u, v, r); surge force tau1 and yaw torque
# tau2, no sway actuator. Diagonal inertia and damping; the values are
# illustrative (m22 > m11 as for a ship). The drift vanishes exactly where
# u = v = r = 0; at the origin the rank is 4 at depth 2, 5 at depth 3 and
# 6 at depth 4 (derived by hand in tests/verdict_test.cpp, cross-checked by
# tests/specs/surface_vessel_6_rank.py).
name: surface_vessel_6
title: Underactuated surface vessel (x, y, psi, u, v, r)
order: 1
states: [x, y, psi, u, v, r]
inputs: [tau1, tau2]
parameters: {m11: 1.2, m22: 1.8, m33: 0.5, d11: 0.4, d22: 1.0, d33: 0.3}
dynamics:
  x: u*cos(psi) - v*sin(psi)
  y: u*sin(psi) + v*cos(psi)
  psi: r
  u: m22/m11*v*r - d11/m11*u + tau1/m11
  v: -m11/m22*u*r - d22/m22*v
  r: (m11 - m22)/m33*u*v - d33/m33*r + tau2/m33
