"""set_operator feeds the controller like a teleop script; set_commands bypasses it per channel."""

import math

import numpy as np
import pytest
import vinesim

from conftest import DATA, FLAT, ROBOSOFT


def test_set_operator_reproduces_the_same_teleop_script_bit_for_bit():
    # constant_teleop.yaml holds knob 0.8, slider 0.6, grow, a 0.35 rad bend in plane 0, no e-stop.
    scripted = vinesim.Simulation(vinesim.load_scene(FLAT, teleop=DATA / "constant_teleop.yaml"), duration_s=1.5)
    by_python = vinesim.Simulation(vinesim.load_scene(FLAT), duration_s=1.5)
    by_python.set_operator(knob=0.8, slider=0.6, direction="grow", bend=(0.35, 0.0), estop=False)
    assert by_python.run()["state_hash"] == scripted.run()["state_hash"]
    # The bend steered: the tip left the straight line toward the base's +y (plane 0).
    assert by_python.tip()[1] > 0.005


def test_readings_are_the_adc_counts_of_the_controls():
    sim = vinesim.Simulation(vinesim.load_scene(FLAT), duration_s=1.0)
    assert sim.operator["knob"] == 0.0 and sim.operator["estop"] is False  # no teleop: at rest
    sim.set_operator(knob=0.5, slider=0.25, direction="retract", quaternion=(1.0, 0.0, 0.0, 0.0))
    sim.step()
    r = sim.readings()
    assert (r["r_p"], r["r_m"], r["direction"], r["estop"]) == (512, 256, +1, False)  # 0.5 x 1023 rounds up
    assert r["quaternion"] == (1.0, 0.0, 0.0, 0.0)
    # Arguments left out keep their values.
    sim.set_operator(slider=1.0, direction=-1)
    sim.step()
    r = sim.readings()
    assert (r["r_p"], r["r_m"], r["direction"]) == (512, 1023, -1)
    assert sim.operator["knob"] == 0.5 and sim.operator["direction"] == "grow"


def test_estop_vents_and_ends_the_run():
    sim = vinesim.Simulation(vinesim.load_scene(FLAT), duration_s=10.0)
    sim.set_operator(knob=1.0, slider=0.8, direction="grow")
    sim.run(until_s=1.5)
    p_before = sim.pressures()[0]
    assert p_before > 5e3
    sim.set_operator(estop=True)
    vented = []
    while sim.step(250) == "running":
        vented.append(sim.pressures()[0])
    assert sim.status == "estop"
    assert sim.time_s == pytest.approx(2.5, abs=0.002)  # the e-stop held 1 s
    assert sim.readings()["estop"] is True
    assert sim.commands()["p_body_pa"] == 0.0
    # The solenoid vents the body: its pressure only falls, to under half in the second.
    assert np.all(np.diff(vented) < 0.0)
    assert sim.pressures()[0] < 0.5 * p_before


def test_set_commands_bypasses_the_controller_per_channel():
    sim = vinesim.Simulation(vinesim.load_scene(FLAT), duration_s=10.0)
    # The operator's knob says no pressure; the body's regulator is told 8 kPa instead.
    sim.set_operator(knob=0.0, slider=0.0)
    sim.set_commands(p_body_pa=8000.0)
    sim.run(until_s=2.0)
    c = sim.commands()
    assert c["p_body_pa"] == 8000.0 and c["bypassed"] == ["p_body_pa"]
    assert sim.pressures()[0] == pytest.approx(8000.0, rel=0.05)
    # One actuator prescribed, the others left to the controller (straight joystick: 0).
    sim.set_commands(p_body_pa=8000.0, p_act_pa=[6000.0, None, None])
    sim.run(until_s=4.0)
    p = sim.pressures()
    assert p[1] == pytest.approx(6000.0, rel=0.05) and p[2] < 100.0 and p[3] < 100.0
    assert sim.commands()["bypassed"] == ["p_body_pa", "p_act_pa[0]"]
    # Every channel handed back: the controller's knob (0) holds again.
    sim.set_commands()
    sim.run(until_s=6.0)
    assert sim.commands()["p_body_pa"] == 0.0 and sim.commands()["bypassed"] == []
    assert sim.pressures()[0] < 0.1 * 8000.0


def test_prescribed_motor_voltage_overrides_the_growth_loop():
    def grown(motor_v):
        sim = vinesim.Simulation(vinesim.load_scene(FLAT), duration_s=3.0)
        sim.set_operator(knob=1.0, slider=0.8, direction="grow")
        if motor_v is not None:
            sim.set_commands(motor_v=motor_v)
        sim.run()
        return sim.length_m, sim.base_station()
    free_length, _ = grown(None)
    held_length, station = grown(6.0)  # retraction voltage: the spool holds the tail against the pressure
    start = vinesim.Simulation(vinesim.load_scene(FLAT)).length_m
    assert free_length > start + 0.05
    assert held_length < start + 0.25 * (free_length - start)
    assert station["motor_omega_radps"] >= 0.0  # never paying out


def test_bad_operator_and_command_values_raise_value_error():
    sim = vinesim.Simulation(vinesim.load_scene(FLAT), duration_s=1.0)
    for kwargs in ({"knob": 1.5}, {"slider": -0.1}, {"direction": "up"}, {"quaternion": (1.0, 1.0, 0.0, 0.0)},
                   {"bend": (4.0, 0.0)}, {"bend": (0.1, 0.0), "quaternion": (1.0, 0.0, 0.0, 0.0)},
                   {"aim": {"point_m": (1.0, 0.0, 0.0)}}, {"estop": 1}, {"knob": math.nan}):
        with pytest.raises(ValueError):
            sim.set_operator(**kwargs)
    for kwargs in ({"p_body_pa": -1.0}, {"p_act_pa": [1.0, 2.0]}, {"motor_v": 1e3}, {"motor_v": math.inf}):
        with pytest.raises(ValueError):
            sim.set_commands(**kwargs)
    assert sim.commands()["bypassed"] == []  # nothing was applied


def test_use_teleop_hands_the_operator_back():
    sim = vinesim.Simulation(vinesim.load_scene(ROBOSOFT), duration_s=1.0)
    assert sim.operator is None
    sim.set_operator(knob=0.2, aim={"point_m": (3.0, 0.0, 0.025), "gain": 1.5, "max_bend_rad": 0.17})
    sim.step(10)
    assert sim.readings()["r_p"] == 205 and sim.operator["aim"]["gain"] == 1.5
    sim.use_teleop()
    sim.step(10)
    assert sim.operator is None
    assert sim.readings()["r_p"] == round(0.9 * 1023)  # the script's knob
    flat = vinesim.Simulation(vinesim.load_scene(FLAT))
    with pytest.raises(RuntimeError):
        flat.use_teleop()
