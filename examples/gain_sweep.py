"""A gain sweep in Python: the growth speed loop's proportional gain k_p on the RoboSoft start.

The operator holds the slider at 20 % (2 cm/s) while the knob's pressure would evert the body
faster, so the motor brakes the tail and the PI loop's gain decides how closely the growth follows
the slider. vinesim.grid builds the runs (the same overrides a sweep file's `grid` would),
vinesim.sweep runs them on a thread pool over the CLI's batch machinery, and the table gives, per
gain, how far the tip ran ahead of the slider (overshoot), the RMS speed error, the tail's slack
and the length grown. (At a fast slider the body is pressure-limited, the backdrive rule leaves
the motor free and the gain changes nothing.)

    PYTHONPATH=build/python python3 examples/gain_sweep.py --gains 0.1 0.25 0.5 1.0 --duration 10
"""

import argparse
import pathlib

import vinesim

COURSE = pathlib.Path(__file__).resolve().parent.parent / "scenes" / "robosoft2018.yaml"
GAIN = "robot.controller.k_p_v_per_radps"
METRICS = ["growth_speed_rms_error_mps", "growth_overshoot_max_mps", "slack_max_m", "grown_length_m"]
SLOW_SLIDER = {"teleop.keyframes.start.speed": 0.2}  # fraction of the slider's travel


def sweep(gains, duration_s=10.0, jobs=None):
    """One run per gain [V/(rad/s)], duration_s [s] each; returns the results rows as dicts."""
    runs = vinesim.grid(str(COURSE), {GAIN: list(gains)}, name="k_p",
                        overrides={"duration_s": duration_s, **SLOW_SLIDER})
    table = vinesim.sweep(runs=runs, metrics=METRICS, jobs=jobs)
    return table.to_dict("records") if hasattr(table, "to_dict") else table


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--gains", type=float, nargs="+", default=[0.1, 0.25, 0.5, 1.0], help="k_p [V/(rad/s)]")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated seconds per run")
    parser.add_argument("--jobs", type=int, default=None, help="threads (default: one per core)")
    args = parser.parse_args(argv)
    rows = sweep(args.gains, args.duration, args.jobs)
    print(f"{'k_p':>6}  {'status':<8} {'rms err cm/s':>12} {'overshoot cm/s':>14} {'slack cm':>8} {'grown m':>8}")
    for row in rows:
        print(f"{float(row[GAIN]):>6.3g}  {row['status']:<8} {row['growth_speed_rms_error_mps'] * 100:>12.2f} "
              f"{row['growth_overshoot_max_mps'] * 100:>14.2f} {row['slack_max_m'] * 100:>8.2f} "
              f"{row['grown_length_m']:>8.3f}")
    return rows


if __name__ == "__main__":
    main()
