# expect: 17:5: the desired equilibrium is not a stationary point of H_d: ∂H_d/∂q = -k*qs/2 at x*
# hint: put the minimum of V_d at q*
# stage: derive
mechc: 1
name: equilibrium_not_minimum
parameters: {m: 1.0, k: 2.0, qs: 1.0}
coordinates:
  q: 0.0
hamiltonian:
  H: p_q**2/(2*m)
controller:
  ida_pbc:
    G: [[1]]
    controls: [u]
    V_d: k/2*(q - qs)**2 + k/4*q**2 - k*q*qs
    D_d: [[1.0]]
    equilibrium:
      q: qs
simulate: {duration: 1.0, dt: 0.1}
