# Fuzz seed: one obstacle of each kind but mesh (the Chavin scenes have
# meshes), a camera of each attachment, each goal kind and a scoring block.
kind: scene
name: every_kind
gravity_mps2: [0, 0, -9.81]
duration_s: 5
physics_step_ms: 1
control_period_s: 0.01
log_rate_hz: 50
materials:
  - {name: floor, friction: 0.5}
  - {name: sand, friction: 0.6, rolling_friction: 0.1, restitution: 0.1}
ground: {kind: plane, height_m: 0, material: floor}
robot:
  preset: competition
  base: {position_m: [0, 0, 0.04], yaw_deg: 0}
  body: {pressure_max_kpa: 12}
teleop: teleop/robosoft2018.yaml
obstacles:
  - {name: block, kind: box, pose: {position_m: [1, 1, 0.1], rpy_deg: [0, 0, 30]}, size_m: [0.2, 0.2, 0.2], mass_kg: 0.5, pass: {}}
  - {name: post, kind: cylinder, pose: {position_m: [1, -1, 0.1], quaternion: [1, 0, 0, 0]}, radius_cm: 3, height_m: 0.2, material: floor}
  - {name: ball, kind: sphere, pose: {position_m: [2, 1, 0.1]}, radius_m: 0.1, mass_g: 50, knocked_over_tilt_deg: 30, displaced_threshold_cm: 2}
  - {name: ramp, kind: plane, pose: {position_m: [0, 0, -1]}}
  - {name: hole, kind: aperture_wall, pose: {position_m: [3, 0, 0]}, wall_width_m: 0.8, wall_height_m: 0.5, thickness_cm: 2, side_cm: 4.5, center_height_cm: 2.5, pass: {}}
  - {name: steps, kind: stairs, pose: {position_m: [4.5, 0, 0]}, steps: 2, rise_cm: 5, run_cm: 28, width_m: 0.9, landing_m: 0.6, descending: true, pass: {}}
  - {name: field, kind: cylinder_field, pose: {position_m: [7, 0, 0]}, rows: 2, columns: 3, stagger: true, spacing_x_cm: 18, spacing_y_cm: 20, diameter_cm: 6.5, height_cm: 26, mass_g: 100, pass: {max_knocked_over: 0}}
  - {name: pit, kind: terrain_patch, material: sand, pose: {position_m: [1.25, 0, 0]}, size_m: [1.5, 0.9, 0.07], pass: {}}
  - name: tunnel
    kind: duct
    pose: {position_m: [9, 0, 0.2]}
    width_cm: 30
    height_cm: 30
    wall_thickness_cm: 5
    closed_end: true
    segments:
      - {name: straight, length_m: 1}
      - {name: left, length_m: 0.5, yaw_deg: 45}
      - {name: up, length_m: 0.5, pitch_deg: 30, width_cm: 25}
    pass: {gate: {point_m: [10, 0, 0], normal: [1, 0, 0]}}
cameras:
  - {name: side, position_m: [4, -5, 3], look_at_m: [4, 0, 0], up: [0, 0, 1], fov_y_deg: 50}
  - {name: tipcam, attach: tip}
goals:
  - {name: far, kind: tip_past_gate, gate: {point_m: [9.5, 0, 0], normal: [1, 0, 0]}}
  - {name: long, kind: grown_length, length_m: 3}
  - {name: high, kind: tip_height, height_cm: 30}
scoring:
  time_limit_s: 300
  partial_pass_fraction: 0.5
  obstacles:
    - {name: hole, points: 10, whole_body_rule: true, size_bonus_points: 5}
    - {name: field, points: 5, knocked_over_penalty_points: 1}
