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
#include "dmlsSideTests.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace dmls
{
namespace
{
/** The detail step: the neighbours whose offsets give a point's variance; the fewest points. */
constexpr std::size_t DetailNeighbors = 64;
constexpr std::size_t MinimumDetailPoints = 8;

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

/**
 * Whether point i's spacing exceeds MlsParameters::IsolatedSpacingRatio times
 * that of every other point of its spread (false for a spread of itself alone).
 */
bool SparserThanItsSpread(std::uint32_t i,
  const std::vector<std::uint32_t>& spread,
  const std::vector<double>& spacing)
{
  double sparsest = -1.0;
  for (std::uint32_t j : spread)
  {
    if (j != i)
    {
      sparsest = std::max(sparsest, spacing[j]);
    }
  }
  return sparsest >= 0.0 && spacing[i] > MlsParameters::IsolatedSpacingRatio * sparsest;
}

/**
 * One run of the Delaunay-kernel MLS: its steps, in order, and the state they
 * share. The trees hold pointers into SurfacePoints and KeptPoints, so a run
 * is neither copied nor moved.
 */
class DelaunayKernelRun
{
public:
  DelaunayKernelRun(const std::vector<Vec3>& points,
    const std::vector<std::array<std::uint32_t, 3>>& triangles,
    const std::vector<Vec3>& insideDirection,
    const MlsParameters& parameters,
    const ProgressCallback& progress,
    const std::vector<double>& cloudSpacing)
    : Points(points)
    , Triangles(triangles)
    , InsideDirection(insideDirection)
    , Parameters(parameters)
    , Progress(progress)
    , CloudSpacing(cloudSpacing)
  {
  }
  DelaunayKernelRun(const DelaunayKernelRun&) = delete;
  DelaunayKernelRun& operator=(const DelaunayKernelRun&) = delete;

  MlsResult Execute();

private:
  /** The 1-rings and spread radii of the surface vertices; false when there are none. */
  bool FindSurfaceVertices();
  /** The cloud's noise, which sets the keep margin and the spread cap. */
  void EstimateNoiseAndCap();
  /** P': the points near the preliminary surface. */
  void SelectNearSurface();
  /** Gathers the spreads and fits the first pass. */
  void GatherSpreadsAndFit();
  /** The later passes, on the same spreads. */
  void FitLaterPasses();
  /** Every pass again on wider spreads, into WidePositions. */
  void FitWideSpreads();
  /** After the tests, each kept point moves toward its wide fit, the more the nearer they land. */
  void TakeWideFits();
  /**
   * The over-surface test and the layer probe need the sides, so the normals
   * are oriented before the tests, among every kept point, and stay so.
   * Returns whether those tests run: not where the noise hides the sides.
   * Also gives each kept point an inside direction, its nearest surface
   * vertex's when it has none of its own.
   */
  bool OrientForSideTests();
  /** The outlier tests against the fits. */
  void RemoveFailedPoints();
  /** The normals' orientation (unless it ran before the tests) and the floating-point test. */
  void OrientAndRemoveFloatingPoints();
  /** Where offsets from the fits vary more than noise does, a point keeps part of its own. */
  void KeepDetailAboveNoise();
  /** Every point removed by any test leaves unmoved, without a fit. */
  void Finish();

  double KeepRadius(std::uint32_t v) const
  {
    return std::max(this->Result.SpreadRadius[v], this->Margin);
  }
  bool HasNormal(std::uint32_t v) const { return IsFittedNormal(this->Result.Normals[v]); }
  void StoreFit(std::size_t k, const LocalFit& fit);
  /**
   * The first pass fits each spread as soon as it is gathered, while its
   * points are still in cache; it reads the input positions.
   */
  void FitFirstPass(std::size_t k, std::uint32_t i, std::uint32_t s)
  {
    this->StoreFit(k,
      FitAndProject(this->Points[i],
        this->Spreads[k],
        this->Points,
        this->Result.SpreadRadius[s],
        this->Parameters,
        true,
        this->Noise.Noise));
  }
  /**
   * The graph the orientation runs on: the kept points with a fitted normal,
   * at their smoothed positions.
   */
  void GatherNodes(std::vector<std::uint32_t>& nodes, std::vector<Vec3>& nodePositions) const;

  const std::vector<Vec3>& Points;
  const std::vector<std::array<std::uint32_t, 3>>& Triangles;
  const std::vector<Vec3>& InsideDirection;
  const MlsParameters& Parameters;
  const ProgressCallback& Progress;
  const std::vector<double>& CloudSpacing;

  MlsResult Result;
  /** Per point: its 1-ring on the preliminary surface. */
  std::vector<std::vector<std::uint32_t>> Ring;
  std::vector<std::uint32_t> SurfaceVertices;
  std::vector<Vec3> SurfacePoints;
  std::unique_ptr<KdTree> SurfaceTree;
  NoiseEstimate Noise;
  std::size_t Cap = 0;
  /** A ball spread with fewer points takes this many nearest (0 = off). */
  std::size_t Floor = 0;
  /** The wide fits' spread size (0 = no wide fits). */
  std::size_t WideSize = 0;
  /** The progress range of the passes on the current spreads. */
  double PassesFrom = 0.2, PassesTo = 0.9;
  double Margin = 0.0;
  bool ResidualTest = false;
  /** Per point: its nearest surface vertex. */
  std::vector<std::uint32_t> NearestSurface;
  std::vector<std::uint32_t> KeptIndices;
  std::vector<Vec3> KeptPoints;
  std::unique_ptr<KdTree> KeptTree;
  /** Jacobi passes: every fit of a pass reads the positions of the previous one. */
  std::vector<Vec3> Current, Next;
  /** The wide fits' positions (FitWideSpreads); empty when there are none. */
  std::vector<Vec3> WidePositions;
  std::vector<std::array<double, 6>> Hessians;
  std::vector<double> LastResidual;
  /** Per kept point (as KeptIndices orders them): its spread, as indices into Points, for every
   * pass. */
  std::vector<std::vector<std::uint32_t>> Spreads;
  std::vector<double> Displacement, SpreadMovement;
  std::vector<Vec3> Inside;
  /** Per point: whether the orientation before the tests flipped it; empty when it did not run. */
  std::vector<std::uint8_t> FlippedEarly;
};

void DelaunayKernelRun::StoreFit(std::size_t k, const LocalFit& fit)
{
  MlsResult& result = this->Result;
  const bool residualTest = this->ResidualTest;
  auto& keptIndices = this->KeptIndices;
  auto& next = this->Next;
  auto& hessians = this->Hessians;
  auto& spreads = this->Spreads;
  auto& lastResidual = this->LastResidual;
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
}

void DelaunayKernelRun::GatherNodes(std::vector<std::uint32_t>& nodes,
  std::vector<Vec3>& nodePositions) const
{
  for (std::uint32_t i : this->KeptIndices)
  {
    if (this->Result.Kept[i] && this->HasNormal(i))
    {
      nodes.push_back(i);
      nodePositions.push_back(this->Current[i]);
    }
  }
}

MlsResult DelaunayKernelRun::Execute()
{
  const std::size_t n = this->Points.size();
  MlsResult& result = this->Result;
  result.Positions = this->Points;
  result.Normals.assign(n, Vec3{ 0.0, 0.0, 0.0 });
  result.SpreadRadius.assign(n, 0.0);
  result.SpreadSize.assign(n, 0);
  result.FitDegree.assign(n, 0);
  result.Kept.assign(n, 0);
  result.OnSurface.assign(n, 0);
  if (this->FindSurfaceVertices())
  {
    this->EstimateNoiseAndCap();
    this->SelectNearSurface();
    this->GatherSpreadsAndFit();
    this->FitLaterPasses();
    this->FitWideSpreads();
    this->RemoveFailedPoints();
    this->TakeWideFits();
    this->OrientAndRemoveFloatingPoints();
    this->KeepDetailAboveNoise();
    this->Finish();
  }
  return std::move(this->Result);
}

bool DelaunayKernelRun::FindSurfaceVertices()
{
  const std::vector<Vec3>& points = this->Points;
  const auto& triangles = this->Triangles;
  const MlsParameters& parameters = this->Parameters;
  const std::size_t n = this->Points.size();
  MlsResult& result = this->Result;
  auto& ring = this->Ring;
  auto& surfaceVertices = this->SurfaceVertices;
  ring.assign(n, {});
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ring[t[k]].push_back(t[(k + 1) % 3]);
      ring[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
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
    return false;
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
  return true;
}

void DelaunayKernelRun::EstimateNoiseAndCap()
{
  const std::vector<Vec3>& points = this->Points;
  const MlsParameters& parameters = this->Parameters;
  MlsResult& result = this->Result;
  NoiseEstimate& noise = this->Noise;
  std::size_t& cap = this->Cap;
  cap = static_cast<std::size_t>(parameters.MaximumSpreadSize);
  const bool capFollowsNoise = cap > 0 && parameters.SpreadSizeNoiseFactor > 0.0;
  const bool floorFollowsNoise =
    parameters.MinimumSpreadSize > 0 && parameters.SpreadFloorNoiseFactor > 0.0;
  this->ResidualTest = parameters.MaximumResidualNoiseWidths > 0.0 && parameters.Passes >= 2;
  const bool residualTest = this->ResidualTest;
  if (capFollowsNoise || floorFollowsNoise || parameters.KeepNoiseWidths > 0.0 ||
    parameters.MaximumMoveNoiseWidths > 0.0 || parameters.IsolatedMoveNoiseWidths > 0.0 ||
    residualTest || parameters.WideFitNoiseWidths > 0.0 ||
    (parameters.SheetGapRatio > 0.0 && parameters.SheetGapNoiseWidths > 0.0))
  {
    noise = parameters.KnownNoise.Noise > 0.0 ? parameters.KnownNoise
                                              : EstimateNoise(points, parameters.Threads);
    result.Noise = noise.Noise;
    result.LocalNoise = noise.LocalNoise;
    result.NoiseToSpacing = noise.Spacing > 0.0 ? noise.Noise / noise.Spacing : 0.0;
  }
  // A band a few spacings thick needs many points to average, a thin one is
  // smoothed best by few (Documentation/measurements.md).
  if (capFollowsNoise)
  {
    const double wanted =
      std::round(parameters.SpreadSizeNoiseFactor * result.NoiseToSpacing * result.NoiseToSpacing);
    const double lowest = std::max(6, parameters.MinimumSpreadSize);
    cap = static_cast<std::size_t>(std::max(lowest, std::min(static_cast<double>(cap), wanted)));
  }
  // The floor follows the local noise, which curvature inflates less: a
  // detailed surface under thin noise keeps 20-point spreads.
  std::size_t& spreadFloor = this->Floor;
  spreadFloor = static_cast<std::size_t>(parameters.MinimumSpreadSize);
  // The raise limit is also the wide fits' spread size.
  const double floorLimit =
    std::floor(MlsParameters::SpreadFloorRaiseLimit * parameters.MinimumSpreadSize);
  if (floorFollowsNoise && noise.Spacing > 0.0)
  {
    const double localToSpacing = noise.LocalNoise / noise.Spacing;
    double raised = std::round(parameters.SpreadFloorNoiseFactor * localToSpacing);
    raised = std::min(raised, floorLimit);
    if (parameters.MaximumSpreadSize > 0)
    {
      raised = std::min(raised, static_cast<double>(parameters.MaximumSpreadSize));
    }
    spreadFloor = std::max(spreadFloor, static_cast<std::size_t>(raised));
    if (cap > 0)
    {
      cap = std::max(cap, spreadFloor);
    }
  }
  result.SpreadCap = cap;
  result.SpreadFloor = spreadFloor;
  // Below the raise limit the floor keeps spreads small for detail's sake,
  // while flat and gently curved parts would smooth better on more points.
  // A wide fit with under a fifth more points than the floor averages little
  // more noise away, yet moves points all the same.
  const auto wide = static_cast<std::size_t>(floorLimit);
  this->WideSize = parameters.WideFitNoiseWidths > 0.0 && parameters.Spread == SpreadMode::Ball &&
      noise.LocalNoise > 0.0 && 5 * wide >= 6 * spreadFloor &&
      (parameters.MaximumSpreadSize == 0 ||
        wide <= static_cast<std::size_t>(parameters.MaximumSpreadSize))
    ? wide
    : 0;
  this->PassesTo = this->WideSize > 0 ? 0.55 : 0.9;
  // Where the noise is thick against the spacing, the band reaches beyond the
  // spread radius of its surface vertex; the margin keeps its tails.
  this->Margin = parameters.KeepNoiseWidths * noise.Noise;
}

void DelaunayKernelRun::SelectNearSurface()
{
  const std::vector<Vec3>& points = this->Points;
  const MlsParameters& parameters = this->Parameters;
  const ProgressCallback& progress = this->Progress;
  const std::size_t n = this->Points.size();
  MlsResult& result = this->Result;
  auto& surfaceVertices = this->SurfaceVertices;
  auto& surfacePoints = this->SurfacePoints;
  auto& nearestSurface = this->NearestSurface;
  auto& keptIndices = this->KeptIndices;
  for (std::uint32_t v : surfaceVertices)
  {
    surfacePoints.push_back(points[v]);
  }
  this->SurfaceTree = std::make_unique<KdTree>(surfacePoints, parameters.Threads);
  const KdTree& surfaceTree = *this->SurfaceTree;
  double largestRadius = 0.0;
  for (std::uint32_t v : surfaceVertices)
  {
    largestRadius = std::max(largestRadius, this->KeepRadius(v));
  }
  nearestSurface.assign(n, 0);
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
        const double r = this->KeepRadius(nearestSurface[i]);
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
            const double rv = this->KeepRadius(v);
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
  for (std::uint32_t i = 0; i < n; ++i)
  {
    if (result.Kept[i])
    {
      keptIndices.push_back(i);
    }
  }
  std::vector<Vec3>& keptPoints = this->KeptPoints;
  keptPoints.reserve(keptIndices.size());
  for (std::uint32_t i : keptIndices)
  {
    keptPoints.push_back(points[i]);
  }
  this->KeptTree = std::make_unique<KdTree>(keptPoints, parameters.Threads);
}

void DelaunayKernelRun::GatherSpreadsAndFit()
{
  const std::vector<Vec3>& points = this->Points;
  const MlsParameters& parameters = this->Parameters;
  const ProgressCallback& progress = this->Progress;
  const std::size_t n = this->Points.size();
  MlsResult& result = this->Result;
  auto& ring = this->Ring;
  const std::size_t cap = this->Cap;
  const bool residualTest = this->ResidualTest;
  auto& nearestSurface = this->NearestSurface;
  auto& keptIndices = this->KeptIndices;
  const KdTree& keptTree = *this->KeptTree;
  auto& current = this->Current;
  auto& next = this->Next;
  auto& hessians = this->Hessians;
  auto& spreads = this->Spreads;
  auto& lastResidual = this->LastResidual;
  // Jacobi passes: every fit of a pass reads the positions of the previous one.
  current = points;
  next = points;
  hessians.assign(parameters.RemoveFloatingPoints ? n : 0, std::array<double, 6>{});
  lastResidual.assign(residualTest ? n : 0, -1.0);
  const double passShare = (this->PassesTo - this->PassesFrom) / parameters.Passes;
  // Spreads (as indices into `points`), stored once and reused by every pass.
  spreads.assign(keptIndices.size(), {});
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
          this->FitFirstPass(k, i, i);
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
        const std::size_t floorSize = this->Floor;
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
        this->FitFirstPass(k, i, s);
      }
    },
    SubRange(progress, this->PassesFrom, this->PassesFrom + passShare));
  current.swap(next);
}

void DelaunayKernelRun::FitLaterPasses()
{
  const std::vector<Vec3>& points = this->Points;
  const MlsParameters& parameters = this->Parameters;
  const ProgressCallback& progress = this->Progress;
  const std::size_t n = this->Points.size();
  MlsResult& result = this->Result;
  const NoiseEstimate& noise = this->Noise;
  auto& nearestSurface = this->NearestSurface;
  auto& keptIndices = this->KeptIndices;
  auto& current = this->Current;
  auto& next = this->Next;
  auto& spreads = this->Spreads;
  const double passShare = (this->PassesTo - this->PassesFrom) / parameters.Passes;
  const bool sameSide = parameters.SameSideTolerance > 0.0;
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
                !IsFittedNormal(nj) ? -1.0 : std::abs(Dot(nj, current[i] - current[j])));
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
          this->StoreFit(k,
            FitAndProject(
              current[i], *spread, current, result.SpreadRadius[s], parameters, true, noise.Noise));
        }
      },
      SubRange(
        progress, this->PassesFrom + pass * passShare, this->PassesFrom + (pass + 1) * passShare));
    current.swap(next);
  }
}

void DelaunayKernelRun::FitWideSpreads()
{
  if (this->WideSize == 0 || this->KeptIndices.empty())
  {
    return;
  }
  const std::vector<Vec3>& points = this->Points;
  const MlsParameters& parameters = this->Parameters;
  MlsResult& result = this->Result;
  const auto& keptIndices = this->KeptIndices;
  const auto& nearestSurface = this->NearestSurface;
  const KdTree& keptTree = *this->KeptTree;
  const std::size_t wide = this->WideSize;
  // The narrow fits are the run's fits: the tests read them, their spreads
  // and their normals; the wide positions wait for TakeWideFits.
  std::vector<Vec3> narrowPositions;
  narrowPositions.swap(this->Current);
  std::vector<Vec3> narrowNormals = result.Normals;
  std::vector<std::uint8_t> narrowDegree = result.FitDegree;
  std::vector<std::int32_t> narrowSize = result.SpreadSize;
  std::vector<std::array<double, 6>> narrowHessians = this->Hessians;
  std::vector<double> narrowResidual = this->LastResidual;
  std::vector<std::vector<std::uint32_t>> narrowSpreads(keptIndices.size());
  narrowSpreads.swap(this->Spreads);

  this->PassesFrom = this->PassesTo;
  this->PassesTo = 0.9;
  const double passShare = (this->PassesTo - this->PassesFrom) / parameters.Passes;
  this->Current = points;
  this->Next = points;
  ParallelFor(
    keptIndices.size(),
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> nearest;
      for (std::size_t k = begin; k < end; ++k)
      {
        const std::uint32_t i = keptIndices[k];
        const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
        const Vec3& center = parameters.Center == SpreadCenter::AtPoint ? points[i] : points[s];
        keptTree.KNearest(center, wide, nearest);
        std::vector<std::uint32_t>& spread = this->Spreads[k];
        spread.reserve(nearest.size());
        for (const auto& hit : nearest)
        {
          spread.push_back(keptIndices[hit.second]);
        }
        this->FitFirstPass(k, i, s);
      }
    },
    SubRange(this->Progress, this->PassesFrom, this->PassesFrom + passShare));
  this->Current.swap(this->Next);
  this->FitLaterPasses();

  // The tests after the passes measure the narrow fits: a wide fit pulls a
  // floating group toward the surface beneath, out of the tests' reach.
  this->WidePositions.swap(this->Current);
  this->Current = std::move(narrowPositions);
  result.Normals = std::move(narrowNormals);
  result.FitDegree = std::move(narrowDegree);
  result.SpreadSize = std::move(narrowSize);
  this->Hessians = std::move(narrowHessians);
  this->LastResidual = std::move(narrowResidual);
  this->Spreads.swap(narrowSpreads);
}

void DelaunayKernelRun::TakeWideFits()
{
  if (this->WidePositions.empty())
  {
    return;
  }
  // The nearer the two fits land, the more of the way to the wide one a point
  // goes: all of it where they coincide, none from the tolerance on.
  const double tolerance = this->Parameters.WideFitNoiseWidths * this->Noise.LocalNoise;
  for (std::uint32_t i : this->KeptIndices)
  {
    if (!this->Result.Kept[i])
    {
      continue;
    }
    const Vec3 toWide = this->WidePositions[i] - this->Current[i];
    const double share = 1.0 - Norm(toWide) / tolerance;
    if (share > 0.0)
    {
      this->Current[i] = this->Current[i] + share * toWide;
      this->Result.Positions[i] = this->Current[i];
    }
  }
  this->WidePositions = {};
}

bool DelaunayKernelRun::OrientForSideTests()
{
  const std::vector<Vec3>& insideDirection = this->InsideDirection;
  const MlsParameters& parameters = this->Parameters;
  const std::size_t n = this->Points.size();
  MlsResult& result = this->Result;
  auto& inside = this->Inside;
  const auto& keptIndices = this->KeptIndices;
  const auto& nearestSurface = this->NearestSurface;
  // A point off the surface takes its nearest surface vertex's inside direction.
  inside.assign(insideDirection.empty() ? 0 : n, Vec3{ 0.0, 0.0, 0.0 });
  if (!insideDirection.empty())
  {
    for (std::uint32_t i : keptIndices)
    {
      const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
      inside[i] = Norm(insideDirection[i]) > 0.0 ? insideDirection[i] : insideDirection[s];
    }
  }
  bool sideTests = (parameters.OverSurfaceVotes > 0 || parameters.LayerProbeVotes > 0) &&
    parameters.MaximumMoveNoiseWidths > 0.0 && this->Noise.Noise > 0.0 && !insideDirection.empty();
  if (sideTests)
  {
    const std::vector<Vec3>& points = this->Points;
    auto& flippedEarly = this->FlippedEarly;
    std::vector<std::uint32_t> nodes;
    std::vector<Vec3> nodePositions;
    this->GatherNodes(nodes, nodePositions);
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
  return sideTests;
}

void DelaunayKernelRun::RemoveFailedPoints()
{
  const std::vector<Vec3>& points = this->Points;
  const MlsParameters& parameters = this->Parameters;
  const ProgressCallback& progress = this->Progress;
  MlsResult& result = this->Result;
  auto& surfaceVertices = this->SurfaceVertices;
  auto& surfacePoints = this->SurfacePoints;
  const KdTree& surfaceTree = *this->SurfaceTree;
  const NoiseEstimate& noise = this->Noise;
  const bool residualTest = this->ResidualTest;
  auto& nearestSurface = this->NearestSurface;
  auto& keptIndices = this->KeptIndices;
  const KdTree& keptTree = *this->KeptTree;
  auto& current = this->Current;
  auto& spreads = this->Spreads;
  auto& spreadMovement = this->SpreadMovement;
  auto& displacement = this->Displacement;
  auto& lastResidual = this->LastResidual;
  const std::vector<double>& cloudSpacing = this->CloudSpacing;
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
  // The isolated-move test reads the whole cloud's 5-nearest spacing (measured
  // here when not given, then shared with the layer probe).
  const double isolatedLimit = parameters.IsolatedMoveNoiseWidths * noise.LocalNoise;
  const bool isolatedTest = isolatedLimit > 0.0;
  std::vector<double> measuredSpacing;
  const std::vector<double>* spacing = isolatedTest
    ? &dmls::CloudSpacing(points, cloudSpacing, parameters.Threads, measuredSpacing)
    : nullptr;
  const bool sideTests = this->OrientForSideTests();
  const bool overSurfaceTest = sideTests && parameters.OverSurfaceVotes > 0;
  const bool layerProbe = sideTests && parameters.LayerProbeVotes > 0;
  if (progress && !progress(0.9))
  {
    throw AbortedError();
  }
  const SideTestInput sideInput{ points,
    current,
    result.Normals,
    result.OnSurface,
    result.Kept,
    nearestSurface,
    surfaceVertices,
    surfacePoints,
    surfaceTree,
    keptIndices,
    keptTree,
    spreads,
    spacing ? *spacing : cloudSpacing };
  const SideTests sides(sideInput, parameters, overSurfaceLimit, overSurfaceTest, layerProbe);
  std::vector<std::uint8_t> removed(keptIndices.size(), 0);
  ParallelFor(keptIndices.size(),
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      SideTests::Scratch scratch;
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
          if (!movedTooFar && !result.OnSurface[i] && this->HasNormal(nearest) && farAbove(nearest))
          {
            // A vertex without a fitted normal has no say.
            surfaceTree.KNearest(points[i], 3, scratch.Nearest);
            movedTooFar = std::all_of(scratch.Nearest.begin(),
              scratch.Nearest.end(),
              [&](const std::pair<double, KdTree::Index>& hit)
              {
                const std::uint32_t v = surfaceVertices[hit.second];
                return !this->HasNormal(v) || farAbove(v);
              });
          }
        }
        // Moved less far, but sparser than every point its fit used: a
        // scattered outlier, not a sample from the band's tail.
        const bool isolatedMover = !movedTooFar && isolatedTest &&
          SquaredDistance(current[i], points[i]) > isolatedLimit * isolatedLimit &&
          SparserThanItsSpread(i, spreads[k], *spacing);
        const bool failedMoveTests = movedTooFar || isolatedMover;
        const bool overSurface = !failedMoveTests && sides.FloatsOverSurface(i, scratch);
        const bool besideDenserSheet =
          !failedMoveTests && !overSurface && sides.BesideDenserSheet(k, scratch);
        removed[k] =
          offItsFit || inThickLayer || failedMoveTests || overSurface || besideDenserSheet ? 1 : 0;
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
  // The points that stay take their smoothed positions; those off the surface
  // the spread radius of their surface vertex.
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
}

void DelaunayKernelRun::OrientAndRemoveFloatingPoints()
{
  const std::vector<Vec3>& points = this->Points;
  const std::vector<Vec3>& insideDirection = this->InsideDirection;
  const MlsParameters& parameters = this->Parameters;
  const ProgressCallback& progress = this->Progress;
  MlsResult& result = this->Result;
  auto& hessians = this->Hessians;
  auto& spreadMovement = this->SpreadMovement;
  auto& inside = this->Inside;
  auto& flippedEarly = this->FlippedEarly;
  if (parameters.RemoveFloatingPoints && insideDirection.empty())
  {
    result.Warnings.push_back("RemoveFloatingPoints needs the inside directions of the ball "
                              "classification to orient the normals: no point was removed by it");
  }
  // The points left after the tests: the orientation (unless it ran before
  // them), the noise measure (likewise) and the floating-point test search
  // the same tree. The few points the tests removed do not change the share
  // measured before them, so it is not measured again.
  const bool orientedEarly = !flippedEarly.empty();
  const bool graphAfterTests =
    !insideDirection.empty() && (!orientedEarly || parameters.RemoveFloatingPoints);
  std::vector<std::uint32_t> nodes;
  std::vector<Vec3> nodePositions;
  if (graphAfterTests)
  {
    this->GatherNodes(nodes, nodePositions);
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
}

// A Wiener shrink of each offset along its normal: where the offsets of a
// point's nearest neighbours on the smoothed surface vary by s^2, more than
// DetailVarianceRatio times the cloud's median sigma^2, the excess is surface
// the fits cannot follow, so the point keeps the share
// (s^2 - ratio sigma^2) / s^2 of its offset. Where offsets vary as noise does
// the projection stays whole. Only where the noise is thinner than
// DetailNoiseSpacingLimit spacings (MlsParameters).
void DelaunayKernelRun::KeepDetailAboveNoise()
{
  const double ratio = this->Parameters.DetailVarianceRatio;
  const NoiseEstimate& noise = this->Noise;
  // An unknown noise (too few points to fit) leaves the step off too.
  if (!(ratio > 0.0) || !(noise.Noise > 0.0) ||
    !(noise.Noise < MlsParameters::DetailNoiseSpacingLimit * noise.Spacing))
  {
    return;
  }
  MlsResult& result = this->Result;
  const std::vector<Vec3>& points = this->Points;
  // The kept points with a fitted normal; their smoothed positions are final here.
  std::vector<std::uint32_t> fitted;
  std::vector<Vec3> smoothed;
  this->GatherNodes(fitted, smoothed);
  if (fitted.size() < MinimumDetailPoints)
  {
    return;
  }
  std::vector<double> offset(fitted.size());
  for (std::size_t a = 0; a < fitted.size(); ++a)
  {
    const std::uint32_t i = fitted[a];
    offset[a] = Dot(points[i] - smoothed[a], result.Normals[i]);
  }
  // Neighbours on the smoothed surface: a disc of it, not a slab of the band.
  const KdTree tree(smoothed, this->Parameters.Threads);
  std::vector<double> variance(fitted.size(), 0.0);
  ParallelFor(
    fitted.size(),
    this->Parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> nearest;
      for (std::size_t a = begin; a < end; ++a)
      {
        tree.KNearest(smoothed[a], DetailNeighbors, nearest);
        double sum = 0.0;
        for (const auto& hit : nearest)
        {
          sum += offset[hit.second] * offset[hit.second];
        }
        variance[a] = sum / static_cast<double>(nearest.size());
      }
    },
    SubRange(this->Progress, 0.995, 1.0));
  std::vector<double> sorted = variance;
  const double noiseVariance = Median(sorted);
  if (!(noiseVariance > 0.0))
  {
    return;
  }
  for (std::size_t a = 0; a < fitted.size(); ++a)
  {
    const double v = variance[a];
    if (v > ratio * noiseVariance)
    {
      const std::uint32_t i = fitted[a];
      result.Positions[i] =
        smoothed[a] + (offset[a] * (v - ratio * noiseVariance) / v) * result.Normals[i];
    }
  }
}

void DelaunayKernelRun::Finish()
{
  const std::vector<Vec3>& points = this->Points;
  const ProgressCallback& progress = this->Progress;
  const std::size_t n = this->Points.size();
  MlsResult& result = this->Result;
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
  DelaunayKernelRun run(points, triangles, insideDirection, parameters, progress, cloudSpacing);
  return run.Execute();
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
