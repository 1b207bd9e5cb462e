# expect: 11:21: error: reference.outputs.z: 'z' is not a state (expected one of: x, y, theta)
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
reference:
  outputs: {x: "t", z: "0"}
