# The RoboSoft 2018 course, driven the way the competition operator drove it:
# with line of sight of the tip (paper), steering toward the next opening and
# growing. Each `aim` is that operator: the joystick bends toward the point in
# proportion to the tip's heading error (gain, rad of joystick bend per rad of
# error), never beyond max_bend (docs/file-formats.md). Times are when the
# operator turns to the next target; the tip runs at ~6.5 cm/s.
kind: teleop
name: robosoft2018_operator
interpolation: linear

keyframes:
  - name: start
    t_s: 0
    pressure: 0.9          # ~12.6 kPa of the 14 kPa maximum
    speed: 0.7
    direction: grow
    bend: {angle_deg: 0, plane_deg: 270}
    estop: false
  - name: aim_aperture     # tip ~2.2 m: line up with the 4.5 cm hole
    t_s: 28
    aim: {point_m: [3.0, 0.0, 0.025], gain: 1.5, max_bend_deg: 10}
  - name: through_aperture # tip at the panel: keep the line, full pressure to squeeze
    t_s: 41
    pressure: 0.9
    aim: {point_m: [4.0, 0.0, 0.04], gain: 1.5, max_bend_deg: 10}
  - t_s: 43
    pressure: 1.0
  - name: climb            # tip ~4 m: up over the two 5 cm steps to the landing
    t_s: 54
    aim: {point_m: [5.3, 0.0, 0.16], gain: 0.8, max_bend_deg: 12}
  - name: landing          # along the landing, 10 cm up
    t_s: 62
    aim: {point_m: [6.0, 0.0, 0.13], gain: 0.8, max_bend_deg: 12}
  - name: descend          # down the two steps to the floor
    t_s: 72
    aim: {point_m: [6.9, 0.0, 0.03], gain: 0.8, max_bend_deg: 12}
  - name: aim_gap          # tip ~6.4 m: the gap at y = +0.1 m between the cylinders
    t_s: 88
    aim: {point_m: [7.2, 0.1, 0.03], gain: 1.0, max_bend_deg: 10}
  - name: through_gap
    t_s: 100
    aim: {point_m: [8.6, 0.1, 0.03], gain: 1.0, max_bend_deg: 10}
  - name: finish_line      # toward the 9.5 m line
    t_s: 118
    aim: {point_m: [9.8, 0.0, 0.03], gain: 1.0, max_bend_deg: 10}
  - t_s: 150
    speed: 0.7
  - name: stop
    t_s: 152
    speed: 0.0
