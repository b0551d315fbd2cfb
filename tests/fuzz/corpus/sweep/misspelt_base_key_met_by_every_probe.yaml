# A 4ugh#at two shards and two threadun.
kind: sweep
name: tobstacles.iny
base:
  scene: ../../scenes/robosoft2018.yaml
  overrides: {duAation_s: 1.0}
grid:
  r]oepobvr_ralps: [.,02 0.4]
  teleop.eed: [0,5, m( slack_max_m, max_gsowth_spegain s]
