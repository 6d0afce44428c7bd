# expect: 13:16: control `H_d` takes the name of a logged quantity: `H_d` is the desired closed-loop energy H_d (eq. 4.193)
# hint: rename the control, e.g. `H_d_control`
mechc: 1
name: control_named_desired_energy
parameters: {m: 1.0, k: 2.0, qs: 1.0}
coordinates:
  q: 0.0
hamiltonian:
  H: p_q**2/(2*m)
controller:
  ida_pbc:
    G: [[1]]
    controls: [H_d]
    V_d: k/2*(q - qs)**2
    D_d: [[1.0]]
    equilibrium:
      q: qs
simulate: {duration: 1.0, dt: 0.1}
