# expect: 3:1: missing required field `lagrangian`
# hint: add `lagrangian:` with `kinetic:` and `potential:`, or with `L:`
mechc: 1
name: pendulum
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
  c: 0.1
coordinates:
  theta: {initial: 0.5, rate: 0.0, unit: rad}
forces:
  theta: -c*theta_dot
outputs:
  bob_x: l*sin(theta)
simulate:
  duration: 10.0
  dt: 0.01
