# expect: 9:12: the attitude of `top` has the state `top_wz`, which is already declared
# hint: rename the body or the declared `top_wz`
mechc: 1
name: top
parameters: {m: 1.0, top_wz: 10.0}
bodies:
  top:
    parent: world
    joint: {type: spherical, initial: {angular_velocity: [0, 0, top_wz]}}
    mass: m
    centre_of_mass: [0, 0, 0.1]
    inertia: {about: centre_of_mass, moments: [1, 1, 2]}
simulate: {duration: 1.0, dt: 0.01}
