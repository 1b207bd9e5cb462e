# expect: 11:25: error: reference.outputs.y: unknown name 'x' (expected a parameter or t)
name: unicycle
order: 1
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
reference:
  outputs: {x: "t", y: "x + 1"}
