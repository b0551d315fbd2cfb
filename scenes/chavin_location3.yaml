# Chavin de Huantar, Location 3: a duct sloping upward, then turning
# vertical; the vine robot grew about 3 m [P] (Coad et al., IEEE RAM 2020).
#
# [P] paper, [V] verified source, [E] estimate of scenes-notes section 2.5:
# level 0.5 m, ramp 1.2 m at 30 degrees (20-35), vertical shaft 1.5 m of
# 30 x 30 cm. Gravity matters: the vertical body carries the camera cap.
kind: scene
name: chavin_location3
description: Chavin L3, duct ramping up at 30 degrees into a vertical shaft

gravity_mps2: [0, 0, -9.81]
duration_s: 150
physics_step_s: 0.002   # same outcomes as 1 ms on this location (measured: goal times to 0.1 s), half the cost
control_period_s: 0.01
log_rate_hz: 100

materials:
  - name: stone
    friction: 0.6
  - name: earth
    friction: 0.6
    rolling_friction: 0.05

ground:
  kind: plane
  height_m: 0
  material: earth

robot:
  preset: archaeology
  base:
    position_m: [-0.6, 0, 0.1]
    yaw_deg: 0

teleop: teleop/chavin_location3.yaml

obstacles:
  - name: canal_wall
    kind: aperture_wall
    material: stone
    pose: {position_m: [0, 0, 0]}
    wall_width_m: 3.0
    wall_height_m: 1.2
    thickness_m: 0.3
    side_m: 0.35
    center_height_m: 0.175
  - name: canal_far_wall
    kind: box
    material: stone
    pose: {position_m: [-1.15, 0, 0.6]}
    size_m: [0.3, 3.0, 1.2]
  - name: duct
    kind: duct
    material: stone
    pose: {position_m: [0.15, 0, 0.175]}
    width_cm: 35
    height_cm: 35
    wall_thickness_m: 0.1
    segments:
      - {name: level, length_m: 0.5}
      - {name: ramp, length_m: 1.2, pitch_deg: 30}           # 20-35 deg [E]
      - {name: shaft, length_m: 1.5, pitch_deg: 60, width_cm: 30, height_cm: 30}   # now vertical

cameras:
  - name: overview               # oblique, the duct cut along its centre plane (its near half removed)
    position_m: [-0.6, -3.6, 2.6]
    look_at_m: [0.9, 0, 0.8]
    fov_y_deg: 55
    cutaway: {mode: section, point_m: [0, 0, 0], normal: [0, -1, 0]}
  - name: tip
    attach: tip
    fov_y_deg: 100
  - name: section               # side view of the ramp and shaft, cut along the duct's centre plane
    position_m: [1.2, -3.5, 1.2]
    look_at_m: [1.2, 0, 1.0]
    fov_y_deg: 60
    cutaway: section

goals:
  # The shaft starts at centre-line height 0.175 + 1.2 sin 30 = 0.775 m;
  # "rises at least 1 m inside the vertical shaft" puts the tip at 1.775 m.
  - name: up_the_shaft
    kind: tip_height
    height_m: 1.775
