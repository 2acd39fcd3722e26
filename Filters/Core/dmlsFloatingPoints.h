// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The optional floating-point test of the MLS stage (MlsParameters::RemoveFloatingPoints).
 */
#ifndef dmlsFloatingPoints_h
#define dmlsFloatingPoints_h

#include "dmlsKdTree.h"
#include "dmlsTypes.h"

#include <array>
#include <cstdint>
#include <vector>

namespace dmls
{
/**
 * Points floating off a sheet of the smoothed surface. Each point with a normal
 * looks along it, within its spread radius sideways: the points of its own
 * sheet (within the noise, facing the same way) are vouched for; points a few
 * noise widths off the fitted quadratic that do not face back at it (a sheet
 * facing back is the other side of a thin part) are voted against when there
 * are fewer of them than of the sheet. A point voted against more often than
 * vouched for is dropped: a clustered group pushed off the surface, whose
 * spreads are too thick to give a plane, a ghost layer, a stray outlier.
 * `noise[i]` is the robust scale of how far the spread of point i moved.
 */
std::vector<std::uint8_t> FindFloatingPoints(const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& nodePositions,
  const KdTree& tree,
  const std::vector<Vec3>& normals,
  const std::vector<std::array<double, 6>>& hessians,
  const std::vector<double>& noise,
  const std::vector<double>& reach,
  int threads,
  const ProgressCallback& progress);
} // namespace dmls

#endif
