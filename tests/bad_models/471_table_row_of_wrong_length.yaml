# expect: 12:9: row 2 of `values` needs 3 values (one per y), got 2
# hint: a 2-D table's rows all have one value per point of `y`
mechc: 1
name: drag
coordinates: {u: 1.0}
tables:
  cd:
    x: [0.0, 1.0]
    y: [-1.0, 0.0, 1.0]
    values:
      - [1.0, 0.5, 1.0]
      - [1.1, 0.6]
    input: [u, u_dot]
    outside: extrapolate
lagrangian: {kinetic: 0.5*u_dot**2}
forces: {u: -cd}
simulate: {duration: 1.0, dt: 0.01}
