# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Outlier removal of vtkDelaunayMLSSmoothing on the default cloud, by its labels.

    PYTHONPATH=<build>/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \\
        /usr/bin/python3 TestDefaultCloud.py Data/noisy_knot.ply

Data/noisy_knot.ply labels each point with `kind`: 0 surface, 1 uniform outlier,
2 clustered outlier. The labels travel through the filter as a point array, so
the Outliers port can be checked point by point. With the default parameters:
- at most MAX_SURFACE_REMOVED of the surface points are removed;
- at least MIN_UNIFORM_REMOVED of the uniform outliers are removed;
- the kept and removed points account for every input point.
The share of clustered outliers removed is printed, not checked: the Walk
labelling keeps nearly all of them (the Confidence labelling removes most, at
the cost of surface points).

The final surface (Generate Final Surface) is edge-manifold, at most
MAX_BOUNDARY_SHARE of its edges border a hole, and it is the same on 1 and 2
threads: the parallel Delaunay's cell order must not reach the hole closing.
"""
import hashlib
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_testing  # noqa: E402
import numpy as np  # noqa: E402
from delaunaymls import vtkDelaunayMLSSmoothing  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

# Measured (default parameters): 6 of 30000 surface points removed,
# 483 of 600 uniform outliers (80.5%), 300 of 300 clustered outliers.
# The uniform bound guards the measured level with a margin; the method aims
# higher (the sphere test asks 75%).
MAX_SURFACE_REMOVED = 0.01
MIN_UNIFORM_REMOVED = 2.0 / 3.0
# Measured: 5,893 of 92,048 edges (6.4 %) on the boundary; 12,823 of 89,552
# (14.3 %) with MaximumHoleEdges 0.
MAX_BOUNDARY_SHARE = 0.08
KINDS = ("surface", "uniform outlier", "clustered outlier")


def main():
    checker = dmls_testing.Checker("TestDefaultCloud")
    vertices = dmls_testing.read_ply_vertices(sys.argv[1])
    points = np.c_[vertices["x"], vertices["y"], vertices["z"]].astype(np.float64)
    kind = vertices["kind"].astype(np.int8)

    def final_surface(threads, hole_edges=8):
        run = vtkDelaunayMLSSmoothing()
        run.SetInputData(dmls_testing.to_polydata(points))
        run.GenerateFinalSurfaceOn()
        run.SetNumberOfThreads(threads)
        run.SetMaximumHoleEdges(hole_edges)
        run.Update()
        polys = run.GetOutput(5).GetPolys()
        return vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)

    def edge_uses(triangles):
        edges = np.sort(np.r_[triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]], axis=1)
        _, uses = np.unique(edges, axis=0, return_counts=True)
        return uses

    if len(sys.argv) > 2 and sys.argv[2] == "--final-surface-digest":
        print(hashlib.sha256(final_surface(2).tobytes()).hexdigest())
        return
    totals = np.bincount(kind, minlength=3)
    smoothing = vtkDelaunayMLSSmoothing()
    smoothing.SetInputData(dmls_testing.to_polydata(points, {"kind": kind}))
    smoothing.Update()
    kept, removed = smoothing.GetOutput(0), smoothing.GetOutput(2)
    kept_kind = np.bincount(dmls_testing.point_array(kept, "kind"), minlength=3)
    removed_kind = (np.bincount(dmls_testing.point_array(removed, "kind"), minlength=3)
                    if removed.GetNumberOfPoints() else np.zeros(3, dtype=int))
    for i, name in enumerate(KINDS):
        print("%-18s %6d points: %6d kept, %6d removed (%.1f%%)"
              % (name, totals[i], kept_kind[i], removed_kind[i], 100.0 * removed_kind[i] / max(1, totals[i])))
    checker.check(np.array_equal(kept_kind + removed_kind, totals), "kept + removed = input, for every kind")
    checker.check(removed_kind[0] <= MAX_SURFACE_REMOVED * totals[0],
                  "at most %.0f%% of the surface points are removed (%d of %d)"
                  % (100 * MAX_SURFACE_REMOVED, removed_kind[0], totals[0]))
    checker.check(removed_kind[1] >= MIN_UNIFORM_REMOVED * totals[1],
                  "at least %.0f%% of the uniform outliers are removed (%d of %d)"
                  % (100 * MIN_UNIFORM_REMOVED, removed_kind[1], totals[1]))

    two, one = final_surface(2), final_surface(1)
    # Another process: CGAL's spatial sort shuffles with a process-wide random
    # state, so the Delaunay's cell order differs between processes.
    other = subprocess.run([sys.executable, os.path.abspath(__file__), sys.argv[1], "--final-surface-digest"],
                           check=True, capture_output=True, text=True).stdout.split()[-1]
    uses, uses_open = edge_uses(two), edge_uses(final_surface(2, 0))
    print("final surface: %d triangles, %d of %d edges on the boundary (%d of %d without closing holes)"
          % (len(two), np.sum(uses == 1), len(uses), np.sum(uses_open == 1), len(uses_open)))
    checker.check(len(two) > 0 and np.array_equal(one, two) and hashlib.sha256(two.tobytes()).hexdigest() == other,
                  "final surface: the same on 1 and 2 threads, and in another process")
    checker.check(np.all(uses <= 2), "final surface: edge-manifold")
    checker.check(np.sum(uses == 1) <= MAX_BOUNDARY_SHARE * len(uses),
                  "final surface: at most %.0f%% of the edges border a hole" % (100 * MAX_BOUNDARY_SHARE))
    checker.finish()


if __name__ == "__main__":
    main()
