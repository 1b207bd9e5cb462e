# expect: 7:3: error: constraints: give either 'dynamics' or 'constraints', not both
name: car
states: [x, y, theta]
inputs: [u1, u2]
dynamics: {x: u1, y: u2, theta: u1}
constraints:
  - sin(theta)*x_dot - cos(theta)*y_dot
