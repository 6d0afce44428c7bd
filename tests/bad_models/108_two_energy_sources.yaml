# expect: 9:1: give one energy source: `lagrangian` or `hamiltonian`, not both
# hint: exactly one of `lagrangian`, `hamiltonian`, `port_hamiltonian` and `vehicle`
mechc: 1
name: two_energies
coordinates:
  theta: 0.5
lagrangian:
  L: theta_dot**2/2 + cos(theta)
hamiltonian:
  H: p_theta**2/2 - cos(theta)
simulate: {duration: 1.0, dt: 0.1}
