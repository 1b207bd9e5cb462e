# expect: 12:1: error: chained_form: duplicate key 'chained_form' (first given on line 9); YAML keys must be unique
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
chained_form:
  generator: x
  chains: [y]
chained_form:
  t_final: 20
