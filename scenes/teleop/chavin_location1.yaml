# Operator script for Chavin Location 1 (scenes/chavin_location1.yaml),
# driven from the tip camera the way an operator would: full pressure
# throughout; full speed along the empty canal and duct; half speed at the
# rock pile, steering up toward the opening the camera shows above the pile
# and holding it while the tip climbs; straighten once the tip runs under the
# ceiling; full speed again on the clear floor beyond, on to ~6 m.
# Plane angles as measured on the twin (270 up, 90 down, 0 left, 180 right).
# Measured on the twin: speed 1.0 grows ~10 cm/s (the paper's maximum
# observed growth speed), speed 0.5 ~5 cm/s. The foot of the pile is ~1.65 m
# from the base, its far end ~3.1 m (grown length along the passage).
kind: teleop
name: chavin_l1_operator
interpolation: linear

keyframes:
  - name: start
    t_s: 0
    pressure: 1.0        # 21 kPa
    speed: 1.0
    direction: grow
    bend: {angle_deg: 0, plane_deg: 270}
    estop: false
  - name: rocks_ahead    # tip ~1.2 m: the pile fills the camera image; slow down
    t_s: 11
    speed: 1.0
  - t_s: 13
    speed: 0.5
  - name: aim_up         # tip at the foot of the pile (~1.6 m): steer up toward the opening
    t_s: 20
    bend: {angle_deg: 0, plane_deg: 270}
  - t_s: 23
    bend: {angle_deg: 20, plane_deg: 270}
  - name: climb          # hold while the tip climbs the pile
    t_s: 32
    bend: {angle_deg: 20, plane_deg: 270}
  - name: under_ceiling  # tip under the ceiling (~2.3 m): straighten
    t_s: 38
    bend: {angle_deg: 0, plane_deg: 270}
  - name: past_pile      # tip over the far end of the pile (~3.2 m): full speed on the floor beyond
    t_s: 48
    speed: 0.5
  - t_s: 50
    speed: 1.0
  - name: stop           # ~6.3 m grown
    t_s: 96
    speed: 1.0
  - t_s: 98
    speed: 0.0
