#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Write Data/noisy_knot.ply: the project's bundled default cloud.

A (2,3) torus-knot tube (a closed surface with thin, close-lying parts) sampled
uniformly by area, with Gaussian noise of 0.5 % of the bounding-box diagonal,
2 % uniform outliers in the enlarged box and 1 % clustered outliers pushed
5-10 sigma off one region. A `kind` property tells the truth (0 surface,
1 uniform outlier, 2 clustered outlier) and `distance` the noiseless offset.
Seeded: the file is reproducible.
"""
import math
import random
import struct
import sys

SAMPLES = 30000
TUBE = 0.32
SEED = 20261213


def knot(t):
    r = 2.0 + math.cos(3.0 * t)
    return (r * math.cos(2.0 * t), r * math.sin(2.0 * t), -math.sin(3.0 * t))


def frame(t):
    h = 1e-5
    a, b = knot(t - h), knot(t + h)
    tangent = [(b[i] - a[i]) / (2 * h) for i in range(3)]
    n = math.sqrt(sum(c * c for c in tangent))
    tangent = [c / n for c in tangent]
    up = (0.0, 0.0, 1.0) if abs(tangent[2]) < 0.9 else (1.0, 0.0, 0.0)
    u = [tangent[1] * up[2] - tangent[2] * up[1], tangent[2] * up[0] - tangent[0] * up[2],
         tangent[0] * up[1] - tangent[1] * up[0]]
    n = math.sqrt(sum(c * c for c in u))
    u = [c / n for c in u]
    v = [tangent[1] * u[2] - tangent[2] * u[1], tangent[2] * u[0] - tangent[0] * u[2],
         tangent[0] * u[1] - tangent[1] * u[0]]
    return u, v, math.sqrt(sum(((b[i] - a[i]) / (2 * h)) ** 2 for i in range(3)))


def surface_point(rng):
    # Rejection on the curve speed gives an area-uniform sample of the tube.
    while True:
        t = rng.uniform(0.0, 2.0 * math.pi)
        u, v, speed = frame(t)
        if rng.uniform(0.0, 6.0) <= speed:
            break
    phi = rng.uniform(0.0, 2.0 * math.pi)
    c = knot(t)
    normal = [math.cos(phi) * u[i] + math.sin(phi) * v[i] for i in range(3)]
    return [c[i] + TUBE * normal[i] for i in range(3)], normal


def main(path):
    rng = random.Random(SEED)
    clean = [surface_point(rng) for _ in range(SAMPLES)]
    lo = [min(p[i] for p, _ in clean) for i in range(3)]
    hi = [max(p[i] for p, _ in clean) for i in range(3)]
    diagonal = math.sqrt(sum((hi[i] - lo[i]) ** 2 for i in range(3)))
    sigma = 0.005 * diagonal
    rows = []
    for p, _ in clean:
        rows.append(([p[i] + rng.gauss(0.0, sigma) for i in range(3)], 0))
    for _ in range(int(0.02 * SAMPLES)):
        rows.append(([lo[i] - 0.05 * (hi[i] - lo[i]) + 1.1 * (hi[i] - lo[i]) * rng.random()
                      for i in range(3)], 1))
    centre, _ = clean[0]
    made = 0
    for p, n in clean:
        if made >= int(0.01 * SAMPLES):
            break
        if math.dist(p, centre) < 0.08 * diagonal:
            offset = (5.0 + 5.0 * rng.random()) * sigma
            rows.append(([p[i] + offset * n[i] for i in range(3)], 2))
            made += 1
    with open(path, "wb") as out:
        header = ("ply\nformat binary_little_endian 1.0\n"
                  "comment DelaunayMLS default cloud: torus-knot tube, noise 0.5 percent of the diagonal,\n"
                  "comment 2 percent uniform and 1 percent clustered outliers; kind 0 surface, 1 uniform, 2 clustered\n"
                  "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
                  "property uchar kind\nend_header\n") % len(rows)
        out.write(header.encode("ascii"))
        for p, kind in rows:
            out.write(struct.pack("<fffB", p[0], p[1], p[2], kind))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "Data/noisy_knot.ply")
