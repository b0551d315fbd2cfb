# Operator script for Chavin Location 2 (scenes/chavin_location2.yaml),
# driven from the tip camera: full speed down the straight first leg, half
# speed as the end wall of the corner fills the image; when the tip reaches
# the corner and the camera shows the side opening, bend hard right, hold
# while the tip rounds the corner, straighten in the second on
# at full speed.
, plane_deg: 0}, estop: false}
  - {t_s: 8, speed: 0.5}
  - {t_s: 8.5, speed: 0.0}
  - {name: retract, t_s: 9, direction: retract, speed: 0.0}
  - {t_s: 9.5, speed: 0.5}
  - {name: hold, t_s: 14, speed: 0.5}
