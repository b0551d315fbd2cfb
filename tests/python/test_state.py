"""State as NumPy: link poses, tip, pressures, length, base station, contacts, cross-checked with
trajectory.csv, with each other and with the tip's force balance against a wall."""

import numpy as np
import vinesim

from conftest import DATA, ROBOSOFT, cli_run_summary


def rotate_x(q):
    """The local +x axis of unit quaternions (w, x, y, z), as rows."""
    w, x, y, z = q.T
    return np.stack([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)], axis=1)


def test_state_matches_the_clis_trajectory_at_the_same_step(out):
    summary, rows = cli_run_summary(out / "cli", ROBOSOFT, "--duration", "1.0")
    last = rows[-1]
    sim = vinesim.Simulation(vinesim.load_scene(ROBOSOFT), duration_s=1.0)
    sim.run()
    assert float(last["t_s"]) == sim.time_s
    tip = sim.tip()
    assert tip.shape == (3,)
    assert [float(last[k]) for k in ("tip_x_m", "tip_y_m", "tip_z_m")] == list(tip)
    assert float(last["length_m"]) == sim.length_m == summary["grown_length_m"]
    p = sim.pressures()
    assert p.shape == (4,)
    kpa = [float(last[k]) for k in ("p_body_kpa", "p_act1_kpa", "p_act2_kpa", "p_act3_kpa")]
    assert kpa == list(p * 1e-3)
    assert float(last["tip_thrust_n"]) == sim.tip_thrust_n
    station = sim.base_station()
    assert station["t_s"] == sim.time_s
    assert float(last["growth_speed_mps"]) == station["growth_speed_mps"]
    assert float(last["slack_m"]) == station["slack_m"]
    assert [station["p_body_pa"], *station["p_act_pa"]] == list(p)
    assert float(last["p_tank_kpa"]) == station["p_tank_pa"] * 1e-3
    commands = sim.commands()
    assert float(last["motor_u_v"]) == commands["motor_v"]
    assert float(last["p_cmd_body_kpa"]) == commands["p_body_pa"] * 1e-3
    assert commands["bypassed"] == []


def test_link_poses_form_the_chain_that_ends_at_the_tip():
    sim = vinesim.Simulation(vinesim.load_scene(ROBOSOFT), duration_s=2.0)
    summary = sim.run()
    positions, orientations = sim.link_positions(), sim.link_orientations()
    n = summary["links"] + 1  # full links, then the growing tip body
    assert positions.shape == (n, 3) and orientations.shape == (n, 4)
    assert positions.dtype == np.float64
    assert np.allclose(np.linalg.norm(orientations, axis=1), 1.0, atol=1e-12)
    axes = rotate_x(orientations)
    # The tip body's axis is the tip direction.
    assert np.allclose(axes[-1], sim.tip_direction(), atol=1e-12)
    # Full links: centres one link length apart along their axes (joints at the ends).
    spacing = np.linalg.norm(np.diff(positions[:-1], axis=0), axis=1)
    link = np.median(spacing)
    assert np.allclose(spacing, link, rtol=0.02)
    chord = np.diff(positions[:-1], axis=0) / spacing[:, None]
    assert np.all(np.einsum("ij,ij->i", chord, axes[:-2]) > 0.99)
    # The tip body's centre is half a link behind the tip, on its axis.
    assert np.allclose(positions[-1] + 0.5 * link * axes[-1], sim.tip(), atol=0.02 * link)
    # A copy, not a view: an array keeps its values as the run goes on.
    sim = vinesim.Simulation(vinesim.load_scene(ROBOSOFT), duration_s=1.0)
    sim.run(until_s=0.5)
    held = sim.link_positions()
    kept = held.copy()
    sim.run()
    assert np.array_equal(held, kept)
    assert not np.array_equal(held[-1], sim.link_positions()[-1])


def test_contacts_balance_the_tip_thrust_on_a_dead_end():
    # The robot grows into the closed end of a narrow duct (wall.yaml) and stalls there: the growth
    # motor pushes the tip on the end wall.
    sim = vinesim.Simulation(vinesim.load_scene(DATA / "wall.yaml"), duration_s=6.0)
    sim.run()
    thrust = sim.tip_thrust_n
    assert thrust > 10.0 and sim.base_station()["growth_speed_mps"] == 0.0
    c = sim.contacts()
    k = len(c["piece"])
    assert k > 0
    for key, shape in (("point_m", (k, 3)), ("normal", (k, 3)), ("force_n", (k, 3)),
                       ("normal_force_n", (k,)), ("depth_m", (k,)), ("other_piece", (k,)),
                       ("other_dynamic", (k,))):
        assert c[key].shape == shape, key
    n_pieces = len(sim.link_positions())
    assert np.all((c["piece"] >= 0) & (c["piece"] < n_pieces))
    assert np.all(c["other_dynamic"] == -1)  # the duct is static
    assert np.all(c["normal_force_n"] >= 0.0) and np.all(c["depth_m"] >= 0.0)
    # The duct's faces are axis-aligned: every normal is one of them, pointing into the duct.
    faces = np.array([[-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=float)
    assert np.all(np.min(np.linalg.norm(c["normal"][:, None, :] - faces[None], axis=2), axis=1) < 0.02)
    # Newton on the tip body, which has no friction along its axis: what the duct pushes back with
    # along the axis is the thrust the motor pushes it with.
    on_tip = c["piece"] == n_pieces - 1
    assert on_tip.any()
    axial = c["force_n"][on_tip] @ sim.tip_direction()
    assert abs(axial.sum() + thrust) <= 0.05 * thrust, (axial.sum(), thrust)
