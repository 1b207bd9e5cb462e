# expect: 1:1: error: controller.method: no stabilizing method applies to this system; sigma-process: needs a chained form (the spec has no chained_form); sigma-process-p: needs a chained form (the spec has no chained_form); puol: needs a chained form (the spec has no chained_form); ls-steering: driftless systems only (the plan composes flows of the input fields); surface-vessel: needs the vessel model in the thesis' form (3.18): order 2, three configurations, two inputs; mccloskey-murray: needs a chained form (the spec has no chained_form); chained-tracking: needs reference.outputs (a trajectory to track)
# No controller block and no chained form: the refusal points at the spec's first line.
# A unicycle in a uniform current (drift 0.1 along x): no method applies (ls-steering needs a driftless system).
name: unicycle_in_current
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v + 0.1
  y: sin(theta)*v
  theta: w
