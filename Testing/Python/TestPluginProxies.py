# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every proxy of the DelaunayMLS plugin, driven from pvpython.

    pvpython TestPluginProxies.py --plugin DelaunayMLSPlugin.so --data bun000.ply --temp DIR \
        [--python-package <build>/lib/python3.11/site-packages]

For each of the four proxies:
- every property is given a value other than its XML default, inside its
  domain; after the update the VTK object's getter (named after the XML
  command) must return that value, which catches XML/C++ name mismatches and
  properties the test does not know about;
- the proxy runs on real data (the bun000 range scan, or a synthetic noisy
  sphere with outliers, which has an inside) and its outputs have sane point
  counts and the documented arrays.
Then the stages are chained in pvpython, Classifier -> Preliminary Surface ->
Kernel MLS (two inputs), and compared with the all-in-one filter.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_testing  # noqa: E402
import numpy as np  # noqa: E402
from paraview import simple  # noqa: E402

checker = dmls_testing.Checker("TestPluginProxies")

# A value other than the XML default for every property, by proxy XML name.
NON_DEFAULTS = {
    "DelaunayMLSSmoothing": {
        "Rho": 1.7, "KNeighbors": 7, "BigBallRule": 1, "ThetaFF": 12.0, "ThetaIF": 6.0,
        "TraverseSparseCells": 0, "OutlierSpacingFactor": 4.0, "LeaveOutSparsePoints": 0, "SampleSide": 1, "CoconeAngle": 25.0,
        "MaximumEdgeFactor": 6.0, "SpreadMode": 0, "SpreadCenter": 1, "Kernel": 1, "KeepRule": 1,
        "PolynomialDegree": 1, "NumberOfPasses": 3, "MinimumPointsQuadratic": 8, "MinimumPointsPlane": 4,
        "RadiusClamp": 4.0, "ResidualThreshold": 6.0, "SameSideTolerance": 2.0, "SheetGapRatio": 3.0, "SheetGapNoiseWidths": 1.5, "MaximumSpreadSize": 40, "SpreadSizeNoiseFactor": 10.0, "KeepNoiseWidths": 2.0, "MaximumMoveNoiseWidths": 6.0, "IsolatedMoveNoiseWidths": 2.0, "OverSurfaceVotes": 8, "LayerProbeVotes": 5, "MaximumResidualNoiseWidths": 2.0, "DetailVarianceRatio": 2.0, "WideFitNoiseWidths": 2.0, "MinimumSpreadSize": 12, "SpreadFloorNoiseFactor": 20.0, "RemoveFloatingPoints": 1, "DropOutliers": 0, "GenerateBalls": 1,
        "GenerateFinalSurface": 1, "NumberOfThreads": 2, "Labeling": 1, "SparseSampleFactor": 4.0, "SparseLayerFactor": 2.0,
        "EdgeSpacingFactor": 5.0, "MinimumComponentFraction": 0.1, "SpreadScale": 1.2,
        "ManifoldSurface": 1, "MaximumHoleEdges": 5, "WatertightFinalSurface": 1,
    },
    "DelaunayMLSBigBallClassifier": {
        "Rho": 1.8, "KNeighbors": 6, "BigBallRule": 1, "ThetaFF": 14.0, "ThetaIF": 7.0,
        "TraverseSparseCells": 0, "OutlierSpacingFactor": 5.0, "LeaveOutSparsePoints": 0, "NumberOfThreads": 1, "Labeling": 1,
    },
    "DelaunayMLSPreliminarySurface": {
        "SampleSelection": 1, "SampleSide": 1, "CoconeAngle": 30.0, "MaximumEdgeFactor": 5.0,
        "NumberOfThreads": 1, "SparseSampleFactor": 0.0, "SparseLayerFactor": 0.0, "EdgeSpacingFactor": 4.0,
        "MinimumComponentFraction": 0.0, "ManifoldSurface": 1, "MaximumHoleEdges": 5, "Watertight": 1,
    },
    "DelaunayMLSKernelSmoothing": {
        "SpreadMode": 0, "SpreadCenter": 1, "Kernel": 1, "KeepRule": 1, "PolynomialDegree": 1,
        "NumberOfPasses": 3, "MinimumPointsQuadratic": 7, "MinimumPointsPlane": 4, "RadiusClamp": 3.0,
        "ResidualThreshold": 5.0, "SameSideTolerance": 0.0, "SheetGapRatio": 0.0, "SheetGapNoiseWidths": 0.0, "MaximumSpreadSize": 50, "SpreadSizeNoiseFactor": 0.0, "KeepNoiseWidths": 0.0, "MaximumMoveNoiseWidths": 0.0, "IsolatedMoveNoiseWidths": 0.0, "OverSurfaceVotes": 0, "LayerProbeVotes": 0, "MaximumResidualNoiseWidths": 1.5, "DetailVarianceRatio": 0.0, "WideFitNoiseWidths": 0.0, "MinimumSpreadSize": 0, "SpreadFloorNoiseFactor": 0.0, "RemoveFloatingPoints": 1, "DropOutliers": 0, "NumberOfThreads": 1, "SpreadScale": 0.8,
    },
}


def value_properties(proxy):
    """Names of the non-input properties of a proxy."""
    names = []
    iterator = proxy.SMProxy.NewPropertyIterator()
    iterator.Begin()
    while not iterator.IsAtEnd():
        prop = iterator.GetProperty()
        if not prop.IsA("vtkSMInputProperty") and not prop.GetInformationOnly():
            names.append(iterator.GetKey())
        iterator.Next()
    return sorted(names)


def in_domains(prop, value):
    """Whether `value` lies in every range, enumeration and boolean domain of `prop`."""
    inside = True
    iterator = prop.NewDomainIterator()
    iterator.Begin()
    while not iterator.IsAtEnd():
        domain = iterator.GetDomain()
        if domain.IsA("vtkSMDoubleRangeDomain") or domain.IsA("vtkSMIntRangeDomain"):
            if domain.GetMinimumExists(0) and value < domain.GetMinimum(0):
                inside = False
            if domain.GetMaximumExists(0) and value > domain.GetMaximum(0):
                inside = False
        elif domain.IsA("vtkSMEnumerationDomain"):
            inside = inside and value in [domain.GetEntryValue(i) for i in range(domain.GetNumberOfEntries())]
        elif domain.IsA("vtkSMBooleanDomain"):
            inside = inside and value in (0, 1)
        iterator.Next()
    return inside


def set_non_defaults(proxy):
    """Give every property its NON_DEFAULTS value; returns {name: (command, value)}."""
    xml_name = proxy.SMProxy.GetXMLName()
    wanted = NON_DEFAULTS[xml_name]
    names = value_properties(proxy)
    checker.check(sorted(wanted) == names,
                  "%s: the test covers exactly the proxy's properties (missing %s, unknown %s)"
                  % (xml_name, sorted(set(names) - set(wanted)), sorted(set(wanted) - set(names))))
    commands = {}
    for name in names:
        if name not in wanted:
            continue
        prop = proxy.GetProperty(name).SMProperty
        default = prop.GetElement(0)
        value = wanted[name]
        checker.check(not math.isclose(default, value),
                      "%s.%s: %r differs from the XML default %r" % (xml_name, name, value, default))
        checker.check(in_domains(prop, value), "%s.%s: %r is inside the property's domain" % (xml_name, name, value))
        prop.SetElement(0, value)
        commands[name] = (prop.GetCommand(), value)
    proxy.UpdateVTKObjects()
    return commands


def check_vtk_object(proxy, commands):
    """The VTK object behind the proxy holds the values set on the proxy.

    Its getters are reachable from Python once the delaunaymls package (the
    Python wrapping of the same classes) is imported."""
    xml_name = proxy.SMProxy.GetXMLName()
    algorithm = proxy.GetClientSideObject()
    if not checker.check(algorithm.GetClassName() == type(algorithm).__name__,
                         "%s: the VTK object %s is wrapped for Python (import delaunaymls)"
                         % (xml_name, algorithm.GetClassName())):
        return
    for name, (command, value) in sorted(commands.items()):
        getter = "Get" + command[3:] if command and command.startswith("Set") else None
        if not checker.check(getter is not None and hasattr(algorithm, getter),
                             "%s.%s: command %r has a getter on %s" % (xml_name, name, command,
                                                                         algorithm.GetClassName())):
            continue
        actual = float(getattr(algorithm, getter)())
        checker.check(math.isclose(actual, value),
                      "%s.%s: %s() returns %r after setting %r" % (xml_name, name, getter, actual, value))


def output(proxy, port):
    return proxy.GetClientSideObject().GetOutputDataObject(port)


def has_arrays(label, dataset, names):
    present = dmls_testing.array_names(dataset)
    for name in names:
        checker.check(name in present, "%s has point array %s (arrays: %s)" % (label, name, present))


def labels_in(label, dataset, name, allowed):
    if dataset.GetNumberOfPoints() == 0 or dataset.GetPointData().GetArray(name) is None:
        return checker.check(False, "%s: %s is available" % (label, name))
    values = set(np.unique(dmls_testing.point_array(dataset, name)).astype(int).tolist())
    return checker.check(values <= set(allowed), "%s: %s takes values in %s (%s)" % (label, name, allowed, values))


def ids_valid(label, dataset, count):
    if dataset.GetNumberOfPoints() == 0:
        return checker.check(False, "%s is not empty" % label)
    ids = dmls_testing.point_array(dataset, "vtkOriginalPointIds").astype(np.int64)
    return checker.check(ids.min() >= 0 and ids.max() < count and len(np.unique(ids)) == len(ids),
                         "%s: vtkOriginalPointIds are distinct ids below %d" % (label, count))


def triangles(label, dataset):
    polys = dataset.GetPolys().GetNumberOfCells()
    valid = polys > 0 and polys == dataset.GetNumberOfCells()
    if valid:
        sizes = np.diff(dmls_testing.vtk_to_numpy(dataset.GetPolys().GetOffsetsArray()))
        connectivity = dmls_testing.vtk_to_numpy(dataset.GetPolys().GetConnectivityArray())
        valid = bool(np.all(sizes == 3)) and connectivity.max() < dataset.GetNumberOfPoints()
    return checker.check(valid, "%s is made of %d valid triangles" % (label, polys))


def test_all_in_one(scan, count):
    """The all-in-one filter with every property changed, on the range scan."""
    name = "DelaunayMLSSmoothing"
    proxy = simple.DelaunayMLSSmoothing(Input=scan)
    commands = set_non_defaults(proxy)
    proxy.UpdatePipeline()
    check_vtk_object(proxy, commands)
    smoothed, surface, outliers, preliminary, balls, final = (output(proxy, p) for p in range(6))
    counts = [proxy.GetDataInformation(p).GetNumberOfPoints() for p in range(6)]
    print("%s (non-defaults) on the scan: points per port %s" % (name, counts))
    # DropOutliers off: every input point stays on port 0, flagged by Outlier.
    checker.check(smoothed.GetNumberOfPoints() == count,
                  "%s port 0 keeps all %d points with DropOutliers off (%d)" % (name, count, smoothed.GetNumberOfPoints()))
    has_arrays(name + " port 0", smoothed, ["SpreadRadius", "SpreadSize", "FitDegree", "OnPreliminarySurface",
                                             "Normals", "vtkOriginalPointIds", "Outlier"])
    if smoothed.GetPointData().GetArray("Outlier") is not None:
        flagged = int(dmls_testing.point_array(smoothed, "Outlier").astype(bool).sum())
        checker.check(flagged == outliers.GetNumberOfPoints(),
                      "%s: the Outlier flags (%d) match the Outliers port (%d)" % (name, flagged, outliers.GetNumberOfPoints()))
    labels_in(name + " port 0", smoothed, "FitDegree", [0, 1])  # PolynomialDegree 1: no quadratic
    checker.check(outliers.GetNumberOfPoints() < 0.2 * count,
                  "%s port 2 holds fewer than 20%% of the points (%d)" % (name, outliers.GetNumberOfPoints()))
    triangles(name + " port 1 (smoothed surface)", surface)
    triangles(name + " port 3 (preliminary surface)", preliminary)
    checker.check(surface.GetNumberOfCells() == preliminary.GetNumberOfCells(),
                  "%s: smoothed and preliminary surfaces share their connectivity" % name)
    checker.check(balls.GetNumberOfPoints() > count, "%s port 4 holds the balls (%d)" % (name, balls.GetNumberOfPoints()))
    has_arrays(name + " port 4", balls, ["Radius", "BallLabel"])
    labels_in(name + " port 4", balls, "BallLabel", [0, 1, 2])
    triangles(name + " port 5 (final surface)", final)
    checker.check(final.GetNumberOfPoints() > 0.5 * count,
                  "%s port 5 uses most of the points (%d)" % (name, final.GetNumberOfPoints()))
    simple.Delete(proxy)


def test_stages_non_defaults(sphere, count):
    """The three stage proxies with every property changed, on the sphere."""
    classifier = simple.DelaunayBigBallClassifier(Input=sphere)
    commands = set_non_defaults(classifier)
    classifier.UpdatePipeline()
    check_vtk_object(classifier, commands)
    name = "DelaunayMLSBigBallClassifier"
    points, balls = output(classifier, 0), output(classifier, 1)
    print("%s (non-defaults) on the sphere: %d points, %d balls" % (name, points.GetNumberOfPoints(),
                                                                     balls.GetNumberOfPoints()))
    checker.check(points.GetNumberOfPoints() == count, "%s port 0 keeps all %d points" % (name, count))
    has_arrays(name + " port 0", points, ["MeanNeighborDistance", "PointLabel", "InsideDirection",
                                           "vtkOriginalPointIds"])
    labels_in(name + " port 0", points, "PointLabel", [0, 1, 2])
    direction = points.GetPointData().GetArray("InsideDirection")
    checker.check(direction is not None and direction.GetNumberOfComponents() == 3,
                  "%s: InsideDirection has 3 components" % name)
    # A Delaunay tetrahedralisation has about 6.5 tetrahedra per point.
    checker.check(3 * count < balls.GetNumberOfPoints() < 10 * count,
                  "%s port 1 holds 3 to 10 balls per point (%d)" % (name, balls.GetNumberOfPoints()))
    has_arrays(name + " port 1", balls, ["Radius", "BallLabel"])
    if labels_in(name + " port 1", balls, "BallLabel", [0, 1, 2]):
        inner = int((dmls_testing.point_array(balls, "BallLabel") == 2).sum())
        checker.check(inner > 0, "%s: the closed sphere has inner balls (%d)" % (name, inner))
    radius = dmls_testing.point_array(balls, "Radius") if balls.GetNumberOfPoints() else np.zeros(0)
    checker.check(len(radius) > 0 and radius.min() > 0, "%s: ball radii are positive" % name)

    surface = simple.DelaunayPreliminarySurface(Input=classifier)
    commands = set_non_defaults(surface)
    surface.UpdatePipeline()
    check_vtk_object(surface, commands)
    name = "DelaunayMLSPreliminarySurface"
    mesh = output(surface, 0)
    print("%s (non-defaults): %d points, %d triangles" % (name, mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()))
    triangles(name, mesh)
    ids_valid(name, mesh, count)
    checker.check(mesh.GetNumberOfPoints() > 0.8 * (count * 0.98),
                  "%s with All Points uses most of the sphere (%d)" % (name, mesh.GetNumberOfPoints()))

    mls = simple.DelaunayKernelMLS(Input=classifier, Surface=surface)
    commands = set_non_defaults(mls)
    mls.UpdatePipeline()
    check_vtk_object(mls, commands)
    name = "DelaunayMLSKernelSmoothing"
    smoothed, smoothed_surface, outliers = (output(mls, p) for p in range(3))
    print("%s (non-defaults): points per port %s" % (name, [d.GetNumberOfPoints() for d in
                                                           (smoothed, smoothed_surface, outliers)]))
    checker.check(smoothed.GetNumberOfPoints() == count,
                  "%s port 0 keeps all %d points with DropOutliers off" % (name, count))
    has_arrays(name + " port 0", smoothed, ["SpreadRadius", "SpreadSize", "FitDegree", "OnPreliminarySurface",
                                             "Normals", "Outlier"])
    labels_in(name + " port 0", smoothed, "FitDegree", [0, 1])
    checker.check(smoothed_surface.GetNumberOfCells() == mesh.GetNumberOfCells(),
                  "%s port 1 keeps the %d triangles of the Surface input" % (name, mesh.GetNumberOfCells()))
    positions = dmls_testing.points_of(smoothed)
    inside = np.abs(np.linalg.norm(positions, axis=1) - 1.0) < 0.05
    checker.check(inside.mean() > 0.9, "%s: most smoothed points lie near the sphere (%.1f%%)"
                  % (name, 100 * inside.mean()))
    for proxy in (mls, surface, classifier):
        simple.Delete(proxy)


def test_pipeline(scan, count):
    """Classifier -> Preliminary Surface -> Kernel MLS with defaults equals the all-in-one filter."""
    classifier = simple.DelaunayBigBallClassifier(Input=scan)
    surface = simple.DelaunayPreliminarySurface(Input=classifier)
    mls = simple.DelaunayKernelMLS(Input=simple.OutputPort(classifier, 0), Surface=surface)
    whole = simple.DelaunayMLSSmoothing(Input=scan)
    mls.UpdatePipeline()
    whole.UpdatePipeline()
    staged = [mls.GetDataInformation(p).GetNumberOfPoints() for p in range(3)]
    direct = [whole.GetDataInformation(p).GetNumberOfPoints() for p in range(3)]
    print("pipeline of stages: points per port %s; all-in-one: %s" % (staged, direct))
    checker.check(staged[0] > 0.9 * count, "the staged pipeline keeps most of the scan (%d of %d)" % (staged[0], count))
    checker.check(staged[0] + staged[2] == count, "staged: smoothed + outliers = input points")
    for port, label in ((0, "smoothed points"), (1, "smoothed surface vertices"), (2, "outliers")):
        checker.check(abs(staged[port] - direct[port]) <= max(2, 0.001 * count),
                      "staged and all-in-one %s agree (%d vs %d)" % (label, staged[port], direct[port]))
    a, b = output(mls, 0), output(whole, 0)
    if a.GetNumberOfPoints() == b.GetNumberOfPoints():
        ids_a = dmls_testing.point_array(a, "vtkOriginalPointIds")
        ids_b = dmls_testing.point_array(b, "vtkOriginalPointIds")
        bounds = np.array(b.GetBounds()).reshape(3, 2)
        diagonal = float(np.linalg.norm(bounds[:, 1] - bounds[:, 0]))
        same = bool(np.array_equal(ids_a, ids_b))
        gap = float(np.abs(dmls_testing.points_of(a) - dmls_testing.points_of(b)).max()) if same else math.inf
        checker.check(same and gap < 1e-3 * diagonal,
                      "staged and all-in-one positions agree within 0.1%% of the diagonal (max %.3g, diagonal %.3g)"
                      % (gap, diagonal))
    triangles("staged smoothed surface", output(mls, 1))
    for proxy in (whole, mls, surface, classifier):
        simple.Delete(proxy)


def test_multiblock(scan, sphere):
    """A multiblock of two clouds: each block is smoothed on its own, as if alone."""
    group = simple.GroupDatasets(Input=[scan, sphere])
    whole = simple.DelaunayMLSSmoothing(Input=group)
    whole.UpdatePipeline()
    result = simple.servermanager.Fetch(whole)
    blocks = [result.GetBlock(b) for b in range(result.GetNumberOfBlocks())] \
        if result.IsA("vtkMultiBlockDataSet") else []
    checker.check(len(blocks) == 2, "multiblock input: a multiblock output of 2 blocks (%s, %d)"
                  % (result.GetClassName(), len(blocks)))
    for block, source in zip(blocks, (scan, sphere)):
        alone = simple.DelaunayMLSSmoothing(Input=source)
        alone.UpdatePipeline()
        expected = output(alone, 0)
        same = block is not None and block.GetNumberOfPoints() == expected.GetNumberOfPoints() and \
            np.array_equal(dmls_testing.points_of(block), dmls_testing.points_of(expected))
        checker.check(same, "multiblock input: a block's smoothed points equal its cloud smoothed alone (%s vs %d)"
                      % (block.GetNumberOfPoints() if block is not None else None, expected.GetNumberOfPoints()))
        simple.Delete(alone)
    simple.Delete(whole)
    simple.Delete(group)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--plugin", required=True, help="DelaunayMLSPlugin.so")
    parser.add_argument("--data", required=True, help="bun000.ply")
    parser.add_argument("--temp", required=True, help="folder for the synthetic cloud")
    parser.add_argument("--python-package", help="folder holding the delaunaymls package (else on PYTHONPATH)")
    arguments = parser.parse_args()
    if arguments.python_package:
        sys.path.insert(0, arguments.python_package)
    try:
        import delaunaymls  # noqa: F401  (gives Python types to the plugin's VTK objects)
    except ImportError as error:
        checker.check(False, "the delaunaymls package imports (%s)" % error)

    # Without `ns`, LoadPlugin adds the filter functions to paraview.simple.
    simple.LoadPlugin(arguments.plugin, remote=False)
    for function in ("DelaunayMLSSmoothing", "DelaunayBigBallClassifier", "DelaunayPreliminarySurface",
                     "DelaunayKernelMLS"):
        checker.check(hasattr(simple, function), "LoadPlugin defines paraview.simple.%s" % function)
    if checker.failures:
        checker.finish()

    scan = simple.PLYReader(FileNames=[arguments.data])
    scan.UpdatePipeline()
    scan_count = scan.GetDataInformation().GetNumberOfPoints()
    checker.check(scan_count == 40256, "bun000.ply has 40256 points (%d)" % scan_count)

    os.makedirs(arguments.temp, exist_ok=True)
    points, _, _ = dmls_testing.noisy_sphere(count=6000, sigma=0.005, outlier_fraction=0.02, seed=3)
    sphere_file = os.path.join(arguments.temp, "noisy_sphere.vtp")
    dmls_testing.write_vtp(dmls_testing.to_polydata(points, vertices=True), sphere_file)
    sphere = simple.XMLPolyDataReader(FileName=[sphere_file])
    sphere.UpdatePipeline()

    test_all_in_one(scan, scan_count)
    test_stages_non_defaults(sphere, len(points))
    test_pipeline(scan, scan_count)
    test_multiblock(scan, sphere)
    checker.finish()


if __name__ == "__main__":
    main()
