# RoboSoft 2018 soft-robot navigation course (Livorno, 28 April 2018), as run
# by the vine robot of Coad et al., "Vine Robots", IEEE RAM 2020.
#
# Sources. [P] = the paper; [V] = verified source in scenes-notes; [E] =
# estimate of scenes-notes section 1.5 (the 2018 rule book was not found).
# Every dimension below is a parameter: change it here or with
#   vinesim run scenes/robosoft2018.yaml --set obstacles.aperture.side_m=0.04
# Course axis: world +x from the start line; z up; y to the left.
# Obstacle order follows the paper's text (sand, aperture, stairs,
# cylinders); its figure caption lists them in reverse, so order is [P?].
# Note: the paper gives the competition body as 7 cm across in the text
# [P] but 5 cm diameter in Table 2 [P]; a 5 cm tube lies flat at 7.85 cm.
# The `competition` preset keeps Table 2 (model/robot_description.cpp).
kind: scene
name: robosoft2018
description: RoboSoft 2018 locomotion course, 9.5 m, four obstacles

gravity_mps2: [0, 0, -9.81]
duration_s: 240          # practice runs took under 3 minutes [P]; 4 min before "timeout"
physics_step_s: 0.001   # 1 ms: at 2 ms no cylinder is displaced (docs/design/steering.md, "Speed of the course")
control_period_s: 0.01   # controller preset rate (controller/config.cpp)
log_rate_hz: 100

materials:
  - name: floor          # hall floor of Bagni Pancaldi [V venue]; smooth tiles/board [E]
    friction: 0.5
  - name: sand           # dry fine sand [V sand]; granular-like: high friction, rolling loss, sinkage [E]
    friction: 0.6
    rolling_friction: 0.1
    sinkage_cm: 1.0
  - name: wood           # aperture panel and stairs: painted board [E]
    friction: 0.4
  - name: cardboard      # light cardboard/PVC tubes [E]
    friction: 0.5

ground:
  kind: plane
  height_m: 0
  material: floor

robot:
  preset: competition    # 14 kPa body and steering pressure, 10 m body [P Table 2]
  base:
    position_m: [0.0, 0.0, 0.04]   # body leaves the base 4 cm above the floor, at the start line [E]
    yaw_deg: 0                     # grows along +x

teleop: teleop/robosoft2018.yaml

obstacles:
  - name: sand_pit                 # 0.5-2.0 m along the course [E]
    kind: terrain_patch
    material: sand
    pose: {position_m: [1.25, 0, 0]}   # centre of the sand surface, flush with the floor [E]
    size_m: [1.5, 0.9, 0.07]           # length, width, depth: 1.5 x 0.8-1.0 m, 5-10 cm deep [E]
    pass: {}                           # tip past the far edge

  - name: aperture                 # square hole in a rigid panel at ~3.0 m [E]
    kind: aperture_wall
    material: wood
    pose: {position_m: [3.0, 0, 0]}    # panel centre at floor level; hole passage along +x
    wall_width_m: 0.8                  # >= 0.6 m [E]
    wall_height_m: 0.5                 # >= 0.4 m [E]
    thickness_cm: 2.0                  # [E]
    side_cm: 4.5                       # the vine robot's chosen side [P]
    # Hole centre at the centre line of the body lying on the floor, its lower
    # edge 2.5 mm above the floor [E]. The research estimate was 5-10 cm, with no
    # source; we moved away from it because, measured on the twin, a tip lifted
    # into a hole at 6 cm is a cantilevered column that buckles at 1-2 N of
    # thrust, before the 5 cm body squeezes into the 4.5 cm hole. The paper says
    # the body passes 4 cm; it says nothing about lifting to reach the hole.
    center_height_cm: 2.5
    pass: {}

  - name: stairs                   # 4.5-6.0 m [E]
    kind: stairs
    material: wood
    pose: {position_m: [4.5, 0, 0]}    # foot of the first riser
    steps: 2                           # two steps [V 2016 course]
    rise_cm: 5.0                       # 50 mm [V 2016 course]
    run_cm: 28.0                       # 25-30 cm [E]
    width_m: 0.9                       # 0.8-1.0 m [E]
    landing_m: 0.6                     # top landing [E]
    descending: true                   # two steps back down [E, "optionally"]
    pass: {}

  - name: cylinders                # unstable cylinders, 7.0-8.5 m [E]
    kind: cylinder_field
    material: cardboard
    pose: {position_m: [7.2, 0, 0]}    # centre line of the first row
    rows: 3
    columns: 3                         # 6-10 cylinders [E]: 9
    stagger: true
    spacing_x_cm: 18                   # centre spacing 12-20 cm [E]
    spacing_y_cm: 20                   # gaps ~1-2 body diameters [E]
    diameter_cm: 6.5                   # 5-8 cm [E]
    height_cm: 26                      # 20-30 cm [E]
    mass_g: 100                        # 50-150 g [E]
    knocked_over_tilt_deg: 45
    displaced_threshold_cm: 1.0
    pass:
      max_knocked_over: 0              # pass "without knocking any of them over" [P]

cameras:
  - name: overview                 # the whole course filling the width of a 16:9 frame
    position_m: [4.6, -8.2, 3.4]
    look_at_m: [4.6, 0.3, 0.1]
    fov_y_deg: 36
  - name: aperture
    position_m: [2.4, -0.6, 0.35]
    look_at_m: [3.0, 0, 0.06]
    fov_y_deg: 40
  - name: cylinders
    position_m: [6.4, 0.9, 0.8]
    look_at_m: [7.4, 0, 0.1]
    fov_y_deg: 45

goals:
  - name: finish                   # course is 9.5 m long [P]
    kind: tip_past_gate
    gate: {point_m: [9.5, 0, 0], normal: [1, 0, 0]}

# Task-completion scoring [P]: crossing sand and stairs gives full points;
# smaller apertures relative to the body give more; cylinders must not be
# knocked over; robots that do not move their whole body through lose
# points: the vine robot got half points on the first three obstacles [P].
# Point values and the time limit are estimates [E, scenes-notes 1.3].
scoring:
  time_limit_s: 900                # 10-15 min per run [E]
  partial_pass_fraction: 0.5       # the half-points rule [P]
  obstacles:
    - {name: sand_pit, points: 10, whole_body_rule: true}
    - {name: aperture, points: 10, whole_body_rule: true, size_bonus_points: 10}
    - {name: stairs, points: 10, whole_body_rule: true}
    - {name: cylinders, points: 10, whole_body_rule: false, knocked_over_penalty_points: 5}
