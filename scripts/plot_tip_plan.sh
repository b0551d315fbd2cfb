#!/usr/bin/env bash
# Plan view of a run's tip path over the scene's footprint, with gnuplot
# (gnuplot-nox): the obstacles' outlines (footprint.csv, written by
# `vinesim run --render`) in grey, the tip path coloured by time with a
# labelled colour bar, start and end marked. Axes in metres, to scale.
# usage: plot_tip_plan.sh TRAJECTORY.csv FOOTPRINT.csv OUT.png [TITLE]
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 TRAJECTORY.csv FOOTPRINT.csv OUT.png [TITLE]" >&2; exit 2; }
csv=$1; footprint=$2; png=$3; title=${4:-tip path}
command -v gnuplot >/dev/null || { echo "plot_tip_plan: gnuplot not found: install it (apt-get install gnuplot-nox)" >&2; exit 2; }
[ -s "$csv" ] || { echo "$csv:1:1: error: missing or empty trajectory" >&2; exit 2; }
[ -f "$footprint" ] || { echo "$footprint:1:1: error: missing footprint (run the scene with vinesim run --render)" >&2; exit 2; }
col() {
  local c
  c=$(head -1 "$csv" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1)
  [ -n "$c" ] || { echo "$csv:1:1: error: no column '$1'" >&2; exit 2; }
  echo "$c"
}
t=$(col t_s); x=$(col tip_x_m); y=$(col tip_y_m)
# The extent of both, for a canvas of the plan's aspect (to scale, 0.25 m margin).
read -r x0 x1 y0 y1 < <(awk -F, -v cx="$x" -v cy="$y" '
  function grow(px, py) { if (!n++) { a = b = px; c = d = py } if (px < a) a = px; if (px > b) b = px; if (py < c) c = py; if (py > d) d = py }
  FNR == 1 && FILENAME == ARGV[1] { next }
  FILENAME == ARGV[1] { grow($cx, $cy); next }
  /^#/ || NF < 2 { next }
  { grow($1, $2) }
  END { printf "%.3f %.3f %.3f %.3f\n", a - 0.25, b + 0.25, c - 0.25, d + 0.25 }' "$csv" "$footprint")
height=$(awk -v x0="$x0" -v x1="$x1" -v y0="$y0" -v y1="$y1" 'BEGIN {
  h = int(1200 * (y1 - y0) / (x1 - x0)) + 160; if (h < 360) h = 360; if (h > 1100) h = 1100; print h }')
gnuplot <<GP
set datafile separator ','
set terminal pngcairo size 1200,${height} font 'DejaVu Sans,11' noenhanced
set output '${png}'
set title '${title}: tip path over the scene (plan view)'
set xlabel 'x [m]'; set ylabel 'y [m]'
set size ratio -1
set xrange [${x0}:${x1}]; set yrange [${y0}:${y1}]
set grid
set palette defined (0 '#2c7bb6', 0.5 '#ffffbf', 1 '#d7191c')
set cblabel 't [s]'
set key outside right top
plot '${footprint}' using 1:2 with filledcurves closed fillcolor rgb '#d9d9d9' fs solid 0.6 border lc rgb '#707070' title 'obstacles', \
     '${csv}' every ::1 using ${x}:${y}:${t} with lines lw 2.5 lc palette title 'tip', \
     '${csv}' every ::1::1 using ${x}:${y} with points pt 7 ps 1.5 lc rgb 'black' title 'start', \
     '< tail -n 1 ${csv}' using ${x}:${y} with points pt 9 ps 1.8 lc rgb 'black' title 'end'
GP
echo "plan view: $png"
