# expect: 7:15: the coordinates `alpha`, `beta` move without inertia together
# hint: every coordinate needs inertia
# stage: derive
mechc: 1
name: massless_gimbal
parameters: {m: 1.0, l: 0.5, g: 9.81}
coordinates: {alpha: 0.2, beta: 0.1}
bodies:
  gimbal:
    joint: {type: revolute, axis: [1, 0, 0], coordinate: alpha}
    mass: 0
  bob:
    parent: gimbal
    joint: {type: revolute, axis: [1, 0, 0], coordinate: beta}
    mass: m
    centre_of_mass: [0, 0, -l]
gravity: [0, 0, -g]
simulate: {duration: 1.0, dt: 0.01}
