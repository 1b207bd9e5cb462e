# expect: 9:1: error: dynamics: duplicate key 'dynamics' (first given on line 5); YAML keys must be unique
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
dynamics:
  x: v
