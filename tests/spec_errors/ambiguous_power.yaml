# expect: 7:9: error: dynamics.y: 'a^b^c' is ambiguous in 'x^2^3*v': write a^(b^c) or (a^b)^c
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: x^2^3*v
  theta: w
