# expect: 5:5: error: constraints[0]: 'sin(theta)*x_dot - cos(theta)/y_dot' is not linear in the velocities (expected sum A_j(q) q_dot_j; y_dot enters otherwise)
name: unicycle
states: [x, y, theta]
constraints:
  - sin(theta)*x_dot - cos(theta)/y_dot
