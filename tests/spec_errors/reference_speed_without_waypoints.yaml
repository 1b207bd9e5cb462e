# expect: 12:10: error: reference.speed: speed belongs to waypoints (outputs are functions of t)
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
reference:
  outputs: {x: "t", y: "0"}
  speed: 2
