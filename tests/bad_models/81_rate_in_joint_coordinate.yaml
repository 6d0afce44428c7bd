# expect: 8:67: `joint/coordinate` of `link` depends on the rate `q_dot`
# hint: positions, joint coordinates and mass properties depend on `t` and the coordinates only; rates belong in `loads` or `forces`
mechc: 1
name: arm
parameters: {m: 1.0}
coordinates: {q: 0.1}
bodies:
  link: {joint: {type: revolute, axis: [0, 0, 1], coordinate: q + q_dot}, mass: m, centre_of_mass: [1, 0, 0]}
simulate: {duration: 1.0, dt: 0.01}
