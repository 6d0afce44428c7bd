# expect: 14:12: the input of table `b` uses the table `a`
# hint: a table is read at inputs of the state, parameters and other signals, not of tables
mechc: 1
name: chained
coordinates: {x: 0.0}
definitions: {scaled: 2*a}
tables:
  a:
    x: [0.0, 1.0]
    values: [0.0, 1.0]
    input: x
    outside: clamp
  b:
    input: scaled
    x: [0.0, 1.0]
    values: [0.0, 1.0]
    outside: clamp
lagrangian: {kinetic: 0.5*x_dot**2}
forces: {x: -b}
simulate: {duration: 1.0, dt: 0.01}
