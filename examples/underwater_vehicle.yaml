# Underwater vehicle, kinematic model (thesis sec. 4.4.1, eq. (4.26)-(4.28)),
# case study 1 (sec. 4.4.2, 4.4.4.1, 4.4.5): bounded disturbance on one input.
# eta = (x, y, z, phi, theta, psi), (u1, u2, u3, u4) = (v, wx, wy, wz).
# Domain: the thesis' manifold |phi| < pi/2, and theta, psi != pi/2 (4.29):
# open boxes |theta|, |psi| < pi/2 keep cos(theta), cos(psi) nonzero.
# Chained form: coordinates (4.31) as printed; target (4.33) is
#   z1' = v1, z2' = v2, z3' = z2 v1, z4' = v3, z5' = z4 v1, z6' = v4.
# The thesis writes the model with u1bar = cos(psi) cos(theta) u1 (4.29); the
# spec keeps the physical u1 of (4.28), so v1 = cos(psi) cos(theta) u1.
# The printed input matrix A of (4.32) is not copied (it is not the derived
# one, see docs/examples.md); the tool derives it.
# Perturbation: sec. 4.4.2 says u4 is perturbed, but the chained system (4.34)
# and the design of 4.4.5 put Delta on the last chained equation, z6' = v4 +
# Delta; the simulated Delta of 4.4.5.2 is 0.5 sin(2t) + 0.4 cos(t) + x3 x2 t
# in the chained coordinates x_i = z_i. The thesis gives no value for M; the
# bound 2.0 holds only while |z2 z3 t| < 1.1 (the term grows with t).
name: underwater_vehicle
title: Underwater vehicle, kinematic model, disturbance on v4 (case 1)
order: 1
states: [x, y, z, phi, theta, psi]
inputs: [u1, u2, u3, u4]
dynamics:
  x: cos(psi)*cos(theta)*u1
  y: sin(psi)*cos(theta)*u1
  z: -sin(theta)*u1
  phi: u2 + sin(phi)*tan(theta)*u3 + cos(phi)*tan(theta)*u4
  theta: cos(phi)*u3 - sin(phi)*u4
  psi: sin(phi)*sec(theta)*u3 + cos(phi)*sec(theta)*u4
domain:
  phi: [-pi/2, pi/2]
  theta: [-pi/2, pi/2]
  psi: [-pi/2, pi/2]
chained_form:
  coordinates: [x, tan(psi), y, -tan(theta)*sec(psi), z, phi]
perturbations:
  - input: v4
    expr: 0.5*sin(2*t) + 0.4*cos(t) + z3*z2*t
    bound: 2.0
simulation:
  t_final: 20
  step: 1e-3
  initial_conditions:
    - [2, 0, -2, pi/6, pi/8, pi/5]
  success_radius: 1e-2
