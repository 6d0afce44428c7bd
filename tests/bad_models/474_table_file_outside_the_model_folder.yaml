# expect: 8:11: cannot read the table file `../secrets.csv`: the file must lie inside the model's folder (no `..`)
# hint: put the CSV file in the model's folder (or below it) and name it relative to the model
mechc: 1
name: gusts
coordinates: {x: 0.0}
tables:
  gust:
    file: ../secrets.csv
    columns: [t, u]
    input: t
    outside: clamp
lagrangian: {kinetic: 0.5*x_dot**2}
forces: {x: gust}
simulate: {duration: 1.0, dt: 0.01}
