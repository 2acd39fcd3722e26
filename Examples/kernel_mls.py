# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Stage 3 of Delaunay MLS: MLS projection with the Delaunay kernel of the preliminary surface.

    pvpython Examples/kernel_mls.py [input.ply] [--output smoothed.vtp]
        [--screenshot smoothed.png] [--passes 2] [--one-ring]

Chains the three stage filters by hand: Delaunay Big-Ball Classifier ->
Delaunay Preliminary Surface -> Delaunay Kernel MLS, whose two inputs are the
classified points (Input) and the preliminary surface (Surface). This is what
Delaunay MLS Smoothing does in one filter; the stages let you inspect or
replace one of them. Prints the outliers removed and the spread statistics.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_example_utils as utils  # noqa: E402
from paraview import simple  # noqa: E402


def main():
    parser = utils.argument_parser(__doc__.split("\n")[0])
    parser.add_argument("--passes", type=int, default=2, help="MLS passes (default 2)")
    parser.add_argument("--one-ring", action="store_true",
                        help="spread = 1-ring on the preliminary surface (the paper's literal reading)")
    arguments = parser.parse_args()
    utils.load_plugin(arguments.plugin)
    cloud = utils.open_cloud(arguments.input)

    classifier = simple.DelaunayBigBallClassifier(Input=cloud)
    surface = simple.DelaunayPreliminarySurface(Input=classifier)
    mls = simple.DelaunayKernelMLS(Input=simple.OutputPort(classifier, 0), Surface=surface)
    mls.NumberOfPasses = arguments.passes
    mls.SpreadMode = "One Ring" if arguments.one_ring else "Ball"
    mls.UpdatePipeline()

    kept, outliers = utils.point_count(mls, 0), utils.point_count(mls, 2)
    print("smoothed points: %d, outliers: %d (%.1f%% of the input)"
          % (kept, outliers, 100.0 * outliers / max(1, utils.point_count(cloud))))
    radius = utils.array_range(mls, "SpreadRadius")
    size = utils.array_range(mls, "SpreadSize")
    if radius and size:
        print("spread radius in [%.4g, %.4g], spread size in [%d, %d]" % (radius + tuple(int(s) for s in size)))
    print("smoothed surface: %d triangles" % utils.cell_count(mls, 1))

    if arguments.output:
        utils.save_vtp(mls, 0, arguments.output)
    if arguments.screenshot:
        view = simple.CreateView("RenderView")
        points = utils.show(mls, view, 0, representation="Points", PointSize=2)
        simple.ColorBy(points, ("POINTS", "SpreadRadius"))
        points.RescaleTransferFunctionToDataRange(True, False)
        points.SetScalarBarVisibility(view, True)
        utils.show(mls, view, 2, representation="Points", color=[0.85, 0.1, 0.1], PointSize=3)
        view.ResetCamera()
        utils.screenshot(arguments.screenshot, view)


if __name__ == "__main__":
    main()
