#!/bin/sh
# usage: kill_safety.sh VINESIM run|render WORKDIR ARGS...
# Kill safety of `vinesim run` and `vinesim render` (docs/outputs.md, "When a
# command is stopped"): starts `VINESIM COMMAND ARGS --out DIR` and stops it
#  1. with SIGKILL after a random 1-4 s (the delay is printed): every file
#     left is whole (check_outputs.py), the summary absent or complete;
#  2. with SIGTERM after 2 s, and 3. with SIGINT after 2 s: it exits 0 and
#     its summary.json / render.json says "incomplete": true.
# ARGS must make the command last longer than 4 s.
set -u
vinesim=$1; command=$2; work=$3; shift 3
args="$*"
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work"; mkdir -p "$work"
delay=$(awk 'BEGIN { srand(); printf "%.2f", 1 + 3 * rand() }')

# shellcheck disable=SC2086  # ARGS are words, split on purpose
stop_run() { sig=$1; when=$2; dir=$3; "$vinesim" "$command" $args --out "$dir" >"$dir.out" 2>"$dir.err" &
  pid=$!; sleep "$when"
  kill -0 "$pid" 2>/dev/null || fail "$command ended before SIG$sig at $when s: $(cat "$dir.err")"
  kill "-$sig" "$pid"; wait "$pid"; code=$?; }

echo "SIGKILL after $delay s"
stop_run KILL "$delay" "$work/killed"
[ "$code" -eq 137 ] || fail "SIGKILL: exit $code, expected 137"
python3 "$here/check_outputs.py" "$command" "$work/killed" || exit 1
for sig in TERM INT; do
  stop_run "$sig" 2 "$work/$sig"
  [ "$code" -eq 0 ] || fail "SIG$sig: exit $code, expected 0: $(cat "$work/$sig.err")"
  python3 "$here/check_outputs.py" "$command" "$work/$sig" --incomplete || exit 1
done
echo "ok: $command survives SIGKILL at $delay s, SIGTERM and SIGINT at 2 s"
