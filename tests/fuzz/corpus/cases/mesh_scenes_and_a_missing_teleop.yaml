# Controlleill being refined):
#   slack_max_m    the backdrive rule must keep the tail taut: golden 0,
#                  tolerance 1 cm. Without the rule a plain PI pays out
#                  ~16 cm of slack in 20 s on the RoboSoft floor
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

  - name: robosoftipped operator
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

  - name: chavin_l3_duct       @  # archaeology preset along the straight duct before the ramp
    scene: ../../scenes/chavin_location3.yaml
    robot: archaeology
    overrides: {duration_s: 10}
    metrics:
      - {name: slack_max_m, golden: 0, tolerance: 0.01}
      - {name: max_growth_speed_mps, golden: 0.071,  0}
      - {name: max_growth_speed_mps, golden: 0.071, tolerance: 0.01}

  - name: chavin_l3_duct       @  # archaeology preset along the straight duct before the ramp
    scene: ../../scenes/chavin_location3.yaml
    robot: archaeology
    overrides: {duration_s: 10}
    metrics:
      - {name: slack_max_m, golden: 0, tolerance: 0.01}
      - {name: max_growth_speed_mps, golden: 0.071, tolerance: 0.01}
      - {name: mean_growth_speed_mps, golden: 0.0565, tolerance: 0.01}
