// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsPipeline.h"

#include "dmlsDelaunay.h"

#include <chrono>
#include <future>

namespace dmls
{
namespace
{
double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Append(WarningList& to, const WarningList& from)
{
  to.insert(to.end(), from.begin(), from.end());
}
} // namespace

std::vector<std::uint32_t> SelectSample(const Classification& balls,
  SampleSide side,
  SampleSource& source,
  WarningList& warnings)
{
  std::vector<std::uint32_t> inner, outer, all;
  for (std::uint32_t i = 0; i < balls.Labels.size(); ++i)
  {
    all.push_back(i);
    if (balls.Labels[i] == PointLabel::OnInnerBall)
    {
      inner.push_back(i);
    }
    else if (balls.Labels[i] == PointLabel::OnOuterBall)
    {
      outer.push_back(i);
    }
  }
  // The outer sample is every point on an outer big ball, inner ones included.
  std::vector<std::uint32_t> outerSide;
  for (std::uint32_t i = 0; i < balls.Labels.size(); ++i)
  {
    if (balls.Labels[i] != PointLabel::SmallBallsOnly)
    {
      outerSide.push_back(i);
    }
  }
  const std::size_t minimum = 4;
  if (side == SampleSide::Inner && inner.size() >= minimum)
  {
    source = SampleSource::InnerBalls;
    return inner;
  }
  if (outerSide.size() >= minimum)
  {
    if (side == SampleSide::Inner)
    {
      warnings.push_back("no inner big balls (an open surface or a single scan has no inside): "
                         "the preliminary surface uses the points on outer big balls");
    }
    source = SampleSource::OuterBalls;
    return outerSide;
  }
  warnings.push_back("too few points on big balls: the preliminary surface uses all points");
  source = SampleSource::AllPoints;
  return all;
}

SmoothingResult SmoothPointCloud(const double* xyz,
  std::size_t count,
  const PipelineParameters& parameters,
  const ProgressCallback& progress)
{
  parameters.Classifier.Validate();
  parameters.Cocone.Validate();
  parameters.Mls.Validate();
  SmoothingResult result;
  result.Cloud = PrepareCloud(xyz, count, parameters.Classifier.Threads);
  if (result.Cloud.NonFiniteCount > 0)
  {
    result.Warnings.push_back(std::to_string(result.Cloud.NonFiniteCount) +
      " points with NaN, infinite or huge (beyond 1e300) coordinates were removed");
  }
  const std::vector<Vec3>& points = result.Cloud.Points;

  // Below the parallel insertion's size the classification triangulates on one
  // thread: the noise estimate, which needs only the points, runs beside it.
  // The spacing, which the insertion needs to leave the sparse points out,
  // goes first on every thread, so that the two do not compete.
  const bool needNoise = parameters.Cocone.SparseLayerFactor > 0.0 &&
    parameters.Cocone.NoiseWidth == 0.0 && parameters.Mls.KnownNoise.Noise == 0.0;
  const bool noiseBeside = needNoise &&
    !cgal::InsertsInParallel(points.size(), parameters.Classifier.Threads) &&
    ResolveThreadCount(parameters.Classifier.Threads) > 1;
  auto start = std::chrono::steady_clock::now();
  std::future<NoiseEstimate> noiseAhead;
  if (noiseBeside)
  {
    std::vector<double> spacing = MeanNeighborDistances(points,
      parameters.Classifier.KNeighbors,
      parameters.Classifier.Threads,
      SubRange(progress, 0.0, 0.05));
    const double spacingSeconds = SecondsSince(start);
    noiseAhead = std::async(std::launch::async, [&points]() { return EstimateNoise(points, 1); });
    result.Balls = ClassifyBigBalls(
      points, std::move(spacing), parameters.Classifier, SubRange(progress, 0.05, 0.45));
    result.Balls.SpacingSeconds += spacingSeconds;
  }
  else
  {
    result.Balls = ClassifyBigBalls(points, parameters.Classifier, SubRange(progress, 0.0, 0.45));
  }
  result.Times.ClassificationSeconds = SecondsSince(start);
  Append(result.Warnings, result.Balls.Warnings);
  if (!result.Balls.Valid)
  {
    return result;
  }

  start = std::chrono::steady_clock::now();
  // One noise estimate (a kd-tree over all points and 4096 fits) serves the
  // sparse-layer test and the MLS stage.
  CoconeParameters cocone = parameters.Cocone;
  MlsParameters mls = parameters.Mls;
  if (needNoise)
  {
    mls.KnownNoise = noiseAhead.valid() ? noiseAhead.get() : EstimateNoise(points, mls.Threads);
  }
  if (cocone.SparseLayerFactor > 0.0 && cocone.NoiseWidth == 0.0)
  {
    cocone.NoiseWidth = mls.KnownNoise.Noise;
  }
  // The classifier's spacing is the one the later stages read when it counts as many neighbours.
  const std::vector<double> noSpacing;
  const std::vector<double>& cloudSpacing =
    parameters.Classifier.KNeighbors == CloudSpacingNeighbors ? result.Balls.MeanNeighborDistance
                                                              : noSpacing;
  result.Sample = SelectSample(result.Balls, parameters.Side, result.Source, result.Warnings);
  result.Surface = ReconstructCoconeSurface(
    points, result.Sample, cocone, SubRange(progress, 0.45, 0.7), cloudSpacing);
  result.Times.SurfaceSeconds = SecondsSince(start);
  Append(result.Warnings, result.Surface.Warnings);

  start = std::chrono::steady_clock::now();
  result.Smoothed = SmoothWithDelaunayKernel(points,
    result.Surface.Triangles,
    result.Balls.InsideDirection,
    mls,
    SubRange(progress, 0.7, 1.0),
    cloudSpacing);
  // The surface faces the way the oriented normals do (edges only fed the kernel).
  OrientTriangles(result.Surface.Triangles, points, result.Smoothed.Normals);
  result.Times.SmoothingSeconds = SecondsSince(start);
  Append(result.Warnings, result.Smoothed.Warnings);
  result.Processed = !result.Surface.Triangles.empty();
  return result;
}
} // namespace dmls
