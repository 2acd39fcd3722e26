// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsBigBallClassifier.h"

#include "dmlsDelaunay.h"
#include "dmlsKdTree.h"
#include "dmlsParallel.h"
#include "dmlsPreparedCloud.h"
#include "dmlsSelection.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <functional>
#include <future>
#include <queue>
#include <sstream>
#include <string>

namespace dmls
{
namespace
{
constexpr double DegreesToRadians = 3.14159265358979323846 / 180.0;
} // namespace

void ClassifierParameters::Validate() const
{
  if (!(this->Rho > 0.0) || !std::isfinite(this->Rho))
  {
    throw InvalidParameterError("Rho must be a finite number > 0");
  }
  if (this->KNeighbors < 1)
  {
    throw InvalidParameterError("KNeighbors must be >= 1");
  }
  if (!(this->ThetaFF > 0.0 && this->ThetaFF < 180.0))
  {
    throw InvalidParameterError("ThetaFF must lie in (0, 180) degrees");
  }
  if (!(this->ThetaIF > 0.0 && this->ThetaIF < 90.0))
  {
    throw InvalidParameterError("ThetaIF must lie in (0, 90) degrees");
  }
  if (!(this->OutlierSpacingFactor >= 1.0) || !std::isfinite(this->OutlierSpacingFactor))
  {
    throw InvalidParameterError("OutlierSpacingFactor must be a finite number >= 1");
  }
}

std::vector<double> MeanNeighborDistances(const std::vector<Vec3>& points,
  int k,
  int threads,
  const ProgressCallback& progress)
{
  if (points.size() < 2)
  {
    return std::vector<double>(points.size(), 0.0);
  }
  return MeanNeighborDistances(KdTree(points, threads), points, k, threads, progress);
}

const std::vector<double>& CloudSpacing(const std::vector<Vec3>& points,
  const std::vector<double>& given,
  int threads,
  std::vector<double>& storage)
{
  if (given.size() == points.size())
  {
    return given;
  }
  storage = MeanNeighborDistances(points, CloudSpacingNeighbors, threads);
  return storage;
}

std::vector<double> MeanNeighborDistances(const KdTree& tree,
  const std::vector<Vec3>& points,
  int k,
  int threads,
  const ProgressCallback& progress)
{
  std::vector<double> spacing(points.size(), 0.0);
  if (points.size() < 2)
  {
    return spacing;
  }
  const std::size_t kEff =
    std::min<std::size_t>(static_cast<std::size_t>(std::max(1, k)), points.size() - 1);
  ParallelFor(
    points.size(),
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> neighbors;
      double reach = 0.0;
      for (std::size_t i = begin; i < end; ++i)
      {
        tree.KNearestNear(points[i], kEff, neighbors, static_cast<std::int64_t>(i), reach);
        double sum = 0.0;
        for (const auto& n : neighbors)
        {
          sum += std::sqrt(n.first);
        }
        spacing[i] = neighbors.empty() ? 0.0 : sum / neighbors.size();
      }
    },
    progress);
  return spacing;
}

namespace
{
/** One more ball labelled of `count`; progress every 65,536 balls. */
void CountLabelled(const ProgressCallback& progress, std::size_t& visited, std::size_t count)
{
  if ((++visited & 0xffff) == 0)
  {
    Report(progress, 0.75 + 0.15 * std::min(1.0, static_cast<double>(visited) / count));
  }
}

/**
 * The Delaunay balls of a triangulation's finite cells (numbered as
 * cgal::NumberFiniteCells numbers them): centre, radius, whether the
 * circumcentre could be computed, big, and touching a sparse point.
 */
template<typename Triangulation>
struct CellBalls
{
  const Triangulation& Delaunay;
  std::vector<typename Triangulation::Cell_handle> Cells;
  std::vector<Vec3> Centers{};
  std::vector<double> Radii{};
  std::vector<std::uint8_t> Usable{}, Big{}, Sparse{};

  std::size_t Count() const { return this->Cells.size(); }
  /** The walk and the confidences pass through big cells and cells of sparse points. */
  bool Traversable(std::size_t c) const { return this->Big[c] || this->Sparse[c]; }
};

/** Centres, radii and the big and sparse tests of every ball. */
template<typename Triangulation>
void MeasureBalls(const std::vector<Vec3>& points,
  const std::vector<double>& lambda,
  double sparseSpacing,
  const std::vector<std::array<std::uint32_t, 4>>& cellVertices,
  const ClassifierParameters& parameters,
  const ProgressCallback& progress,
  CellBalls<Triangulation>& balls)
{
  const std::size_t cellCount = balls.Count();
  balls.Centers.assign(cellCount, Vec3{ 0.0, 0.0, 0.0 });
  balls.Radii.assign(cellCount, 0.0);
  balls.Usable.assign(cellCount, 0);
  balls.Big.assign(cellCount, 0);
  balls.Sparse.assign(cellCount, 0);
  auto& centers = balls.Centers;
  auto& radii = balls.Radii;
  auto& usable = balls.Usable;
  auto& big = balls.Big;
  auto& sparse = balls.Sparse;

  ParallelFor(
    cellCount,
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t c = begin; c < end; ++c)
      {
        // From the input arrays, which hold the same coordinates as the cell's
        // vertices and lie in spatial order: far fewer cache misses.
        const std::array<std::uint32_t, 4>& ids = cellVertices[c];
        usable[c] = cgal::RobustCircumcenter(cgal::ToPoint(points[ids[0]]),
                      cgal::ToPoint(points[ids[1]]),
                      cgal::ToPoint(points[ids[2]]),
                      cgal::ToPoint(points[ids[3]]),
                      centers[c],
                      radii[c])
          ? 1
          : 0;
        double lo = lambda[ids[0]], hi = lo;
        for (int i = 1; i < 4; ++i)
        {
          const double l = lambda[ids[i]];
          lo = std::min(lo, l);
          hi = std::max(hi, l);
        }
        const double reference = parameters.Rule == BigBallRule::AllVertices ? hi : lo;
        big[c] = usable[c] && radii[c] > parameters.Rho * reference ? 1 : 0;
        sparse[c] = usable[c] && parameters.TraverseSparseCells && hi > sparseSpacing ? 1 : 0;
      }
    },
    SubRange(progress, 0.6, 0.75));
}

/**
 * The walk from the unbounded side (the paper): balls that meet the outside
 * deeply, then balls that meet an outer one deeply, become outer. Returns the
 * number of balls it starts from.
 */
template<typename Triangulation>
std::size_t LabelByWalk(const CellBalls<Triangulation>& balls,
  const ClassifierParameters& parameters,
  const ProgressCallback& progress,
  std::vector<std::uint8_t>& outer)
{
  const auto& cells = balls.Cells;
  const auto& centers = balls.Centers;
  const auto& radii = balls.Radii;
  const auto& big = balls.Big;
  const std::size_t cellCount = balls.Count();
  const double cosFF = std::cos(parameters.ThetaFF * DegreesToRadians);
  const double sinIF = std::sin(parameters.ThetaIF * DegreesToRadians);
  auto deepFiniteFinite = [&](std::size_t a, std::size_t b)
  {
    const double ra = radii[a], rb = radii[b];
    const double d2 = SquaredDistance(centers[a], centers[b]);
    return d2 <= ra * ra + rb * rb - 2.0 * ra * rb * cosFF;
  };
  // Finite ball of cell `c` against the half-space beyond its hull facet opposite vertex i.
  auto deepWithInfinity = [&](std::size_t c, int i)
  {
    const auto& cell = cells[c];
    const Vec3 normal = cgal::FacetNormalAwayFrom(cell, i);
    if (Norm(normal) == 0.0)
    {
      return false;
    }
    const auto f = cgal::SortedFacet(cell, i);
    const Vec3 facetCenter =
      cgal::ToVec(CGAL::circumcenter(f[0]->point(), f[1]->point(), f[2]->point()));
    const Vec3 f0 = cgal::ToVec(f[0]->point());
    if (Dot(centers[c] - facetCenter, normal) <= 0.0)
    {
      return false; // the ball does not bulge out of the hull
    }
    const double facetRadius = Distance(facetCenter, f0);
    return facetRadius < sinIF * radii[c];
  };

  std::deque<std::size_t> queue;
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    if (!balls.Traversable(c))
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      if (balls.Delaunay.is_infinite(cells[c]->neighbor(i)) && (deepWithInfinity(c, i) || !big[c]))
      {
        outer[c] = 1;
        queue.push_back(c);
        break;
      }
    }
  }
  const std::size_t seeds = queue.size();
  std::size_t visited = 0;
  while (!queue.empty())
  {
    const std::size_t c = queue.front();
    queue.pop_front();
    CountLabelled(progress, visited, cellCount);
    for (int i = 0; i < 4; ++i)
    {
      const std::int64_t t = cells[c]->neighbor(i)->info();
      if (t < 0 || outer[t] || !balls.Traversable(t))
      {
        continue;
      }
      if (deepFiniteFinite(c, static_cast<std::size_t>(t)))
      {
        outer[t] = 1;
        queue.push_back(static_cast<std::size_t>(t));
      }
    }
  }
  return seeds;
}

/**
 * Confidences in [0,1] that a ball is inside / outside, propagated greedily
 * from the most certain ball: a deep intersection (cos > 0) says "same side"
 * with confidence cos, a shallow one says "other side" with -cos; the two
 * polar balls of a point (its largest ball and the largest one pointing the
 * other way) lie on opposite sides.
 * Balls no confidence reaches stay outer. Returns the number of hull facets
 * it starts from.
 */
template<typename Triangulation>
std::size_t LabelByConfidence(const CellBalls<Triangulation>& balls,
  const std::vector<Vec3>& points,
  const std::vector<double>& lambda,
  double sparseSpacing,
  const ClassifierParameters& parameters,
  const ProgressCallback& progress,
  std::vector<std::uint8_t>& outer)
{
  const auto& cells = balls.Cells;
  const auto& centers = balls.Centers;
  const auto& radii = balls.Radii;
  const auto& big = balls.Big;
  const std::size_t cellCount = balls.Count();
  const std::size_t n = points.size();
  std::size_t seeds = 0;
  auto cosine = [&](std::size_t a, std::size_t b)
  {
    const double ra = radii[a], rb = radii[b];
    const double value =
      (ra * ra + rb * rb - SquaredDistance(centers[a], centers[b])) / (2.0 * ra * rb);
    return std::max(-1.0, std::min(1.0, value));
  };
  std::vector<double> inside(cellCount, 0.0), outside(cellCount, 0.0);
  std::vector<std::uint8_t> labelled(cellCount, 0);
  using Entry =
    std::pair<double, std::pair<std::int64_t, std::uint8_t>>; // (confidence, (-cell, outer))
  std::priority_queue<Entry> heap;
  auto offer = [&](std::size_t c, bool toOuter, double confidence)
  {
    double& current = toOuter ? outside[c] : inside[c];
    if (!labelled[c] && confidence > current)
    {
      current = confidence;
      heap.push({ confidence, { -static_cast<std::int64_t>(c), toOuter ? 1 : 0 } });
    }
  };
  // Hull facets: a ball bulging out of the hull (centre beyond the facet) is
  // outer with confidence cos = h / R; one whose centre stays inside is inner.
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    if (!balls.Traversable(c))
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      if (!balls.Delaunay.is_infinite(cells[c]->neighbor(i)))
      {
        continue;
      }
      ++seeds;
      const Vec3 normal = cgal::FacetNormalAwayFrom(cells[c], i);
      const auto f = cgal::SortedFacet(cells[c], i);
      const Vec3 facetCenter =
        cgal::ToVec(CGAL::circumcenter(f[0]->point(), f[1]->point(), f[2]->point()));
      const double h = Dot(centers[c] - facetCenter, normal) / radii[c];
      if (!big[c] || h > 0.0)
      {
        offer(c, true, big[c] ? std::min(1.0, h) : 1.0);
      }
      else
      {
        offer(c, false, std::min(1.0, -h));
      }
    }
  }
  // Polar pairs per point, among the traversable cells around it.
  std::vector<std::int64_t> firstPole(n, -1), secondPole(n, -1);
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    if (!balls.Traversable(c))
    {
      continue;
    }
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t v = cells[c]->vertex(k)->info();
      if (firstPole[v] < 0 || radii[c] > radii[firstPole[v]])
      {
        firstPole[v] = static_cast<std::int64_t>(c);
      }
    }
  }
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    if (!balls.Traversable(c))
    {
      continue;
    }
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t v = cells[c]->vertex(k)->info();
      const std::int64_t p = firstPole[v];
      if (p < 0 || static_cast<std::size_t>(p) == c ||
        Dot(centers[c] - points[v], centers[p] - points[v]) >= 0.0)
      {
        continue;
      }
      if (secondPole[v] < 0 || radii[c] > radii[secondPole[v]])
      {
        secondPole[v] = static_cast<std::int64_t>(c);
      }
    }
  }
  // (cell, point) for each point's polar pair, by cell and then point: far
  // fewer entries than cells, so sorted pairs cost less than a table per cell.
  // Only sample-like points have two sides: an outlier in open space has
  // outer balls all around it, and its "pair" would call half of them inner
  // and turn the whole labelling inside out (6 of 15 grid cases with 2 %
  // uniform outliers oriented their normals inward).
  std::vector<std::pair<std::size_t, std::uint32_t>> poleOf;
  for (std::uint32_t v = 0; v < n; ++v)
  {
    if (secondPole[v] >= 0 && lambda[v] <= sparseSpacing)
    {
      poleOf.emplace_back(static_cast<std::size_t>(firstPole[v]), v);
      poleOf.emplace_back(static_cast<std::size_t>(secondPole[v]), v);
    }
  }
  ParallelSort(poleOf.begin(), poleOf.end(), std::less<>(), parameters.Threads);
  std::size_t visited = 0;
  while (!heap.empty())
  {
    const Entry top = heap.top();
    heap.pop();
    const std::size_t c = static_cast<std::size_t>(-top.second.first);
    const bool isOuter = top.second.second != 0;
    if (labelled[c] || top.first < (isOuter ? outside[c] : inside[c]))
    {
      continue;
    }
    if ((isOuter ? outside[c] : inside[c]) < (isOuter ? inside[c] : outside[c]))
    {
      continue; // the other side is more certain; its entry comes first
    }
    labelled[c] = 1;
    outer[c] = isOuter ? 1 : 0;
    const double confidence = top.first;
    CountLabelled(progress, visited, cellCount);
    for (int i = 0; i < 4; ++i)
    {
      const std::int64_t t = cells[c]->neighbor(i)->info();
      if (t < 0 || labelled[t] || !balls.Traversable(t))
      {
        continue;
      }
      const double w = cosine(c, static_cast<std::size_t>(t));
      offer(static_cast<std::size_t>(t), w > 0.0 ? isOuter : !isOuter, confidence * std::abs(w));
    }
    auto pole = std::lower_bound(
      poleOf.begin(), poleOf.end(), std::pair<std::size_t, std::uint32_t>(c, 0), std::less<>());
    for (; pole != poleOf.end() && pole->first == c; ++pole)
    {
      const std::uint32_t v = pole->second;
      const std::size_t partner = static_cast<std::size_t>(
        firstPole[v] == static_cast<std::int64_t>(c) ? secondPole[v] : firstPole[v]);
      const Vec3 a = centers[c] - points[v], b = centers[partner] - points[v];
      const double w = -Dot(a, b) / (Norm(a) * Norm(b));
      offer(partner, !isOuter, confidence * w);
    }
  }
  // Balls no confidence reached stay outer: they never feed the surface sample.
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    if (balls.Traversable(c) && !labelled[c])
    {
      outer[c] = 1;
    }
  }
  return seeds;
}

/**
 * The per-ball and per-point results: ball counts and labels, the balls kept,
 * the points' labels and their inside directions (from `orientationOuter`,
 * the sides the normals are oriented by).
 */
template<typename Triangulation>
void CollectLabels(const CellBalls<Triangulation>& balls,
  const std::vector<std::uint8_t>& outer,
  const std::vector<std::uint8_t>& orientationOuter,
  const std::vector<Vec3>& points,
  const ClassifierParameters& parameters,
  Classification& result)
{
  const std::size_t cellCount = balls.Count();
  const auto& cells = balls.Cells;
  const auto& centers = balls.Centers;
  const auto& radii = balls.Radii;
  const auto& usable = balls.Usable;
  const auto& big = balls.Big;
  if (parameters.KeepBalls)
  {
    result.Balls.reserve(cellCount);
  }
  for (std::size_t c = 0; c < cellCount; ++c)
  {
    if (!usable[c])
    {
      ++result.DegenerateCount;
      continue;
    }
    DelaunayBall ball;
    ball.Label = !big[c] ? BallLabel::Small : (outer[c] ? BallLabel::Outer : BallLabel::Inner);
    switch (ball.Label)
    {
      case BallLabel::Small:
        ++result.SmallCount;
        break;
      case BallLabel::Outer:
        ++result.OuterCount;
        break;
      case BallLabel::Inner:
        ++result.InnerCount;
        break;
    }
    if (ball.Label == BallLabel::Small && !parameters.KeepBalls)
    {
      continue; // most cells: nothing to add, and reading their vertices misses the cache
    }
    ball.Center = centers[c];
    ball.Radius = radii[c];
    for (int i = 0; i < 4; ++i)
    {
      ball.Vertices[i] = cells[c]->vertex(i)->info();
    }
    std::sort(ball.Vertices.begin(), ball.Vertices.end());
    if (ball.Label != BallLabel::Small)
    {
      const double sign = orientationOuter[c] ? -1.0 : 1.0;
      for (std::uint32_t v : ball.Vertices)
      {
        const Vec3 toCenter = ball.Center - points[v];
        const double length = Norm(toCenter);
        if (length > 0.0)
        {
          // Weighted by the radius: the large (polar-like) balls are the reliable
          // witnesses of a side; small mislabelled ones near the surface are not.
          result.InsideDirection[v] =
            result.InsideDirection[v] + (sign * ball.Radius * ball.Radius / length) * toCenter;
        }
        PointLabel& label = result.Labels[v];
        if (ball.Label == BallLabel::Inner)
        {
          label = PointLabel::OnInnerBall;
        }
        else if (label == PointLabel::SmallBallsOnly)
        {
          label = PointLabel::OnOuterBall;
        }
      }
    }
    if (parameters.KeepBalls)
    {
      result.Balls.push_back(ball);
    }
  }
  for (Vec3& direction : result.InsideDirection)
  {
    const double length = Norm(direction);
    direction = length > 0.0 ? (1.0 / length) * direction : Vec3{ 0.0, 0.0, 0.0 };
  }
  if (result.SeedCount == 0)
  {
    result.Warnings.push_back("no big ball meets the unbounded side deeply: every big ball is "
                              "labelled inner (typical of convex shapes)");
  }
  result.Valid = true;
}

/** OutlierSpacingFactor times the median spacing: above it a point is sparse. */
double SparseSpacing(const std::vector<double>& lambda, const ClassifierParameters& parameters)
{
  std::vector<double> spacings = lambda;
  return parameters.OutlierSpacingFactor * Median(spacings);
}

/**
 * Per point: whether LeaveOutSparsePoints leaves it out of the triangulation;
 * empty when none is (the option off, or too many sparse points).
 */
std::vector<std::uint8_t> SparsePointsToLeaveOut(const std::vector<double>& lambda,
  double sparseSpacing,
  const ClassifierParameters& parameters,
  std::size_t& count)
{
  count = 0;
  if (!parameters.LeaveOutSparsePoints)
  {
    return {};
  }
  std::vector<std::uint8_t> leaveOut(lambda.size(), 0);
  for (std::size_t i = 0; i < lambda.size(); ++i)
  {
    leaveOut[i] = lambda[i] > sparseSpacing ? 1 : 0;
    count += leaveOut[i];
  }
  if (static_cast<double>(count) >
    ClassifierParameters::MaximumLeftOutShare * static_cast<double>(lambda.size()))
  {
    count = 0;
    return {};
  }
  return leaveOut;
}

/**
 * The steps after the neighbour spacing: Delaunay, balls, labels and the
 * per-point results, for either triangulation type (cgal::WithTriangulation).
 */
template<typename Triangulation>
void ClassifyCells(const std::vector<Vec3>& points,
  const ClassifierParameters& parameters,
  const ProgressCallback& progress,
  const std::function<double()>& lap,
  std::future<std::vector<double>>& spacingAhead,
  Triangulation& triangulation,
  Classification& result)
{
  // The spacing is known here unless it is being measured beside the insertion
  // (then nothing is left out).
  double sparseSpacing = 0.0;
  std::vector<std::uint8_t> leaveOut;
  if (!spacingAhead.valid())
  {
    sparseSpacing = SparseSpacing(result.MeanNeighborDistance, parameters);
    leaveOut = SparsePointsToLeaveOut(
      result.MeanNeighborDistance, sparseSpacing, parameters, result.LeftOutCount);
  }
  cgal::Triangulate(points,
    triangulation,
    parameters.Threads,
    SubRange(progress, 0.15, 0.55),
    leaveOut.empty() ? nullptr : &leaveOut);
  Report(progress, 0.55);
  result.DelaunaySeconds = lap();
  if (spacingAhead.valid())
  {
    result.MeanNeighborDistance = spacingAhead.get();
    result.SpacingSeconds = lap(); // the wait for it
    sparseSpacing = SparseSpacing(result.MeanNeighborDistance, parameters);
  }
  if (triangulation.dimension() < 3)
  {
    result.Warnings.push_back("the Delaunay triangulation is not 3-dimensional" +
      (result.LeftOutCount > 0
          ? " once the sparse points (" + std::to_string(result.LeftOutCount) + ") are left out"
          : std::string()) +
      ": no balls were classified");
    return;
  }
  std::vector<std::array<std::uint32_t, 4>> cellVertices;
  CellBalls<Triangulation> balls{ triangulation,
    cgal::NumberFiniteCells(triangulation, parameters.Threads, &cellVertices) };
  const std::size_t cellCount = balls.Count();
  Report(progress, 0.6);

  const std::vector<double>& lambda = result.MeanNeighborDistance;
  MeasureBalls(points, lambda, sparseSpacing, cellVertices, parameters, progress, balls);
  std::vector<std::array<std::uint32_t, 4>>().swap(cellVertices); // 16 bytes a cell
  result.BallsSeconds = lap();

  std::vector<std::uint8_t> outer(cellCount, 0);
  // Sides for orienting normals: the confidence labels, which also recognise
  // the outer balls the walk cannot reach.
  std::vector<std::uint8_t> sideOuter;
  if (parameters.Labeling == LabelingMethod::Walk)
  {
    result.SeedCount = LabelByWalk(balls, parameters, progress, outer);
    sideOuter.assign(cellCount, 0);
    LabelByConfidence(balls, points, lambda, sparseSpacing, parameters, progress, sideOuter);
  }
  else
  {
    result.SeedCount =
      LabelByConfidence(balls, points, lambda, sparseSpacing, parameters, progress, outer);
  }
  const std::vector<std::uint8_t>& orientationOuter =
    parameters.Labeling == LabelingMethod::Walk ? sideOuter : outer;
  Report(progress, 0.9);
  result.LabelSeconds = lap();
  CollectLabels(balls, outer, orientationOuter, points, parameters, result);
  Report(progress, 1.0);
}
} // namespace

namespace
{
/** ClassifyBigBalls, measuring the spacing unless `given` holds it. */
Classification Classify(const std::vector<Vec3>& points,
  std::vector<double>* given,
  const ClassifierParameters& parameters,
  const ProgressCallback& progress)
{
  parameters.Validate();
  Classification result;
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&clock]()
  {
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - clock).count();
    clock = now;
    return seconds;
  };
  const std::size_t n = points.size();
  result.Labels.assign(n, PointLabel::SmallBallsOnly);
  result.InsideDirection.assign(n, Vec3{ 0.0, 0.0, 0.0 });
  const bool spansSpace = n >= 5 && AffineDimension(points) >= 3;
  // One thread inserts the points below the parallel insertion's size; the
  // spacing, unless given, not needed before the cells, takes another
  // meanwhile (unless the sparse points are to be left out: then the insertion
  // needs it).
  std::future<std::vector<double>> spacingAhead;
  if (given)
  {
    if (given->size() != n)
    {
      throw InvalidParameterError("the given neighbour spacing has " +
        std::to_string(given->size()) + " values for " + std::to_string(n) + " points");
    }
    result.MeanNeighborDistance = std::move(*given);
  }
  else if (spansSpace && !parameters.LeaveOutSparsePoints &&
    !cgal::InsertsInParallel(n, parameters.Threads) && ResolveThreadCount(parameters.Threads) > 1)
  {
    spacingAhead = std::async(std::launch::async,
      [&points, &parameters]()
      { return MeanNeighborDistances(points, parameters.KNeighbors, 1, ProgressCallback()); });
  }
  else
  {
    result.MeanNeighborDistance = MeanNeighborDistances(
      points, parameters.KNeighbors, parameters.Threads, SubRange(progress, 0.0, 0.15));
    result.SpacingSeconds = lap();
  }
  if (!spansSpace)
  {
    result.Warnings.push_back("the points do not span 3D (fewer than 5 points, or all collinear or "
                              "coplanar): no Delaunay balls were classified");
    return result;
  }

  cgal::WithTriangulation(n,
    parameters.Threads,
    [&](auto& triangulation)
    { ClassifyCells(points, parameters, progress, lap, spacingAhead, triangulation, result); });
  return result;
}
} // namespace

Classification ClassifyBigBalls(const std::vector<Vec3>& points,
  const ClassifierParameters& parameters,
  const ProgressCallback& progress)
{
  return Classify(points, nullptr, parameters, progress);
}

Classification ClassifyBigBalls(const std::vector<Vec3>& points,
  std::vector<double> meanNeighborDistance,
  const ClassifierParameters& parameters,
  const ProgressCallback& progress)
{
  return Classify(points, &meanNeighborDistance, parameters, progress);
}
} // namespace dmls
