"""Replays the RoboSoft 2018 course with its shipped operator script and plots the tip's path.

The scene and script are the CLI's (`vinesim run scenes/robosoft2018.yaml`): the same run, its
tip sampled from Python every 0.1 s. The plot shows the path from above and from the side (the
stairs), with the moment each obstacle was passed. Writes a PNG; prints the summary's outcome.

    PYTHONPATH=build/python python3 examples/robosoft_tip_path.py --out out/robosoft_tip_path.png
    PYTHONPATH=build/python python3 examples/robosoft_tip_path.py --duration 20   # the first 20 s
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # headless: a file, no window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import vinesim  # noqa: E402

COURSE = pathlib.Path(__file__).resolve().parent.parent / "scenes" / "robosoft2018.yaml"


def replay(duration_s=None, sample_s=0.1):
    """Runs the course; returns times [s], tip positions (K, 3) [m] and the summary dict."""
    sim = vinesim.Simulation(vinesim.load_scene(str(COURSE)), duration_s=duration_s)
    every = max(1, round(sample_s / sim.physics_step_s))
    times, tips = [sim.time_s], [sim.tip()]
    while sim.step(every) == "running":
        times.append(sim.time_s)
        tips.append(sim.tip())
    times.append(sim.time_s)
    tips.append(sim.tip())
    return np.array(times), np.array(tips), sim.summary()


def plot(times, tips, summary, out):
    fig, (top, side) = plt.subplots(2, 1, figsize=(9, 5), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    top.plot(tips[:, 0], tips[:, 1], color="tab:green", label="tip")
    side.plot(tips[:, 0], tips[:, 2] * 100.0, color="tab:green")
    for obstacle in summary["obstacles"]:
        if obstacle["passed"]:
            k = int(np.searchsorted(times, obstacle["time_s"]))
            k = min(k, len(times) - 1)
            top.plot(tips[k, 0], tips[k, 1], "o", color="tab:red")
            top.annotate(f"{obstacle['name']}\n{obstacle['time_s']:.0f} s", (tips[k, 0], tips[k, 1]),
                         textcoords="offset points", xytext=(4, 6), fontsize=8)
    top.set_ylabel("y [m]")
    top.set_title(f"RoboSoft 2018 course: {summary['status']} after {summary['sim_time_s']:.1f} s, "
                  f"grown {summary['grown_length_m']:.2f} m")
    top.legend(loc="upper left")
    top.grid(True, alpha=0.3)
    side.set_xlabel("x along the course [m]")
    side.set_ylabel("tip height [cm]")
    side.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=None, help="simulated seconds (default: the whole run)")
    parser.add_argument("--out", default="out/robosoft_tip_path.png", help="the plot (PNG)")
    args = parser.parse_args(argv)
    times, tips, summary = replay(args.duration)
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    plot(times, tips, summary, out)
    passed = [o["name"] for o in summary["obstacles"] if o["passed"]]
    print(f"{summary['status']} at t = {summary['sim_time_s']:.1f} s, tip at x = {tips[-1, 0]:.2f} m, "
          f"passed: {', '.join(passed) or 'none'}; plot: {out}")
    return times, tips, summary


if __name__ == "__main__":
    main()
