# expect: 11:11: unknown body `tool`
# hint: the bodies are `link`
mechc: 1
name: arm
parameters: {m: 1.0}
coordinates: {q: 0.1}
bodies:
  link: {joint: {type: revolute, axis: [0, 0, 1], coordinate: q}, mass: m, centre_of_mass: [1, 0, 0]}
points:
  tip:
    body: tool
simulate: {duration: 1.0, dt: 0.01}
