# expect: 6:12: the vehicle's inertia about its centre of mass breaks the triangle inequality I1 + I2 >= I3 of principal moments: 1, 2, 5 (1 + 2 < 5)
mechc: 1
name: vehicle_with_impossible_moments
vehicle:
  mass: 1.0
  inertia: [1.0, 2.0, 5.0]
simulate: {duration: 1.0, dt: 0.1}
