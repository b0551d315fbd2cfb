"""capture / restore: a restored run continues bit-identically, in the same or a new Simulation."""

import pytest
import vinesim

from conftest import DATA, FLAT, ROBOSOFT, without_wall_clock

# The aiming operator from 0.5 s on, so the restored run replays joystick readings computed from the tip.
AIMING = {"teleop.keyframes.aim_aperture.t_s": 0.5}


def test_restored_state_continues_bit_identically():
    scene = vinesim.load_scene(ROBOSOFT, overrides=AIMING)
    sim = vinesim.Simulation(scene, duration_s=2.5)
    sim.run(until_s=1.0)
    state = sim.capture()
    assert (state.time_s, state.steps) == (1.0, 1000)
    assert "robosoft2018.yaml" in state.scene and "aim_aperture" in state.scene
    at_capture = sim.state_hash()
    first = sim.run()
    # Back to the captured instant, in the same Simulation ...
    sim.restore(state)
    assert sim.state_hash() == at_capture and sim.time_s == 1.0 and sim.status == "running"
    again = sim.run()
    assert without_wall_clock(again) == without_wall_clock(first)
    # ... and in a new one.
    fresh = vinesim.Simulation(scene, duration_s=2.5)
    fresh.restore(state)
    assert fresh.state_hash() == at_capture
    assert without_wall_clock(fresh.run()) == without_wall_clock(first)
    # Going on past the end changes the outcome: the comparison can fail.
    assert first["state_hash"] != at_capture


def test_a_body_pushing_on_a_wall_restores_bit_identically():
    # In contact the body's contact compliance (set from the body pressure) is state too.
    scene = vinesim.load_scene(DATA / "wall.yaml")
    sim = vinesim.Simulation(scene, duration_s=6.0)
    sim.run(until_s=4.5)
    assert len(sim.contacts()["piece"]) > 0
    state = sim.capture()
    first = sim.run()["state_hash"]
    fresh = vinesim.Simulation(scene, duration_s=6.0)
    fresh.restore(state)
    assert fresh.run()["state_hash"] == first


def test_the_operator_and_the_bypassed_channels_are_part_of_the_state():
    scene = vinesim.load_scene(FLAT)
    sim = vinesim.Simulation(scene, duration_s=2.0)
    sim.set_operator(knob=1.0, slider=0.7, bend=(0.3, 1.0))
    sim.set_commands(p_act_pa=[None, 3000.0, None])
    sim.run(until_s=0.8)
    state = sim.capture()
    first = sim.run()["state_hash"]
    fresh = vinesim.Simulation(scene, duration_s=2.0)  # at rest, nothing bypassed
    fresh.restore(state)
    assert fresh.operator["knob"] == 1.0 and fresh.commands()["bypassed"] == ["p_act_pa[1]"]
    assert fresh.run()["state_hash"] == first


def test_a_state_of_another_scene_is_refused():
    state = vinesim.Simulation(vinesim.load_scene(FLAT)).capture()
    other = vinesim.Simulation(vinesim.load_scene(ROBOSOFT))
    with pytest.raises(ValueError, match="captured from"):
        other.restore(state)
    # The same file with other overrides is another scene too.
    changed = vinesim.Simulation(vinesim.load_scene(FLAT, overrides={"duration_s": 5}))
    with pytest.raises(ValueError):
        changed.restore(state)
