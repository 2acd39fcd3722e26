// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The whole method on one point array: hygiene, big-ball classification,
 * preliminary surface from the chosen sample, Delaunay-kernel MLS. Del P is
 * built once; the preliminary surface triangulates only its sample.
 */
#ifndef dmlsPipeline_h
#define dmlsPipeline_h

#include "dmlsBigBallClassifier.h"
#include "dmlsCoconeSurface.h"
#include "dmlsKernelMLS.h"
#include "dmlsPreparedCloud.h"

namespace dmls
{
enum class SampleSide : std::uint8_t
{
  Inner = 0, // points on inner big balls (the paper)
  Outer = 1  // points on outer big balls (the authors' code)
};

/** Which points the preliminary surface was built from after fallbacks. */
enum class SampleSource : std::uint8_t
{
  InnerBalls = 0,
  OuterBalls = 1,
  AllPoints = 2
};

struct PipelineParameters
{
  ClassifierParameters Classifier;
  SampleSide Side = SampleSide::Inner;
  CoconeParameters Cocone;
  MlsParameters Mls;
};

struct StageTimes
{
  double ClassificationSeconds = 0.0;
  double SurfaceSeconds = 0.0;
  double SmoothingSeconds = 0.0;
};

struct SmoothingResult
{
  PreparedCloud Cloud;
  Classification Balls;
  std::vector<std::uint32_t> Sample;
  SampleSource Source = SampleSource::InnerBalls;
  TriangleSurface Surface;
  MlsResult Smoothed;
  StageTimes Times;
  WarningList Warnings;
  /** False when the input could not be processed (it is then passed through). */
  bool Processed = false;
};

/**
 * The sample for the preliminary surface, with the fallbacks of the method:
 * the requested side, then the other, then all points when a side has fewer
 * than 4 points or covers too little of the cloud.
 */
std::vector<std::uint32_t> SelectSample(const Classification& balls,
  SampleSide side,
  SampleSource& source,
  WarningList& warnings);

/** Run every stage; progress goes from 0 to 1 over the whole pipeline. */
SmoothingResult SmoothPointCloud(const double* xyz,
  std::size_t count,
  const PipelineParameters& parameters,
  const ProgressCallback& progress = {});
} // namespace dmls

#endif
