# expect: 15:16: the inertia of `arm` about its centre of mass (moved from the body origin by eq. 3.42, I_C = I_origin + m S²(r_C) with m = 1 and centre_of_mass [2, 0, 0]) is not positive semi-definite: its principal moments are -3, -3, 1
# hint: about the origin, each moment must exceed its parallel-axis part m (|r_C|² − r_k²)
mechc: 1
name: arm_about_its_joint
description: The moments about the joint are too small for a centre of mass 2 m away (m d² = 4 > 1).
parameters: {m: 1.0}
coordinates: {q: 0.0}
bodies:
  arm:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: q}
    mass: m
    centre_of_mass: [2, 0, 0]
    inertia:
      about: origin
      moments: [1, 1, 1]
simulate: {duration: 1.0, dt: 0.01}
