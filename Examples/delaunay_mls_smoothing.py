# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Delaunay MLS Smoothing, the all-in-one filter: clean and smooth a noisy point cloud.

    pvpython Examples/delaunay_mls_smoothing.py [input.ply] [--output smoothed.vtp]
        [--surface surface.vtp] [--screenshot result.png] [--final-surface]

No parameter needs tuning. Writes the smoothed points (with SpreadRadius,
SpreadSize, FitDegree, OnPreliminarySurface, Normals and the input's arrays),
optionally the smoothed surface, and prints what each stage produced and how
long it took.
"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_example_utils as utils  # noqa: E402
from paraview import simple  # noqa: E402

PORTS = ["Smoothed Points", "Smoothed Surface", "Outliers", "Preliminary Surface", "Balls", "Final Surface"]


def main():
    parser = utils.argument_parser(__doc__.split("\n")[0])
    parser.add_argument("--surface", help="write the smoothed surface to this .vtp file")
    parser.add_argument("--final-surface", action="store_true",
                        help="also reconstruct a surface from the smoothed points (port 5)")
    arguments = parser.parse_args()
    utils.load_plugin(arguments.plugin)
    cloud = utils.open_cloud(arguments.input)

    smoothing = simple.DelaunayMLSSmoothing(Input=cloud)
    smoothing.GenerateFinalSurface = 1 if arguments.final_surface else 0
    start = time.time()
    smoothing.UpdatePipeline()
    print("Delaunay MLS Smoothing took %.2f s" % (time.time() - start))
    algorithm = smoothing.GetClientSideObject()
    if hasattr(algorithm, "GetClassificationTime"):  # with the delaunaymls Python package
        print("  classification %.2f s, surface %.2f s, smoothing %.2f s"
              % (algorithm.GetClassificationTime(), algorithm.GetSurfaceTime(), algorithm.GetSmoothingTime()))
    for port, name in enumerate(PORTS):
        print("  port %d %-20s %8d points %8d cells"
              % (port, name, utils.point_count(smoothing, port), utils.cell_count(smoothing, port)))

    if arguments.output:
        utils.save_vtp(smoothing, 0, arguments.output)
    if arguments.surface:
        utils.save_vtp(smoothing, 1, arguments.surface)
    if arguments.screenshot:
        view = simple.CreateView("RenderView")
        utils.show(smoothing, view, 5 if arguments.final_surface else 1, representation="Surface",
                   color=[0.85, 0.85, 0.8])
        view.ResetCamera()
        utils.screenshot(arguments.screenshot, view)


if __name__ == "__main__":
    main()
