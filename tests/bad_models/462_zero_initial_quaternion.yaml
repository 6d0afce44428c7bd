# expect: 10:29: the initial quaternion is zero and gives no attitude
# hint: e.g. `quaternion: [1, 0, 0, 0]` for the joint frame's own attitude
mechc: 1
name: top
parameters: {m: 1.0}
bodies:
  top:
    joint:
      type: spherical
      initial: {quaternion: [0, 0, 0, 0], angular_velocity: [0, 0, 10]}
    mass: m
    centre_of_mass: [0, 0, 0.1]
    inertia: {about: centre_of_mass, moments: [1, 1, 2]}
simulate: {duration: 1.0, dt: 0.01}
