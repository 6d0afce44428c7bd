# expect: 13:3: 3 free variables for 4 equations (3 zeroed derivatives and 1 constraint row); it must be square
# hint: free 1 more of `x`
mechc: 1
name: spinning_body
parameters: {m: 1.0, Ixx: 10.0, Iyy: 20.0, Izz: 26.0}
vehicle:
  mass: m
  inertia: [Ixx, Iyy, Izz]
  initial: {p: 1.0, q: 15.0, r: 1.0}
simulate: {duration: 1.0, dt: 0.01}
trim:
  zero: [p, q, r]
  free: [p, q, r]
