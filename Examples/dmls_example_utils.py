# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared pieces of the pvpython examples: command line, plugin, input cloud.

The plugin is found, in this order, from --plugin, the DELAUNAYMLS_PLUGIN
environment variable, a plugin already loaded (PV_PLUGIN_PATH), a build folder
of this repository (build*/lib/paraview-*/plugins/DelaunayMLSPlugin/) and the
usual install prefixes. Without an input file the examples use the default
cloud Data/noisy_knot.ply, or generate a noisy torus with outliers when the
repository's Data folder is not next to them.
"""
import argparse
import glob
import os
import sys
import tempfile

from paraview import simple

HERE = os.path.dirname(os.path.abspath(__file__))
REPOSITORY = os.path.dirname(HERE)
DEFAULT_CLOUD = os.path.join(REPOSITORY, "Data", "noisy_knot.ply")
PLUGIN_NAME = "DelaunayMLSPlugin"


def argument_parser(description):
    """Parser with the options every example takes."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("input", nargs="?",
                        help="point cloud (.ply, .vtp, .vtk, ...); default: Data/noisy_knot.ply")
    parser.add_argument("--plugin", help="path of DelaunayMLSPlugin.so")
    parser.add_argument("--output", help="write the main output to this .vtp file")
    parser.add_argument("--screenshot", help="render the result into this .png file")
    return parser


def _plugin_candidates():
    patterns = [os.path.join(REPOSITORY, "build*", "lib", "paraview-*", "plugins", PLUGIN_NAME, PLUGIN_NAME + ".so")]
    for prefix in ("/usr/local", "/usr"):
        patterns.append(os.path.join(prefix, "lib*", "paraview-*", "plugins", PLUGIN_NAME, PLUGIN_NAME + ".so"))
        patterns.append(os.path.join(prefix, "lib", "*", "paraview-*", "plugins", PLUGIN_NAME, PLUGIN_NAME + ".so"))
    for pattern in patterns:
        for path in sorted(glob.glob(pattern)):
            yield path


def load_plugin(path=None):
    """Make the DelaunayMLS filters available in paraview.simple."""
    if hasattr(simple, "DelaunayMLSSmoothing"):
        return
    candidates = [path] if path else []
    if os.environ.get("DELAUNAYMLS_PLUGIN"):
        candidates.append(os.environ["DELAUNAYMLS_PLUGIN"])
    candidates.extend(_plugin_candidates())
    for candidate in candidates:
        if candidate and os.path.isfile(candidate):
            simple.LoadPlugin(candidate, remote=False)
            if hasattr(simple, "DelaunayMLSSmoothing"):
                print("plugin: %s" % candidate)
                return
    sys.exit("DelaunayMLS plugin not found: pass --plugin <build>/lib/paraview-5.11/plugins/"
             "DelaunayMLSPlugin/DelaunayMLSPlugin.so or set DELAUNAYMLS_PLUGIN")


def synthetic_torus_file(count=20000, seed=5):
    """A noisy torus (radii 1 and 0.4, noise 0.5% of its size) with 2% uniform
    outliers in its enlarged bounding box, written to a temporary .vtp file."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    rng = np.random.default_rng(seed)
    major, minor = 1.0, 0.4
    u = rng.uniform(0.0, 2.0 * np.pi, 4 * count)
    v = rng.uniform(0.0, 2.0 * np.pi, 4 * count)
    # Keep (u, v) with probability proportional to the area element.
    keep = rng.uniform(0.0, major + minor, 4 * count) < major + minor * np.cos(v)
    u, v = u[keep][:count], v[keep][:count]
    ring = major + minor * np.cos(v)
    surface = np.c_[ring * np.cos(u), ring * np.sin(u), minor * np.sin(v)]
    surface += rng.normal(scale=0.005 * 2 * (major + minor), size=surface.shape)
    extent = 1.2 * np.array([major + minor, major + minor, minor])
    outliers = rng.uniform(-extent, extent, size=(count // 50, 3))
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.vstack([surface, outliers]), deep=1))
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    path = os.path.join(tempfile.mkdtemp(prefix="dmls_example_"), "noisy_torus.vtp")
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(cloud)
    writer.SetDataModeToBinary()  # inline: readable with every expat
    writer.Write()
    return path


def open_cloud(path=None):
    """Reader proxy for `path`, the default cloud, or a synthetic torus."""
    if not path:
        path = DEFAULT_CLOUD if os.path.isfile(DEFAULT_CLOUD) else synthetic_torus_file()
    if not os.path.isfile(path):
        sys.exit("no such file: %s" % path)
    reader = simple.OpenDataFile(path)
    if reader is None:
        sys.exit("ParaView has no reader for %s" % path)
    reader.UpdatePipeline()
    print("input: %s, %d points" % (path, reader.GetDataInformation().GetNumberOfPoints()))
    return reader


def renderable(cloud):
    """The cloud with one vertex cell per point: ParaView draws cells, and a
    cloud read from PLY or XYZ has none."""
    if cloud.GetDataInformation().GetNumberOfCells() > 0:
        return cloud
    return simple.ConvertToPointCloud(Input=cloud, CellGenerationMode="Vertex cells")


def save_vtp(source, port, path):
    """Write one output port of `source` to a .vtp file with binary inline data."""
    simple.SaveData(path, proxy=simple.OutputPort(source, port), DataMode="Binary", CompressorType="None")
    print("wrote %s" % path)


def point_count(source, port=0):
    return source.GetDataInformation(port).GetNumberOfPoints()


def cell_count(source, port=0):
    return source.GetDataInformation(port).GetNumberOfCells()


def array_range(source, name, port=0):
    array = source.GetDataInformation(port).GetPointDataInformation().GetArrayInformation(name)
    return array.GetComponentRange(0) if array else None


def show(source, view, port=0, representation=None, color=None, **properties):
    """Show one output port in `view`: a representation type ("Points",
    "Surface", ...), a solid colour or none (None keeps ParaView's choice)."""
    # An explicit geometry representation: the plugin's per-port hints name a
    # representation type as if it were a representation proxy.
    display = simple.Show(simple.OutputPort(source, port), view, "GeometryRepresentation")
    if representation:
        display.SetRepresentationType(representation)
    if color is not None:
        display.ColorArrayName = ["POINTS", ""]
        display.AmbientColor = display.DiffuseColor = color
    for name, value in properties.items():
        setattr(display, name, value)
    return display


def screenshot(path, view, width=800, height=600):
    view.ViewSize = [width, height]
    simple.SaveScreenshot(path, view, ImageResolution=[width, height])
    print("wrote %s" % path)
