#!/bin/sh
# usage: diverged_run.sh VINESIM WORKDIR REASON ARGS...
# The divergence path (SPEC exit code 3, docs/outputs.md): `VINESIM run ARGS
# --out WORKDIR` must exit 3, say on stderr that it diverged, and leave
#  * summary.json complete, with status "diverged" and a "divergence" that
#    contains REASON;
#  * trajectory.csv whole and every value finite (a diverged step is not
#    logged), its last row at or before the time the run stopped.
set -u
vinesim=$1; work=$2; reason=$3; shift 3
rm -rf "$work"
"$vinesim" run "$@" --quiet --out "$work" 2>"$work.err"
code=$?
[ "$code" -eq 3 ] || { echo "FAIL: exit $code, expected 3"; cat "$work.err"; exit 1; }
grep -q "diverged at t = " "$work.err" || { echo "FAIL: stderr does not say it diverged"; cat "$work.err"; exit 1; }
python3 - "$work" "$reason" <<'PY'
import csv, json, math, os, sys
d, reason = sys.argv[1], sys.argv[2]
s = json.load(open(os.path.join(d, "summary.json")))
assert s["status"] == "diverged", s["status"]
assert reason in s.get("divergence", ""), "divergence %r lacks %r" % (s.get("divergence"), reason)
rows = list(csv.DictReader(open(os.path.join(d, "trajectory.csv"))))
assert rows, "trajectory.csv has no rows"
for r in rows:
    for k, v in r.items():
        assert math.isfinite(float(v)), "%s = %s at t = %s" % (k, v, r["t_s"])
last = float(rows[-1]["t_s"])
assert last <= s["sim_time_s"], "a row (t = %g) after the run stopped (t = %g)" % (last, s["sim_time_s"])
print("ok: diverged at t = %g s (%s); %d finite rows, the last at t = %g s" % (s["sim_time_s"], s["divergence"], len(rows), last))
PY
