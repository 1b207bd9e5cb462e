# expect: 11:32: error: reference.waypoints.y: expected 3 values, as many as the other waypoint lists, got 2
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
reference:
  waypoints: {x: [0, 1, 2], y: [0, 1]}
