"""vinesim.sweep / vinesim.regress over the CLI's batch machinery, checked against the CLI."""

import json
import sys
import types

import pytest
import vinesim

from conftest import ROBOSOFT, SOURCE, run_cli

TINY = SOURCE / "tests" / "batch" / "tiny_sweep.yaml"
BAD_GAINS = SOURCE / "tests" / "batch" / "bad_gains.yaml"


@pytest.fixture(autouse=True)
def no_pandas(monkeypatch):
    """Lists of dicts, whether or not pandas is installed here (the DataFrame path has its own test)."""
    monkeypatch.setitem(sys.modules, "pandas", None)


def flat(row):
    return {"run": row["run"], "status": row["status"], **row["overrides"], **row["metrics"], "error": None}


def test_sweep_file_gives_the_clis_results_table(out):
    r = run_cli("sweep", TINY, "--out", out / "cli", "--jobs", "2", "--quiet")
    assert r.returncode == 0, r.stderr
    with open(out / "cli" / "results.json") as f:
        cli_rows = [flat(row) for row in json.load(f)["runs"]]
    rows = vinesim.sweep(TINY, jobs=2)
    assert rows == cli_rows
    assert [row["run"] for row in rows] == ["tiny/0", "tiny/1", "tiny/2", "tiny/3"]
    # The same grid built in Python is the same sweep.
    runs = vinesim.grid(ROBOSOFT,
                        {"robot.controller.k_p_v_per_radps": [0.2, 0.4], "teleop.keyframes.start.speed": [0.5, 1.0]},
                        name="tiny", overrides={"duration_s": 1.0})
    assert [r["name"] for r in runs] == ["tiny/0", "tiny/1", "tiny/2", "tiny/3"]
    by_grid = vinesim.sweep(runs=runs, metrics=["grown_length_m", "slack_max_m", "max_growth_speed_mps"], jobs=2)
    assert [row["state_hash"] for row in by_grid] == [row["state_hash"] for row in rows]
    assert [row["teleop.keyframes.start.speed"] for row in by_grid] == ["0.5", "1.0", "0.5", "1.0"]


def test_regress_gives_the_clis_verdicts(out):
    r = run_cli("regress", BAD_GAINS, "--junit", out / "bad.junit.xml")
    assert r.returncode == 1  # slack_max_m misses
    rows = vinesim.regress(BAD_GAINS)
    verdicts = {row["metric"]: row for row in rows}
    assert set(verdicts) == {"slack_max_m", "buckled"}
    assert verdicts["slack_max_m"]["pass"] is False and verdicts["slack_max_m"]["got"] > 0.01
    assert verdicts["buckled"]["pass"] is True
    for row in rows:
        line = next(l for l in r.stdout.splitlines() if l.split()[:2] == [row["case"], row["metric"]])
        assert line.split()[-1] == ("ok" if row["pass"] else "MISS")


def test_regress_compares_the_state_hash_exactly(out):
    summary_dir = out / "run"
    r = run_cli("run", ROBOSOFT, "--duration", "1", "--quiet", "--out", summary_dir)
    assert r.returncode == 0, r.stderr
    with open(summary_dir / "summary.json") as f:
        cli_hash = json.load(f)["state_hash"]
    cases = out / "cases.yaml"
    cases.write_text(f"""kind: cases
cases:
  - name: start
    scene: {ROBOSOFT}
    overrides: {{duration_s: 1}}
    metrics:
      - {{name: state_hash, golden: "{cli_hash}"}}
      - {{name: obstacles_passed, golden: 0, tolerance: 0}}
  - name: slower
    scene: {ROBOSOFT}
    overrides: {{duration_s: 1, teleop.keyframes.start.speed: 0.5}}
    metrics:
      - {{name: state_hash, golden: "{cli_hash}"}}
""")
    rows = vinesim.regress(cases, jobs=2)
    assert [(row["case"], row["metric"], row["pass"]) for row in rows] == [
        ("start", "state_hash", True), ("start", "obstacles_passed", True), ("slower", "state_hash", False)]
    assert rows[0]["got"] == cli_hash and rows[2]["got"] != cli_hash


def test_bad_batch_input_raises_input_error():
    with pytest.raises(vinesim.InputError) as caught:
        vinesim.sweep(SOURCE / "tests" / "batch" / "bad_sweep.yaml")
    assert caught.value.line == 9 and "non-empty list" in caught.value.message
    with pytest.raises(vinesim.InputError) as caught:
        vinesim.sweep(runs=[{"name": "x", "scene": ROBOSOFT, "overrides": {"duration_s": 1, "no.such.gain": 1}}])
    assert (caught.value.file, caught.value.line) == ("run 'x' overrides", 2)
    with pytest.raises(vinesim.InputError):
        vinesim.regress(SOURCE / "tests" / "batch" / "bad_case.yaml")
    with pytest.raises(ValueError):
        vinesim.sweep(TINY, runs=[])


def test_sweep_reports_progress_unless_quiet(capfd):
    rows = vinesim.sweep(runs=vinesim.grid(ROBOSOFT, {"duration_s": [0.05, 0.1]}), quiet=False, jobs=1)
    assert [row["status"] for row in rows] == ["timeout", "timeout"]
    progress = capfd.readouterr().err.splitlines()
    assert [line.split()[0] for line in progress] == ["[1/2]", "[2/2]"]
    assert "sweep/0: timeout" in progress[0]


def test_tables_are_dataframes_when_pandas_is_installed(monkeypatch):
    frames = []
    fake = types.ModuleType("pandas")
    fake.DataFrame = lambda rows: frames.append(rows) or ("DataFrame", rows)
    monkeypatch.setitem(sys.modules, "pandas", fake)
    kind, rows = vinesim.sweep(runs=vinesim.grid(ROBOSOFT, {"duration_s": [0.1]}))
    assert kind == "DataFrame" and frames == [rows] and rows[0]["run"] == "sweep/0"
