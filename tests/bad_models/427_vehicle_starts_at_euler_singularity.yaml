# expect: 9:20: the vehicle starts at the Euler-angle singularity: theta = 1.5708 rad, |cos theta| = 6.12e-17 <= 0.001 (T(Θ) of eq. 2.87 is singular)
# hint: use the default `attitude: quaternion`, or start away from theta = +-pi/2
mechc: 1
name: vehicle_at_the_pole
vehicle:
  attitude: euler
  mass: 1.0
  inertia: [1.0, 1.0, 1.0]
  initial: {theta: 1.5707963267948966}
simulate: {duration: 1.0, dt: 0.1}
