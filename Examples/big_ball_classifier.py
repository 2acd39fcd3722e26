# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Stage 1 of Delaunay MLS: label the Delaunay balls of a cloud small, outer or inner.

    pvpython Examples/big_ball_classifier.py [input.ply] [--output classified.vtp]
        [--screenshot inner_balls.png] [--rho 1.5]

Prints how many balls and points carry each label. The screenshot shows the
input points and the inner big balls (BallLabel 2) as spheres of their radius.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_example_utils as utils  # noqa: E402
from paraview import simple  # noqa: E402

BALL_LABELS = {0: "small", 1: "outer", 2: "inner"}
POINT_LABELS = {0: "on small balls only", 1: "on an outer big ball", 2: "on an inner big ball"}


def main():
    parser = utils.argument_parser(__doc__.split("\n")[0])
    parser.add_argument("--rho", type=float, default=1.5, help="big-ball ratio (default 1.5)")
    arguments = parser.parse_args()
    utils.load_plugin(arguments.plugin)
    cloud = utils.open_cloud(arguments.input)

    classifier = simple.DelaunayBigBallClassifier(Input=cloud)
    classifier.Rho = arguments.rho
    classifier.UpdatePipeline()

    # Per-label counts, from the client-side copy of the outputs (builtin session).
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy as np

    balls = simple.servermanager.Fetch(classifier, arg1=None, arg2=None, idx=1)
    points = simple.servermanager.Fetch(classifier, arg1=None, arg2=None, idx=0)
    ball_labels = np.bincount(vtk_to_numpy(balls.GetPointData().GetArray("BallLabel")).astype(int), minlength=3)
    point_labels = np.bincount(vtk_to_numpy(points.GetPointData().GetArray("PointLabel")).astype(int), minlength=3)
    print("%d Delaunay balls:" % balls.GetNumberOfPoints())
    for label, name in BALL_LABELS.items():
        print("  %-6s %8d" % (name, ball_labels[label]))
    print("%d points:" % points.GetNumberOfPoints())
    for label, name in POINT_LABELS.items():
        print("  %-22s %8d" % (name, point_labels[label]))

    if arguments.output:
        utils.save_vtp(classifier, 0, arguments.output)
    if arguments.screenshot:
        view = simple.CreateView("RenderView")
        utils.show(utils.renderable(cloud), view, representation="Points", color=[0.2, 0.2, 0.2], PointSize=1.5)
        inner = simple.Threshold(Input=simple.OutputPort(classifier, 1), Scalars=["POINTS", "BallLabel"],
                                 LowerThreshold=2, UpperThreshold=2)
        # Point Gaussian spheres whose radius is the Radius array (no scale function).
        spheres = utils.show(inner, view, representation="Point Gaussian", color=[0.9, 0.45, 0.1])
        spheres.ShaderPreset = "Sphere"
        spheres.ScaleByArray = 1
        spheres.SetScaleArray = ["POINTS", "Radius"]
        spheres.UseScaleFunction = 0
        spheres.GaussianRadius = 1.0
        spheres.Opacity = 0.35
        view.ResetCamera()
        utils.screenshot(arguments.screenshot, view)


if __name__ == "__main__":
    main()
