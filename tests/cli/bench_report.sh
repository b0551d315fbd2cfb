#!/bin/sh
# usage: bench_report.sh VINESIM SCENE WORKDIR SCHEMA OUTPUTS_MD [FIXTURE.json...]
# `vinesim bench` end to end on 1 s of SCENE, two repeats:
#  * it prints the state_hash that `vinesim run` (no profiler) gives for the same second, for both repeats;
#  * its --json report, and the fixtures, validate against the documented schema (check_bench_report.py);
#  * the cost plot is drawn when gnuplot is installed;
#  * --compare of the report with itself gives ratios of exactly 1.
vinesim=$1; scene=$2; dir=$3; schema=$4; outputs=$5; shift 5
here=$(dirname "$0")
rm -rf "$dir"; mkdir -p "$dir" || exit 1
"$vinesim" run "$scene" --duration 1 --quiet --out "$dir/run" || { echo "run failed"; exit 1; }
run_hash=$(sed -n 's/.*"state_hash": *"\([0-9a-f]*\)".*/\1/p' "$dir/run/summary.json")
"$vinesim" bench "$scene" --duration 1 --repeat 2 --json "$dir/bench.json" --plot "$dir/bench.png" > "$dir/bench.txt" \
  || { echo "bench failed"; cat "$dir/bench.txt"; exit 1; }
cat "$dir/bench.txt"
grep -q "state_hash $run_hash (the same in every repeat)" "$dir/bench.txt" \
  || { echo "bench's state_hash is not run's $run_hash"; exit 1; }
python3 "$here/check_bench_report.py" "$schema" "$outputs" "$dir/bench.json" "$@" || exit 1
if command -v gnuplot >/dev/null; then
  [ -s "$dir/bench.png" ] || { echo "no plot"; exit 1; }
fi
"$vinesim" bench --compare "$dir/bench.json" "$dir/bench.json" > "$dir/compare.txt" || { echo "compare failed"; exit 1; }
if grep -E '^(real-time|step \[s\])' "$dir/compare.txt" | grep -v -q ' 1\.000 *1\.000$'; then
  echo "a report compared with itself gave a ratio other than 1:"; cat "$dir/compare.txt"; exit 1
fi
exit 0
