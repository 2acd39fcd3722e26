# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Helpers shared by the Python tests: synthetic noisy clouds and small checks.

Works with /usr/bin/python3 (ParaView's vtkmodules on the path) and with
pvpython/pvbatch. Every cloud is generated from a fixed seed, so a test sees the
same points on every run.
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def unit_directions(rng, count):
    """`count` directions uniformly distributed on the unit sphere."""
    d = rng.normal(size=(count, 3))
    return d / np.linalg.norm(d, axis=1)[:, None]


def noisy_sphere(count=8000, sigma=0.005, outlier_fraction=0.02, box=1.5, seed=1):
    """Unit sphere sampled at `count` points with Gaussian noise `sigma` on every
    coordinate, plus `outlier_fraction * count` points uniform in [-box, box]^3.

    Returns (points, is_outlier, clean) where `clean` are the noise-free samples
    of the inliers (in the same order as the first `count` points)."""
    rng = np.random.default_rng(seed)
    clean = unit_directions(rng, count)
    inliers = clean + rng.normal(scale=sigma, size=(count, 3))
    outliers = rng.uniform(-box, box, size=(int(round(outlier_fraction * count)), 3))
    points = np.vstack([inliers, outliers])
    is_outlier = np.r_[np.zeros(count, dtype=bool), np.ones(len(outliers), dtype=bool)]
    return points, is_outlier, clean


def noisy_torus(count=100000, major=1.0, minor=0.35, sigma=0.004, outlier_fraction=0.01, seed=7):
    """Torus around z (radii `major`, `minor`) sampled uniformly by area, with
    Gaussian noise and uniform outliers in its enlarged bounding box."""
    rng = np.random.default_rng(seed)
    u = rng.uniform(0.0, 2.0 * np.pi, count)
    # Area density of the tube angle v is proportional to major + minor*cos(v).
    v = np.empty(0)
    while len(v) < count:
        candidate = rng.uniform(0.0, 2.0 * np.pi, 2 * count)
        accept = rng.uniform(0.0, major + minor, 2 * count) < major + minor * np.cos(candidate)
        v = np.r_[v, candidate[accept]]
    v = v[:count]
    ring = major + minor * np.cos(v)
    points = np.c_[ring * np.cos(u), ring * np.sin(u), minor * np.sin(v)]
    points += rng.normal(scale=sigma, size=points.shape)
    extent = np.array([major + minor, major + minor, minor]) * 1.2
    outliers = rng.uniform(-extent, extent, size=(int(round(outlier_fraction * count)), 3))
    return np.vstack([points, outliers])


PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
             "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
             "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read_ply_vertices(path):
    """Every property of the vertex element of a PLY file (ASCII or binary,
    the vertex element first, no list properties) as a dict of numpy arrays.
    ParaView's reader keeps only the coordinates, normals and colours."""
    with open(path, "rb") as stream:
        data = stream.read()
    end = data.index(b"end_header") + len(b"end_header")
    end = data.index(b"\n", end) + 1
    header = data[:end].decode("ascii").split("\n")
    file_format, count, fields, in_vertex = None, 0, [], False
    for line in header:
        words = line.split()
        if not words:
            continue
        if words[0] == "format":
            file_format = words[1]
        elif words[0] == "element":
            in_vertex = words[1] == "vertex"
            if in_vertex:
                count = int(words[2])
            elif not fields:
                raise ValueError("%s: the vertex element is not the first one" % path)
        elif words[0] == "property" and in_vertex:
            if words[1] == "list":
                raise ValueError("%s: list property in the vertex element" % path)
            fields.append((words[2], PLY_TYPES[words[1]]))
    if file_format == "ascii":
        rows = np.loadtxt(data[end:].decode("ascii").split("\n")[:count], ndmin=2)
        return {name: rows[:, i].astype(kind) for i, (name, kind) in enumerate(fields)}
    order = "<" if file_format == "binary_little_endian" else ">"
    records = np.frombuffer(data, dtype=np.dtype([(n, order + k) for n, k in fields]), count=count, offset=end)
    return {name: records[name].copy() for name, _ in fields}


def to_polydata(points, arrays=None, vertices=False):
    """vtkPolyData holding `points` (N x 3) and the named point arrays of the dict
    `arrays`; with `vertices` one vertex cell per point."""
    polydata = vtkPolyData()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=1))
    polydata.SetPoints(vtk_points)
    for name, values in (arrays or {}).items():
        array = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
        array.SetName(name)
        polydata.GetPointData().AddArray(array)
    if vertices:
        count = len(points)
        offsets = numpy_to_vtkIdTypeArray(np.arange(count + 1, dtype=np.int64), deep=1)
        connectivity = numpy_to_vtkIdTypeArray(np.arange(count, dtype=np.int64), deep=1)
        cells = vtkCellArray()
        cells.SetData(offsets, connectivity)
        polydata.SetVerts(cells)
    return polydata


def write_vtp(polydata, path):
    """Write `polydata` to the .vtp file `path` with binary inline data.

    Not appended: with the expat of Debian 12 (reparse deferral) the XML readers
    of ParaView 5.11's VTK fail on files whose data is appended."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(polydata)
    writer.SetDataModeToBinary()
    if writer.Write() != 1:
        raise RuntimeError("could not write " + path)


def point_array(dataset, name):
    """The point array `name` of `dataset` as a numpy array (fails if missing)."""
    array = dataset.GetPointData().GetArray(name)
    if array is None:
        raise AssertionError("point array %r is missing; arrays: %s" % (name, array_names(dataset)))
    return vtk_to_numpy(array)


def array_names(dataset):
    data = dataset.GetPointData()
    return [data.GetArrayName(i) for i in range(data.GetNumberOfArrays())]


def points_of(dataset):
    if dataset.GetNumberOfPoints() == 0:
        return np.zeros((0, 3))
    return vtk_to_numpy(dataset.GetPoints().GetData()).astype(np.float64)


class Checker:
    """Collects failed expectations so that one run reports all of them."""

    def __init__(self, name):
        self.name = name
        self.failures = []

    def check(self, condition, message):
        print(("ok      " if condition else "FAILED  ") + message)
        sys.stdout.flush()
        if not condition:
            self.failures.append(message)
        return condition

    def finish(self):
        if self.failures:
            print("%s: %d check(s) failed" % (self.name, len(self.failures)))
            sys.exit(1)
        print("%s: all checks passed" % self.name)
        sys.exit(0)
