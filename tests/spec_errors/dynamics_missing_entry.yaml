# expect: 6:3: error: dynamics.y: missing entry for state 'y' (every state needs one)
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics:
  x: cos(theta)*u1
  theta: u2
