// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Outward orientation of the fitted normals, from the inside directions the
 * ball classification gives.
 */
#ifndef dmlsNormalOrientation_h
#define dmlsNormalOrientation_h

#include "dmlsKdTree.h"
#include "dmlsTypes.h"

#include <cstdint>
#include <vector>

namespace dmls
{
/**
 * Consistent outward orientation. Signs are propagated along a spanning tree of
 * the k-nearest-neighbour graph that prefers the most parallel normals (Hoppe
 * et al. 1992), then each piece of the tree takes the side that most of its
 * inside directions agree with. Mislabelled balls thus cannot flip a patch on
 * their own; only the majority of a piece decides its side. `tree` holds
 * `nodePositions`, the positions of `nodes`; returns per node whether its
 * normal was flipped.
 */
std::vector<std::uint8_t> OrientAlongSpanningTree(const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& nodePositions,
  const KdTree& tree,
  std::vector<Vec3>& normals,
  const std::vector<Vec3>& inside,
  int threads);
} // namespace dmls

#endif
