# expect: 9:6: `R` must be N x N (N states) = 2 x 2; got 1 x 2
# hint: write 2 rows of 2 entries each
mechc: 1
name: r_wrong_shape
port_hamiltonian:
  states: {q: 1.0, p: 0.0}
  H: q**2/2 + p**2/2
  J: [[0, 1], [-1, 0]]
  R: [[0, 1]]
simulate: {duration: 1.0, dt: 0.1}
