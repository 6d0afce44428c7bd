# expect: 17:1: `bodies` derive a Lagrangian; they do not combine with `hamiltonian`
# hint: remove `hamiltonian`, or describe the system without `bodies`
mechc: 1
name: bodies_with_hamiltonian
parameters:
  m: 1.0
  l: 1.0
  g: 9.81
coordinates:
  theta: 0.3
bodies:
  bob:
    joint: {type: revolute, axis: [0, 0, 1], coordinate: theta}
    mass: m
    centre_of_mass: [l, 0, 0]
gravity: [0, -g, 0]
hamiltonian:
  H: p_theta**2/(2*m*l**2) - m*g*l*cos(theta)
simulate: {duration: 1.0, dt: 0.1}
