# The worked example of docs/fit-example.md: fit the plain tube's growth law
# (yield, fluidity) and its reel's Coulomb friction to three measured logs
# (eversion at a few prescribed pressures), and check on a fourth held out.
# The logs were made by scripts/make_plain_tube_logs.py.
kind: fit
name: plain_tube
scene: floor.yaml
robot: plain_tube.yaml
max_iterations: 25
parameters:
  - {path: base_station.growth.yield_kpa, min: 0.2, max: 10}
  - {path: base_station.growth.fluidity_mpspa, min: 1.0e-6, max: 1.0e-4}
  - {path: base_station.reel.coulomb_nm, min: 0, max: 0.05}
logs:
  - {file: logs/steps_low.csv, observe: length, sigma_mm: 1}
  - {file: logs/steps_high.csv, observe: length, sigma_mm: 1}
  - {file: logs/ramp_hold.csv, observe: length, sigma_mm: 1}
  - {file: logs/held_out.csv, observe: length, sigma_mm: 1, held_out: true}
