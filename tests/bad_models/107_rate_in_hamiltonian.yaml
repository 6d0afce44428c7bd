# expect: 8:5: unknown name `theta_dot`
mechc: 1
name: rate_in_hamiltonian
coordinates:
  theta: 0.5
hamiltonian:
  H: |
    theta_dot**2/2 - cos(theta)
simulate: {duration: 1.0, dt: 0.1}
