# Underactuated surface vessel without side thruster (thesis sec. 3.2.2,
# eq. (3.13)-(3.18)); second order with drift (damping).
# q = (psi, xi, eta): heading and body-frame position of the centre of mass.
# alpha = d22/m22, beta = m11/m22: the thesis gives no numerical m_ii, d_ii,
# so alpha = 0.5, beta = 1.2 are illustrative values.
# (3.18) was re-derived from (3.13)-(3.15): correct as printed.
# No chained form, initial condition or controller in the thesis: none given.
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
