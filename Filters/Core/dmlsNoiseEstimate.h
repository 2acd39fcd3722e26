// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * How noisy a cloud is: the width of its noisy band, estimated from local
 * quadratic fits before smoothing, and after smoothing the share of the
 * surface whose features the noise hides.
 */
#ifndef dmlsNoiseEstimate_h
#define dmlsNoiseEstimate_h

#include "dmlsKdTree.h"
#include "dmlsTypes.h"

#include <cstdint>
#include <vector>

namespace dmls
{
/** The noise of a cloud: medians over an evenly spread sample (0 when nothing could be fitted). */
struct NoiseEstimate
{
  /** RMS residual of a quadratic fit to a point's 128 nearest, in the points' units. */
  double Noise = 0.0;
  /** Spacing those points imply: their disc of radius r holds 128 points, r sqrt(pi / 128). */
  double Spacing = 0.0;
  /**
   * The same residual from the fewest nearest (24, 32, 48, 64, 96 or 128)
   * whose ball reaches five times it: closer to the noise alone where 128
   * points span curvature a quadratic cannot follow (0 when not estimated).
   */
  double LocalNoise = 0.0;
};

/** How much of the smoothed surface the noise leaves unresolved. */
struct UnresolvedNoise
{
  /** Above this share of the points the result carries a warning. */
  static constexpr double WarningShare = 0.35;
  /**
   * Share of the oriented points with an oppositely facing smoothed point
   * behind them, within twice their noise. Measured: at most 17 % on six
   * closed models (20,000 points, noise 0.25-1 % of the diagonal), 25 % on
   * 100,000 dragon points at 1 %, 0 % on a raw range scan; 47 % on a ball of
   * half the noise's radius, 76 % on a needle of 0.4 times it.
   */
  double Share = 0.0;
  /** Median noise of the probed points (robust scale of their movement), in the points' units. */
  double Noise = 0.0;
};

/**
 * The noise of a cloud from quadratic fits to the 128 nearest points of an
 * evenly spread sample of 4096 points (zero for 128 points or fewer). The keep
 * margin, the move test, the spread cap and the sparse-layer test of the
 * preliminary surface measure against Noise, the over-surface test against
 * LocalNoise.
 */
NoiseEstimate EstimateNoise(const std::vector<Vec3>& points, int threads = 0);

/**
 * Share of the oriented points that have an oppositely facing point of the
 * smoothed surface closer than twice their noise: there the noise exceeds the
 * feature (the two sides of a part thinner than the noise, or a body smaller
 * than it) and the smoothing cannot resolve it. The noise of a point is the
 * robust scale of how far its 32 nearest oriented points moved. Between 5,000
 * and 10,000 evenly strided points are probed: the share is known to about a
 * percent, at a small cost. `nodes` index into `inputPositions` and `normals`;
 * `tree` holds `nodePositions`, their smoothed positions.
 */
UnresolvedNoise MeasureUnresolvedNoise(const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& nodePositions,
  const KdTree& tree,
  const std::vector<Vec3>& normals,
  const std::vector<Vec3>& inputPositions,
  int threads);
} // namespace dmls

#endif
