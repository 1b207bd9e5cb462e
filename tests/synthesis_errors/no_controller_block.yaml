# expect: 1:1: error: controller.method: no stabilizing method applies to this system; sigma-process: needs a chained form (the spec has no chained_form); sigma-process-p: needs a chained form (the spec has no chained_form); puol: needs a chained form (the spec has no chained_form); mccloskey-murray: needs a chained form (the spec has no chained_form) (name thesis-extended explicitly to reproduce the thesis)
# No controller block and no chained form: the refusal points at the spec's first line.
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
