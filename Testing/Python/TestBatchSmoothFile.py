# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Smooth a point-cloud file into a .vtp file with pvbatch, then read it back.

    pvbatch TestBatchSmoothFile.py --plugin DelaunayMLSPlugin.so input.ply output.vtp

The pipeline is reader -> Delaunay MLS Smoothing -> XML PolyData writer with
binary inline data (no appended block). The test checks that the file is an
XML PolyData file whose arrays are all binary inline, and that reading it back
gives the points, vertex cells and arrays of the filter's Smoothed Points.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ElementTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_testing  # noqa: E402
import numpy as np  # noqa: E402
from paraview import servermanager, simple  # noqa: E402

EXPECTED_ARRAYS = ["SpreadRadius", "SpreadSize", "FitDegree", "OnPreliminarySurface", "Normals",
                   "vtkOriginalPointIds"]


def xml_header(path):
    """The XML of a .vtp file whose data is inline (the whole file parses)."""
    return ElementTree.parse(path).getroot()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--plugin", required=True)
    parser.add_argument("input")
    parser.add_argument("output")
    arguments = parser.parse_args()
    checker = dmls_testing.Checker("TestBatchSmoothFile")

    simple.LoadPlugin(arguments.plugin, remote=False)
    reader = simple.OpenDataFile(arguments.input)
    checker.check(reader is not None, "ParaView has a reader for %s" % arguments.input)
    smoothing = simple.DelaunayMLSSmoothing(Input=reader)
    if os.path.exists(arguments.output):
        os.remove(arguments.output)
    writer = simple.XMLPolyDataWriter(Input=simple.OutputPort(smoothing, 0), FileName=arguments.output,
                                      DataMode="Binary", CompressorType="None")
    writer.UpdatePipeline()
    count = smoothing.GetDataInformation(0).GetNumberOfPoints()
    print("%s: %d input points, %d smoothed points written to %s (%d bytes)"
          % (os.path.basename(arguments.input), reader.GetDataInformation().GetNumberOfPoints(), count,
             arguments.output, os.path.getsize(arguments.output) if os.path.exists(arguments.output) else 0))
    if not checker.check(os.path.isfile(arguments.output), "the writer created the output file"):
        checker.finish()
    checker.check(count > 0.9 * reader.GetDataInformation().GetNumberOfPoints(),
                  "most input points are written (%d)" % count)

    root = xml_header(arguments.output)
    checker.check(root.tag == "VTKFile" and root.get("type") == "PolyData", "the file is an XML PolyData file")
    formats = {array.get("format") for array in root.iter("DataArray")}
    checker.check(formats == {"binary"}, "every DataArray is binary inline (formats %s)" % sorted(formats))
    checker.check(root.find("AppendedData") is None, "the file has no appended data block")
    piece = root.find("./PolyData/Piece")
    checker.check(piece is not None and int(piece.get("NumberOfPoints")) == count,
                  "the header declares the %d points" % count)

    # Read back through a fresh reader and compare with the filter's output.
    back = simple.XMLPolyDataReader(FileName=[arguments.output])
    back.UpdatePipeline()
    read = servermanager.Fetch(back)
    written = smoothing.GetClientSideObject().GetOutputDataObject(0)
    checker.check(read.GetNumberOfPoints() == count, "the file reads back with %d points (%d)"
                  % (count, read.GetNumberOfPoints()))
    checker.check(read.GetNumberOfVerts() == written.GetNumberOfVerts(),
                  "the vertex cells read back (%d)" % read.GetNumberOfVerts())
    names = dmls_testing.array_names(read)
    for name in EXPECTED_ARRAYS:
        checker.check(name in names, "array %s reads back (arrays: %s)" % (name, names))
    if read.GetNumberOfPoints() == count:
        gap = float(np.abs(dmls_testing.points_of(read) - dmls_testing.points_of(written)).max())
        checker.check(gap == 0.0, "positions read back exactly (max difference %g)" % gap)
        for name in ("SpreadRadius", "Normals"):
            if name in names:
                same = np.array_equal(dmls_testing.point_array(read, name), dmls_testing.point_array(written, name))
                checker.check(same, "%s reads back exactly" % name)
    checker.finish()


if __name__ == "__main__":
    main()
