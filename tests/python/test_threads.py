"""The GIL is released while a Simulation steps: threads run simulations in parallel, with the
hashes of sequential runs."""

import threading
import time

import vinesim

from conftest import ROBOSOFT


def scenes():
    # Two different runs (two slider speeds), so that a mix-up between threads would show.
    return [vinesim.load_scene(ROBOSOFT, overrides={"teleop.keyframes.start.speed": v}) for v in (0.5, 1.0)]


def test_two_threads_give_the_hashes_of_sequential_runs():
    sequential = [vinesim.Simulation(s, duration_s=1.0).run()["state_hash"] for s in scenes()]
    assert sequential[0] != sequential[1]
    sims = [vinesim.Simulation(s, duration_s=1.0) for s in scenes()]
    hashes = [None, None]

    def work(i):
        hashes[i] = sims[i].run()["state_hash"]

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert hashes == sequential


def test_python_runs_while_a_simulation_steps():
    sim = vinesim.Simulation(scenes()[0], duration_s=1.5)
    done = threading.Event()

    def work():
        sim.run()
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    # Each pass sleeps 1 ms and needs the GIL back to go on: if run() held the GIL, this loop
    # would stand still until the run ended.
    passes = 0
    while not done.is_set():
        time.sleep(0.001)
        passes += 1
    worker.join()
    assert sim.status == "timeout"
    assert passes >= 20
