"""Simulation.step / run / summary: the CLI's run, with the loop in Python."""

import vinesim

from conftest import ROBOSOFT, cli_run_summary, run_cli, without_wall_clock


def test_summary_equals_the_clis_for_the_same_run(out):
    cli_summary, _ = cli_run_summary(out / "cli", ROBOSOFT, "--duration", "1.5")
    sim = vinesim.Simulation(vinesim.load_scene(ROBOSOFT), duration_s=1.5)
    summary = sim.run()
    assert without_wall_clock(summary) == without_wall_clock(cli_summary)
    assert summary["state_hash"] == cli_summary["state_hash"] == sim.state_hash()
    assert sim.status == summary["status"] == "timeout"  # the course has a goal, unmet after 1.5 s
    assert summary["wall_time_s"] > 0.0
    assert sim.summary()["state_hash"] == summary["state_hash"]
    assert sim.scene == summary["scene"] == "robosoft2018"
    # The module is the CLI's version.
    assert summary["vinesim_version"] == vinesim.__version__
    assert run_cli("--version").stdout.splitlines()[0] == f"vinesim {vinesim.__version__}"


def test_step_and_paused_runs_count_physics_steps():
    scene = vinesim.load_scene(ROBOSOFT)
    sim = vinesim.Simulation(scene, duration_s=1.0)
    assert (sim.steps, sim.time_s, sim.status) == (0, 0.0, "running")
    assert sim.duration_s == 1.0 and sim.physics_step_s == 0.001
    assert sim.step() == "running"
    assert sim.steps == 1 and sim.time_s == 0.001
    sim.step(99)
    assert sim.steps == 100 and sim.time_s == 100 * 0.001
    paused = sim.run(until_s=0.5)
    assert paused["incomplete"] is True and paused["steps"] == 500 and sim.status == "running"
    final = sim.run()
    assert final["incomplete"] is False and final["steps"] == 1000 and sim.status == "timeout"
    # The run has ended: more steps change nothing.
    assert sim.step(10) == "timeout" and sim.steps == 1000
    # Pausing and going on is the same run as going through at once.
    assert vinesim.Simulation(scene, duration_s=1.0).run()["state_hash"] == final["state_hash"]


def test_duration_defaults_to_the_scenes_and_is_checked():
    scene = vinesim.load_scene(ROBOSOFT, overrides={"duration_s": 0.2})
    sim = vinesim.Simulation(scene)
    assert sim.duration_s == 0.2
    assert sim.run()["steps"] == 200
    for bad in (0.0, -1.0, float("nan")):
        try:
            vinesim.Simulation(scene, duration_s=bad)
        except ValueError:
            continue
        raise AssertionError(f"duration_s={bad} was accepted")
    try:
        vinesim.Simulation(scene).step(-1)
    except ValueError:
        pass
    else:
        raise AssertionError("step(-1) was accepted")
