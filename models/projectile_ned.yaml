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
checks:
  # NED, z down, gravity [0, 0, g]: r(t) = r0 + v0 t + g t^2/2, with r0 = (0, 0, -1.5) m, v0 = (30, 20, -40) m/s.
  # Lands (down = 0) at t = (40 + sqrt(40^2 + 2 g 1.5))/g = 8.192273 s.
  outcome: {stop: landed, between: [8.19227, 8.19228]}
  expect:
    - name: north_uniform                 # no force along x: north = 30 t
      quantity: north
      equals: 30*t
      rtol: 1.0e-9
      atol: 1.0e-9
    - name: east_uniform
      quantity: east
      equals: 20*t
      rtol: 1.0e-9
      atol: 1.0e-9
    - name: down_ballistic
      quantity: down
      equals: -1.5 - 40*t + g*t**2/2
      rtol: 1.0e-9
      atol: 1.0e-9
    - name: apex                          # -1.5 - 40^2/(2 g) = -83.0494 m; rows 10 ms apart: within g (5 ms)^2/2 = 1.2e-4
      quantity: down
      reduction: min
      equals: -1.5 - 40**2/(2*g)
      atol: 2.0e-4
    - name: range_north                   # 30 t_landed = 245.768 m
      quantity: north
      reduction: final
      equals: 30*(40 + sqrt(40**2 + 2*g*1.5))/g
      rtol: 1.0e-8
    - name: spin_constant                 # torque free sphere: w stays (0, 0, 12) rad/s
      quantity: ball_wz
      equals: 12
      rtol: 1.0e-10
    - name: energy_conserved              # E = m |v0|^2/2 + V(0) = 652.5 J + ...: no dissipation
      quantity: E
      reduction: drift
      below: 1.0e-7
    - name: unit_quaternion               # |q| = 1 to the integrator's tolerance (rtol 1e-11)
      quantity: ball_quaternion_norm
      equals: 1
      rtol: 0
      atol: 1.0e-11
  power_residual_below: 1.0e-9        # dE/dt - (power of the non-conservative forces): round-off (tests/test_vehicles.py)
  golden: {dt: 0.1, rtol: 1.0e-6, atol: 1.0e-9}
simulate:
  duration: 10.0
  dt: 0.01
  integrator: dopri5
  rtol: 1.0e-11
  atol: 1.0e-12
  stop_when:
    - {name: landed, expression: down, direction: rising}
