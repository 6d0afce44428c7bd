# expect: 6:3: `p_theta` is the momentum of coordinate `theta` and cannot be declared as parameter
# hint: rename the parameter
mechc: 1
name: momentum_taken
parameters:
  p_theta: 1.0
coordinates:
  theta: 0.5
hamiltonian:
  H: p_theta**2/2 - cos(theta)
simulate: {duration: 1.0, dt: 0.1}
