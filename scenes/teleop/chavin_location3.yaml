# Operator script for Chavin Location 3 (scenes/chavin_location3.yaml),
# driven from the tip camera: grow at half speed along the level stretch
# and let the ramp's floor lift the tip (no steering needed there); when the
# camera shows the top of the ramp and the shaft opening above it, steer up
# hard toward the opening, hold while the tip turns into the shaft, then
# straighten and grow on up the shaft (its walls guide the tip).
# Plane angles as measured on the twin (270 up, 90 down, 0 left, 180 right).
# At speed 0.5 the tip advances ~5 cm/s; the ramp starts ~1.25 m and the
# shaft ~2.45 m from the base (grown length).
kind: teleop
name: chavin_l3_operator
interpolation: linear

keyframes:
  - name: start
    t_s: 0
    pressure: 1.0        # 21 kPa
    speed: 0.5
    direction: grow
    bend: {angle_deg: 0, plane_deg: 270}
    estop: false
  - name: shaft_ahead    # tip ~2.15 m, near the top of the ramp: steer up toward the shaft
    t_s: 36
    bend: {angle_deg: 0, plane_deg: 270}
  - t_s: 39
    bend: {angle_deg: 50, plane_deg: 270}
  - name: in_shaft       # hold while the tip turns into the shaft
    t_s: 50
    bend: {angle_deg: 50, plane_deg: 270}
  - name: climb          # straighten: the shaft walls guide the tip up
    t_s: 54
    bend: {angle_deg: 0, plane_deg: 270}
  - name: stop           # ~4.2 m grown
    t_s: 86
    speed: 0.5
  - t_s: 88
    speed: 0.0
