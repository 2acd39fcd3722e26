# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Render the figures of the Delaunay MLS method for a point cloud.

    pvpython Examples/render_figures.py [input.ply] [--output-dir Documentation/images]
        [--size 800 600] [--prefix knot]

Without an input the default cloud Data/noisy_knot.ply is used (or a noisy
torus generated here when the Data folder is missing). Under a headless
session run it inside xvfb-run. Writes, into the output folder:

  <prefix>_1_input.png                the noisy input with its outliers
  <prefix>_2_inner_balls.png          the inner big Delaunay balls (BallLabel 2)
                                      as discs of their radius (Point Gaussian,
                                      black-edged circles) over the input; only
                                      balls inside the object's bounding box
  <prefix>_3_preliminary_surface.png  the Cocone surface of the inner-ball sample
  <prefix>_4_spread_radii.png         the kept points coloured by spread radius in
                                      thirds: lowest blue, middle green, top red
  <prefix>_5_outliers.png             kept points (grey) and removed outliers (red)
  <prefix>_6_smoothed_surface.png     the preliminary surface on the smoothed points
  <prefix>_7_final_surface.png        a Cocone surface of the smoothed points

The thirds of figure 4 split the range between the 1st and 99th percentiles of
the spread radii, so that a few very long preliminary-surface edges do not
squeeze every other point into the lowest third.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_example_utils as utils  # noqa: E402
import numpy as np  # noqa: E402
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

BACKGROUND = [1.0, 1.0, 1.0]
POINT_GREY = [0.35, 0.35, 0.38]
SURFACE_GREY = [0.86, 0.86, 0.82]
OUTLIER_RED = [0.85, 0.1, 0.1]
BALL_ORANGE = [0.95, 0.55, 0.15]
THIRD_COLOURS = [0.0, 0.2, 1.0, 0.0, 0.7, 0.0, 0.9, 0.0, 0.0]  # blue, green, red


class FigureView:
    """One render view with a fixed camera, cleared between figures."""

    def __init__(self, size, bounds):
        self.size = size
        self.view = simple.CreateView("RenderView")
        self.view.ViewSize = list(size)
        self.view.OrientationAxesVisibility = 0
        if hasattr(self.view, "UseColorPaletteForBackground"):
            self.view.UseColorPaletteForBackground = 0
        self.view.Background = BACKGROUND
        self.bounds = bounds

    def clear(self):
        for source in list(simple.GetSources().values()):
            simple.Hide(source, self.view)
        for port_source in getattr(self, "_ports", []):
            simple.Hide(port_source, self.view)
        self._ports = []

    def show(self, source, port=0, **kwargs):
        display = utils.show(source, self.view, port, **kwargs)
        self._ports.append(simple.OutputPort(source, port))
        return display

    def save(self, path):
        # Frame the object, not the outliers: the camera looks at the bounds
        # of the kept points along -z (the scanner's axis for range scans),
        # tilted a little from above and from the right.
        b = self.bounds
        center = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
        direction = np.array([0.35, 0.3, 1.0])
        direction /= np.linalg.norm(direction)
        self.view.CameraFocalPoint = center
        self.view.CameraPosition = list(np.array(center) + direction)
        self.view.CameraViewUp = [0.0, 1.0, 0.0]
        self.view.ResetCamera(b)
        self.view.GetActiveCamera().Zoom(1.15)
        simple.Render(self.view)
        simple.SaveScreenshot(path, self.view, ImageResolution=list(self.size),
                              TransparentBackground=0, CompressionLevel=9)
        print("wrote %s (%d bytes)" % (path, os.path.getsize(path)))


def fetch(source, port):
    return servermanager.Fetch(source, arg1=None, arg2=None, idx=port)


def spread_thirds(smoothed_points):
    """Thresholds splitting the robust range of SpreadRadius into thirds."""
    radius = vtk_to_numpy(smoothed_points.GetPointData().GetArray("SpreadRadius"))
    low, high = np.percentile(radius, [1.0, 99.0])
    step = (high - low) / 3.0
    counts = [int(np.sum(radius <= low + step)), int(np.sum((radius > low + step) & (radius <= low + 2 * step))),
              int(np.sum(radius > low + 2 * step))]
    return low + step, low + 2 * step, counts


def main():
    parser = utils.argument_parser(__doc__.split("\n")[0])
    parser.add_argument("--output-dir", default=os.path.join(utils.REPOSITORY, "Documentation", "images"))
    parser.add_argument("--size", type=int, nargs=2, default=[800, 600], metavar=("WIDTH", "HEIGHT"))
    parser.add_argument("--prefix", help="file-name prefix (default: the input's base name)")
    parser.add_argument("--point-size", type=float, default=2.0)
    arguments = parser.parse_args()
    utils.load_plugin(arguments.plugin)
    cloud = utils.open_cloud(arguments.input)
    prefix = arguments.prefix or os.path.splitext(os.path.basename(
        arguments.input or (utils.DEFAULT_CLOUD if os.path.isfile(utils.DEFAULT_CLOUD) else "noisy_torus")))[0]
    os.makedirs(arguments.output_dir, exist_ok=True)

    def path(name):
        return os.path.join(arguments.output_dir, "%s_%s.png" % (prefix, name))

    # The whole method once; the balls and the final surface are optional ports.
    smoothing = simple.DelaunayMLSSmoothing(Input=cloud)
    smoothing.GenerateBalls = 1
    smoothing.GenerateFinalSurface = 1
    smoothing.UpdatePipeline()
    for port, name in enumerate(("smoothed points", "smoothed surface", "outliers", "preliminary surface",
                                 "balls", "final surface")):
        print("  %-20s %8d points %8d cells" % (name, utils.point_count(smoothing, port),
                                                 utils.cell_count(smoothing, port)))

    bounds = smoothing.GetDataInformation(0).GetBounds()
    input_points = utils.renderable(cloud)
    figure = FigureView(arguments.size, bounds)
    size = arguments.point_size

    # 1: the noisy input.
    figure.clear()
    figure.show(input_points, representation="Points", color=POINT_GREY, PointSize=size)
    figure.save(path("1_input"))

    # 2: inner big balls over the input, as opaque discs of their radius (flat
    # discs keep the PNG small; translucent shaded spheres triple its size).
    # Only balls inside the (5% enlarged) bounding box of the kept points are
    # drawn: an inner ball lies inside the object, so the others are labelling
    # errors that would hide everything; their number is printed.
    inner = simple.Threshold(Input=simple.OutputPort(smoothing, 4), Scalars=["POINTS", "BallLabel"],
                             LowerThreshold=2, UpperThreshold=2)
    margin = [0.05 * (bounds[2 * i + 1] - bounds[2 * i]) for i in range(3)]
    box = [bounds[2 * i] - margin[i] for i in range(3)], [bounds[2 * i + 1] + margin[i] for i in range(3)]
    inside = simple.Calculator(Input=inner, AttributeType="Point Data", ResultArrayName="InsideBox",
                               ResultArrayType="Int", Function="*".join(
                                   "(coords%s-Radius>=%.9g)*(coords%s+Radius<=%.9g)" % (axis, box[0][i], axis, box[1][i])
                                   for i, axis in enumerate("XYZ")))
    drawn = simple.Threshold(Input=inside, Scalars=["POINTS", "InsideBox"], LowerThreshold=1, UpperThreshold=1)
    drawn.UpdatePipeline()
    print("  inner big balls      %8d, %d of them inside the bounding box of the kept points"
          % (utils.point_count(inner), utils.point_count(drawn)))
    figure.clear()
    figure.show(input_points, representation="Points", color=POINT_GREY, PointSize=size)
    balls = figure.show(drawn, representation="Point Gaussian", color=BALL_ORANGE)
    balls.ShaderPreset = "Black-edged circle"
    balls.ScaleByArray = 1
    balls.SetScaleArray = ["POINTS", "Radius"]
    balls.UseScaleFunction = 0
    balls.GaussianRadius = 1.0
    balls.Opacity = 1.0
    figure.save(path("2_inner_balls"))

    # 3: the preliminary surface.
    figure.clear()
    figure.show(smoothing, 3, representation="Surface", color=SURFACE_GREY)
    figure.save(path("3_preliminary_surface"))

    # 4: spread radii in thirds (a categorical colouring of a 0/1/2 array).
    first, second, counts = spread_thirds(fetch(smoothing, 0))
    print("  spread radius thirds: <= %.4g: %d, <= %.4g: %d, above: %d" % (first, counts[0], second,
                                                                           counts[1], counts[2]))
    thirds = simple.Calculator(Input=simple.OutputPort(smoothing, 0), AttributeType="Point Data",
                               ResultArrayName="SpreadThird", ResultArrayType="Int",
                               Function="(SpreadRadius > %.9g) + (SpreadRadius > %.9g)" % (first, second))
    figure.clear()
    display = figure.show(thirds, representation="Points", PointSize=size)
    simple.ColorBy(display, ("POINTS", "SpreadThird"))
    table = simple.GetColorTransferFunction("SpreadThird")
    table.InterpretValuesAsCategories = 1
    table.Annotations = ["0", "lowest third", "1", "middle third", "2", "top third"]
    table.IndexedColors = THIRD_COLOURS
    display.SetScalarBarVisibility(figure.view, False)
    figure.save(path("4_spread_radii"))

    # 5: what was removed.
    figure.clear()
    figure.show(smoothing, 0, representation="Points", color=POINT_GREY, PointSize=size)
    figure.show(smoothing, 2, representation="Points", color=OUTLIER_RED, PointSize=size + 2)
    figure.save(path("5_outliers"))

    # 6 and 7: the smoothed surface and the final reconstruction.
    figure.clear()
    figure.show(smoothing, 1, representation="Surface", color=SURFACE_GREY)
    figure.save(path("6_smoothed_surface"))
    figure.clear()
    figure.show(smoothing, 5, representation="Surface", color=SURFACE_GREY)
    figure.save(path("7_final_surface"))


if __name__ == "__main__":
    main()
