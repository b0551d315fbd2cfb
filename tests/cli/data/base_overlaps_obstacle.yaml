kind: scene
name: cli_check
duration_s: 5
physics_step_s: 0.001
ground: {material: default}
robot:
  preset: competition
  base: {position_m: [0, 0, 0.04]}
teleop: ../../../scenes/teleop/robosoft2018.yaml
obstacles:
  - name: post
    kind: cylinder
    pose: {position_m: [0.08, 0.03, 0.1]}
    radius_cm: 2
    height_m: 0.2
