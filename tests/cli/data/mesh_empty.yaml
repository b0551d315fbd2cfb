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
  - name: rock
    kind: mesh
    pose: {position_m: [2, 0, 0]}
    file: no_triangles.obj
