# A scene with one mistake: a negative box size on line 12.
kind: scene
name: bad
duration_s: 5
physics_step_s: 0.001
ground: {kind: plane, height_m: 0, material: default}
robot:
  preset: competition
  base: {position_m: [0.0, 0.0, 0.04], yaw_deg: 0}
obstacles:
  - name: block
    size_m: [0.1, 0.1, -0.1]
    kind: box
