// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsFloatingPoints.h"

#include "dmlsParallel.h"
#include "dmlsSelection.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>

namespace dmls
{
std::vector<std::uint8_t> FindFloatingPoints(const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& nodePositions,
  const KdTree& tree,
  const std::vector<Vec3>& normals,
  const std::vector<std::array<double, 6>>& hessians,
  const std::vector<double>& noise,
  const std::vector<double>& reach,
  int threads,
  const ProgressCallback& progress)
{
  const std::size_t m = nodes.size();
  // Integer counts: the sums do not depend on the order the threads add them.
  std::vector<std::atomic<std::uint32_t>> vouched(m), against(m);
  ParallelFor(
    m,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<KdTree::Index> hits;
      std::vector<std::uint32_t> own, above, below;
      for (std::size_t a = begin; a < end; ++a)
      {
        const std::uint32_t i = nodes[a];
        const Vec3& na = normals[i];
        const std::array<double, 6>& hh = hessians[i];
        const double lateral = reach[i];
        const double gap = 2.5 * noise[i];
        const double height = std::min(12.0 * noise[i], 4.0 * lateral);
        if (!(lateral > 0.0) || !(height > gap))
        {
          continue;
        }
        tree.WithinRadius(nodePositions[a], std::sqrt(lateral * lateral + height * height), hits);
        own.clear();
        above.clear();
        below.clear();
        for (KdTree::Index h : hits)
        {
          const std::uint32_t j = nodes[h];
          const Vec3 d = nodePositions[h] - nodePositions[a];
          const Vec3 t = d - Dot(d, na) * na;
          if (Dot(t, t) > lateral * lateral)
          {
            continue;
          }
          // Height above the fitted quadratic: the sheet's own bending is no gap.
          const double bend = 0.5 *
            (hh[0] * t[0] * t[0] + hh[3] * t[1] * t[1] + hh[5] * t[2] * t[2] +
              2.0 * (hh[1] * t[0] * t[1] + hh[2] * t[0] * t[2] + hh[4] * t[1] * t[2]));
          const double along = Dot(d, na) - bend;
          const double facing = Dot(normals[j], na);
          const double off = std::abs(along);
          if (off <= 0.8 * gap && facing > 0.8)
          {
            own.push_back(static_cast<std::uint32_t>(h));
          }
          else if (off > gap && off <= height && facing > -0.5)
          {
            (along > 0.0 ? above : below).push_back(static_cast<std::uint32_t>(h));
          }
        }
        for (std::uint32_t h : own)
        {
          vouched[h].fetch_add(1, std::memory_order_relaxed);
        }
        for (const std::vector<std::uint32_t>* side : { &above, &below })
        {
          if (5 * side->size() < 4 * own.size())
          {
            for (std::uint32_t h : *side)
            {
              against[h].fetch_add(1, std::memory_order_relaxed);
            }
          }
        }
      }
    },
    progress);
  std::vector<std::uint8_t> floating(m, 0);
  for (std::size_t a = 0; a < m; ++a)
  {
    const std::uint32_t no = against[a].load();
    floating[a] = no >= 3 && no > vouched[a].load();
  }
  return floating;
}
} // namespace dmls
