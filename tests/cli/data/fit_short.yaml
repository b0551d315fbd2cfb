# A one-parameter fit on one short log: exercises every output of vinesim fit in seconds.
kind: fit
name: fit_short
scene: ../../../examples/plain_tube/floor.yaml
robot: ../../../examples/plain_tube/plain_tube.yaml
max_iterations: 5
parameters:
  - {path: base_station.growth.fluidity_mpspa, min: 1.0e-6, max: 1.0e-4}
logs:
  - {file: fit_short_log.csv, observe: length}
  - {file: fit_short_log.csv, observe: length, held_out: true, name: again}
