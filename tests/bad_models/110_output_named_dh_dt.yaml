# expect: 11:3: output `dH_dt` takes the name of a logged quantity: `dH_dt` is dH/dt along the motion (eq. 4.174)
# hint: rename the output, e.g. `dH_dt_output`
mechc: 1
name: output_named_dh_dt
parameters: {m: 1.0, k: 4.0}
coordinates:
  q: 0.1
hamiltonian:
  H: p_q**2/(2*m) + k*q**2/2
outputs:
  dH_dt: p_q/m*(-k*q) + k*q*p_q/m
simulate: {duration: 1.0, dt: 0.1}
