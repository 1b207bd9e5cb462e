# expect: 10:12: error: reference.outputs: missing 'outputs' (the flat outputs as expressions in t) or 'waypoints'
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
reference: {}
