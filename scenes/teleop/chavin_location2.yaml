# Operator script for Chavin Location 2 (scenes/chavin_location2.yaml),
# driven from the tip camera: full speed down the straight first leg, half
# speed as the end wall of the corner fills the image; when the tip reaches
# the corner and the camera shows the side opening, bend hard right, hold
# while the tip rounds the corner, straighten in the second leg and grow on
# at full speed.
# Plane angles as measured on the twin (270 up, 90 down, 0 left, 180 right).
# Measured on the twin: speed 1.0 grows ~10 cm/s (the paper's maximum
# observed growth speed), speed 0.5 ~5 cm/s. The corner is ~3.25 m from the
# base (grown length).
# Measured: the bend coils the free body in the first leg (summed joint
# angles ~6 rad) and the tip waits near the corner; once straightened it slides
# along the end wall into the second leg. A 60 deg bend sent it into the
# left-hand corner instead (stuck there), 45 deg rounds the corner.
kind: teleop
name: chavin_l2_operator
interpolation: linear

keyframes:
  - name: start
    t_s: 0
    pressure: 1.0        # 21 kPa
    speed: 1.0
    direction: grow
    bend: {angle_deg: 0, plane_deg: 180}
    estop: false
  - name: corner_ahead   # tip ~2 m: slow down
    t_s: 19
    speed: 1.0
  - t_s: 21
    speed: 0.5
  - name: at_corner      # tip ~3 m, the end wall close ahead: bend right toward the opening
    t_s: 39
    bend: {angle_deg: 0, plane_deg: 180}
  - t_s: 43
    bend: {angle_deg: 45, plane_deg: 180}
  - name: round_corner   # hold while the tip goes round
    t_s: 53
    bend: {angle_deg: 45, plane_deg: 180}
  - t_s: 57
    bend: {angle_deg: 0, plane_deg: 180}
  - name: second_leg     # straight second leg: full speed
    t_s: 60
    speed: 0.5
  - t_s: 62
    speed: 1.0
  - name: stop           # ~5.4 m grown
    t_s: 88
    speed: 1.0
  - t_s: 90
    speed: 0.0
