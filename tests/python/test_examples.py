"""The examples in examples/ run, with short durations, and do what they say."""

import importlib.util
import sys

import numpy as np
import pytest
from PIL import Image

from conftest import SOURCE


def example(name):
    spec = importlib.util.spec_from_file_location(name, SOURCE / "examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(autouse=True)
def no_pandas(monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)


def test_robosoft_tip_path_replays_and_plots(out, capsys):
    png = out / "tip.png"
    times, tips, summary = example("robosoft_tip_path").main(["--duration", "3", "--out", str(png)])
    assert summary["sim_time_s"] == pytest.approx(3.0) and summary["status"] == "timeout"
    assert times[0] == 0.0 and times[-1] == pytest.approx(3.0)
    assert np.all(np.diff(tips[:, 0]) >= -1e-3)  # the tip grows along the course
    assert tips[-1, 0] - tips[0, 0] > 0.1
    assert tips[-1].tolist() == summary["tip_position_m"]
    with Image.open(png) as image:
        assert image.format == "PNG" and image.size[0] > 100
    assert "plot:" in capsys.readouterr().out


def test_policy_steers_the_tip_toward_the_point():
    steered, straight, path = example("steer_to_point").main(["--target", "0.7", "0.2", "--duration", "10"])
    # Growing straight along +x passes the point 0.2 m to the side; steering brings the tip closer.
    assert straight > 0.15
    assert steered < 0.5 * straight
    assert path[-1, 1] > 0.05  # it turned toward +y


def test_gain_sweep_tabulates_one_run_per_gain(capsys):
    rows = example("gain_sweep").main(["--gains", "0.1", "1.0", "--duration", "3", "--jobs", "2"])
    assert [row["run"] for row in rows] == ["k_p/0", "k_p/1"]
    assert [row["robot.controller.k_p_v_per_radps"] for row in rows] == ["0.1", "1.0"]
    assert all(row["status"] == "timeout" and row["error"] is None for row in rows)
    # A stiffer speed loop brakes the tail harder: the tip runs less far ahead of the slow slider.
    assert rows[1]["growth_overshoot_max_mps"] < rows[0]["growth_overshoot_max_mps"]
    assert all(row["grown_length_m"] > 0.1 and row["slack_max_m"] < 0.01 for row in rows)
    assert len(capsys.readouterr().out.splitlines()) == 3
