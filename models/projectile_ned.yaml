# yaml-language-server: $schema=../schemas/mechc-model-v1.json
mechc: 1
name: projectile_ned
description: >
  A spinning ball thrown from a geodetic origin in Trondheim, in a North-East-Down world
  (notes sec. 2.17): x north, y east, z down, gravity [0, 0, g]. The ball is on a free joint
  with a quaternion attitude; its NED position follows r0 + v0 t + g t^2/2 until it lands at
  z = 0 (stop condition `landed`), its spin stays constant, and its latitude, longitude,
  height and ECEF coordinates (WGS-84, eqs. 2.113-2.114) are written with the tables and drawn
  on a map in the recording.
parameters:
  m: {value: 0.45, unit: kg}
  radius: {value: 0.11, unit: m}
  g: {value: 9.81, unit: m/s^2}
coordinates:
  north: {initial: 0.0, rate: 30.0, unit: m}
  east: {initial: 0.0, rate: 20.0, unit: m}
  down: {initial: -1.5, rate: -40.0, unit: m, description: thrown upwards from 1.5 m above the origin}
bodies:
  ball:
    joint:
      type: free
      coordinates: [north, east, down]
      initial: {angular_velocity: [0, 0, 12]}
    mass: m
    inertia: shape
    shape: {type: sphere, radius: radius}
gravity: [0, 0, g]
navigation:
  origin: {latitude: 63.4305, longitude: 10.3951, height: 12.0}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-11
  atol: 1.0e-12
  stop_when:
    - {name: landed, expression: down, direction: rising}
