# A plain everting tube, not one of the paper's robots: a 4 cm LDPE tube with
# no steering actuators, paid out from a passive reel (no motor) that only its
# inertia and friction hold back. The starting guess of the worked example
# (docs/fit-example.md): vinesim fit fit.yaml refines the growth law and the
# reel's friction from measured logs.
kind: robot
name: plain_tube
preset: competition
body:
  radius_cm: 2
  wall_thickness_mm: 0.05
  length_max_m: 3
  pressure_max_kpa: 15
  tape_mass_per_length_kgpm: 0
  material: {name: ldpe, density_kgpm3: 920, youngs_modulus_gpa: 0.2}
actuators: {count: 0}
discretisation: {link_length_cm: 5}
base_station:
  reel: {inertia_kgm2: 0.0002, coulomb_nm: 0.004, viscous_nmspr: 0.002}
  spool: {hub_radius_cm: 2, tube_thickness_mm: 0.4}
  growth: {yield_kpa: 2.0, fluidity_mpspa: 1.0e-5, tail_drag_npm: 0.1}
