# Chavin de Huantar, Location 2: a duct with a 90-degree right-hand turn;
# the vine robot grew about 5 m [P] (Coad et al., IEEE RAM 2020).
#
# [P] paper, [V] verified source, [E] estimate of scenes-notes section 2.5:
# straight 2.5 m, sharp right corner, straight 2.5 m, 40 x 40 cm, loose
# cobbles on the floor. Base in a canal as in Location 1.
kind: scene
name: chavin_location2
description: Chavin L2, 40 cm duct with a sharp 90-degree right turn

gravity_mps2: [0, 0, -9.81]
duration_s: 200
physics_step_s: 0.002   # same outcomes as 1 ms on this location (measured: goal times to 0.1 s), half the cost
control_period_s: 0.01
log_rate_hz: 100

materials:
  - name: stone
    friction: 0.6        # mu 0.5-0.7 [E]
  - name: earth
    friction: 0.6
    rolling_friction: 0.05
  - name: rock
    friction: 0.65

ground:
  kind: plane
  height_m: 0
  material: earth

robot:
  preset: archaeology
  base:
    position_m: [-0.6, 0, 0.1]
    yaw_deg: 0

teleop: teleop/chavin_location2.yaml

obstacles:
  - name: canal_wall
    kind: aperture_wall
    material: stone
    pose: {position_m: [0, 0, 0]}
    wall_width_m: 3.0
    wall_height_m: 1.2
    thickness_m: 0.3
    side_m: 0.40
    center_height_m: 0.20
  - name: canal_far_wall
    kind: box
    material: stone
    pose: {position_m: [-1.15, 0, 0.6]}
    size_m: [0.3, 3.0, 1.2]
  - name: duct
    kind: duct
    material: stone
    pose: {position_m: [0.15, 0, 0.20]}
    width_cm: 40               # 30-60 cm [E]
    height_cm: 40
    # 10 cm wall boxes [E]: thick against the body's soft contact. At 21 kPa a 2.5 cm link's
    # contact stiffness is p (pi R / 2) l / (R (1 - pi/4)) = 3.8 kN/m; pushing a link's centre
    # past a wall's mid-plane (R + 5 cm = 8.75 cm deep) takes ~340 N, 3.6x the tip's largest
    # thrust p pi R^2 = 93 N. Measured (teleop script of this scene): the tip capsule never
    # sinks more than 3.3 mm into a wall.
    wall_thickness_m: 0.1
    closed_end: true
    segments:
      - {name: before_turn, length_m: 2.5}
      - {name: after_turn, length_m: 2.7, yaw_deg: -90}   # right-hand turn, inside radius ~0 [P]/[E]
    pass:                      # the turn is passed when the tip is 0.5 m into the second leg
      gate: {point_m: [2.65, -0.5, 0.2], normal: [0, -1, 0]}
  - name: rubble                # 2-10 cm cobbles [E]; scripts/gen_assets.py, seed 20180802
    kind: mesh
    material: rock
    file: ../assets/chavin/l2_rubble.obj
    pose: {position_m: [0.15, 0, 0.20]}

cameras:
  - name: tip
    attach: tip
    fov_y_deg: 100
  - name: plan                  # from above, looking down on the turn, the roof cut away
    position_m: [1.5, -1.2, 5.0]
    look_at_m: [1.5, -1.2, 0]
    up: [1, 0, 0]
    fov_y_deg: 60
    cutaway: {mode: roof, height_m: 0.30}
  - name: overview              # oblique, the roof cut away
    position_m: [0.2, -4.6, 3.6]
    look_at_m: [1.6, -0.9, 0]
    fov_y_deg: 55
    cutaway: {mode: roof, height_m: 0.30}

goals:
  - name: past_turn
    kind: tip_past_gate
    gate: {point_m: [2.65, -2.0, 0.2], normal: [0, -1, 0]}
  - name: length
    kind: grown_length
    length_m: 5.0                # about 5 m [P]
