// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsNoiseEstimate.h"

#include "dmlsLocalFit.h"
#include "dmlsParallel.h"
#include "dmlsSelection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace dmls
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
} // namespace

NoiseEstimate EstimateNoise(const std::vector<Vec3>& points, int threads)
{
  constexpr std::size_t fitNeighbors = 128;
  constexpr std::size_t sampleCount = 4096;
  // Fewer nearest follow a curved surface better, but a ball not much wider
  // than the noise holds mostly points at its centre's own height and reads
  // too little: the local estimate takes the fewest whose ball reaches
  // reachNoiseWidths of their own estimate, else all fitNeighbors.
  constexpr std::array<std::size_t, 5> localSizes{ 24, 32, 48, 64, 96 };
  constexpr double reachNoiseWidths = 5.0;
  NoiseEstimate estimate;
  if (points.size() <= fitNeighbors)
  {
    return estimate;
  }
  const KdTree tree(points, threads);
  // In Z-order (as PrepareCloud numbers them) a fixed stride spreads the
  // sample over the whole surface; in any order it stays deterministic.
  const std::size_t stride = std::max<std::size_t>(1, points.size() / sampleCount);
  const std::size_t count = (points.size() + stride - 1) / stride;
  std::vector<std::uint32_t> nearestIds(count * fitNeighbors, 0);
  std::vector<double> reaches(count * localSizes.size(), 0.0), spacings(count, 0.0);
  ParallelFor(count,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> nearest;
      for (std::size_t t = begin; t < end; ++t)
      {
        // More than 128 points, so the query always finds 128.
        tree.KNearest(points[t * stride], fitNeighbors, nearest);
        for (std::size_t h = 0; h < fitNeighbors; ++h)
        {
          nearestIds[t * fitNeighbors + h] = nearest[h].second;
        }
        for (std::size_t j = 0; j < localSizes.size(); ++j)
        {
          reaches[t * localSizes.size() + j] = std::sqrt(nearest[localSizes[j] - 1].first);
        }
        // Spacing over the surface: the k nearest cover a disc of radius r_k.
        spacings[t] = std::sqrt(nearest.back().first * Pi / static_cast<double>(fitNeighbors));
      }
    },
    {});
  MlsParameters plain; // box kernel, quadratic
  plain.Threads = threads;
  // Median RMS residual of the fits to each sample point's `size` nearest.
  auto medianResidual = [&](std::size_t size)
  {
    std::vector<double> residuals(count, -1.0);
    ParallelFor(count,
      threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<std::uint32_t> neighbors;
        for (std::size_t t = begin; t < end; ++t)
        {
          neighbors.assign(nearestIds.begin() + static_cast<std::ptrdiff_t>(t * fitNeighbors),
            nearestIds.begin() + static_cast<std::ptrdiff_t>(t * fitNeighbors + size));
          residuals[t] =
            FitAndProject(points[t * stride], neighbors, points, 0.0, plain, false).Residual;
        }
      },
      {});
    residuals.erase(
      std::remove_if(residuals.begin(), residuals.end(), [](double r) { return r < 0.0; }),
      residuals.end());
    return Median(residuals);
  };
  const double spacing = Median(spacings);
  const double noise = medianResidual(fitNeighbors);
  if (!(noise > 0.0) || !(spacing > 0.0))
  {
    return estimate;
  }
  estimate.Noise = noise;
  estimate.Spacing = spacing;
  estimate.LocalNoise = noise;
  for (std::size_t j = 0; j < localSizes.size(); ++j)
  {
    const double local = medianResidual(localSizes[j]);
    std::vector<double> reach(count);
    for (std::size_t t = 0; t < count; ++t)
    {
      reach[t] = reaches[t * localSizes.size() + j];
    }
    if (Median(reach) >= reachNoiseWidths * local)
    {
      estimate.LocalNoise = local;
      break;
    }
  }
  return estimate;
}

UnresolvedNoise MeasureUnresolvedNoise(const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& nodePositions,
  const KdTree& tree,
  const std::vector<Vec3>& normals,
  const std::vector<Vec3>& inputPositions,
  int threads)
{
  UnresolvedNoise measured;
  const std::size_t m = nodes.size();
  constexpr std::size_t neighborCount = 32;
  if (m <= neighborCount)
  {
    return measured;
  }
  const std::size_t stride = std::max<std::size_t>(1, m / 5000);
  const std::size_t probes = (m + stride - 1) / stride;
  std::vector<std::uint8_t> unresolved(probes, 0);
  std::vector<double> noise(probes, 0.0);
  ParallelFor(probes,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> nearest;
      std::vector<KdTree::Index> within;
      std::vector<double> moved;
      for (std::size_t p = begin; p < end; ++p)
      {
        const std::size_t a = p * stride;
        const Vec3& normal = normals[nodes[a]];
        tree.KNearest(nodePositions[a], neighborCount, nearest);
        moved.clear();
        for (const auto& hit : nearest)
        {
          const std::uint32_t j = nodes[hit.second];
          moved.push_back(Distance(inputPositions[j], nodePositions[hit.second]));
        }
        noise[p] = 1.4826 * Median(moved);
        const double reach = 2.0 * noise[p];
        // The other side of a thin part lies behind the point, mostly along
        // the normal, and faces back; a flipped neighbour on the same sheet
        // lies beside it.
        auto facesBack = [&](KdTree::Index b)
        {
          const Vec3 offset = nodePositions[b] - nodePositions[a];
          return Dot(normals[nodes[b]], normal) < -0.5 && -Dot(offset, normal) > 0.5 * Norm(offset);
        };
        bool found = false;
        for (const auto& hit : nearest)
        {
          if (hit.first < reach * reach && facesBack(hit.second))
          {
            found = true;
            break;
          }
        }
        if (!found && !nearest.empty() && nearest.back().first < reach * reach)
        {
          tree.WithinRadius(nodePositions[a], reach, within);
          found = std::any_of(within.begin(), within.end(), facesBack);
        }
        unresolved[p] = found ? 1 : 0;
      }
    },
    {});
  std::size_t count = 0;
  for (std::uint8_t u : unresolved)
  {
    count += u;
  }
  measured.Share = static_cast<double>(count) / static_cast<double>(probes);
  measured.Noise = Median(noise);
  return measured;
}
} // namespace dmls
