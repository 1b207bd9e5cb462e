# expect: 11:18: error: controller.gains.m_pre: expected m_pre >= 0 (0: heads held)
name: m_pre_bad
states: [x1, x2, x3]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1}
chained_form:
  generator: x1
  chains: [x3]
controller:
  method: sigma-process
  gains: {m_pre: -1}
