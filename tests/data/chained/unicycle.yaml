# Unicycle (stabilizers note 6.5): z = (theta, x cos + y sin, x sin - y cos).
name: unicycle
states: [x, y, theta]
inputs: [v, w]
dynamics: {x: cos(theta)*v, y: sin(theta)*v, theta: w}
chained_form: {coordinates: [theta, x*cos(theta) + y*sin(theta), x*sin(theta) - y*cos(theta)]}
