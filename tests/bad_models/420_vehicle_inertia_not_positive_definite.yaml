# expect: 7:12: the vehicle's inertia about its centre of mass is not positive semi-definite: its principal moments are -5, 20, 26
# hint: a moment of inertia ∫ (y² + z²) dm is never negative (I = ∫ (rᵀr 𝟙 − r rᵀ) dm, eq. 3.35): check the signs
mechc: 1
name: vehicle_with_a_negative_moment
vehicle:
  mass: 1.0
  inertia: [-5.0, 20.0, 26.0]
simulate: {duration: 1.0, dt: 0.1}
