"""vinesim: the vine-robot simulator and digital twin, from Python.

A thin layer over the C++ core that the `vinesim` CLI runs (the extension
vinesim._core): the same scenes, the same simulation, the same summary and
state_hash, the same renderer. Nothing here computes physics; this file only
shapes arguments and result tables. Units are SI (m, s, kg, N, Pa gauge, rad,
V) unless a name says otherwise. The manual is docs/python.md.

    import vinesim
    scene = vinesim.load_scene("scenes/robosoft2018.yaml")
    sim = vinesim.Simulation(scene, duration_s=5.0)
    summary = sim.run()            # the dict summary.json holds
    tip = sim.tip()                # (3,) array [m]
"""

import itertools

from ._core import (  # noqa: F401  (re-exported)
    InputError,
    Scene,
    Simulation,
    SimulationError,
    State,
    __version__,
    load_scene,
)
from . import _core

__all__ = [
    "InputError",
    "Scene",
    "Simulation",
    "SimulationError",
    "State",
    "__version__",
    "grid",
    "load_scene",
    "regress",
    "sweep",
]


def _table(rows):
    """The rows as a pandas DataFrame when pandas can be imported, else the list itself."""
    try:
        import pandas
    except ImportError:
        return rows
    return pandas.DataFrame(rows)


def _flat(row):
    """A results.json row {run, status, overrides, metrics, error} as one flat dict."""
    flat = {"run": row["run"], "status": row["status"]}
    flat.update(row["overrides"])
    flat.update(row["metrics"])
    flat["error"] = row["error"]
    return flat


def grid(scene, axes, name="sweep", robot=None, teleop=None, overrides=None):
    """The runs of a grid sweep, as `vinesim sweep` expands a sweep file's `grid`.

    axes: {override path: [values]}; every combination is one run, in
    row-major order of the axes (the last axis varies fastest), named
    "<name>/<index>". overrides: {path: value} applied to every run before the
    axis values. Returns the list of run dicts that sweep(runs=...) takes.
    """
    paths = list(axes)
    runs = []
    for index, values in enumerate(itertools.product(*(axes[p] for p in paths))):
        run_overrides = dict(overrides or {})
        run_overrides.update(zip(paths, values))
        runs.append({"name": f"{name}/{index}", "scene": str(scene), "robot": robot, "teleop": teleop,
                     "overrides": run_overrides})
    return runs


def sweep(path=None, *, runs=None, metrics=(), jobs=None, quiet=True):
    """Runs a sweep on a thread pool and returns its results table.

    Either `path`, a sweep file (docs/file-formats.md, the input of
    `vinesim sweep`), or `runs`, a list of {"name", "scene", "robot", "teleop",
    "overrides"} dicts (see grid()), with `metrics` the summary paths to
    tabulate. Every scene is loaded and checked before any run (InputError).
    jobs: threads (None: one per core); quiet=False prints a line per run.

    One row per run, in order: run, status, one column per override path (its
    value text), the metrics (the sweep's, then grown_length_m, slack_max_m,
    growth_overshoot_max_mps, growth_speed_rms_error_mps, obstacles_passed,
    completion_time_s, buckled, state_hash; numbers in their SI units, None
    where a run has none) and error (None, or why the run failed). A pandas
    DataFrame when pandas is installed, else a list of dicts.
    """
    if (path is None) == (runs is None):
        raise ValueError("give a sweep file or runs=[...], not both")
    if path is not None:
        rows = _core._sweep_file(path, jobs=jobs, quiet=quiet)
    else:
        rows = _core._sweep_runs(list(runs), list(metrics), jobs=jobs, quiet=quiet)
    return _table([_flat(r) for r in rows])


def regress(path, *, jobs=None, quiet=True):
    """Runs a regression case file (the input of `vinesim regress`) and returns its verdicts.

    One row per case and metric: case, metric, golden, tolerance, got (the
    run's value; text for state_hash or a missing value), pass (bool), error
    (None, or why the run failed). Reference tip paths stored by
    `vinesim regress --update` are used for tip_path_deviation_m. Nothing is
    written. A pandas DataFrame when pandas is installed, else a list of dicts.
    """
    return _table(_core._regress_file(path, jobs=jobs, quiet=quiet))
