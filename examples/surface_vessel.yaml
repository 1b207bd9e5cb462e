# Underactuated surface vessel without side thruster (thesis sec. 3.2.2,
# eq. (3.13)-(3.18)); second order with drift (damping).
# q = (psi, xi, eta): heading and body-frame position of the centre of mass.
# alpha = d22/m22, beta = m11/m22: the thesis gives no numerical m_ii, d_ii,
# so alpha = 0.5, beta = 1.2 are illustrative values.
# (3.18) was re-derived from (3.13)-(3.15): correct as printed.
# No chained form, initial condition or controller in the thesis. The default
# is nhgen's surface-vessel stabilizer (docs/synthesis.md): (psi, p, -q) with
# p = xi + (beta/alpha)(xi' - psi' eta), q = eta + (eta' + psi' xi)/alpha is a
# chained form with an integrator. The starts below are nhgen's (at rest, or
# with a small yaw rate), not the thesis'.
name: surface_vessel
title: Underactuated surface vessel (second order, with drift)
order: 2
states: [psi, xi, eta]
inputs: [u1, u2]
parameters: {alpha: 0.5, beta: 1.2}
dynamics:
  psi: u1
  xi: u2
  eta: -xi*u1 - alpha*(eta_dot + psi_dot*xi) - (1+beta)*psi_dot*xi_dot + beta*psi_dot^2*eta
simulation:
  t_final: 80
  step: 1e-3
  initial_conditions:
    - [0.5, 1, 1, 0, 0, 0]
    - [0, 0, 1, 0, 0, 0]
    - [-0.3, -1, 0.5, 0.05, 0, 0]
  success_radius: 1e-2
  sweep:
    samples: 200
    seed: 1
    box: {psi: [-0.5, 0.5], xi: [-1, 1], eta: [-1, 1], psi_dot: [-0.05, 0.05], xi_dot: [-0.05, 0.05], eta_dot: [-0.05, 0.05]}
