"""Simulation.render: the CLI's renderer, the same frame, pixel for pixel."""

import numpy as np
import pytest
import vinesim
from PIL import Image

from conftest import ROBOSOFT, run_cli


@pytest.mark.parametrize("camera", ["overview", "aperture"])
def test_rendered_array_equals_the_png_the_cli_writes(out, camera):
    png = out / f"{camera}.png"
    r = run_cli("render", ROBOSOFT, "--at", "0.3", "--camera", camera, "--size", "160x120", "--out", png, "--quiet")
    assert r.returncode == 0, r.stderr
    sim = vinesim.Simulation(vinesim.load_scene(ROBOSOFT))
    sim.run(until_s=0.3)
    image = sim.render(camera, size=(160, 120))
    assert image.shape == (120, 160, 3) and image.dtype == np.uint8
    expected = np.asarray(Image.open(png).convert("RGB"))
    assert np.array_equal(image, expected)


def test_frames_follow_the_run_and_bad_requests_raise():
    sim = vinesim.Simulation(vinesim.load_scene(ROBOSOFT))
    first = sim.render("tip", size=(64, 48))
    sim.run(until_s=0.5)
    assert not np.array_equal(first, sim.render("tip", size=(64, 48)))  # the tip camera moved with the tip
    assert sim.render("auto", size=(32, 24), overlay=True).shape == (24, 32, 3)
    with pytest.raises(ValueError, match="unknown camera"):
        sim.render("no-such-camera", size=(32, 24))
    with pytest.raises(ValueError):
        sim.render("overview", size=(0, 24))
    with pytest.raises(ValueError):
        sim.render("overview", size=(32, 24), backend="vulkan")
