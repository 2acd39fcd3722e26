# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Progress reporting and abort of every DelaunayMLS filter on a large cloud.

Run with /usr/bin/python3, the build's Python package and ParaView's vtkmodules
on PYTHONPATH:

    PYTHONPATH=<build>/lib/python3.11/site-packages:/usr/lib/python3/dist-packages \
        /usr/bin/python3 TestProgressAbort.py [smoothing|classifier|preliminary_surface|kernel_mls]

On a noisy torus of about 100K points (1% outliers):
- a full run of each filter emits ProgressEvents whose values never decrease,
  take many distinct values inside (0, 1) and end at 1, with no long silence
  between two events;
- setting AbortExecute from a progress observer once progress passes 0.3 makes
  Update return quickly, with outputs that are empty or valid polydata;
- after resetting AbortExecute the same filter runs to completion again.
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_testing  # noqa: E402
import numpy as np  # noqa: E402
from delaunaymls import (  # noqa: E402
    vtkDelaunayBigBallClassifier,
    vtkDelaunayKernelMLS,
    vtkDelaunayMLSSmoothing,
    vtkDelaunayPreliminarySurface,
)
from vtkmodules.vtkCommonCore import vtkCommand  # noqa: E402

MIN_DISTINCT_VALUES = 20  # distinct progress values inside (0, 1) per full run
ABORT_AT = 0.3
MAX_ABORT_LATENCY = 2.0  # seconds between the abort request and Update returning
# Longest wall time between two progress events, which bounds the latency of an
# abort requested from elsewhere: at most MAX_SILENCE seconds, or a quarter of
# the run on a loaded machine. Measured on 2 cores: 0.6-0.9 s alone (after the
# triangulation at 0.065, or in the final reconstruction after 0.85), 2.4 s of
# a 14.9 s run with a load of 4.
MAX_SILENCE = 2.0
MAX_SILENCE_SHARE = 0.25

checker = dmls_testing.Checker("TestProgressAbort")


def outputs_are_valid(algorithm):
    """Every output is a polydata whose cells only use its own points."""
    for port in range(algorithm.GetNumberOfOutputPorts()):
        output = algorithm.GetOutput(port)
        if output is None:
            return False
        count = output.GetNumberOfPoints()
        for cells in (output.GetVerts(), output.GetLines(), output.GetPolys()):
            if cells.GetNumberOfCells() == 0:
                continue
            connectivity = dmls_testing.vtk_to_numpy(cells.GetConnectivityArray())
            if len(connectivity) and (connectivity.min() < 0 or connectivity.max() >= count):
                return False
    return True


def point_counts(algorithm):
    return [algorithm.GetOutput(p).GetNumberOfPoints() for p in range(algorithm.GetNumberOfOutputPorts())]


def full_run(name, algorithm):
    values = []
    stamps = []

    def on_progress(caller, event):
        values.append(caller.GetProgress())
        stamps.append(time.time())

    tag = algorithm.AddObserver(vtkCommand.ProgressEvent, on_progress)
    start = time.time()
    algorithm.Modified()
    algorithm.Update()
    end = time.time()
    algorithm.RemoveObserver(tag)
    inside = sorted(set(v for v in values if 0.0 < v < 1.0))
    moments = [start] + stamps + [end]
    gaps = [(b - a, at) for a, b, at in zip(moments, moments[1:], [0.0] + values)]
    silence, silence_at = max(gaps)
    print("%s: %.2f s, %d progress events, %d distinct values in (0,1), longest silence %.2f s "
          "after progress %.3f, outputs %s"
          % (name, end - start, len(values), len(inside), silence, silence_at, point_counts(algorithm)))
    checker.check(len(values) > 0, "%s reports progress" % name)
    checker.check(all(a <= b for a, b in zip(values, values[1:])), "%s progress never decreases" % name)
    checker.check(len(inside) >= MIN_DISTINCT_VALUES,
                  "%s progress passes through >= %d distinct values in (0,1) (saw %d)"
                  % (name, MIN_DISTINCT_VALUES, len(inside)))
    checker.check(bool(values) and values[-1] == 1.0, "%s progress ends at 1" % name)
    allowed = max(MAX_SILENCE, MAX_SILENCE_SHARE * (end - start))
    checker.check(silence <= allowed, "%s reports progress at least every %.1f s (longest silence %.2f s)"
                  % (name, allowed, silence))


def aborted_run(name, algorithm, reference_counts, abort_at=ABORT_AT):
    state = {}

    def on_progress(caller, event):
        if "requested" not in state and caller.GetProgress() > abort_at:
            state["requested"] = time.time()
            state["at"] = caller.GetProgress()
            caller.SetAbortExecute(1)

    tag = algorithm.AddObserver(vtkCommand.ProgressEvent, on_progress)
    algorithm.Modified()
    algorithm.Update()
    returned = time.time()
    algorithm.RemoveObserver(tag)
    if not checker.check("requested" in state, "%s: progress passed %.2f, abort requested" % (name, abort_at)):
        return
    latency = returned - state["requested"]
    counts = point_counts(algorithm)
    print("%s: abort requested at progress %.3f, Update returned %.3f s later, outputs %s"
          % (name, state["at"], latency, counts))
    checker.check(latency <= MAX_ABORT_LATENCY,
                  "%s returns within %.1f s of the abort (took %.3f s)" % (name, MAX_ABORT_LATENCY, latency))
    checker.check(outputs_are_valid(algorithm), "%s outputs are valid after the abort" % name)
    checker.check(all(c <= r for c, r in zip(counts, reference_counts)),
                  "%s outputs after the abort are empty or partial" % name)
    return counts


def rerun(name, algorithm, reference_counts):
    # The abort flag stays set (ParaView 5.11's VTK does not clear it after the
    # update); once cleared, the filter runs in full again.
    algorithm.SetAbortExecute(0)
    algorithm.Modified()
    algorithm.Update()
    checker.check(point_counts(algorithm) == reference_counts,
                  "%s runs in full again once AbortExecute is cleared" % name)


def test_smoothing(cloud):
    # With its optional outputs the filter makes a second triangulation after
    # the smoothing (progress 0.85 to 1): one full run covers every stage, an
    # abort at 0.3 empties every output, an abort at 0.9 (in the final
    # reconstruction) keeps ports 0-4 and empties port 5.
    name = "vtkDelaunayMLSSmoothing (balls, final surface)"
    smoothing = vtkDelaunayMLSSmoothing()
    smoothing.SetInputData(cloud)
    smoothing.SetGenerateFinalSurface(1)
    smoothing.SetGenerateBalls(1)
    full_run(name, smoothing)
    reference = point_counts(smoothing)
    checker.check(reference[0] > 90000, "%s keeps at least 90000 of the 100000 torus points" % name)
    checker.check(reference[4] > 0 and smoothing.GetOutput(5).GetNumberOfCells() > 0,
                  "%s: balls and final surface are not empty" % name)
    aborted_run(name, smoothing, reference)
    smoothing.SetAbortExecute(0)
    counts = aborted_run(name, smoothing, reference, abort_at=0.9)
    checker.check(counts is not None and counts[:5] == reference[:5] and counts[5] == 0,
                  "%s: an abort in the final reconstruction keeps ports 0-4 and empties port 5" % name)


def classify(cloud):
    classifier = vtkDelaunayBigBallClassifier()
    classifier.SetInputData(cloud)
    classifier.Update()
    classified = dmls_testing.vtkPolyData()
    classified.ShallowCopy(classifier.GetOutput(0))
    return classified


def test_classifier(cloud):
    name = "vtkDelaunayBigBallClassifier"
    classifier = vtkDelaunayBigBallClassifier()
    classifier.SetInputData(cloud)
    full_run(name, classifier)
    reference = point_counts(classifier)
    aborted_run(name, classifier, reference)
    rerun(name, classifier, reference)


def test_preliminary_surface(cloud):
    name = "vtkDelaunayPreliminarySurface"
    surface = vtkDelaunayPreliminarySurface()
    surface.SetInputData(classify(cloud))
    full_run(name, surface)
    reference = point_counts(surface)
    aborted_run(name, surface, reference)
    rerun(name, surface, reference)


def test_kernel_mls(cloud):
    name = "vtkDelaunayKernelMLS"
    classified = classify(cloud)
    surface = vtkDelaunayPreliminarySurface()
    surface.SetInputData(classified)
    surface.Update()
    preliminary = dmls_testing.vtkPolyData()
    preliminary.ShallowCopy(surface.GetOutput())
    mls = vtkDelaunayKernelMLS()
    mls.SetInputData(0, classified)
    mls.SetSurfaceData(preliminary)
    full_run(name, mls)
    reference = point_counts(mls)
    aborted_run(name, mls, reference)
    rerun(name, mls, reference)


TESTS = {
    "smoothing": test_smoothing,
    "classifier": test_classifier,
    "preliminary_surface": test_preliminary_surface,
    "kernel_mls": test_kernel_mls,
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("filters", nargs="*", metavar="FILTER",
                        help="filters to test among %s (default: all)" % ", ".join(sorted(TESTS)))
    arguments = parser.parse_args()
    unknown = [key for key in arguments.filters if key not in TESTS]
    if unknown:
        parser.error("unknown filter(s): " + ", ".join(unknown))
    cloud = dmls_testing.to_polydata(dmls_testing.noisy_torus(count=100000))
    print("input: %d points" % cloud.GetNumberOfPoints())
    for key in arguments.filters or sorted(TESTS):
        TESTS[key](cloud)
    checker.finish()


if __name__ == "__main__":
    np.seterr(all="ignore")
    main()
