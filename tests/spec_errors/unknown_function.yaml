# expect: 7:7: error: dynamics.y: unknown function 'sine' (expected one of: sin cos tan sec csc cot asin acos atan atan2 sinh cosh tanh exp log sqrt abs)
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta)*u1
  y: "sine(theta)*u1"
  theta: u2
