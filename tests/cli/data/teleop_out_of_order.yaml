# Keyframes out of order (tests/cli: teleop_keyframes_out_of_order).
kind: teleop
interpolation: hold
keyframes:
  - {t_s: 0, pressure: 1.0, speed: 0.7, direction: grow, bend: {angle_deg: 0, plane_deg: 0}, estop: false}
  - {t_s: 5, speed: 0.5}
  - {t_s: 3, speed: 0.2}
