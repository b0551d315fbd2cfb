#!/bin/sh
# usage: sweep_kill_resume.sh VINESIM SWEEP.yaml WORKDIR
# A stopped sweep resumes to the results of an uninterrupted one
# (docs/batch.md, "Resuming"): a reference sweep on one thread; then the
# same sweep on two threads stopped with SIGTERM after 1.5 s (it must exit 0,
# say it was interrupted and leave results.json marked incomplete), resumed
# and stopped with SIGKILL after a random 0.5-2 s, and resumed to the end.
# The final results.csv and results.json must equal the reference's byte
# for byte.
set -u
vinesim=$1; sweep=$2; work=$3
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work"; mkdir -p "$work"
"$vinesim" sweep "$sweep" --out "$work/ref" --jobs 1 --quiet || fail "reference sweep exit $?"

"$vinesim" sweep "$sweep" --out "$work/k" --jobs 2 --quiet 2>"$work/term.err" &
pid=$!
sleep 1.5
kill -0 "$pid" 2>/dev/null || fail "the sweep ended before SIGTERM at 1.5 s"
kill -TERM "$pid"; wait "$pid"; code=$?
[ "$code" -eq 0 ] || fail "SIGTERM: exit $code, expected 0"
grep -q "interrupted" "$work/term.err" || fail "SIGTERM: no 'interrupted' line: $(cat "$work/term.err")"
grep -q '"incomplete": true' "$work/k/results.json" || fail "SIGTERM: results.json not marked incomplete"

delay=$(awk 'BEGIN { srand(); printf "%.2f", 0.5 + 1.5 * rand() }')
echo "SIGKILL after $delay s"
"$vinesim" sweep "$sweep" --out "$work/k" --jobs 2 --quiet &
pid=$!
sleep "$delay"
kill -KILL "$pid" 2>/dev/null; wait "$pid"

"$vinesim" sweep "$sweep" --out "$work/k" --jobs 2 --quiet || fail "final resume exit $?"
cmp "$work/ref/results.csv" "$work/k/results.csv" || fail "results.csv differs from the uninterrupted sweep"
cmp "$work/ref/results.json" "$work/k/results.json" || fail "results.json differs from the uninterrupted sweep"
echo "ok: stopped by SIGTERM and SIGKILL, resumed to the uninterrupted results"
