# A flat, empty floor for the Python examples (examples/steer_to_point.py):
# the competition robot grows along +x from the origin, driven from Python
# (no teleop file: vinesim.Simulation starts with the controls at rest).
kind: scene
name: flat_floor
duration_s: 60
physics_step_s: 0.001
control_period_s: 0.01
ground: {kind: plane, height_m: 0, material: default}
robot:
  preset: competition
  base: {position_m: [0.0, 0.0, 0.04], yaw_deg: 0}
cameras:
  - {name: above, position_m: [0.6, 0.0, 2.5], look_at_m: [0.6, 0.0, 0.0], up: [1, 0, 0], fov_y_deg: 50}
