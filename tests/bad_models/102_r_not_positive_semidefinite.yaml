# expect: 12:3: R must be positive semi-definite; at the default parameters its smallest eigenvalue is -0.5
# hint: every eigenvalue of R must be >= 0
# stage: derive
mechc: 1
name: r_negative
parameters:
  c: -0.5
port_hamiltonian:
  states: {q: 1.0, p: 0.0}
  H: q**2/2 + p**2/2
  J: [[0, 1], [-1, 0]]
  R: [[0, 0], [0, c]]
simulate: {duration: 1.0, dt: 0.1}
