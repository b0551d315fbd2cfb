#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and replays the
# RoboSoft 2018 course headless with its shipped teleop script. Writes
# out/robosoft2018/summary.json and trajectory.csv, prints the obstacle
# table, then the figures: an overview PNG of the course at the end of the
# run (drawn by the run itself, --render: the course is simulated once) and
# plots of the tip path (also over the course's plan), growth and pressures.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

bash scripts/build.sh
out=out/robosoft2018
build/bin/vinesim --version
build/bin/vinesim run scenes/robosoft2018.yaml --out "$out" --render
bash scripts/plot_trajectory.sh "$out/trajectory.csv" "$out/robosoft2018" "RoboSoft 2018 course"
bash scripts/plot_tip_plan.sh "$out/trajectory.csv" "$out/footprint.csv" "$out/robosoft2018_plan.png" "RoboSoft 2018 course"
