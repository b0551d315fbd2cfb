"""A closed-loop policy in Python: steer the growing tip toward a point on the floor.

Each control period the policy reads the tip (position and heading) and sets the operator's
joystick with Simulation.set_operator: a bend proportional to the heading error toward the
target, capped, in the bending plane that turns the tip toward it. (The plane convention is the
teleop scripts': plane 0 bends toward the robot base's +y, pi/2 down, pi right, 3 pi/2 up.) The
knob and slider stay at full pressure and 80 % speed. The run stops when the tip is within
`reach_m` of the target or the time is up; the closest approach is reported, with and without
steering.

    PYTHONPATH=build/python python3 examples/steer_to_point.py --target 0.8 0.25 --duration 12
"""

import argparse
import math
import pathlib

import numpy as np

import vinesim

FLOOR = pathlib.Path(__file__).resolve().parent / "flat_floor.yaml"


def joystick_toward(tip, heading, target, gain, max_bend_rad):
    """(bend angle, plane angle) [rad] that turns the tip toward target (base frame = world here)."""
    h = heading / np.linalg.norm(heading)
    d = target - tip
    d_perp = d - d.dot(h) * h
    error = math.atan2(np.linalg.norm(d_perp), d.dot(h))
    left, up = np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])
    return min(max_bend_rad, gain * error), math.atan2(-d_perp.dot(up), d_perp.dot(left))


def steer(target_xy=(0.8, 0.25), duration_s=12.0, gain=1.0, max_bend_rad=0.35, reach_m=0.03, steering=True):
    """Runs the policy (or grows straight, steering=False); returns the closest approach [m],
    the tip path (K, 3) [m] and the Simulation."""
    scene = vinesim.load_scene(str(FLOOR))
    sim = vinesim.Simulation(scene, duration_s=duration_s)
    target = np.array([target_xy[0], target_xy[1], sim.tip()[2]])  # on the floor, at the tip's height
    sim.set_operator(knob=1.0, slider=0.8, direction="grow", bend=(0.0, 0.0))
    every = round(scene.control_period_s / sim.physics_step_s)
    path, closest = [sim.tip()], math.inf
    while sim.status == "running":
        tip = sim.tip()
        closest = min(closest, float(np.linalg.norm((target - tip)[:2])))
        if closest <= reach_m:
            break
        if steering:
            sim.set_operator(bend=joystick_toward(tip, sim.tip_direction(), target, gain, max_bend_rad))
        sim.step(every)
        path.append(sim.tip())
    return closest, np.array(path), sim


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--target", type=float, nargs=2, default=(0.8, 0.25), metavar=("X", "Y"),
                        help="the point on the floor [m]")
    parser.add_argument("--duration", type=float, default=12.0, help="time limit [s]")
    parser.add_argument("--gain", type=float, default=1.0, help="joystick bend per heading error [rad/rad]")
    parser.add_argument("--max-bend", type=float, default=0.35, help="the joystick's limit [rad]")
    args = parser.parse_args(argv)
    steered, path, sim = steer(args.target, args.duration, args.gain, args.max_bend)
    straight, _, _ = steer(args.target, args.duration, steering=False)
    print(f"closest approach to ({args.target[0]}, {args.target[1]}) m: {steered * 100:.1f} cm steered "
          f"({sim.time_s:.1f} s, grown {sim.length_m:.2f} m), {straight * 100:.1f} cm growing straight")
    return steered, straight, path


if __name__ == "__main__":
    main()
