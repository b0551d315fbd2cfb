# Operator script for Chavin Location 3 (scenes/chavin_location3.yaml),
# driven from the tip camera: half speed throughout (~5 cm/s, ~4 cm/s in
# the shaft). The joystick steers the tip toward what the camera shows
# (`aim`, docs/file-formats.md: bend = min(max_bend, gain x heading error),
# toward the point): along the level stretch at the ramp, up the ramp's
# centre line, then at a point on the shaft's axis 1.5 m above its mouth
# (duct centre line: level to x 0.65 m; ramp at 30 deg to the shaft mouth
# at (1.69, 0, 0.775) m; shaft 30 x 30 cm up to z 2.275 m). The turn into
# the shaft gets a larger cap (30 deg): the tip must turn 60 deg at the top
# of the ramp. Once the tip is in the shaft the operator lets the joystick
# go straight and the shaft's walls guide the tip up: holding a bend there
# would curl the body (the pouches bend the whole body, not only its tip)
# and the hunting of an aim costs pouch air the compressor must make up.
# Measured on the twin (t: tip world x, z): 24 s: 0.83, 0.12 (foot of the
# ramp); 36 s: 1.39, 0.44 (near its top); 45 s: 1.65, 0.73 (turning in);
# 51 s: 1.79, 0.96 (in the shaft); tip 1 m up the shaft (z 1.775 m, the
# scene's goal) at 68 s.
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
  - name: toward_ramp    # tip ~0.0 m, at the duct mouth: the ramp ahead
    t_s: 10
    aim: {point_m: [1.0, 0.0, 0.40], gain: 1.0, max_bend_deg: 10}
  - name: up_the_ramp    # tip ~0.8 m, at the foot of the ramp: along its centre line
    t_s: 24
    aim: {point_m: [1.45, 0.0, 0.63], gain: 1.0, max_bend_deg: 12}
  - name: shaft_ahead    # tip ~1.4 m, near the top: turn up into the shaft
    t_s: 38
    aim: {point_m: [1.69, 0.0, 2.3], gain: 1.0, max_bend_deg: 30}
  - name: in_shaft       # tip in the shaft (z ~1 m): straight, the walls guide it
    t_s: 52
    bend: {angle_deg: 0, plane_deg: 270}
  - name: stop           # ~4 m grown
    t_s: 86
    speed: 0.5
  - t_s: 88
    speed: 0.0
