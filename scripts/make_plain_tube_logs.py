#!/usr/bin/env python3
"""Makes the measured logs of the worked example (docs/fit-example.md).

There is no rig here, so the twin stands in for one: each log is a run of
examples/plain_tube/floor.yaml under prescribed body-pressure steps
(vinesim run --inputs) with the robot's growth law and reel friction set to
the "true" values below, sampled as a rig would log it: at about 50 Hz with
+/-4 ms of timing jitter, the pressure read with 30 Pa and the length with
1 mm of sensor noise (seeded, so the files are reproducible), the tip with
2 mm. The fit starts from examples/plain_tube/plain_tube.yaml, whose values
are off from these by 30-45 %.

Usage: scripts/make_plain_tube_logs.py [build/bin/vinesim]
"""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLE = os.path.join(ROOT, "examples", "plain_tube")
TRUTH = {
    "base_station.growth.yield_kpa": 3.0,
    "base_station.growth.fluidity_mpspa": 1.5e-5,
    "base_station.reel.coulomb_nm": 0.0065,
}
# name: pressure steps [kPa] and how long each is held [s]; 10 s each.
LOGS = {
    "steps_low": ([4.5, 6.0, 5.0, 7.0], 2.5),
    "steps_high": ([7.5, 5.5, 8.5], 10.0 / 3),
    "ramp_hold": ([5.0, 6.5, 8.0, 6.0, 7.0], 2.0),
    "held_out": ([6.0, 8.0, 4.5, 7.5], 2.5),
}
DURATION_S = 10.0


def main():
    vinesim = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "bin", "vinesim")
    rng = np.random.default_rng(14)
    os.makedirs(os.path.join(EXAMPLE, "logs"), exist_ok=True)
    for name, (levels, hold) in LOGS.items():
        n = int(round(DURATION_S / 0.02))
        t = 0.02 * np.arange(n + 1) + np.concatenate([[0.0], rng.uniform(-0.004, 0.004, n)])
        t[-1] = min(t[-1], DURATION_S)
        idx = np.minimum((t / hold).astype(int), len(levels) - 1)
        p_kpa = np.maximum(0.0, np.asarray(levels)[idx] + rng.normal(0.0, 0.03, t.size))
        with tempfile.TemporaryDirectory() as tmp:
            inputs = os.path.join(tmp, "inputs.csv")
            with open(inputs, "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["t_s", "p_body_kpa"])
                w.writerows(zip((f"{v:.4f}" for v in t), (f"{v:.3f}" for v in p_kpa)))
            cmd = [vinesim, "run", os.path.join(EXAMPLE, "floor.yaml"), "--inputs", inputs, "--quiet", "--out", tmp]
            for path, value in TRUTH.items():
                cmd += ["--set", f"robot.{path}={value}"]
            subprocess.run(cmd, check=True)
            traj = np.genfromtxt(os.path.join(tmp, "trajectory.csv"), delimiter=",", names=True)
        cols = {k: np.interp(t, traj["t_s"], traj[k]) for k in ("length_m", "tip_x_m", "tip_y_m", "tip_z_m")}
        length = cols["length_m"] + rng.normal(0.0, 1e-3, t.size)
        tip = [cols[k] + rng.normal(0.0, 2e-3, t.size) for k in ("tip_x_m", "tip_y_m", "tip_z_m")]
        with open(os.path.join(EXAMPLE, "logs", name + ".csv"), "w", newline="") as f:
            f.write(f"# examples/plain_tube: twin-generated log (scripts/make_plain_tube_logs.py), truth {TRUTH}\n")
            w = csv.writer(f)
            w.writerow(["t_s", "p_body_kpa", "length_m", "tip_x_m", "tip_y_m", "tip_z_m"])
            for i in range(t.size):
                w.writerow([f"{t[i]:.4f}", f"{p_kpa[i]:.3f}", f"{length[i]:.4f}"] + [f"{c[i]:.4f}" for c in tip])
        print(f"{name}: {t.size} rows, final length {cols['length_m'][-1]:.3f} m")


if __name__ == "__main__":
    main()
