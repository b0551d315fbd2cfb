# A fit whose second parameter names a key the robot file does not have.
kind: fit
scene: ../../../examples/plain_tube/floor.yaml
robot: ../../../examples/plain_tube/plain_tube.yaml
parameters:
  - {path: base_station.growth.yield_kpa, min: 0.2, max: 10}
  - {path: base_station.reel.stiction_nm, min: 0, max: 1, start: 0.1}
logs:
  - {file: ../../../examples/plain_tube/logs/steps_low.csv, observe: length}
