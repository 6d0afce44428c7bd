# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: planar_manipulator
description: >
  The two-link planar manipulator of notes Examples 5 and 9 (Figure 2.9), built from
  bodies: link 1 turns about the base z axis by psi1, link 2 about the z axis at the
  elbow A = (l1, 0, 0) of link 1 by psi2. Each link is a uniform rod along its x axis
  with a tool mass at its end. Gravity acts along -y (the arm moves in a vertical plane);
  the tool point B = (l2, 0, 0) on link 2 is logged with its velocity and acceleration
  (eqs. 2.102, 2.106, 2.109). A shoulder torque tau acts on link 1.
parameters:
  m1: {value: 2.0, unit: kg, description: mass of link 1}
  m2: {value: 1.5, unit: kg, description: mass of link 2}
  l1: {value: 1.0, unit: m, description: length of link 1}
  l2: {value: 0.8, unit: m, description: length of link 2}
  g: {value: 9.81, unit: m/s^2}
  tau: {value: 0.0, unit: N m, description: shoulder torque}
coordinates:
  psi1: {initial: 0.4, rate: 0.0, unit: rad, description: link 1 from the base x axis}
  psi2: {initial: 0.9, rate: 0.0, unit: rad, description: link 2 relative to link 1}
bodies:
  link1:
    parent: world
    joint: {type: revolute, axis: [0, 0, 1], coordinate: psi1}
    mass: m1
    centre_of_mass: [l1/2, 0, 0]
    inertia: shape
    shape: {type: rod, length: l1}
  link2:
    parent: link1
    joint: {type: revolute, axis: [0, 0, 1], coordinate: psi2}
    offset: [l1, 0, 0]
    mass: m2
    centre_of_mass: [l2/2, 0, 0]
    inertia: {about: centre_of_mass, moments: [0, m2*l2**2/12, m2*l2**2/12]}
    shape: {type: rod, length: l2}
gravity: [0, -g, 0]
points:
  tool: {body: link2, position: [l2, 0, 0], acceleration: true}
loads:
  shoulder: {body: link1, torque: [0, 0, tau]}
checks:
  expect:
    - name: energy_conserved          # tau = 0: no work on the arm; RK4 at step 1e-3
      quantity: E
      reduction: drift
      below: 1.0e-5
    - name: tool_within_reach         # |B| <= l1 + l2 (Figure 2.9)
      quantity: sqrt(tool_x**2 + tool_y**2)
      reduction: max
      below: 1.8000001
    - name: elbow_within_l1           # the origin of link 2 is the elbow A, at distance l1 from the base
      quantity: link2.x
      reduction: max_abs
      below: 1.0000001
  golden: {dt: 0.05, rtol: 1.0e-5, atol: 1.0e-7, time_tolerance: 0.001}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: rk4
  step: 0.001
