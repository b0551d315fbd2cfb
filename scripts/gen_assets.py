#!/usr/bin/env python3
"""Generates the project's procedural meshes under assets/ (no downloaded models).

Rocks are noisy, anisotropic icospheres (star-shaped, nearly convex; the L1
fill uses plain icosahedra, 20 faces a rock, to keep its contact search cheap) placed
from a fixed seed, so every run sees the same tunnel. Output is plain OBJ with
fixed-precision coordinates in metres, so regenerating with the same seed
gives byte-identical files.

    python3 scripts/gen_assets.py            # writes assets/chavin/*.obj

Geometry follows the estimates of scenes-notes section 2.5 [E]:
  * L1: 35 x 35 cm duct, rock pile over x = 1.0..2.2 m of the duct (rock
    centres), angular rocks 5-18 cm across, 45-60 % of each cross-section
    solid, leaving a winding passage 12-14 cm across over the pile (see
    L1_* below for why: the rigid 10.4 cm camera cap must fit through).
    The notes' first estimate, a 5-15 cm gap with 70-90 % fill, left gaps of
    6-10 cm that no rigid cap of 10.4 cm could have passed.
  * L2: 40 x 40 cm duct with a 90-degree right turn after 2.5 m; loose
    cobbles 2-10 cm across on the floor of both legs.
The meshes are in the duct's own frame (origin at the start of the duct
centre line, x along the first segment, z up); the scene places them with
the duct's pose. If a scene changes the duct size, rerun with new values.
"""
import math
import os
import random

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Icosahedron, faces wound counter-clockwise seen from outside.
_T = (1.0 + 5.0 ** 0.5) / 2.0
_ICO_V = [(-1, _T, 0), (1, _T, 0), (-1, -_T, 0), (1, -_T, 0), (0, -1, _T), (0, 1, _T),
          (0, -1, -_T), (0, 1, -_T), (_T, 0, -1), (_T, 0, 1), (-_T, 0, -1), (-_T, 0, 1)]
_ICO_F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
          (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
          (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]


def _normalize(v):
    n = math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
    return (v[0] / n, v[1] / n, v[2] / n)


def icosphere(subdivisions):
    verts = [_normalize(v) for v in _ICO_V]
    faces = list(_ICO_F)
    for _ in range(subdivisions):
        cache = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in cache:
                va, vb = verts[a], verts[b]
                verts.append(_normalize(((va[0] + vb[0]) / 2, (va[1] + vb[1]) / 2, (va[2] + vb[2]) / 2)))
                cache[key] = len(verts) - 1
            return cache[key]

        new_faces = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            new_faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new_faces
    return verts, faces


def rotation(rng):
    """Uniform random rotation matrix (Shoemake's quaternion method)."""
    u1, u2, u3 = rng.random(), rng.random(), rng.random()
    w = math.sqrt(1 - u1) * math.sin(2 * math.pi * u2)
    x = math.sqrt(1 - u1) * math.cos(2 * math.pi * u2)
    y = math.sqrt(u1) * math.sin(2 * math.pi * u3)
    z = math.sqrt(u1) * math.cos(2 * math.pi * u3)
    return ((1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)),
            (2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)),
            (2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)))


def rock(rng, center, radius, flatten=1.0, subdivisions=1):
    """One rock: radial noise +-15 %, axes scaled 0.75-1.0, random orientation."""
    verts, faces = icosphere(subdivisions)
    axes = (rng.uniform(0.75, 1.0), rng.uniform(0.75, 1.0), rng.uniform(0.75, 1.0) * flatten)
    rot = rotation(rng) if flatten == 1.0 else ((1, 0, 0), (0, 1, 0), (0, 0, 1))
    out = []
    for v in verts:
        s = radius * rng.uniform(0.85, 1.15)
        p = (v[0] * s * axes[0], v[1] * s * axes[1], v[2] * s * axes[2])
        q = tuple(sum(rot[i][j] * p[j] for j in range(3)) for i in range(3))
        out.append((center[0] + q[0], center[1] + q[1], center[2] + q[2]))
    return out, faces


def write_obj(path, rocks, header):
    lines = ["# " + h for h in header]
    offset = 1
    for verts, faces in rocks:
        lines += ["v %.6f %.6f %.6f" % v for v in verts]
        lines += ["f %d %d %d" % (a + offset, b + offset, c + offset) for a, b, c in faces]
        offset += len(verts)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


# L1 passage [E]. The robot of Location 1 got past the rocks with its rigid camera cap (10.4 cm inner diameter,
# paper; outer diameter about 11 cm [E]). A rock cannot squeeze like the fabric, so a pile it got through must
# leave a passage at least as wide as the cap: gaps of 6-10 cm (the first estimate of scenes-notes 2.5) would
# have stopped the real cap, and did stop it in the twin. The passage here is 12-14 cm across everywhere. It runs
# over the pile, as rocks settle to the floor and leave their gap under the ceiling (the paper counts "navigation
# over rocks" among the robot's strengths): it leaves the floor at the foot of the pile, climbs to the ceiling
# along the pile's slope and winds from side to side.
L1_HALF_M = 0.35 / 2              # duct half-width and half-height (35 x 35 cm)
L1_FILL_X_M = (1.0, 2.2)          # extent of the rock fill along the duct
L1_RISE_END_X_M = 1.8             # the passage reaches the ceiling here
L1_PASSAGE_R_M = (0.060, 0.070)   # passage radius range: 12-14 cm clear for the ~11 cm cap
L1_WIND_M, L1_WIND_PERIOD_M = 0.04, 1.2   # lateral winding amplitude and period
L1_ROCK_R_M = (0.025, 0.09)       # rock radii: 5-18 cm across


def l1_passage(x, phase):
    """Centre (y, z) and radius [m] of the free passage at duct coordinate x."""
    x0, x1 = L1_FILL_X_M
    r = 0.5 * (L1_PASSAGE_R_M[0] + L1_PASSAGE_R_M[1]) + 0.5 * (L1_PASSAGE_R_M[1] - L1_PASSAGE_R_M[0]) * math.sin(
        2 * math.pi * x / 0.5)
    z_floor, z_ceiling = -L1_HALF_M + r, L1_HALF_M - r  # the passage touching the floor / the ceiling
    s = min(1.0, max(0.0, (x - x0) / (L1_RISE_END_X_M - x0)))
    z = z_floor + (z_ceiling - z_floor) * s * s * (3 - 2 * s)  # smoothstep: the pile's slope, steepest ~22 deg
    y = L1_WIND_M * math.sin(2 * math.pi * (x - x0) / L1_WIND_PERIOD_M + phase)
    return y, z, r


def _point_triangle_distance(p, a, b, c):
    """Euclidean distance from point p to triangle abc (Ericson, Real-Time Collision Detection, 5.1.5)."""
    def sub(u, v): return (u[0] - v[0], u[1] - v[1], u[2] - v[2])
    def dot(u, v): return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
    ab, ac, ap = sub(b, a), sub(c, a), sub(p, a)
    d1, d2 = dot(ab, ap), dot(ac, ap)
    if d1 <= 0 and d2 <= 0: return math.dist(p, a)
    bp = sub(p, b)
    d3, d4 = dot(ab, bp), dot(ac, bp)
    if d3 >= 0 and d4 <= d3: return math.dist(p, b)
    vc = d1 * d4 - d3 * d2
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        v = d1 / (d1 - d3)
        return math.dist(p, (a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2]))
    cp = sub(p, c)
    d5, d6 = dot(ab, cp), dot(ac, cp)
    if d6 >= 0 and d5 <= d6: return math.dist(p, c)
    vb = d5 * d2 - d1 * d6
    if vb <= 0 and d2 >= 0 and d6 <= 0:
        w = d2 / (d2 - d6)
        return math.dist(p, (a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2]))
    va = d3 * d6 - d5 * d4
    if va <= 0 and (d4 - d3) >= 0 and (d5 - d6) >= 0:
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        return math.dist(p, (b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2])))
    denom = 1.0 / (va + vb + vc)
    v, w = vb * denom, vc * denom
    return math.dist(p, (a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w))


def l1_rock_fill(seed=20180801):
    rng = random.Random(seed)
    x0, x1 = L1_FILL_X_M
    phase = rng.uniform(0, 2 * math.pi)
    rocks, centres = [], []
    step = 0.05
    inner = L1_HALF_M - 0.03  # rock centres stay inside the duct; rocks may touch the walls
    nx, ny = int((x1 - x0) / step) + 1, int(2 * inner / step) + 1
    for i in range(nx):
        for j in range(ny):
            for k in range(ny):
                c = (x0 + i * step + rng.uniform(-0.02, 0.02),
                     max(-inner, min(inner, -inner + j * step + rng.uniform(-0.02, 0.02))),
                     max(-inner, min(inner, -inner + k * step + rng.uniform(-0.02, 0.02))))
                # Near the passage rocks shrink (or are left out) to keep it open. The passage is the tube swept
                # by a ball of the passage radius along its centre line; the clearance is the distance to that
                # tube, taken over the centre line within 20 cm along x (1 cm steps).
                clear = min(math.dist(c, (x, y, z)) - r
                            for x, (y, z, r) in ((x, l1_passage(x, phase))
                                                 for x in (c[0] + 0.01 * f for f in range(-20, 21))))
                r = min(rng.uniform(*L1_ROCK_R_M), clear / 1.15)  # 1.15: largest radial noise
                if r < L1_ROCK_R_M[0]:
                    continue
                if any(math.dist(c, o) < 0.35 * (r + ro) for o, ro in centres):
                    continue
                centres.append((c, r))
                # Icosahedra (20 faces): angular rocks, and few triangles for the contact search.
                rocks.append(rock(rng, c, r, subdivisions=0))
    # Check the passage on the triangles themselves: every cross-section, sampled every 1 cm along the fill
    # and 5 cm beyond it, keeps at least its nominal radius (less 1 mm for the sampling) clear of every rock.
    narrowest = math.inf
    for n in range(int(round((x1 - x0 + 0.1) / 0.01)) + 1):
        x = x0 - 0.05 + 0.01 * n
        y, z, r = l1_passage(x, phase)
        p = (x, y, z)
        for (c, rc), (verts, faces) in zip(centres, rocks):
            if math.dist(p, c) - 1.15 * rc > r + 0.01:
                continue
            for a, b, cc in faces:
                d = _point_triangle_distance(p, verts[a], verts[b], verts[cc])
                narrowest = min(narrowest, d)
                assert d >= r - 0.001, "passage closed at x = %.2f m: %.3f m < %.3f m" % (x, d, r)
    write_obj(os.path.join(ROOT, "assets", "chavin", "l1_rock_fill.obj"), rocks,
              ["Chavin L1 rock fill, generated by scripts/gen_assets.py (seed %d)." % seed,
               "Duct frame [m]: x along the duct, origin at the duct mouth centre; %d rocks." % len(rocks),
               "Passage over the pile 12-14 cm across (rigid 10.4 cm camera cap); narrowest clear radius %.3f m."
               % narrowest])
    return len(rocks), narrowest


def l2_rubble(seed=20180802):
    rng = random.Random(seed)
    floor = -0.40 / 2
    rocks = []
    for _ in range(30):
        r = rng.uniform(0.01, 0.05)  # 2-10 cm across
        s = rng.uniform(0.3, 4.7)    # position along the 2.5 m + 2.5 m centre line
        lateral = rng.uniform(-0.15, 0.15)
        if s < 2.5:
            c = (s, lateral, floor + 0.6 * r * 0.9)
        else:
            c = (2.5 + lateral, -(s - 2.5), floor + 0.6 * r * 0.9)
        rocks.append(rock(rng, c, r, flatten=0.6))
    write_obj(os.path.join(ROOT, "assets", "chavin", "l2_rubble.obj"), rocks,
              ["Chavin L2 floor cobbles, generated by scripts/gen_assets.py (seed %d)." % seed,
               "Duct frame [m]: first leg along +x (2.5 m), second leg along -y after the right turn."])
    return len(rocks)


if __name__ == "__main__":
    print("l1_rock_fill.obj: %d rocks, narrowest passage radius %.3f m" % l1_rock_fill())
    print("l2_rubble.obj: %d cobbles" % l2_rubble())
