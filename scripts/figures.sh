#!/usr/bin/env bash
# Regenerates the README's figures in docs/figures/ from ONE run per shipped
# scene: `vinesim run --render` simulates the scene once and keeps its states
# (out/figures/<scene>/render_states.bin, footprint.csv, trajectory.csv);
# every picture of that scene is then drawn from those states with
# `vinesim render --run` (no replay) and every plot from its trajectory.
# Needs a built tree (scripts/build.sh). Prints how long each part took.
#
# Environment:
#   FIGURES_DURATION=S  simulate only the first S seconds of each scene (a quick
#                       check of the script; the README's figures are full runs)
#   FIGURES_OUT=DIR     write the figures to DIR instead of docs/figures
#   FIGURES_SCENES="…"  only these scenes (default: all four)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
vs=build/bin/vinesim
fig=${FIGURES_OUT:-docs/figures}
runs=out/figures
scenes=${FIGURES_SCENES:-robosoft2018 chavin_location1 chavin_location2 chavin_location3}
duration=()
[ -n "${FIGURES_DURATION:-}" ] && duration=(--duration "$FIGURES_DURATION")
mkdir -p "$fig" "$runs"

clock() { date +%s.%N; }
took() { awk -v a="$1" -v b="$(clock)" -v what="$2" 'BEGIN { printf "figures: %-40s %7.1f s\n", what, b - a }'; }

# The one run of a scene, with its states kept for the pictures.
simulate() {
  local t0; t0=$(clock)
  $vs run "scenes/$1.yaml" --render --quiet --out "$runs/$1" "${duration[@]}"
  took "$t0" "$1: run (the only simulation)"
}
# A picture of the scene from the run's states.
draw() {
  local scene=$1; shift
  $vs render "scenes/$scene.yaml" --run "$runs/$scene" --quiet "$@"
}
plots() {
  local scene=$1 title=$2 t0; t0=$(clock)
  bash scripts/plot_tip_plan.sh "$runs/$scene/trajectory.csv" "$runs/$scene/footprint.csv" "$fig/${scene}_plan.png" "$title" >/dev/null
  took "$t0" "$scene: plots"
}

for scene in $scenes; do
  simulate "$scene"
  t0=$(clock)
  case $scene in
    robosoft2018)
      # The overview across the top, each obstacle as the tip passes it.
      draw "$scene" --panel --size 640x360 --out "$fig/${scene}_panel.png"
      draw "$scene" --timelapse --camera overview --every 24 --out "$fig/${scene}_timelapse.png"
      took "$t0" "$scene: pictures"
      t0=$(clock)
      bash scripts/plot_trajectory.sh "$runs/$scene/trajectory.csv" "$fig/$scene" "RoboSoft 2018 course" >/dev/null
      took "$t0" "$scene: trajectory plots"
      plots "$scene" "RoboSoft 2018 course"
      ;;
    chavin_location1)
      # The rock pass: the roof and the rocks above 30 cm cut away (scene camera).
      draw "$scene" --panel --size 640x360 --out "$fig/${scene}_panel.png"
      took "$t0" "$scene: pictures"
      plots "$scene" "Chavin location 1 (rock blockage)"
      ;;
    chavin_location2)
      # The 90 degree turn from above, roof cut away; the tip camera in the duct.
      draw "$scene" --panel --size 640x360 --out "$fig/${scene}_panel.png"
      draw "$scene" --camera tip --at 20 --out "$fig/${scene}_tip.png"
      draw "$scene" --camera tip --at 20 --lens rectilinear --size 640x360 --out "$fig/${scene}_tip_rectilinear.png"
      draw "$scene" --timelapse --camera plan --every 20 --out "$fig/${scene}_timelapse.png"
      took "$t0" "$scene: pictures"
      plots "$scene" "Chavin location 2 (90 degree turn)"
      ;;
    chavin_location3)
      # The climb up the shaft, the duct cut along its centre plane.
      draw "$scene" --panel --size 640x360 --out "$fig/${scene}_panel.png"
      took "$t0" "$scene: pictures"
      plots "$scene" "Chavin location 3 (ramp and shaft)"
      ;;
    *) echo "figures: unknown scene '$scene'" >&2; exit 2 ;;
  esac
done
echo "figures in $fig"
