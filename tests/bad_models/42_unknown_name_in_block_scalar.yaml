# expect: 15:9: unknown name `thetadot`
# hint: did you mean `theta_dot`?
mechc: 1
name: pendulum
parameters:
  m: 1.0
  g: 9.81
  l: {value: 1.0, unit: m}
  c: 0.1
coordinates:
  theta: {initial: 0.5, rate: 0.0, unit: rad}
lagrangian:
  kinetic: |
    0.5*m*l**2
      * thetadot**2
  potential: m*g*l*(1 - cos(theta))
forces:
  theta: -c*theta_dot
outputs:
  bob_x: l*sin(theta)
simulate:
  duration: 10.0
  dt: 0.01
