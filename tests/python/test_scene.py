"""load_scene, Scene and InputError: the CLI's loading, checked against the CLI."""

import pytest
import vinesim

from conftest import DATA, FLAT, ROBOSOFT, run_cli


def test_load_scene_reads_the_shipped_course():
    s = vinesim.load_scene(ROBOSOFT)
    assert s.name == "robosoft2018"
    assert s.source_path == ROBOSOFT
    assert s.robot == "competition"
    assert s.duration_s == 240.0
    assert s.physics_step_s == 0.001
    assert s.control_period_s == 0.01
    assert s.obstacles == ["sand_pit", "aperture", "stairs", "cylinders"]
    assert s.cameras == ["overview", "aperture", "cylinders"]
    assert s.goals == ["finish"]
    assert s.teleop.endswith("teleop/robosoft2018.yaml")
    assert s.overrides == {}


def test_overrides_as_dict_or_list_are_the_clis_set():
    a = vinesim.load_scene(ROBOSOFT, overrides={"duration_s": 2.5, "obstacles.aperture.side_m": 0.038})
    b = vinesim.load_scene(ROBOSOFT, overrides=["duration_s=2.5", "obstacles.aperture.side_m=0.038"])
    assert a.duration_s == b.duration_s == 2.5
    assert a.overrides == b.overrides == {"duration_s": "2.5", "obstacles.aperture.side_m": "0.038"}
    # Booleans and integers are written the way a YAML file would have them.
    c = vinesim.load_scene(ROBOSOFT, overrides={"robot.controller.backdrive_rule_enabled": False, "duration_s": 3})
    assert c.overrides == {"robot.controller.backdrive_rule_enabled": "false", "duration_s": "3"}
    assert c.duration_s == 3.0


def test_robot_and_teleop_replace_the_scenes():
    s = vinesim.load_scene(FLAT, robot="archaeology", teleop=DATA / "constant_teleop.yaml")
    assert s.robot == "archaeology"
    assert s.teleop.endswith("constant_teleop.yaml")
    assert vinesim.load_scene(FLAT).teleop is None


def test_bad_scene_raises_input_error_at_the_clis_line():
    with pytest.raises(vinesim.InputError) as caught:
        vinesim.load_scene(DATA / "bad_scene.yaml")
    e = caught.value
    assert isinstance(e, ValueError)
    assert e.file.endswith("bad_scene.yaml")
    assert e.line == 12  # the negative size (see the file)
    assert "must be > 0" in e.message and len(e.diagnostics) == 1
    assert e.diagnostics[0] == {"file": e.file, "line": e.line, "column": e.column, "message": e.message}
    # The CLI reports the same problems, in the same words.
    r = run_cli("validate", DATA / "bad_scene.yaml")
    assert r.returncode == 2
    assert r.stderr.strip() == str(e)
    assert str(e).startswith(f"{e.file}:12:{e.column}: error: ")


def test_bad_override_is_reported_at_its_position_like_set():
    with pytest.raises(vinesim.InputError) as caught:
        vinesim.load_scene(ROBOSOFT, overrides={"duration_s": 5, "no.such.path": 1})
    e = caught.value
    assert (e.file, e.line, e.column) == ("overrides", 2, 1)
    r = run_cli("run", ROBOSOFT, "--set", "duration_s=5", "--set", "no.such.path=1", "--quiet")
    assert r.returncode == 2
    assert r.stderr.strip() == str(e).replace("overrides:", "--set:")


def test_missing_files_raise_input_error():
    with pytest.raises(vinesim.InputError) as caught:
        vinesim.load_scene("no-such-scene.yaml")
    assert (caught.value.file, caught.value.line, caught.value.column) == ("no-such-scene.yaml", 1, 1)
    with pytest.raises(vinesim.InputError) as caught:
        vinesim.load_scene(ROBOSOFT, teleop="no-such-script.yaml")
    assert "cannot open file" in caught.value.message
    with pytest.raises(ValueError):
        vinesim.load_scene(ROBOSOFT, overrides="duration_s=2")  # a str is not a list of overrides
