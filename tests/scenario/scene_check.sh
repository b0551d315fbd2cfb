#!/bin/sh
# usage: scene_check.sh VINESIM SCENE DURATION_S WORKDIR CLAIM... [-- VINESIM_ARGS...]
# Scene validation (issue 5): runs SCENE once with its shipped teleop script
# (or the one given after --, e.g. --teleop FILE) for at most DURATION_S and
# checks claims of the paper on DIR/summary.json and DIR/trajectory.csv.
# Each CLAIM is "QUANTITY OP NUMBER" (OP one of >= <= > <); QUANTITY is
#   a numeric or boolean summary key      grown_length_m, buckled (true = 1)
#   tip_x | tip_y | tip_z                 tip_position_m at the end [m]
#   passed:OBSTACLE                       1 if that obstacle's pass gate was crossed
#   knocked_over:OBSTACLE, displaced:OBSTACLE   that obstacle's counts
#   goal_reached                          1 if the run ended with status goal_reached
#   buckled_fraction_after:T              fraction of trajectory rows with t_s >= T in the buckled state
#   length_lost_after:T                   everted length [m] at t_s = T less that at the end
#                                         (T: e.g. when the script has the motor retracting)
#   stalled_fraction_after:T              fraction of rows with t_s >= T whose spool turns slower than 0.01 rad/s
# Prints every measured value with its threshold; exits 1 if any claim fails.
vinesim=$1; scene=$2; duration=$3; dir=$4; shift 4
claims=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  claims="$claims$1
"
  shift
done
[ "$1" = "--" ] && shift
rm -rf "$dir"; mkdir -p "$dir" || exit 1
"$vinesim" run "$scene" --duration "$duration" --quiet --out "$dir" "$@" || { echo "vinesim run failed"; exit 1; }
CLAIMS="$claims" python3 - "$dir" <<'EOF'
import csv, json, os, sys

d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
print("status %s, sim %.1f s, wall %.1f s, grown %.3f m, tip [%.3f, %.3f, %.3f] m, buckled %s" % (
    s["status"], s["sim_time_s"], s["wall_time_s"], s["grown_length_m"], *s["tip_position_m"], s["buckled"]))
rows = None


def rows_after(t0):
    global rows
    if rows is None:
        rows = list(csv.DictReader(open(os.path.join(d, "trajectory.csv"))))
    after = [r for r in rows if float(r["t_s"]) >= t0]
    if not after:
        raise SystemExit("the run ended before t = %g s" % t0)
    return after


def value(q):
    if q in ("tip_x", "tip_y", "tip_z"):
        return s["tip_position_m"]["xyz".index(q[-1])]
    if q == "goal_reached":
        return 1.0 if s["status"] == "goal_reached" else 0.0
    if q.split(":", 1)[0] in ("passed", "knocked_over", "displaced"):
        field, name = q.split(":", 1)
        found = [o for o in s["obstacles"] if o["name"] == name]
        if not found:
            raise SystemExit("no obstacle %r in summary.json" % name)
        return float(found[0][field])
    if q.startswith("buckled_fraction_after:"):
        after = rows_after(float(q.split(":", 1)[1]))
        return sum(r["buckled"] == "1" for r in after) / len(after)
    if q.startswith("stalled_fraction_after:"):
        after = rows_after(float(q.split(":", 1)[1]))
        return sum(abs(float(r["motor_omega_radps"])) < 0.01 for r in after) / len(after)
    if q.startswith("length_lost_after:"):
        after = rows_after(float(q.split(":", 1)[1]))
        print("from t = %s s: length %.4f m, motor %s V, tail tension %s N; at the end: length %.4f m, motor %s V,"
              " tail tension %s N" % (after[0]["t_s"], float(after[0]["length_m"]), after[0]["motor_u_v"],
                                     after[0]["tail_tension_n"], float(after[-1]["length_m"]), after[-1]["motor_u_v"],
                                     after[-1]["tail_tension_n"]))
        return float(after[0]["length_m"]) - float(after[-1]["length_m"])
    v = s[q]
    return float(v) if not isinstance(v, bool) else (1.0 if v else 0.0)


ops = {">=": lambda a, b: a >= b, "<=": lambda a, b: a <= b, ">": lambda a, b: a > b, "<": lambda a, b: a < b}
ok = True
for line in os.environ["CLAIMS"].splitlines():
    if not line.strip():
        continue
    q, op, thr = line.split()
    v = value(q)
    good = ops[op](v, float(thr))
    ok = ok and good
    print("%-26s = %.4g (claim %s %s): %s" % (q, v, op, thr, "ok" if good else "FAILED"))
sys.exit(0 if ok else 1)
EOF
