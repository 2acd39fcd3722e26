# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Stage 2 of Delaunay MLS: the Cocone surface of the points on inner big balls.

    pvpython Examples/preliminary_surface.py [input.ply] [--output surface.vtp]
        [--screenshot surface.png] [--all-points]

The cloud is classified first (Delaunay Big-Ball Classifier), then Delaunay
Preliminary Surface triangulates the points on inner big balls. With
--all-points every point is used instead, which is how a surface is rebuilt
from an already smoothed cloud (the paper's final reconstruction).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_example_utils as utils  # noqa: E402
from paraview import simple  # noqa: E402


def main():
    parser = utils.argument_parser(__doc__.split("\n")[0])
    parser.add_argument("--all-points", action="store_true", help="triangulate every point, not the inner-ball sample")
    arguments = parser.parse_args()
    utils.load_plugin(arguments.plugin)
    cloud = utils.open_cloud(arguments.input)

    classifier = simple.DelaunayBigBallClassifier(Input=cloud)
    surface = simple.DelaunayPreliminarySurface(Input=classifier)
    surface.SampleSelection = "All Points" if arguments.all_points else "Ball Labels"
    surface.UpdatePipeline()
    print("preliminary surface: %d vertices (of %d points), %d triangles"
          % (utils.point_count(surface), utils.point_count(cloud), utils.cell_count(surface)))

    if arguments.output:
        utils.save_vtp(surface, 0, arguments.output)
    if arguments.screenshot:
        view = simple.CreateView("RenderView")
        utils.show(surface, view, representation="Surface With Edges", color=[0.85, 0.85, 0.8],
                   EdgeColor=[0.25, 0.25, 0.3])
        view.ResetCamera()
        utils.screenshot(arguments.screenshot, view)


if __name__ == "__main__":
    main()
