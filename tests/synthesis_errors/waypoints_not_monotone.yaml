# expect: 12:18: error: reference.waypoints.x: expected strictly increasing values: the generator moves one way along the path (split it where it reverses), got 2 then 1
name: car_back_and_forth
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
domain: {theta: [-1.5, 1.5]}
chained_form: {generator: x, chains: [y]}
reference:
  waypoints: {x: [0, 2, 1, 3], y: [0, 1, 0, 1]}
