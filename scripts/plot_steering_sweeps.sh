#!/usr/bin/env bash
# The steered-length sweeps of tests/body_sim/steerable_length_test.cpp as a table and a plot (after a build):
#   bash scripts/plot_steering_sweeps.sh [OUT_DIR]
# runs the three sweep tests (actuator pressure, floor friction, weight per length; about 2 minutes), keeps each
# case's Bullet result next to the same law's quasi-static state and the closed form, and writes
# OUT_DIR/steering_sweeps.csv and OUT_DIR/steering_sweeps.png (default OUT_DIR: docs/design). Exit status: the tests'.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/docs/design}
bin=$root/build/bin/test_body_sim
[ -x "$bin" ] || { echo "$bin not built (bash scripts/build.sh)" >&2; exit 2; }
mkdir -p "$out"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
"$bin" --gtest_filter='SteerableLength.SquareRootOfActuatorMoment:SteerableLength.InverseSquareRootOf*' >"$log" || status=$?
csv=$out/steering_sweeps.csv
# One row per case: which sweep, its inputs, then measured and same-law values (lengths [m]).
awk '
  /^\[ RUN/ { sweep = ($4 ~ /Actuator/) ? "p_a" : ($4 ~ /Friction/) ? "mu" : "w" }
  /^L = / {
    gsub(/[(),;|<=]/, " ")
    for (i = 1; i <= NF; ++i) {
      if ($i == "p_a") p = $(i + 1); if ($i == "mu") mu = $(i + 1); if ($i == "w") w = $(i + 1)
      if ($i == "lateral") { tip = $(i + 1); tip_law = $(i + 5) }
      if ($i == "steered") { st = $(i + 1); st_law = $(i + 5) }
      if ($i == "bent") { bent = $(i + 1); bent_law = $(i + 5); sb = $(i + 9) }
    }
    print sweep "," p "," mu "," w "," bent "," bent_law "," sb "," st "," st_law "," tip "," tip_law
  }' "$log" > "$csv.rows"
{
  echo "sweep,p_a_pa,mu,w_npm,bent_m,bent_same_law_m,closed_form_s_b_m,moved_m,moved_same_law_m,tip_lateral_m,tip_lateral_same_law_m"
  cat "$csv.rows"
} > "$csv"
rm -f "$csv.rows"
gnuplot <<EOF
set terminal pngcairo size 1500,480 font ",11"
set output "$out/steering_sweeps.png"
set datafile separator ","
set multiplot layout 1,3 title "Steered length on flat ground, one actuator, 4 m body (Bullet: points; lines: the same law)"
set logscale xy
set key top left
set grid
set ylabel "length from the tip [m]"
set xlabel "actuator pressure p_a [Pa]"
plot "$csv" using (strcol(1) eq "p_a" ? \$2 : NaN):5 with points pt 7 title "bent, Bullet", \
     "" using (strcol(1) eq "p_a" ? \$2 : NaN):6 with lines title "bent, same law", \
     "" using (strcol(1) eq "p_a" ? \$2 : NaN):7 with lines dt 2 title "closed form s_b", \
     "" using (strcol(1) eq "p_a" ? \$2 : NaN):8 with points pt 5 title "moved > 10 %, Bullet", \
     "" using (strcol(1) eq "p_a" ? \$2 : NaN):9 with lines title "moved > 10 %, same law"
# The other two panels: the same curves against mu (column 3) and w (column 4).
array sweeps[2] = ["mu", "w"]
array labels[2] = ["floor friction mu [-]", "weight per length w [N/m]"]
do for [k = 1:2] {
  set xlabel labels[k]
  col = k + 2
  plot for [y in "5 8"] "$csv" using (strcol(1) eq sweeps[k] ? column(col) : NaN):(column(int(y))) \
         with points lt (int(y) - 4) pt (y eq "5" ? 7 : 5) notitle, \
       for [y in "6 9"] "$csv" using (strcol(1) eq sweeps[k] ? column(col) : NaN):(column(int(y))) \
         with lines lt (int(y) - 4) notitle, \
       "$csv" using (strcol(1) eq sweeps[k] ? column(col) : NaN):7 with lines lt 3 dt 2 notitle
}
unset multiplot
EOF
echo "wrote $csv and $out/steering_sweeps.png"
exit "$status"
