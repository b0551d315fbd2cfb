"""Checks what a vinesim command left in a directory after it was stopped
(tests/cli/kill_safety.sh): every file must be whole.

usage: check_outputs.py run DIR [--incomplete]   trajectory.csv parses to its
           last row (every row has the header's fields, all finite numbers);
           summary.json is absent, or complete (the SPEC's keys), and with
           --incomplete it must exist and say "incomplete": true
       check_outputs.py render DIR [--incomplete]  every frame_*.png is a whole
           PNG; render.json, when present (it must with --incomplete), lists
           exactly the frames on disk and says whether the render is incomplete
"""
import json, math, os, sys

SUMMARY_KEYS = ["vinesim_version", "scene", "robot", "status", "sim_time_s", "wall_time_s", "real_time_factor",
                "steps", "links", "grown_length_m", "tip_position_m", "max_growth_speed_mps",
                "mean_growth_speed_mps", "slack_max_m", "buckled", "obstacles", "score", "state_hash"]


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def check_run(d, incomplete):
    traj = os.path.join(d, "trajectory.csv")
    rows = 0
    if os.path.exists(traj):
        with open(traj, "rb") as f:
            data = f.read()
        if data and not data.endswith(b"\n"):
            fail("trajectory.csv ends inside a row")
        lines = data.decode().splitlines()
        if lines:
            width = len(lines[0].split(","))
            for n, line in enumerate(lines[1:], start=2):
                fields = line.split(",")
                if len(fields) != width:
                    fail("trajectory.csv line %d has %d fields, the header %d" % (n, len(fields), width))
                for v in fields:
                    if not math.isfinite(float(v)):
                        fail("trajectory.csv line %d has a non-finite value" % n)
            rows = len(lines) - 1
    summary = os.path.join(d, "summary.json")
    if os.path.exists(summary):
        with open(summary) as f:
            s = json.load(f)  # a half-written file raises here
        missing = [k for k in SUMMARY_KEYS if k not in s]
        if missing:
            fail("summary.json lacks " + ", ".join(missing))
        if incomplete and s.get("incomplete") is not True:
            fail("summary.json does not say incomplete: true")
        state = "incomplete" if s.get("incomplete") else "complete"
    elif incomplete:
        fail("no summary.json after an interrupt")
    else:
        state = "absent"
    print("ok: trajectory.csv %d whole rows, summary.json %s" % (rows, state))


def whole_png(path):
    with open(path, "rb") as f:
        data = f.read()
    return data.startswith(b"\x89PNG\r\n\x1a\n") and data[-8:-4] == b"IEND"


def check_render(d, incomplete):
    frames = sorted(f for f in os.listdir(d) if f.startswith("frame_") and f.endswith(".png"))
    for f in frames:
        if not whole_png(os.path.join(d, f)):
            fail(f + " is not a whole PNG")
    manifest = os.path.join(d, "render.json")
    if os.path.exists(manifest):
        with open(manifest) as f:
            m = json.load(f)
        listed = sorted(e["file"] for e in m["frames"])
        if listed != frames or m["frames_written"] != len(frames):
            fail("render.json lists %d frames, %d on disk" % (len(listed), len(frames)))
        if incomplete and m.get("incomplete") is not True:
            fail("render.json does not say incomplete: true")
        state = "incomplete" if m["incomplete"] else "complete"
    elif incomplete:
        fail("no render.json after an interrupt")
    else:
        state = "absent"
    print("ok: %d whole frames, render.json %s" % (len(frames), state))


if __name__ == "__main__":
    kind, d = sys.argv[1], sys.argv[2]
    incomplete = "--incomplete" in sys.argv[3:]
    {"run": check_run, "render": check_render}[kind](d, incomplete)
