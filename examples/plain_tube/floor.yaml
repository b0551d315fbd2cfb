# A flat, empty floor for the plain tube: the tube grows along +x from its
# reel, driven only by measured inputs (vinesim run floor.yaml --inputs LOG.csv).
kind: scene
name: plain_tube_floor
duration_s: 10
physics_step_s: 0.002
control_period_s: 0.01
ground: {kind: plane, height_m: 0, material: default}
robot:
  file: plain_tube.yaml
  base: {position_m: [0.0, 0.0, 0.03], yaw_deg: 0}
