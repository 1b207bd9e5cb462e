# expect: 9:23: error: controller.gains.zeta: method 'sigma-process' has no gain 'zeta' (its gains: T_ol, c_far, c_min, k, kappa, kappa_r, lqr, m_far, m_pre, plan, plan_horizon, pre_dir, r_stop, sigma, x1_floor)
name: unknown_gain
states: [x1, x2, x3, x4]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}
chained_form: {coordinates: [x1, x2, x3, x4]}
controller:
  method: sigma-process
  gains: {k: 1, zeta: 2}
