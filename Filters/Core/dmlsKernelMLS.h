// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Stage 3 of the method: MLS projection with the Delaunay kernel. The spread
 * radius of a surface vertex q is the distance to its farthest neighbour on the
 * preliminary surface; points near no surface vertex are outliers; each kept
 * point is projected onto a plane + polynomial fitted to its spread.
 */
#ifndef dmlsKernelMLS_h
#define dmlsKernelMLS_h

#include "dmlsMlsParameters.h"
#include "dmlsNoiseEstimate.h"
#include "dmlsTypes.h"

#include <array>
#include <cstdint>
#include <vector>

namespace dmls
{
struct MlsResult
{
  /** Per point: position after projection (the input position when not projected). */
  std::vector<Vec3> Positions;
  /** Per point: unit normal of the fitted surface (zero when no fit). */
  std::vector<Vec3> Normals;
  std::vector<double> SpreadRadius;
  std::vector<std::int32_t> SpreadSize;
  /** 2 = quadratic, 1 = plane, 0 = unchanged. */
  std::vector<std::uint8_t> FitDegree;
  /** 1 when the point belongs to P' (near the preliminary surface). */
  std::vector<std::uint8_t> Kept;
  /** 1 when the point is a vertex of the preliminary surface. */
  std::vector<std::uint8_t> OnSurface;
  std::size_t OutlierCount = 0;
  /**
   * The estimated noise (RMS residual of local quadratic fits, in the points'
   * units) and the noise over the spacing, both 0 when not estimated, and the
   * spread cap and floor used (0 = none).
   */
  double Noise = 0.0;
  double NoiseToSpacing = 0.0;
  std::size_t SpreadCap = 0;
  std::size_t SpreadFloor = 0;
  /** The local noise the over-surface test measured against (NoiseEstimate::LocalNoise). */
  double LocalNoise = 0.0;
  /**
   * Measured where the normals could be oriented (the inside directions were
   * given): on the kept points before the outlier tests when the side tests
   * asked for it, else on those the tests left.
   */
  UnresolvedNoise Unresolved;
  WarningList Warnings;
};

/**
 * `triangles` index into `points`. `insideDirection` (per point, may be empty)
 * orients the normals outward where it is known. `cloudSpacing`, per point, is
 * its mean distance to its 5 nearest among all of them (ClassifyBigBalls's
 * MeanNeighborDistance), which the layer probe reads; empty = measured here
 * when the probe runs.
 */
MlsResult SmoothWithDelaunayKernel(const std::vector<Vec3>& points,
  const std::vector<std::array<std::uint32_t, 3>>& triangles,
  const std::vector<Vec3>& insideDirection,
  const MlsParameters& parameters,
  const ProgressCallback& progress = {},
  const std::vector<double>& cloudSpacing = {});
/**
 * The same plane + polynomial projection with Euclidean k-nearest-neighbour
 * spreads (the comparison of the paper: a k-NN kernel, no outlier removal).
 */
MlsResult SmoothWithNearestNeighbors(const std::vector<Vec3>& points,
  int k,
  const MlsParameters& parameters,
  const ProgressCallback& progress = {});
} // namespace dmls

#endif
