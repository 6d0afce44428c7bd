# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: unicycle
description: >
  A wheeled mobile robot, notes Example 13: position (x, y) and heading psi, with the
  nonholonomic no-side-slip constraint -x_dot sin(psi) + y_dot cos(psi) = 0, i.e.
  x_dot = u cos(psi), y_dot = u sin(psi) with u the forward speed. A forward force F
  along the heading and a heading torque tau are the inputs; `F_side`, a force across
  the heading, cannot move it sideways (the constraint force `no_side_slip` cancels it).
  The inputs park it sideways by manoeuvring, each phase T long with bang-bang profiles:
  turn by +phi, drive forward d, turn by -2 phi, drive back d, turn by +phi. It ends at
  rest with x = 0, y = 2 d sin(phi), psi = 0.
parameters:
  m: {value: 10.0, unit: kg, description: mass of the robot}
  J: {value: 0.5, unit: kg m^2, description: moment of inertia about the vertical axis}
  T: {value: 2.0, unit: s, description: duration of each manoeuvre phase}
  phi: {value: 0.6, unit: rad, description: turning angle}
  d: {value: 1.5, unit: m, description: driven distance}
  F_side: {value: 0.0, unit: N, description: a force across the heading (it cannot move the robot sideways)}
definitions:
  tau0: 4*J*phi/T**2
  F0: 4*m*d/T**2
coordinates:
  x: {initial: 0.0, rate: 0.0, unit: m, description: east position}
  y: {initial: 0.0, rate: 0.0, unit: m, description: north position}
  psi: {initial: 0.0, rate: 0.0, unit: rad, description: heading from the x axis}
lagrangian:
  kinetic: 0.5*m*(x_dot**2 + y_dot**2) + 0.5*J*psi_dot**2
inputs:
  tau: >-
    where(t < 0.5*T, tau0, where(t < T, -tau0, where(t < 2*T, 0, where(t < 2.5*T, -2*tau0,
    where(t < 3*T, 2*tau0, where(t < 4*T, 0, where(t < 4.5*T, tau0, where(t < 5*T, -tau0, 0))))))))
  F: >-
    where(t < T, 0, where(t < 1.5*T, F0, where(t < 2*T, -F0, where(t < 3*T, 0,
    where(t < 3.5*T, -F0, where(t < 4*T, F0, 0))))))
forces:
  x: F*cos(psi) - F_side*sin(psi)
  y: F*sin(psi) + F_side*cos(psi)
  psi: tau
constraints:
  - name: no_side_slip
    nonholonomic: -x_dot*sin(psi) + y_dot*cos(psi)
outputs:
  forward_speed: x_dot*cos(psi) + y_dot*sin(psi)
checks:
  expect:
    - name: parks_at_x                # after the five phases: x = 0, y = 2 d sin(phi), psi = 0, at rest
      quantity: x
      reduction: final
      equals: 0
      atol: 1.0e-6
    - name: parks_at_y
      quantity: y
      reduction: final
      equals: 2*d*sin(phi)
      atol: 1.0e-6
    - name: heading_restored
      quantity: psi
      reduction: final
      equals: 0
      atol: 1.0e-6
    - name: ends_at_rest
      quantity: forward_speed
      reduction: final
      equals: 0
      atol: 1.0e-6
    - name: never_slips_sideways      # the nonholonomic constraint -x_dot sin(psi) + y_dot cos(psi) = 0
      quantity: no_side_slip_velocity_residual
      reduction: max_abs
      below: 1.0e-8
  golden: {dt: 0.05, rtol: 1.0e-6, atol: 1.0e-8}
simulate:
  duration: 12.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-10
  atol: 1.0e-12
