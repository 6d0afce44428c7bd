# expect: 5:14: `formulation: hamiltonian` applies to a `lagrangian` model; this model has `hamiltonian`
# hint: remove `formulation:`
mechc: 1
name: legendre_transform_of_a_hamiltonian
formulation: hamiltonian
coordinates:
  theta: 0.3
hamiltonian:
  H: p_theta**2/2 - cos(theta)
simulate: {duration: 1.0, dt: 0.1}
