# expect: 11:3: error: reference.path: unknown key 'path' (expected one of: outputs, waypoints, speed)
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
reference:
  path: [1, 2]
