# expect: 8:11: error: controller.method: 'astolfi' is not a method (known: sigma-process, sigma-process-p, puol, ls-steering, surface-vessel, mccloskey-murray, chained-tracking, thesis-extended, thesis-chain)
name: unknown_method
states: [x1, x2, x3, x4]
inputs: [u1, u2]
dynamics: {x1: u1, x2: u2, x3: x2*u1, x4: x3*u1}
chained_form: {coordinates: [x1, x2, x3, x4]}
controller:
  method: astolfi
