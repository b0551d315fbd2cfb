#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and replays the
# RoboSoft 2018 course headless with its shipped teleop script. Writes
# out/robosoft2018/summary.json and trajectory.csv, prints the obstacle
# table, then the figures: an overview PNG of the course at the end of the
# run (drawn by the run itself, --render: the course is simulated once) and
# plots of the tip path (also over the course's plan), growth and pressures.
# Builds only the CLI, and prints how long each part took.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

# part NAME COMMAND...: runs COMMAND and records its wall time under NAME.
timings=()
part() {
  local name=$1 start=$SECONDS
  shift
  "$@"
  timings+=("$(printf '%-30s %5d s' "$name" $((SECONDS - start)))")
}
out=out/robosoft2018
part "install and build (the CLI)" env VINESIM_TARGETS=vinesim bash scripts/build.sh
build/bin/vinesim --version
part "replay and overview" build/bin/vinesim run scenes/robosoft2018.yaml --out "$out" --render
part "plots" bash -c 'bash scripts/plot_trajectory.sh "$1/trajectory.csv" "$1/robosoft2018" "RoboSoft 2018 course" &&
  bash scripts/plot_tip_plan.sh "$1/trajectory.csv" "$1/footprint.csv" "$1/robosoft2018_plan.png" "RoboSoft 2018 course"' _ "$out"
echo "main job, wall time per part:"
printf '  %s\n' "${timings[@]}"
