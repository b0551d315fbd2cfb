# Controller-gain regression suite (vinesim regress; docs/batch.md).
#
# The paper's presets and gains (Coad et al., Table 2: competition for the
# RoboSoft 2018 course, archaeology for the Chavín de Huántar ducts) on short
# slices of each shipped scene, 8-14 s of simulated time each, so that ctest
# stays fast. The metrics test the controller's job, not the body's detailed
# physics (which is still being refined):
#   slack_max_m    the backdrive rule must keep the tail taut: golden 0,
#                  tolerance 1 cm. Without the rule a plain PI pays out
#                  ~17 cm of slack in 20 s on the RoboSoft floor
#                  (tests/batch/bad_gains.yaml).
#   max_growth_speed_mps  speed tracking: the tip must not run ahead of the
#                  slider; tolerance 1 cm/s, ~10-15 % of the commanded speed.
#   mean_growth_speed_mps the body keeps up with the command on average;
#                  tolerance 1 cm/s.
#   buckled        retraction inverts a short straight body rather than
#                  kinking it: exact.
#   obstacles.*.passed  where the robot starts just before an obstacle that
#                  it currently passes (the sand pit): exact.
# The golden values move whenever the body or base-station model changes on
# purpose; regenerate them, then review the diff:
#   build/bin/vinesim regress tests/regress/paper_gains.yaml --update
kind: cases
cases:
  - name: robosoft_start          # competition preset, the start line, the shipped operator
    scene: ../../scenes/robosoft2018.yaml
    robot: competition
    overrides: {duration_s: 10}
    metrics:
      - {name: slack_max_m, golden: 0, tolerance: 0.01}
      - {name: max_growth_speed_mps, golden: 0.0776, tolerance: 0.01}
      - {name: mean_growth_speed_mps, golden: 0.0738, tolerance: 0.01}
      - {name: buckled, golden: false, tolerance: 0}

  - name: robosoft_sand_pit       # start 0.8 m before the sand pit's far edge
    scene: ../../scenes/robosoft2018.yaml
    robot: competition
    overrides: {duration_s: 12, robot.base.position_m.0: 1.2}
    metrics:
      - {name: slack_max_m, golden: 0, tolerance: 0.01}
      - {name: max_growth_speed_mps, golden: 0.0776, tolerance: 0.01}
      - {name: obstacles.sand_pit.passed, golden: true, tolerance: 0}

  - name: robosoft_aperture       # start 0.4 m before the 4.5 cm hole, level with its centre
    scene: ../../scenes/robosoft2018.yaml   # (the tip reaches and squeezes through the hole
    robot: competition                      # in this slice: the speed limits must hold there)
    overrides: {duration_s: 10, robot.base.position_m.0: 2.6, robot.base.position_m.2: 0.025}
    metrics:
      - {name: slack_max_m, golden: 0.0003, tolerance: 0.01}
      - {name: max_growth_speed_mps, golden: 0.0826, tolerance: 0.01}

  - name: chavin_l1_canal         # archaeology preset into the duct mouth, the shipped operator
    scene: ../../scenes/chavin_location1.yaml
    robot: archaeology
    overrides: {duration_s: 10}
    metrics:
      - {name: slack_max_m, golden: 0, tolerance: 0.01}
      - {name: max_growth_speed_mps, golden: 0.1028, tolerance: 0.01}
      - {name: mean_growth_speed_mps, golden: 0.093, tolerance: 0.01}

  - name: chavin_l2_retract       # grow 8 s, then retract: the retraction rule must not kink it
    scene: ../../scenes/chavin_location2.yaml
    robot: archaeology
    teleop: teleop/grow_then_retract.yaml
    overrides: {duration_s: 14}
    metrics:
      - {name: slack_max_m, golden: 0, tolerance: 0.01}
      - {name: buckled, golden: false, tolerance: 0}
      - {name: max_growth_speed_mps, golden: 0.071, tolerance: 0.01}

  - name: chavin_l3_duct          # archaeology preset along the straight duct before the ramp
    scene: ../../scenes/chavin_location3.yaml
    robot: archaeology
    overrides: {duration_s: 10}
    metrics:
      - {name: slack_max_m, golden: 0, tolerance: 0.01}
      - {name: max_growth_speed_mps, golden: 0.071, tolerance: 0.01}
      - {name: mean_growth_speed_mps, golden: 0.0565, tolerance: 0.01}
