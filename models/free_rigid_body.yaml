# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: free_rigid_body
description: >
  An asymmetric box in free flight under gravity (a thrown tennis racket): a free joint
  (three translations of the centre of mass, then ZYX Euler angles, eqs. 2.61-2.64)
  with edges a < c < b, so the principal moments about x, y, z are distinct and z is
  the intermediate axis. It is thrown spinning about z with a small wobble about x and
  y: near the intermediate axis the spin is unstable and the box flips over
  (Dzhanibekov effect), while its centre of mass follows the parabola r0 + v0 t + g t^2/2
  and its angular momentum about the centre of mass and its energy stay constant.
  The pitch theta stays below about 65 degrees on this motion, away from the Euler-angle
  singularity at theta = +-pi/2 (where the run would stop with `box_euler_singularity`).
parameters:
  m: {value: 0.5, unit: kg}
  a: {value: 0.1, unit: m, description: edge along x}
  b: {value: 0.3, unit: m, description: edge along y}
  c: {value: 0.2, unit: m, description: edge along z}
  g: {value: 9.81, unit: m/s^2}
coordinates:
  x: {initial: 0.0, rate: 1.0, unit: m}
  y: {initial: 0.0, rate: 0.5, unit: m}
  z: {initial: 1.0, rate: 6.0, unit: m}
  phi: {initial: 0.0, rate: 0.05, unit: rad, description: roll about the body x axis}
  theta: {initial: 0.0, rate: 0.05, unit: rad, description: pitch about the body y axis}
  psi: {initial: 0.0, rate: 8.0, unit: rad, description: yaw about the world z axis}
bodies:
  box:
    joint: {type: free, coordinates: [x, y, z, phi, theta, psi]}
    mass: m
    inertia: shape
    shape: {type: box, size: [a, b, c]}
gravity: [0, 0, -g]
points:
  corner: {body: box, position: [a/2, b/2, c/2]}
checks:
  expect:
    - name: centre_of_mass_falls_freely   # r0 + v0 t + g t^2/2, whatever the box spins
      quantity: z
      equals: 1 + 6*t - g*t**2/2
      rtol: 1.0e-8
      atol: 1.0e-8
    - name: drifts_along_x
      quantity: x
      equals: t
      atol: 1.0e-8
    - name: energy_conserved
      quantity: E
      reduction: drift
      below: 1.0e-7
    - name: away_from_the_euler_singularity   # pitch below ~65 degrees on this motion
      quantity: theta
      reduction: max_abs
      below: 1.2
    - name: flips_over                        # the Dzhanibekov flip: the roll angle passes pi/2
      quantity: phi
      reduction: max_abs
      above: 1.5
  golden: {dt: 0.05, rtol: 1.0e-5, atol: 1.0e-7}
simulate:
  duration: 4.0
  dt: 0.01
