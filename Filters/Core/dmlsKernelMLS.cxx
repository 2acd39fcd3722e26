// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsKernelMLS.h"

#include "dmlsBigBallClassifier.h"
#include "dmlsFloatingPoints.h"
#include "dmlsKdTree.h"
#include "dmlsLocalFit.h"
#include "dmlsNormalOrientation.h"
#include "dmlsParallel.h"
#include "dmlsSelection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

namespace dmls
{
namespace
{
/**
 * How far each kept point moved, and per kept point 1.4826 x the median of
 * that over its spread: a robust scale of the noise where it lies.
 */
void MeasureMovement(const std::vector<Vec3>& points,
  const std::vector<Vec3>& smoothed,
  const std::vector<std::uint32_t>& keptIndices,
  const std::vector<std::vector<std::uint32_t>>& spreads,
  int threads,
  std::vector<double>& displacement,
  std::vector<double>& spreadMovement)
{
  displacement.assign(points.size(), 0.0);
  spreadMovement.assign(points.size(), 0.0);
  for (std::uint32_t i : keptIndices)
  {
    displacement[i] = Distance(points[i], smoothed[i]);
  }
  ParallelFor(keptIndices.size(),
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<double> moved;
      for (std::size_t k = begin; k < end; ++k)
      {
        moved.clear();
        for (std::uint32_t j : spreads[k])
        {
          moved.push_back(displacement[j]);
        }
        spreadMovement[keptIndices[k]] = 1.4826 * Median(moved);
      }
    },
    {});
}

std::string FormatPercent(double share)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.2g %%", 100.0 * share);
  return text;
}

double BoxDiagonal(const std::vector<Vec3>& points)
{
  Vec3 low = points.front(), high = points.front();
  for (const Vec3& p : points)
  {
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min(low[a], p[a]);
      high[a] = std::max(high[a], p[a]);
    }
  }
  return Distance(low, high);
}
} // namespace

MlsResult SmoothWithDelaunayKernel(const std::vector<Vec3>& points,
  const std::vector<std::array<std::uint32_t, 3>>& triangles,
  const std::vector<Vec3>& insideDirection,
  const MlsParameters& parameters,
  const ProgressCallback& progress,
  const std::vector<double>& cloudSpacing)
{
  parameters.Validate();
  const std::size_t n = points.size();
  MlsResult result;
  result.Positions = points;
  result.Normals.assign(n, Vec3{ 0.0, 0.0, 0.0 });
  result.SpreadRadius.assign(n, 0.0);
  result.SpreadSize.assign(n, 0);
  result.FitDegree.assign(n, 0);
  result.Kept.assign(n, 0);
  result.OnSurface.assign(n, 0);

  // 1-rings and spread radii of the surface vertices.
  std::vector<std::vector<std::uint32_t>> ring(n);
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ring[t[k]].push_back(t[(k + 1) % 3]);
      ring[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  std::vector<std::uint32_t> surfaceVertices;
  for (std::uint32_t v = 0; v < n; ++v)
  {
    auto& r = ring[v];
    if (r.empty())
    {
      continue;
    }
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    double farthest = 0.0;
    for (std::uint32_t w : r)
    {
      farthest = std::max(farthest, Distance(points[v], points[w]));
    }
    if (farthest > 0.0)
    {
      result.SpreadRadius[v] = farthest;
      result.OnSurface[v] = 1;
      surfaceVertices.push_back(v);
    }
  }
  if (surfaceVertices.empty())
  {
    result.Warnings.push_back("the preliminary surface has no edge: the points are left unchanged");
    return result;
  }
  if (parameters.RadiusClamp > 0.0)
  {
    std::vector<double> radii;
    for (std::uint32_t v : surfaceVertices)
    {
      radii.push_back(result.SpreadRadius[v]);
    }
    const double limit = parameters.RadiusClamp * Median(radii);
    for (std::uint32_t v : surfaceVertices)
    {
      result.SpreadRadius[v] = std::min(result.SpreadRadius[v], limit);
    }
  }

  // The cloud's noise sets the keep margin and the spread cap.
  NoiseEstimate noise;
  std::size_t cap = static_cast<std::size_t>(parameters.MaximumSpreadSize);
  const bool capFollowsNoise = cap > 0 && parameters.SpreadSizeNoiseFactor > 0.0;
  const bool residualTest = parameters.MaximumResidualNoiseWidths > 0.0 && parameters.Passes >= 2;
  if (capFollowsNoise || parameters.KeepNoiseWidths > 0.0 ||
    parameters.MaximumMoveNoiseWidths > 0.0 || residualTest ||
    (parameters.SheetGapRatio > 0.0 && parameters.SheetGapNoiseWidths > 0.0))
  {
    noise = parameters.KnownNoise.Noise > 0.0 ? parameters.KnownNoise
                                              : EstimateNoise(points, parameters.Threads);
    result.Noise = noise.Noise;
    result.LocalNoise = noise.LocalNoise;
    result.NoiseToSpacing = noise.Spacing > 0.0 ? noise.Noise / noise.Spacing : 0.0;
  }
  // A band a few spacings thick needs many points to average, a thin one is
  // smoothed best by few (measured in the README).
  if (capFollowsNoise)
  {
    const double wanted =
      std::round(parameters.SpreadSizeNoiseFactor * result.NoiseToSpacing * result.NoiseToSpacing);
    const double lowest = std::max(6, parameters.MinimumSpreadSize);
    cap = static_cast<std::size_t>(std::max(lowest, std::min(static_cast<double>(cap), wanted)));
  }
  result.SpreadCap = cap;
  // Where the noise is thick against the spacing, the band reaches beyond the
  // spread radius of its surface vertex; the margin keeps its tails.
  const double margin = parameters.KeepNoiseWidths * noise.Noise;
  auto keepRadius = [&](std::uint32_t v) { return std::max(result.SpreadRadius[v], margin); };

  // P': the points near the preliminary surface.
  std::vector<Vec3> surfacePoints;
  for (std::uint32_t v : surfaceVertices)
  {
    surfacePoints.push_back(points[v]);
  }
  const KdTree surfaceTree(surfacePoints, parameters.Threads);
  double largestRadius = 0.0;
  for (std::uint32_t v : surfaceVertices)
  {
    largestRadius = std::max(largestRadius, keepRadius(v));
  }
  std::vector<std::uint32_t> nearestSurface(n, 0);
  ParallelFor(
    n,
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<KdTree::Index> hits;
      std::vector<std::pair<double, KdTree::Index>> nearest;
      double reach = 0.0;
      for (std::size_t i = begin; i < end; ++i)
      {
        surfaceTree.KNearestNear(points[i], 1, nearest, -1, reach);
        const double d2 = nearest[0].first;
        nearestSurface[i] = surfaceVertices[nearest[0].second];
        const double r = keepRadius(nearestSurface[i]);
        if (result.OnSurface[i] || d2 <= r * r)
        {
          result.Kept[i] = 1;
        }
        else if (parameters.Keep == KeepRule::NearAnySurfaceVertex)
        {
          // Another surface vertex with a larger radius may still reach the
          // point; every such vertex lies within the largest radius.
          surfaceTree.WithinRadiusUnordered(points[i], largestRadius, hits);
          for (KdTree::Index h : hits)
          {
            const std::uint32_t v = surfaceVertices[h];
            const double rv = keepRadius(v);
            if (SquaredDistance(points[v], points[i]) <= rv * rv)
            {
              result.Kept[i] = 1;
              break;
            }
          }
        }
      }
    },
    SubRange(progress, 0.0, 0.2));
  std::vector<std::uint32_t> keptIndices;
  for (std::uint32_t i = 0; i < n; ++i)
  {
    if (result.Kept[i])
    {
      keptIndices.push_back(i);
    }
  }
  std::vector<Vec3> keptPoints;
  keptPoints.reserve(keptIndices.size());
  for (std::uint32_t i : keptIndices)
  {
    keptPoints.push_back(points[i]);
  }
  const KdTree keptTree(keptPoints, parameters.Threads);

  // Jacobi passes: every fit of a pass reads the positions of the previous one.
  std::vector<Vec3> current = points;
  std::vector<Vec3> next = points;
  std::vector<std::array<double, 6>> hessians(
    parameters.RemoveFloatingPoints ? n : 0, std::array<double, 6>{});
  std::vector<double> lastResidual(residualTest ? n : 0, -1.0);
  const double passShare = 0.6 / parameters.Passes;
  const bool sameSide = parameters.SameSideTolerance > 0.0;
  // Spreads (as indices into `points`), stored once and reused by every pass.
  std::vector<std::vector<std::uint32_t>> spreads(keptIndices.size());
  auto storeFit = [&](std::size_t k, const LocalFit& fit)
  {
    const std::uint32_t i = keptIndices[k];
    next[i] = fit.Position;
    result.Normals[i] = fit.Normal;
    result.FitDegree[i] = fit.Degree;
    if (residualTest)
    {
      lastResidual[i] = fit.Residual;
    }
    result.SpreadSize[i] = static_cast<std::int32_t>(spreads[k].size());
    if (!hessians.empty())
    {
      hessians[i] = fit.Hessian;
    }
  };
  // The first pass fits each spread as soon as it is gathered, while its
  // points are still in cache; it reads the input positions.
  auto firstPass = [&](std::size_t k, std::uint32_t i, std::uint32_t s)
  {
    storeFit(k,
      FitAndProject(
        points[i], spreads[k], points, result.SpreadRadius[s], parameters, true, noise.Noise));
  };
  ParallelFor(
    keptIndices.size(),
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<KdTree::Index> hits;
      std::vector<std::pair<double, KdTree::Index>> nearest;
      // Distance to the cap-th nearest point of the last crowded spread (0 = none).
      double lastReach = 0.0;
      for (std::size_t k = begin; k < end; ++k)
      {
        const std::uint32_t i = keptIndices[k];
        std::vector<std::uint32_t>& spread = spreads[k];
        if (result.OnSurface[i] && parameters.Spread == SpreadMode::OneRing)
        {
          spread.push_back(i);
          for (std::uint32_t w : ring[i])
          {
            if (result.Kept[w])
            {
              spread.push_back(w);
            }
          }
          std::sort(spread.begin(), spread.end());
          firstPass(k, i, i);
          continue;
        }
        const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
        const Vec3& center = parameters.Center == SpreadCenter::AtPoint ? points[i] : points[s];
        const double radius = parameters.SpreadScale * result.SpreadRadius[s];
        // The cap nearest of the ball (ties by index). Points are in Z-order,
        // so the last spread's reach is a close guess of this one's: a range
        // query to a little beyond it (grown until it holds the cap) and a
        // selection give the cap nearest exactly, at a fraction of a k-nearest
        // search's cost. The guess restarts with each parallel block, so the
        // order the query and the selection leave (that of the fit's sums)
        // does not depend on the thread count.
        auto takeNearest = [&]()
        {
          hits.clear();
          for (const auto& hit : nearest)
          {
            hits.push_back(hit.second);
          }
        };
        if (k % ParallelBlockSize == 0)
        {
          lastReach = 0.0;
        }
        double reach = cap > 0 && lastReach > 0.0 ? std::min(radius, 1.15 * lastReach) : radius;
        for (;;)
        {
          keptTree.WithinRadiusWithDistances(center, reach, nearest);
          if (cap == 0 || nearest.size() >= cap || reach >= radius)
          {
            break;
          }
          reach = std::min(radius, 1.5 * reach);
        }
        lastReach = 0.0;
        if (cap > 0 && nearest.size() > cap)
        {
          lastReach = std::sqrt(KeepNearest(nearest, cap, reach * reach));
        }
        takeNearest();
        const auto floorSize = static_cast<std::size_t>(parameters.MinimumSpreadSize);
        if (hits.size() < floorSize)
        {
          // Where the surface's edges are short (low noise) the ball holds a
          // handful of points, which a quadratic nearly interpolates.
          keptTree.KNearest(center, floorSize, nearest);
          takeNearest();
        }
        spread.reserve(hits.size());
        for (KdTree::Index h : hits)
        {
          spread.push_back(keptIndices[h]);
        }
        firstPass(k, i, s);
      }
    },
    SubRange(progress, 0.2, 0.3 + passShare));
  current.swap(next);

  std::vector<Vec3> previousNormals;
  std::vector<double> movedSoFar;
  for (int pass = 1; pass < parameters.Passes; ++pass)
  {
    if (sameSide)
    {
      previousNormals = result.Normals;
      movedSoFar.assign(n, 0.0);
      for (std::uint32_t i : keptIndices)
      {
        movedSoFar[i] = Distance(current[i], points[i]);
      }
    }
    ParallelFor(
      keptIndices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<std::uint32_t> sameSideSpread;
        std::vector<double> moved, heights;
        for (std::size_t k = begin; k < end; ++k)
        {
          const std::uint32_t i = keptIndices[k];
          const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
          const std::vector<std::uint32_t>* spread = &spreads[k];
          if (sameSide)
          {
            // Points whose tangent plane of the last pass passes far from
            // this point lie across a thin part or a sharp edge: leave them out.
            // Heights of this point over the spread's last tangent planes; -1
            // for a point without a normal, which always stays.
            moved.clear();
            heights.clear();
            double farthest = 0.0;
            for (std::uint32_t j : spreads[k])
            {
              moved.push_back(movedSoFar[j]);
              const Vec3& nj = previousNormals[j];
              heights.push_back(
                Dot(nj, nj) < 0.5 ? -1.0 : std::abs(Dot(nj, current[i] - current[j])));
              farthest = std::max(farthest, heights.back());
            }
            // The tolerance is scale x the median movement. When at least the
            // upper half of the movements reach the farthest plane, so does
            // the median and every point stays (away from bends and thin
            // parts, most spreads): no selection is needed.
            const double scale = parameters.SameSideTolerance * 1.4826;
            const auto reaching = static_cast<std::size_t>(std::count_if(
              moved.begin(), moved.end(), [&](double m) { return scale * m >= farthest; }));
            if (reaching < moved.size() - moved.size() / 2)
            {
              const double tolerance = scale * Median(moved);
              sameSideSpread.clear();
              for (std::size_t t = 0; t < heights.size(); ++t)
              {
                if (heights[t] < 0.0 || heights[t] <= tolerance)
                {
                  sameSideSpread.push_back(spreads[k][t]);
                }
              }
              if (sameSideSpread.size() >=
                  static_cast<std::size_t>(parameters.MinimumPointsQuadratic) &&
                2 * sameSideSpread.size() >= spreads[k].size())
              {
                spread = &sameSideSpread;
              }
            }
          }
          storeFit(k,
            FitAndProject(
              current[i], *spread, current, result.SpreadRadius[s], parameters, true, noise.Noise));
        }
      },
      SubRange(progress, 0.3 + pass * passShare, 0.3 + (pass + 1) * passShare));
    current.swap(next);
  }

  std::vector<double> displacement, spreadMovement;
  if (parameters.ResidualThreshold > 0.0 || parameters.RemoveFloatingPoints)
  {
    MeasureMovement(
      points, current, keptIndices, spreads, parameters.Threads, displacement, spreadMovement);
  }
  // Outlier tests against the fits, each off at 0.
  const bool noiseKnown = noise.Noise > 0.0;
  const double residualLimit = parameters.MaximumResidualNoiseWidths * noise.Noise;
  const double moveLimit = parameters.MaximumMoveNoiseWidths * noise.Noise;
  // The over-surface test asks many vertices, so it can measure against the
  // smaller local noise: where 128 points span curvature (dragon, 20K points at
  // 0.25 % noise, reads 2.3 times the noise, the local estimate 1.0), a layer
  // 5-10 noise widths off hides under the larger one.
  const double overSurfaceLimit =
    parameters.MaximumMoveNoiseWidths * (noise.LocalNoise > 0.0 ? noise.LocalNoise : noise.Noise);
  std::vector<Vec3> inside(insideDirection.empty() ? 0 : n, Vec3{ 0.0, 0.0, 0.0 });
  if (!insideDirection.empty())
  {
    for (std::uint32_t i : keptIndices)
    {
      const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
      inside[i] = Norm(insideDirection[i]) > 0.0 ? insideDirection[i] : insideDirection[s];
    }
  }
  auto hasNormal = [&](std::uint32_t v) { return Dot(result.Normals[v], result.Normals[v]) > 0.5; };
  // The graph the orientation runs on: the kept points with a fitted normal,
  // at their smoothed positions.
  auto gatherNodes = [&](std::vector<std::uint32_t>& nodes, std::vector<Vec3>& nodePositions)
  {
    for (std::uint32_t i : keptIndices)
    {
      if (result.Kept[i] && hasNormal(i))
      {
        nodes.push_back(i);
        nodePositions.push_back(current[i]);
      }
    }
  };
  // The over-surface test and the layer probe need the sides, so the normals
  // are oriented before the tests, among every kept point, and stay so.
  bool sideTests = (parameters.OverSurfaceVotes > 0 || parameters.LayerProbeVotes > 0) &&
    parameters.MaximumMoveNoiseWidths > 0.0 && noiseKnown && !insideDirection.empty();
  std::vector<std::uint8_t> flippedEarly;
  if (sideTests)
  {
    std::vector<std::uint32_t> nodes;
    std::vector<Vec3> nodePositions;
    gatherNodes(nodes, nodePositions);
    const KdTree nodeTree(nodePositions, parameters.Threads);
    const std::vector<std::uint8_t> flipped = OrientAlongSpanningTree(
      nodes, nodePositions, nodeTree, result.Normals, inside, parameters.Threads);
    flippedEarly.assign(n, 0);
    for (std::size_t a = 0; a < nodes.size(); ++a)
    {
      flippedEarly[nodes[a]] = flipped[a];
    }
    // Where the noise hides the sides (a blob, a needle), outside means nothing.
    result.Unresolved = MeasureUnresolvedNoise(
      nodes, nodePositions, nodeTree, result.Normals, points, parameters.Threads);
    sideTests = result.Unresolved.Share <= UnresolvedNoise::WarningShare;
  }
  const bool orientedEarly = !flippedEarly.empty();
  const bool overSurfaceTest = sideTests && parameters.OverSurfaceVotes > 0;
  const bool layerProbe = sideTests && parameters.LayerProbeVotes > 0;
  if (progress && !progress(0.9))
  {
    throw AbortedError();
  }
  // Each surface vertex's nearest surface vertices, found once: those of a
  // point's nearest surface vertex screen it at a query per vertex, not per point.
  const std::size_t askedVertices = std::min<std::size_t>(
    static_cast<std::size_t>(MlsParameters::OverSurfaceNeighbors), surfaceVertices.size() - 1);
  std::vector<std::uint32_t> vertexNeighbors, surfaceIndex;
  if (overSurfaceTest)
  {
    surfaceIndex.assign(n, 0);
    for (std::size_t a = 0; a < surfaceVertices.size(); ++a)
    {
      surfaceIndex[surfaceVertices[a]] = static_cast<std::uint32_t>(a);
    }
    vertexNeighbors.assign(surfaceVertices.size() * askedVertices, 0);
    ParallelFor(surfaceVertices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<std::pair<double, KdTree::Index>> found;
        double reach = 0.0;
        for (std::size_t a = begin; a < end; ++a)
        {
          surfaceTree.KNearestNear(
            surfacePoints[a], askedVertices, found, static_cast<std::int64_t>(a), reach);
          for (std::size_t t = 0; t < askedVertices; ++t)
          {
            vertexNeighbors[a * askedVertices + t] =
              surfaceVertices[t < found.size() ? found[t].second : a];
          }
        }
      },
      {});
  }
  // Over the surface: outside the tangent planes of many surface vertices
  // near it. Its input position lies between one and
  // OverSurfaceHeightRange times the limit out, each vertex seeing it more
  // above than beside it (a plane's sag over a curved surface grows sideways,
  // a floating point's height does not); its smoothed position still lies
  // half the limit out, since the fit pulls a layer toward the sheet beneath.
  // sideOf is +1 when vertex v sees point i so outside its plane, -1 so inside
  // (the layer probe asks both), 0 otherwise.
  auto sideOf = [&](std::uint32_t i, std::uint32_t v)
  {
    if (v == i || !hasNormal(v))
    {
      return 0;
    }
    const Vec3 offset = points[i] - current[v];
    const double signedHeight = Dot(result.Normals[v], offset);
    const double side = signedHeight < 0.0 ? -1.0 : 1.0;
    const double height = side * signedHeight;
    return height > overSurfaceLimit &&
        height < MlsParameters::OverSurfaceHeightRange * overSurfaceLimit &&
        Dot(offset, offset) <= 2.0 * height * height &&
        side * Dot(result.Normals[v], current[i] - current[v]) > 0.5 * overSurfaceLimit
      ? static_cast<int>(side)
      : 0;
  };
  auto votesOver = [&](std::uint32_t i, std::uint32_t v) { return sideOf(i, v) > 0; };
  // The neighbours of the point's nearest surface vertex screen first (half
  // the votes among them); only the few points that pass search their own.
  auto floatsOverSurface =
    [&](std::uint32_t i, std::vector<std::pair<double, KdTree::Index>>& nearestVertices)
  {
    const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
    const std::size_t a = surfaceIndex[s];
    int screen = votesOver(i, s) ? 1 : 0;
    for (std::size_t t = 0; t < askedVertices; ++t)
    {
      screen += votesOver(i, vertexNeighbors[a * askedVertices + t]) ? 1 : 0;
    }
    if (2 * screen < parameters.OverSurfaceVotes)
    {
      return false;
    }
    surfaceTree.KNearest(current[i],
      static_cast<std::size_t>(MlsParameters::OverSurfaceNeighbors) + (result.OnSurface[i] ? 1 : 0),
      nearestVertices);
    int votes = 0;
    for (const auto& hit : nearestVertices)
    {
      if (votesOver(i, surfaceVertices[hit.second]) && ++votes >= parameters.OverSurfaceVotes)
      {
        return true;
      }
    }
    return false;
  };
  // The layer probe's spacing: the whole cloud's 5-nearest spacing, as a
  // median over each surface vertex's spread (a point's own is taken the
  // same way, once, when a probe first asks for it).
  std::vector<double> measuredSpacing;
  const std::vector<double>& allSpacing = layerProbe
    ? CloudSpacing(points, cloudSpacing, parameters.Threads, measuredSpacing)
    : cloudSpacing;
  std::vector<std::uint32_t> keptSlot;
  std::vector<double> vertexSpacing;
  // Each kept point's, cached: both probes ask for it, and the surface
  // vertices' are all taken. Only the thread handling a point writes its slot.
  std::vector<double> keptSpacing;
  auto spreadSpacing = [&](std::uint32_t i, std::vector<double>& values)
  {
    double& spacing = keptSpacing[keptSlot[i]];
    if (spacing < 0.0)
    {
      values.clear();
      for (std::uint32_t j : spreads[keptSlot[i]])
      {
        values.push_back(allSpacing[j]);
      }
      spacing = values.empty() ? allSpacing[i] : Median(values);
    }
    return spacing;
  };
  if (layerProbe)
  {
    keptSpacing.assign(keptIndices.size(), -1.0);
    keptSlot.assign(n, 0);
    for (std::size_t k = 0; k < keptIndices.size(); ++k)
    {
      keptSlot[keptIndices[k]] = static_cast<std::uint32_t>(k);
    }
    vertexSpacing.assign(surfaceVertices.size(), 0.0);
    ParallelFor(surfaceVertices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<double> values;
        for (std::size_t a = begin; a < end; ++a)
        {
          vertexSpacing[a] = result.Kept[surfaceVertices[a]]
            ? spreadSpacing(surfaceVertices[a], values)
            : std::numeric_limits<double>::infinity();
        }
      },
      {});
  }
  // The surface vertices near the point's normal line, a few widths away on
  // either side, in one range query per side around the middle of the span.
  auto nextToDenserSheet =
    [&](std::uint32_t i, std::vector<KdTree::Index>& hits, std::vector<double>& values)
  {
    if (!hasNormal(i))
    {
      return false;
    }
    const double width = overSurfaceLimit / parameters.MaximumMoveNoiseWidths;
    const double nearest = MlsParameters::LayerProbeNearWidths * width;
    const double farthest = MlsParameters::OverSurfaceHeightRange * overSurfaceLimit;
    const double lateral = MlsParameters::LayerProbeRadiusWidths * width;
    const double half = 0.5 * (farthest - nearest);
    double ownSpacing = -1.0;
    for (double way : { -1.0, 1.0 })
    {
      const Vec3 along = way * result.Normals[i];
      surfaceTree.WithinRadiusUnordered(current[i] + (0.5 * (nearest + farthest)) * along,
        std::sqrt(half * half + lateral * lateral),
        hits);
      int votes = 0;
      for (KdTree::Index h : hits)
      {
        const std::uint32_t v = surfaceVertices[h];
        const Vec3 d = current[v] - current[i];
        const double depth = Dot(d, along);
        const int side =
          depth < nearest || depth > farthest || Dot(d, d) - depth * depth > lateral * lateral
          ? 0
          : sideOf(i, v);
        if (side == 0)
        {
          continue;
        }
        if (ownSpacing < 0.0)
        {
          ownSpacing = spreadSpacing(i, values);
        }
        const double ratio = side > 0 ? MlsParameters::LayerProbeDensityRatio
                                      : MlsParameters::LayerProbeFacingAwayDensityRatio;
        if (ownSpacing > ratio * vertexSpacing[h] && ++votes >= parameters.LayerProbeVotes)
        {
          return true;
        }
      }
    }
    return false;
  };
  // The same probe along the surface vertices' own normals: a layer's points
  // fit a thick sheet, so their normals tilt, but those of the sheet beneath
  // do not. Each vertex looks out both ways along its normal for the kept
  // points whose input position its normal line passes within
  // LayerNormalRadiusWidths, one to OverSurfaceHeightRange times the limit
  // away (as sideOf asks). A point that enough vertices of one side see so
  // goes when it is sparser than their median spacing by the side's ratio,
  // and when a gap parts it from them: a layer floats, while a crease or a
  // fold of the surface reaches the point through the space between.
  std::vector<std::uint8_t> overDenserSheet;
  if (layerProbe)
  {
    const double width = overSurfaceLimit / parameters.MaximumMoveNoiseWidths;
    const double lateral = MlsParameters::LayerNormalRadiusWidths * width;
    const double middle = 0.5 * (1.0 + MlsParameters::OverSurfaceHeightRange) * overSurfaceLimit;
    const double halfSpan = 0.5 * (MlsParameters::OverSurfaceHeightRange - 1.0) * overSurfaceLimit;
    const double reach = std::sqrt(halfSpan * halfSpan + lateral * lateral);
    // seen[a]: the kept points (slot, side) that surface vertex a sees so.
    std::vector<std::vector<std::pair<std::uint32_t, std::int8_t>>> seen(surfaceVertices.size());
    ParallelFor(surfaceVertices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<KdTree::Index> hits;
        for (std::size_t a = begin; a < end; ++a)
        {
          const std::uint32_t v = surfaceVertices[a];
          if (!hasNormal(v))
          {
            continue;
          }
          for (const int way : { -1, 1 })
          {
            keptTree.WithinRadiusUnordered(
              current[v] + (way * middle) * result.Normals[v], reach, hits);
            for (KdTree::Index k : hits)
            {
              const Vec3 offset = points[keptIndices[k]] - current[v];
              const double height = Dot(offset, result.Normals[v]);
              if (Dot(offset, offset) - height * height <= lateral * lateral &&
                sideOf(keptIndices[k], v) == way)
              {
                seen[a].emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int8_t>(way));
              }
            }
          }
        }
      },
      {});
    // Regrouped per point and side (slot 2k + 1 when outside), in vertex order.
    auto slotOf = [](const std::pair<std::uint32_t, std::int8_t>& hit)
    { return 2 * static_cast<std::size_t>(hit.first) + (hit.second > 0 ? 1 : 0); };
    std::vector<std::uint32_t> first(2 * keptIndices.size() + 1, 0);
    for (const auto& list : seen)
    {
      for (const auto& hit : list)
      {
        ++first[slotOf(hit) + 1];
      }
    }
    for (std::size_t c = 1; c < first.size(); ++c)
    {
      first[c] += first[c - 1];
    }
    std::vector<std::uint32_t> seers(first.back());
    {
      std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
      for (std::size_t a = 0; a < seen.size(); ++a)
      {
        for (const auto& hit : seen[a])
        {
          seers[fill[slotOf(hit)]++] = static_cast<std::uint32_t>(a);
        }
      }
    }
    seen = {};
    // The gap: the kept points within one width of the midpoint between
    // vertex and point, against those within one width of the vertex.
    auto partedByGap = [&](std::uint32_t v, std::uint32_t i, std::vector<KdTree::Index>& found)
    {
      keptTree.WithinRadiusUnordered(0.5 * (current[v] + points[i]), width, found);
      const double between = static_cast<double>(found.size());
      keptTree.WithinRadiusUnordered(current[v], width, found);
      return between <= MlsParameters::LayerNormalGapShare * static_cast<double>(found.size());
    };
    overDenserSheet.assign(keptIndices.size(), 0);
    ParallelFor(keptIndices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<double> values, theirs;
        std::vector<KdTree::Index> found;
        const auto votes = static_cast<std::uint32_t>(parameters.LayerProbeVotes);
        for (std::size_t k = begin; k < end; ++k)
        {
          const std::uint32_t i = keptIndices[k];
          double ownSpacing = -1.0;
          for (std::size_t outside = 0; outside < 2 && !overDenserSheet[k]; ++outside)
          {
            const std::uint32_t from = first[2 * k + outside], to = first[2 * k + outside + 1];
            if (to - from < votes)
            {
              continue;
            }
            if (ownSpacing < 0.0)
            {
              ownSpacing = spreadSpacing(i, values);
            }
            theirs.clear();
            for (std::uint32_t c = from; c < to; ++c)
            {
              theirs.push_back(vertexSpacing[seers[c]]);
            }
            const double ratio = outside ? MlsParameters::LayerNormalDensityRatio
                                         : MlsParameters::LayerProbeFacingAwayDensityRatio;
            if (!(ownSpacing > ratio * Median(theirs)))
            {
              continue;
            }
            std::uint32_t parted = 0;
            for (std::uint32_t c = from; c < to && parted < votes; ++c)
            {
              parted += partedByGap(surfaceVertices[seers[c]], i, found) ? 1 : 0;
            }
            overDenserSheet[k] = parted >= votes ? 1 : 0;
          }
        }
      },
      {});
  }
  std::vector<std::uint8_t> removed(keptIndices.size(), 0);
  ParallelFor(keptIndices.size(),
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> nearestVertices;
      std::vector<KdTree::Index> probeHits;
      std::vector<double> probeValues;
      for (std::size_t k = begin; k < end; ++k)
      {
        const std::uint32_t i = keptIndices[k];
        // Far off its own fit, relative to how far its spread moved (optional).
        const bool offItsFit = parameters.ResidualThreshold > 0.0 && result.FitDegree[i] != 0 &&
          spreads[k].size() >= 6 && spreadMovement[i] > 0.0 &&
          displacement[i] > parameters.ResidualThreshold * spreadMovement[i];
        // In a thick, sparse layer off the surface that the first pass could not
        // smooth into a sheet (clustered outliers, ghost layers).
        const bool inThickLayer = residualTest && noiseKnown && lastResidual[i] > residualLimit;
        // Near the surface, but farther from it than a sample could be: moved that
        // far by its own fit, or lying that high over the fitted tangent planes of
        // its nearest surface vertices. The second catches a layer off the surface
        // whose points fit a sheet of their own and hardly move; asking three
        // vertices spares a point next to one whose normal is off.
        bool movedTooFar = false;
        if (parameters.MaximumMoveNoiseWidths > 0.0 && noiseKnown)
        {
          movedTooFar = SquaredDistance(current[i], points[i]) > moveLimit * moveLimit;
          auto farAbove = [&](std::uint32_t v)
          { return std::abs(Dot(result.Normals[v], points[i] - current[v])) > moveLimit; };
          const std::uint32_t nearest = nearestSurface[i];
          if (!movedTooFar && !result.OnSurface[i] && hasNormal(nearest) && farAbove(nearest))
          {
            // A vertex without a fitted normal has no say.
            surfaceTree.KNearest(points[i], 3, nearestVertices);
            movedTooFar = std::all_of(nearestVertices.begin(),
              nearestVertices.end(),
              [&](const std::pair<double, KdTree::Index>& hit)
              {
                const std::uint32_t v = surfaceVertices[hit.second];
                return !hasNormal(v) || farAbove(v);
              });
          }
        }
        const bool overSurface =
          !movedTooFar && overSurfaceTest && floatsOverSurface(i, nearestVertices);
        const bool besideDenserSheet = !movedTooFar && !overSurface && layerProbe &&
          (overDenserSheet[k] || nextToDenserSheet(i, probeHits, probeValues));
        removed[k] =
          offItsFit || inThickLayer || movedTooFar || overSurface || besideDenserSheet ? 1 : 0;
      }
    },
    {});
  for (std::size_t k = 0; k < keptIndices.size(); ++k)
  {
    if (removed[k])
    {
      result.Kept[keptIndices[k]] = 0;
    }
  }
  if (progress && !progress(0.93))
  {
    throw AbortedError();
  }

  for (std::uint32_t i : keptIndices)
  {
    if (!result.Kept[i])
    {
      continue;
    }
    result.Positions[i] = current[i];
    const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
    if (result.OnSurface[i] == 0)
    {
      result.SpreadRadius[i] = result.SpreadRadius[s];
    }
  }
  if (parameters.RemoveFloatingPoints && insideDirection.empty())
  {
    result.Warnings.push_back("RemoveFloatingPoints needs the inside directions of the ball "
                              "classification to orient the normals: no point was removed by it");
  }
  // The points left after the tests: the orientation (unless it ran before
  // them), the noise measure (likewise) and the floating-point test search
  // the same tree. The few points the tests removed do not change the share
  // measured before them, so it is not measured again.
  const bool graphAfterTests =
    !insideDirection.empty() && (!orientedEarly || parameters.RemoveFloatingPoints);
  std::vector<std::uint32_t> nodes;
  std::vector<Vec3> nodePositions;
  if (graphAfterTests)
  {
    gatherNodes(nodes, nodePositions);
  }
  const KdTree nodeTree(nodePositions, parameters.Threads);
  if (!insideDirection.empty())
  {
    std::vector<std::uint8_t> flipped(nodes.size(), 0);
    if (!orientedEarly)
    {
      flipped = OrientAlongSpanningTree(
        nodes, nodePositions, nodeTree, result.Normals, inside, parameters.Threads);
    }
    else
    {
      for (std::size_t a = 0; a < nodes.size(); ++a)
      {
        flipped[a] = flippedEarly[nodes[a]];
      }
    }
    if (!orientedEarly)
    {
      result.Unresolved = MeasureUnresolvedNoise(
        nodes, nodePositions, nodeTree, result.Normals, points, parameters.Threads);
    }
    if (result.Unresolved.Share > UnresolvedNoise::WarningShare)
    {
      const double diagonal = BoxDiagonal(points);
      result.Warnings.push_back("the noise (about " +
        FormatPercent(diagonal > 0.0 ? result.Unresolved.Noise / diagonal : 0.0) +
        " of the bounding-box diagonal) is larger than the features of the surface: " +
        FormatPercent(result.Unresolved.Share) +
        " of the smoothed points have an opposite side of the surface within two noise widths; "
        "parts thinner and details smaller than the noise are not resolved");
    }
    if (parameters.RemoveFloatingPoints)
    {
      for (std::size_t a = 0; a < nodes.size(); ++a)
      {
        if (flipped[a])
        {
          for (double& h : hessians[nodes[a]])
          {
            h = -h; // the height is measured along the flipped normal now
          }
        }
      }
      const std::vector<std::uint8_t> floating = FindFloatingPoints(nodes,
        nodePositions,
        nodeTree,
        result.Normals,
        hessians,
        spreadMovement,
        result.SpreadRadius,
        parameters.Threads,
        SubRange(progress, 0.97, 0.995));
      for (std::size_t a = 0; a < nodes.size(); ++a)
      {
        if (floating[a])
        {
          result.Kept[nodes[a]] = 0;
        }
      }
    }
  }
  // Every point removed by any test leaves unmoved, without a fit.
  for (std::uint32_t i = 0; i < n; ++i)
  {
    if (!result.Kept[i])
    {
      ++result.OutlierCount;
      result.Positions[i] = points[i];
      result.Normals[i] = { 0.0, 0.0, 0.0 };
      result.FitDegree[i] = 0;
    }
  }
  if (progress && !progress(1.0))
  {
    throw AbortedError();
  }
  return result;
}

MlsResult SmoothWithNearestNeighbors(const std::vector<Vec3>& points,
  int k,
  const MlsParameters& parameters,
  const ProgressCallback& progress)
{
  parameters.Validate();
  if (k < 3)
  {
    throw InvalidParameterError("k must be >= 3");
  }
  const std::size_t n = points.size();
  MlsResult result;
  result.Positions = points;
  result.Normals.assign(n, Vec3{ 0.0, 0.0, 0.0 });
  result.SpreadRadius.assign(n, 0.0);
  result.SpreadSize.assign(n, 0);
  result.FitDegree.assign(n, 0);
  result.Kept.assign(n, 1);
  result.OnSurface.assign(n, 0);
  const KdTree tree(points, parameters.Threads);
  std::vector<Vec3> current = points, next = points;
  for (int pass = 0; pass < parameters.Passes; ++pass)
  {
    ParallelFor(
      n,
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<std::pair<double, KdTree::Index>> neighbors;
        std::vector<std::uint32_t> spread;
        for (std::size_t i = begin; i < end; ++i)
        {
          tree.KNearest(points[i], static_cast<std::size_t>(k), neighbors);
          spread.clear();
          for (const auto& nb : neighbors)
          {
            spread.push_back(nb.second);
          }
          const double radius = neighbors.empty() ? 0.0 : std::sqrt(neighbors.back().first);
          const LocalFit fit = FitAndProject(current[i], spread, current, radius, parameters);
          next[i] = fit.Position;
          result.Normals[i] = fit.Normal;
          result.FitDegree[i] = fit.Degree;
          result.SpreadRadius[i] = radius;
          result.SpreadSize[i] = static_cast<std::int32_t>(spread.size());
        }
      },
      progress);
    current.swap(next);
  }
  result.Positions = current;
  return result;
}
} // namespace dmls
