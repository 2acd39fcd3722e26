# SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
# SPDX-License-Identifier: GPL-3.0-or-later
"""Accuracy of vtkDelaunayMLSSmoothing on a noisy unit sphere with outliers.

Plain Python: run with /usr/bin/python3 and

    PYTHONPATH=<build>/lib/python3.11/site-packages:/usr/lib/python3/dist-packages

The cloud: 8000 points on the unit sphere with Gaussian noise (sigma 0.005 on
each coordinate) and 2% outliers (160 points) uniform in [-1.5, 1.5]^3, from a
fixed seed. A point array TrueOutlier travels through the filter, so each
output point is known to be an inlier or an outlier. The error of a point p is
its distance to the sphere, | |p| - 1 |.

Checks (select with the first argument):
  smoothing   the kept inliers are closer to the sphere than the noisy inliers
              (RMS ratio <= MAX_INLIER_RATIO), none is removed, the spread
              radii are plausible;
  normals     the Normals of the inliers point outward, on this sphere and on
              the same sphere without outliers;
  outliers    most outliers end on the Outliers port and the smoothed points
              as a whole are closer to the sphere than the noisy inliers (RMS
              ratio <= MAX_ALL_RATIO).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dmls_testing  # noqa: E402
import numpy as np  # noqa: E402
from delaunaymls import vtkDelaunayMLSSmoothing  # noqa: E402

# Measured on this cloud (seed 1, 8000 points): kept-inlier RMS ratio 0.680,
# all smoothed points 0.730, 149 of 160 outliers removed, no inlier removed.
# Over seeds 1-5 and 5000-10000 points: inlier ratio 0.645-0.726, all points
# 0.672-0.887 (0.80 at most with 8000 points), 88-94% of the outliers removed.
# Outward normals: 99.94% without outliers, 98.22% with them (88.0% and 53.1%
# before the normals were oriented by confidence labels; the target is 98%).
MAX_INLIER_RATIO = 0.75
MAX_ALL_RATIO = 0.85
MIN_OUTLIERS_REMOVED = 0.75
MAX_INLIERS_REMOVED = 0.01
MIN_OUTWARD_NORMALS = 0.98


def rms_to_sphere(points):
    return float(np.sqrt(np.mean((np.linalg.norm(points, axis=1) - 1.0) ** 2)))


def run(outlier_fraction=0.02):
    points, is_outlier, _ = dmls_testing.noisy_sphere(count=8000, sigma=0.005, outlier_fraction=outlier_fraction,
                                                       box=1.5, seed=1)
    cloud = dmls_testing.to_polydata(points, {"TrueOutlier": is_outlier.astype(np.int8)})
    smoothing = vtkDelaunayMLSSmoothing()
    smoothing.SetInputData(cloud)
    smoothing.Update()
    return points, is_outlier, smoothing


def check_smoothing(checker):
    points, is_outlier, smoothing = run()
    smoothed = smoothing.GetOutput(0)
    removed = smoothing.GetOutput(2)
    positions = dmls_testing.points_of(smoothed)
    kept_outlier = dmls_testing.point_array(smoothed, "TrueOutlier").astype(bool)
    removed_outlier = (dmls_testing.point_array(removed, "TrueOutlier").astype(bool)
                       if removed.GetNumberOfPoints() else np.zeros(0, dtype=bool))
    noisy = rms_to_sphere(points[~is_outlier])
    inliers = positions[~kept_outlier]
    smoothed_rms = rms_to_sphere(inliers)
    ratio = smoothed_rms / noisy
    print("noisy inliers RMS %.5f, smoothed inliers RMS %.5f, ratio %.3f" % (noisy, smoothed_rms, ratio))
    checker.check(ratio <= MAX_INLIER_RATIO,
                  "smoothed inliers RMS <= %.2f x noisy RMS (ratio %.3f)" % (MAX_INLIER_RATIO, ratio))
    lost = int((~removed_outlier).sum())
    checker.check(lost <= MAX_INLIERS_REMOVED * (~is_outlier).sum(),
                  "at most %.0f%% of the inliers are removed (%d)" % (100 * MAX_INLIERS_REMOVED, lost))
    for name in ("vtkOriginalPointIds", "SpreadRadius", "SpreadSize", "FitDegree", "OnPreliminarySurface",
                 "Normals"):
        checker.check(smoothed.GetPointData().GetArray(name) is not None, "Smoothed Points has %s" % name)
    radius = dmls_testing.point_array(smoothed, "SpreadRadius")[~kept_outlier]
    # About 0.04 between neighbours on this sphere: the spread reaches a few of them.
    median = float(np.median(radius))
    checker.check(0.02 < median < 0.2, "median spread radius of the inliers is plausible (%.4f)" % median)
    ids = dmls_testing.point_array(smoothed, "vtkOriginalPointIds").astype(np.int64)
    moved = np.linalg.norm(positions - points[ids], axis=1)[~kept_outlier]
    checker.check(float(np.max(moved)) < 0.05,
                  "no inlier moves farther than 0.05 (max %.4f)" % float(np.max(moved)))


def check_outliers(checker):
    label = "defaults"  # the method needs no tuning
    points, is_outlier, smoothing = run()
    smoothed = smoothing.GetOutput(0)
    removed = smoothing.GetOutput(2)
    total = int(is_outlier.sum())
    removed_outlier = (dmls_testing.point_array(removed, "TrueOutlier").astype(bool)
                       if removed.GetNumberOfPoints() else np.zeros(0, dtype=bool))
    caught = int(removed_outlier.sum())
    print("[%s] Outliers port: %d points, %d of the %d true outliers; preliminary surface holds %d outliers"
          % (label, removed.GetNumberOfPoints(), caught, total, preliminary_outliers(smoothing, is_outlier)))
    checker.check(caught >= MIN_OUTLIERS_REMOVED * total,
                  "[%s] at least %.0f%% of the outliers are on the Outliers port (%d of %d)"
                  % (label, 100 * MIN_OUTLIERS_REMOVED, caught, total))
    checker.check(smoothing.GetNumberOfOutliers() == removed.GetNumberOfPoints(),
                  "[%s] GetNumberOfOutliers() matches the Outliers port" % label)
    noisy = rms_to_sphere(points[~is_outlier])
    ratio = rms_to_sphere(dmls_testing.points_of(smoothed)) / noisy
    checker.check(ratio <= MAX_ALL_RATIO,
                  "[%s] RMS of all smoothed points <= %.2f x noisy inlier RMS (ratio %.3f)"
                  % (label, MAX_ALL_RATIO, ratio))


def check_normals(checker):
    for fraction in (0.0, 0.02):
        label = "%.0f%% outliers" % (100 * fraction)
        _, _, smoothing = run(outlier_fraction=fraction)
        smoothed = smoothing.GetOutput(0)
        inlier = ~dmls_testing.point_array(smoothed, "TrueOutlier").astype(bool)
        positions = dmls_testing.points_of(smoothed)[inlier]
        normals = dmls_testing.point_array(smoothed, "Normals")[inlier]
        outward = float(np.mean(np.sum(normals * positions, axis=1) > 0.0))
        checker.check(outward >= MIN_OUTWARD_NORMALS,
                      "[%s] at least %.0f%% of the inlier normals point outward (%.2f%%)"
                      % (label, 100 * MIN_OUTWARD_NORMALS, 100 * outward))


def preliminary_outliers(smoothing, is_outlier):
    surface = smoothing.GetOutput(3)
    if surface.GetNumberOfPoints() == 0:
        return 0
    ids = dmls_testing.point_array(surface, "vtkOriginalPointIds").astype(np.int64)
    return int(is_outlier[ids].sum())


def main():
    mode = sys.argv[1] if len(sys.argv) > 1 else "smoothing"
    checker = dmls_testing.Checker("TestSphereAccuracy " + mode)
    if mode == "smoothing":
        check_smoothing(checker)
    elif mode == "outliers":
        check_outliers(checker)
    elif mode == "normals":
        check_normals(checker)
    else:
        sys.exit("unknown mode %r: smoothing, normals or outliers" % mode)
    checker.finish()


if __name__ == "__main__":
    main()
