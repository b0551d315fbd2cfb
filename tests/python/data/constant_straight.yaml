# Full pressure, growing straight ahead.
kind: teleop
name: constant_straight
interpolation: hold
keyframes:
  - {t_s: 0, pressure: 1.0, speed: 0.8, direction: grow, bend: {angle_deg: 0, plane_deg: 0}, estop: false}
