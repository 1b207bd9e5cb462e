# expect: 13:3: error: reference: a reference replaces simulation.target: give one or the other
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
simulation:
  target: {x: 1, y: 0, theta: 0}
reference:
  outputs: {x: "t", y: "0"}
