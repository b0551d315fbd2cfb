"""Shared fixtures of the Python module's tests: where the sources and the CLI are, and a CLI runner.

ctest sets VINESIM_SOURCE_DIR, VINESIM_CLI and PYTHONPATH (tests/python/CMakeLists.txt); run by hand:
    PYTHONPATH=build/python python3 -m pytest tests/python
"""

import csv
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("VINESIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("VINESIM_CLI", str(SOURCE / "build" / "bin" / "vinesim"))
DATA = pathlib.Path(__file__).resolve().parent / "data"
ROBOSOFT = str(SOURCE / "scenes" / "robosoft2018.yaml")
FLAT = str(SOURCE / "examples" / "flat_floor.yaml")

# Summary keys that measure the machine, not the run.
WALL_CLOCK_KEYS = ("wall_time_s", "real_time_factor")


def run_cli(*args):
    return subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, check=False)


def cli_run_summary(out_dir, scene, *args):
    """`vinesim run SCENE --quiet --out DIR ARGS...`; returns (summary dict, trajectory rows)."""
    r = run_cli("run", scene, "--quiet", "--out", out_dir, *args)
    assert r.returncode == 0, r.stderr
    with open(pathlib.Path(out_dir) / "summary.json") as f:
        summary = json.load(f)
    with open(pathlib.Path(out_dir) / "trajectory.csv") as f:
        rows = list(csv.DictReader(f))
    return summary, rows


def without_wall_clock(summary):
    return {k: v for k, v in summary.items() if k not in WALL_CLOCK_KEYS}


@pytest.fixture
def out(tmp_path):
    return tmp_path
