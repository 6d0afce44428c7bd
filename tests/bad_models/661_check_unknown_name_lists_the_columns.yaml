# expect: 27:42: unknown name `theta0`
# hint: the columns are: `theta`, `theta_dot`, `T`, `V`, `E`
# stage: check
mechc: 1
name: rod
parameters:
  m: 1.2
  l: 0.9
  g: 9.81
coordinates:
  theta: {initial: 0.3, rate: 0.0}
bodies:
  rod:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: theta}
    orientation: {axis: [0, 0, 1], angle: -pi/2}
    mass: m
    centre_of_mass: [l/2, 0, 0]
    inertia: shape
    shape: {type: rod, length: l}
gravity: [0, -g, 0]
simulate:
  duration: 1.0
  dt: 0.01
checks:
  expect:
    - name: yaw
      quantity: rod.psi + pi/2 - theta - theta0
      below: 1.0e-12
