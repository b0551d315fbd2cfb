# Chavin Location 2, then an attempt to retract: the operator drives as in
# chavin_location2.yaml round the corner, stops ~1.5 m into the second leg
# (~4.6 m grown), flips the direction switch to retract and pushes the speed
# slider up, running the motor in the retraction direction. The paper
# reports that the body buckled instead of inverting, so the robot had to be
# pulled back from the base (Coad et al., "Vine Robots", challenges).
kind: teleop
name: chavin_l2_retract
interpolation: linear

keyframes:
  - name: start
    t_s: 0
    pressure: 1.0        # 21 kPa
    speed: 1.0
    direction: grow
    bend: {angle_deg: 0, plane_deg: 180}
    estop: false
  - t_s: 19
    speed: 1.0
  - t_s: 21
    speed: 0.5
  - t_s: 39
    bend: {angle_deg: 0, plane_deg: 180}
  - t_s: 43
    bend: {angle_deg: 45, plane_deg: 180}
  - t_s: 53
    bend: {angle_deg: 45, plane_deg: 180}
  - t_s: 57
    bend: {angle_deg: 0, plane_deg: 180}
  - t_s: 60
    speed: 0.5
  - t_s: 62
    speed: 1.0
  - name: stop           # ~4.6 m grown, tip ~1.5 m into the second leg
    t_s: 76
    speed: 1.0
  - t_s: 78
    speed: 0.0
  - name: retract        # direction switch to retract, slider up again
    t_s: 80
    direction: retract
    speed: 0.0
  - t_s: 82
    speed: 0.5
  - name: stop_retract   # 10 s at half speed: inverting, that would take back ~0.5 m
    t_s: 92
    speed: 0.5
  - t_s: 93
    speed: 0.0
