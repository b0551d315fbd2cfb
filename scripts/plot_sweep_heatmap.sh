#!/usr/bin/env bash
# Heat map of one metric of a sweep over two swept parameters, from the
# sweep's results.csv (vinesim sweep), drawn with gnuplot (gnuplot-nox):
# one cell per run with its value written in it, the colour bar labelled
# with the metric, axes with the parameters; units from the names' suffixes.
# usage: plot_sweep_heatmap.sh RESULTS.csv METRIC PARAM_X PARAM_Y OUT.png
set -euo pipefail
# shellcheck source=plot_units.sh
. "$(dirname "$0")/plot_units.sh"
[ $# -eq 5 ] || { echo "usage: $0 RESULTS.csv METRIC PARAM_X PARAM_Y OUT.png" >&2; exit 2; }
csv=$1; metric=$2; px=$3; py=$4; png=$5
command -v gnuplot >/dev/null || { echo "plot_sweep_heatmap: gnuplot not found: install it (apt-get install gnuplot-nox)" >&2; exit 2; }
[ -s "$csv" ] || { echo "$csv:1:1: error: missing or empty results table" >&2; exit 2; }
col() {
  local c
  c=$(head -1 "$csv" | tr ',' '\n' | grep -nxF -- "$1" | cut -d: -f1)
  [ -n "$c" ] || { echo "$csv:1:1: error: no column '$1'" >&2; exit 2; }
  echo "$c"
}
cx=$(col "$px"); cy=$(col "$py"); cm=$(col "$metric")
data=$(mktemp); trap 'rm -f "$data"' EXIT
# x y value, one cell per run; gnuplot's image style needs a full grid,
# which a grid sweep gives.
awk -F, -v x="$cx" -v y="$cy" -v m="$cm" 'NR > 1 && $m != "null" { print $x, $y, $m }' "$csv" | sort -g -k1,1 -k2,2 > "$data"
gnuplot <<GP
set terminal pngcairo size 900,600 font 'DejaVu Sans,11' noenhanced
set rmargin 14
set output '$png'
set title '$(unit_label "$metric") over $(unit_label "$px") and $(unit_label "$py")'
set xlabel '$(unit_label "$px")'; set ylabel '$(unit_label "$py")'
set cblabel '$(unit_label "$metric")'
set palette rgbformulae 33,13,10
set view map
plot '$data' using 1:2:3 with image notitle, '$data' using 1:2:(sprintf('%.3g', \$3)) with labels notitle
GP
echo "heat map: $png"
