# The robot grows into the closed end of a short, narrow duct (7 x 8 cm
# inside, its floor on the ground): the end wall 0.3 m ahead of the base
# stops the tip, which cannot turn aside, and the growth motor pushes it on
# the wall with its full thrust.
kind: scene
name: wall
duration_s: 30
physics_step_s: 0.001
control_period_s: 0.01
ground: {kind: plane, height_m: 0, material: default}
robot:
  preset: competition
  base: {position_m: [0.0, 0.0, 0.04], yaw_deg: 0}
teleop: constant_straight.yaml
obstacles:
  - name: dead_end
    kind: duct
    pose: {position_m: [-0.05, 0.0, 0.04]}
    width_cm: 7
    height_cm: 8
    wall_thickness_m: 0.05
    closed_end: true
    segments:
      - {name: straight, length_m: 0.35}
