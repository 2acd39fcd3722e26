// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Stage 1 of the method: Delaunay triangulation of P with exact predicates,
 * mean k-nearest-neighbour spacing per point, big Delaunay balls, and their
 * partition into outer and inner balls by a walk from the unbounded side
 * across deep intersections only.
 */
#ifndef dmlsBigBallClassifier_h
#define dmlsBigBallClassifier_h

#include "dmlsTypes.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dmls
{
class KdTree;

enum class BigBallRule : std::uint8_t
{
  AllVertices = 0, // R > rho * lambda(p) for every vertex p (the paper's wording)
  AnyVertex = 1    // R > rho * lambda(p) for at least one vertex (the authors' code)
};

enum class LabelingMethod : std::uint8_t
{
  Walk = 0,      // the paper: outer = reached from infinity through deep intersections
  Confidence = 1 // every big ball labelled by propagated in/out confidences
};

struct ClassifierParameters
{
  /**
   * How big balls are split into inner and outer. Walk leaves every big ball
   * the walk does not reach inner; Confidence also uses shallow intersections
   * (balls across the surface) and the two polar balls of each point, which
   * lie on opposite sides, so unreached outer balls are recognised.
   */
  LabelingMethod Labeling = LabelingMethod::Walk;
  double Rho = 1.5;
  int KNeighbors = 5;
  BigBallRule Rule = BigBallRule::AllVertices;
  /** Deep-intersection angle between two finite balls, degrees. */
  double ThetaFF = 10.0;
  /** Deep-intersection angle between a finite ball and a hull half-space, degrees. */
  double ThetaIF = 5.0;
  /**
   * Let the walk cross cells that touch a sparse point (spacing above
   * OutlierSpacingFactor x the median spacing) as if they were big: scattered
   * outliers otherwise cut the outer space into pieces the walk cannot cross.
   */
  bool TraverseSparseCells = true;
  double OutlierSpacingFactor = 3.0;
  /**
   * Leave the sparse points (spacing above OutlierSpacingFactor x the median)
   * out of the triangulation: they lie on no ball, so they are outliers unless
   * the MLS stage keeps them near the surface. Scattered outliers cut the
   * space on both sides of the surface into cells whose balls are not big and
   * which the walk cannot cross deeply; without them the big balls span that
   * space as in a clean cloud. Skipped (every point triangulated, and
   * TraverseSparseCells as before) when more than MaximumLeftOutShare of the
   * points are sparse: that is a sparser part of the scan, not scattered
   * outliers. Measured in Documentation/measurements.md.
   */
  bool LeaveOutSparsePoints = true;
  static constexpr double MaximumLeftOutShare = 0.1;
  /**
   * Fill Classification::Balls. About 6.5 balls per point: when only the
   * labels are needed, off saves their memory (56 bytes each) and time.
   */
  bool KeepBalls = true;
  int Threads = 0;

  /** Throws InvalidParameterError for values that make the method meaningless. */
  void Validate() const;
};

struct DelaunayBall
{
  Vec3 Center;
  double Radius;
  BallLabel Label;
  std::array<std::uint32_t, 4> Vertices;
};

struct Classification
{
  /** Per point: mean distance to its k nearest other points. */
  std::vector<double> MeanNeighborDistance;
  /** Per point: the most interior kind of big ball it lies on. */
  std::vector<PointLabel> Labels;
  /** Per point: unit vector pointing towards the inner side (zero when unknown). */
  std::vector<Vec3> InsideDirection;
  /**
   * Finite, usable Delaunay balls, in a canonical order (sorted by vertex ids);
   * empty unless ClassifierParameters::KeepBalls.
   */
  std::vector<DelaunayBall> Balls;
  std::size_t SmallCount = 0, OuterCount = 0, InnerCount = 0, DegenerateCount = 0;
  std::size_t SeedCount = 0;
  /** Sparse points left out of the triangulation (ClassifierParameters::LeaveOutSparsePoints). */
  std::size_t LeftOutCount = 0;
  /** True when the points span 3D and the classification ran. */
  bool Valid = false;
  /** Wall time of the steps: neighbour spacing, Delaunay, balls, labels. */
  double SpacingSeconds = 0.0, DelaunaySeconds = 0.0, BallsSeconds = 0.0, LabelSeconds = 0.0;
  WarningList Warnings;
};

/**
 * Classify the Delaunay balls of `points` (unique, finite). Fewer than 5 points
 * or a flat/collinear set give Valid = false and a warning.
 */
Classification ClassifyBigBalls(const std::vector<Vec3>& points,
  const ClassifierParameters& parameters,
  const ProgressCallback& progress = {});
/**
 * The same with each point's mean distance to its parameters.KNeighbors
 * nearest already measured (MeanNeighborDistances; one per point), so that a
 * caller can use the second core while the insertion runs on one thread
 * (below the parallel insertion's size).
 */
Classification ClassifyBigBalls(const std::vector<Vec3>& points,
  std::vector<double> meanNeighborDistance,
  const ClassifierParameters& parameters,
  const ProgressCallback& progress = {});

/** Mean distance from each point to its k nearest other points (k clipped to n-1). */
std::vector<double> MeanNeighborDistances(const std::vector<Vec3>& points,
  int k,
  int threads,
  const ProgressCallback& progress = {});
/** The same, searching `tree`, which holds `points`. */
std::vector<double> MeanNeighborDistances(const KdTree& tree,
  const std::vector<Vec3>& points,
  int k,
  int threads,
  const ProgressCallback& progress = {});

/** The neighbours of the whole cloud's spacing that the later stages' layer tests read. */
constexpr int CloudSpacingNeighbors = 5;
/**
 * `given` when it holds one spacing per point (the classifier's, with
 * CloudSpacingNeighbors), else that spacing measured into `storage`; the
 * result refers to one of the two.
 */
const std::vector<double>& CloudSpacing(const std::vector<Vec3>& points,
  const std::vector<double>& given,
  int threads,
  std::vector<double>& storage);
} // namespace dmls

#endif
