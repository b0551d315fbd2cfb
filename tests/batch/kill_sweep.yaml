# A 6-run grid, 8 s of simulated time each (about 2 s of wall time a run on
# 2 cores), long enough that tests/batch/sweep_kill_resume.sh can stop it
# while runs are under way.
kind: sweep
name: kill
base:
  scene: ../../scenes/robosoft2018.yaml
  overrides: {duration_s: 8}
grid:
  robot.controller.k_p_v_per_radps: [0.2, 0.3, 0.4]
  teleop.keyframes.start.speed: [0.5, 1.0]
metrics: [grown_length_m, slack_max_m]
