# Constant controls for 30 s: the teleop that Simulation.set_operator with the
# same controls must reproduce bit for bit.
kind: teleop
name: constant
interpolation: hold
keyframes:
  - {t_s: 0, pressure: 0.8, speed: 0.6, direction: grow, bend: {angle_rad: 0.35, plane_rad: 0.0}, estop: false}
