# expect: 9:3: J must be skew-symmetric (J = −Jᵀ): J[0][1] + J[1][0] = 2
# hint: write J[j][i] = -J[i][j]
# stage: derive
mechc: 1
name: j_not_skew
port_hamiltonian:
  states: {q: 1.0, p: 0.0}
  H: q**2/2 + p**2/2
  J: [[0, 1], [1, 0]]
simulate: {duration: 1.0, dt: 0.1}
