# expect: 13:3: error: controller.robust: robust: ism is not combined with limits (its sliding term needs inputs beyond any bound to reject a disturbance); say robust: none
name: car_ism_limits
states: [x, y, theta]
inputs: [v, w]
dynamics:
  x: cos(theta)*v
  y: sin(theta)*v
  theta: w
domain: {theta: [-1.5, 1.5]}
chained_form: {generator: x, chains: [y]}
limits: {v: [-1, 1], w: [-1, 1]}
controller:
  method: sigma-process
  robust: ism
