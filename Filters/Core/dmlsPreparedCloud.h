// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Input hygiene shared by every stage: non-finite points are set aside, exact
 * duplicates merged onto one representative, and the unique points moved into
 * a local frame (centroid at the origin, unit bounding-box diagonal) so that
 * circumcentres of scans far from the origin keep their precision.
 */
#ifndef dmlsPreparedCloud_h
#define dmlsPreparedCloud_h

#include "dmlsTypes.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dmls
{
struct PreparedCloud
{
  /**
   * Unique finite points in the local frame, numbered along a Z-order curve
   * (neighbours in space are neighbours in memory), not in input order: map
   * with InputToUnique and UniqueToInput.
   */
  std::vector<Vec3> Points;
  /**
   * For each input point: its unique point, or -1 when a coordinate is not
   * finite or beyond +-1e300 (where the local frame would overflow).
   */
  std::vector<std::int64_t> InputToUnique;
  /** For each unique point: the first input point that maps to it. */
  std::vector<std::int64_t> UniqueToInput;
  Vec3 Origin{ 0.0, 0.0, 0.0 };
  double Scale = 1.0; // local = (input - Origin) / Scale
  std::size_t NonFiniteCount = 0;
  std::size_t DuplicateCount = 0;

  Vec3 ToInputFrame(const Vec3& local) const
  {
    return { local[0] * this->Scale + this->Origin[0],
      local[1] * this->Scale + this->Origin[1],
      local[2] * this->Scale + this->Origin[2] };
  }
};

/**
 * `xyz` holds `count` interleaved points (fewer than 2^32); `threads` as in
 * ParallelFor, the result is the same for any.
 */
PreparedCloud PrepareCloud(const double* xyz, std::size_t count, int threads = 0);

/** Affine dimension of the unique points (0..3), with a relative tolerance. */
int AffineDimension(const std::vector<Vec3>& points);
} // namespace dmls

#endif
