# expect: 13:3: `navigation: bodies:` names bodies of `bodies:`, and a `vehicle:` model has none
# hint: remove `bodies:` from `navigation`; the vehicle itself is tracked (`vehicle.latitude` ...)
mechc: 1
name: boat_with_tracked_bodies
parameters: {m: 1000.0}
vehicle:
  dof: [u, v, r]
  mass: m
  inertia: [0, 0, 5000.0]
  initial: {u: 2.0}
navigation:
  origin: {latitude: 55.6, longitude: 10.9}
  bodies: [hull]
simulate: {duration: 1.0, dt: 0.1}
