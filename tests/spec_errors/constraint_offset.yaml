# expect: 5:5: error: constraints[0]: expected a constraint linear in the velocities with no velocity-free term
name: unicycle
states: [x, y, theta]
constraints:
  - sin(theta)*x_dot - cos(theta)*y_dot + 1
