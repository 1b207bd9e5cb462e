# expect: 3:11: error: the spec is not valid UTF-8 text
name: unicycle
title: café
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
