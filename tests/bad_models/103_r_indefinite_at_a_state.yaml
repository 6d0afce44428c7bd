# expect: 10:3: R must be positive semi-definite; at the initial state (q = -1, p = 0) its smallest eigenvalue is -1
# hint: check the signs of the damping terms
# stage: derive
mechc: 1
name: r_state_dependent
port_hamiltonian:
  states: {q: -1.0, p: 0.0}
  H: q**2/2 + p**2/2
  J: [[0, 1], [-1, 0]]
  R: [[0, 0], [0, q]]
simulate: {duration: 1.0, dt: 0.1}
