// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Accuracy and speed of DelaunayMLS against peers on ground-truth cases.
 *
 * All in one process, one tab-separated line per (case, method) on stdout:
 *   dmls_benchmark --mesh M.off [--samples N] [--noise F] [--uniform F] [--clustered F]
 *                  [--seed S] [--methods dmls,knn20,jet24,sor+jet24,bilateral120,delaunay]
 *                  [--set key=value]... [--header] [--label L]
 *
 * One step per process (what Benchmarks/run.py does, so that each method's
 * time and peak memory are its own; files as in BenchmarkFiles.h):
 *   dmls_benchmark make --mesh M [case options] --out case.cloud
 *   dmls_benchmark info --cloud case.cloud
 *   dmls_benchmark run --method NAME --cloud case.cloud --out NAME.result [--set key=value]...
 *   dmls_benchmark measure [--mesh M --seed S [--noise F]] --cloud case.cloud A.result ...
 */
#include "BenchmarkCases.h"
#include "BenchmarkFiles.h"

#include "dmlsKdTree.h"
#include "dmlsParallel.h"
#include "dmlsPipeline.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/remove_outliers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

namespace
{
using Clock = std::chrono::steady_clock;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_3;
using CgalVector = Kernel::Vector_3;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/** What a method returns: its points and, for each, the input point it came from. */
struct Output
{
  std::vector<dmls::Vec3> Points;
  std::vector<std::uint32_t> Source;
  double Seconds = 0.0;
  std::string Note;
};

void SetParameter(dmls::PipelineParameters& p, const std::string& key, double v)
{
  static const std::map<std::string, std::function<void(dmls::PipelineParameters&, double)>>
    setters = {
      { "rho", [](auto& q, double x) { q.Classifier.Rho = x; } },
      { "k", [](auto& q, double x) { q.Classifier.KNeighbors = static_cast<int>(x); } },
      { "rule",
        [](auto& q, double x) { q.Classifier.Rule = static_cast<dmls::BigBallRule>(x != 0); } },
      { "labeling",
        [](auto& q, double x)
        { q.Classifier.Labeling = static_cast<dmls::LabelingMethod>(x != 0); } },
      { "thetaff", [](auto& q, double x) { q.Classifier.ThetaFF = x; } },
      { "thetaif", [](auto& q, double x) { q.Classifier.ThetaIF = x; } },
      { "sparse", [](auto& q, double x) { q.Classifier.TraverseSparseCells = x != 0; } },
      { "leaveout", [](auto& q, double x) { q.Classifier.LeaveOutSparsePoints = x != 0; } },
      { "sparsefactor", [](auto& q, double x) { q.Classifier.OutlierSpacingFactor = x; } },
      { "side", [](auto& q, double x) { q.Side = static_cast<dmls::SampleSide>(x != 0); } },
      { "cocone", [](auto& q, double x) { q.Cocone.CoconeAngle = x; } },
      { "edgespacing", [](auto& q, double x) { q.Cocone.EdgeSpacingFactor = x; } },
      { "component", [](auto& q, double x) { q.Cocone.MinimumComponentFraction = x; } },
      { "componentedge", [](auto& q, double x) { q.Cocone.SparseComponentEdgeFactor = x; } },
      { "sparsesample", [](auto& q, double x) { q.Cocone.SparseSampleFactor = x; } },
      { "layer", [](auto& q, double x) { q.Cocone.SparseLayerFactor = x; } },
      { "layerreach", [](auto& q, double x) { q.Cocone.SparseLayerReachNoiseWidths = x; } },
      { "sparseneighbors",
        [](auto& q, double x) { q.Cocone.SparseSampleNeighbors = static_cast<int>(x); } },
      { "maxedge", [](auto& q, double x) { q.Cocone.MaximumEdgeFactor = x; } },
      { "spread", [](auto& q, double x) { q.Mls.Spread = static_cast<dmls::SpreadMode>(x != 0); } },
      { "center",
        [](auto& q, double x) { q.Mls.Center = static_cast<dmls::SpreadCenter>(x != 0); } },
      { "kernel",
        [](auto& q, double x) { q.Mls.Kernel = static_cast<dmls::KernelShape>(x != 0); } },
      { "keep", [](auto& q, double x) { q.Mls.Keep = static_cast<dmls::KeepRule>(x != 0); } },
      { "degree", [](auto& q, double x) { q.Mls.PolynomialDegree = static_cast<int>(x); } },
      { "passes", [](auto& q, double x) { q.Mls.Passes = static_cast<int>(x); } },
      { "spreadscale", [](auto& q, double x) { q.Mls.SpreadScale = x; } },
      { "clamp", [](auto& q, double x) { q.Mls.RadiusClamp = x; } },
      { "residual", [](auto& q, double x) { q.Mls.ResidualThreshold = x; } },
      { "spreadcap", [](auto& q, double x) { q.Mls.MaximumSpreadSize = static_cast<int>(x); } },
      { "minspread", [](auto& q, double x) { q.Mls.MinimumSpreadSize = static_cast<int>(x); } },
      { "floornoise", [](auto& q, double x) { q.Mls.SpreadFloorNoiseFactor = x; } },
      { "floating", [](auto& q, double x) { q.Mls.RemoveFloatingPoints = x != 0; } },
      { "sameside", [](auto& q, double x) { q.Mls.SameSideTolerance = x; } },
      { "sheetgap", [](auto& q, double x) { q.Mls.SheetGapRatio = x; } },
      { "sheetnoise", [](auto& q, double x) { q.Mls.SheetGapNoiseWidths = x; } },
      { "spreadnoise", [](auto& q, double x) { q.Mls.SpreadSizeNoiseFactor = x; } },
      { "residualnoise", [](auto& q, double x) { q.Mls.MaximumResidualNoiseWidths = x; } },
      { "movenoise", [](auto& q, double x) { q.Mls.MaximumMoveNoiseWidths = x; } },
      { "isolatedmove", [](auto& q, double x) { q.Mls.IsolatedMoveNoiseWidths = x; } },
      { "detailvariance", [](auto& q, double x) { q.Mls.DetailVarianceRatio = x; } },
      { "widefit", [](auto& q, double x) { q.Mls.WideFitNoiseWidths = x; } },
      { "oversurface", [](auto& q, double x) { q.Mls.OverSurfaceVotes = static_cast<int>(x); } },
      { "layerprobe", [](auto& q, double x) { q.Mls.LayerProbeVotes = static_cast<int>(x); } },
      { "keepnoise", [](auto& q, double x) { q.Mls.KeepNoiseWidths = x; } },
      { "threads",
        [](auto& q, double x)
        {
          const int n = static_cast<int>(x);
          q.Classifier.Threads = q.Cocone.Threads = q.Mls.Threads = n;
        } },
    };
  const auto it = setters.find(key);
  if (it == setters.end())
  {
    throw std::runtime_error("unknown parameter " + key);
  }
  it->second(p, v);
}

std::vector<double> Interleave(const std::vector<dmls::Vec3>& points)
{
  std::vector<double> xyz;
  xyz.reserve(3 * points.size());
  for (const auto& p : points)
  {
    xyz.insert(xyz.end(), p.begin(), p.end());
  }
  return xyz;
}

/** Resident memory of this process in MB (Linux /proc; 0 where unavailable). */
double ResidentMegabytes()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmRSS:", 0) == 0)
    {
      return std::stod(line.substr(6)) / 1024.0; // the line is "VmRSS: <kB> kB"
    }
  }
  return 0.0;
}

Output RunDelaunayMLS(const std::vector<dmls::Vec3>& points,
  const std::vector<std::uint8_t>& kind,
  const dmls::PipelineParameters& parameters)
{
  const std::vector<double> xyz = Interleave(points);
  // Peak resident memory per stage, sampled from the progress callback: the
  // pipeline gives the classification [0, 0.45), the surface [0.45, 0.7) and
  // the MLS [0.7, 1] of its progress bar.
  double stagePeak[3] = { 0.0, 0.0, 0.0 };
  double lastSample = -1.0;
  const dmls::ProgressCallback sampleMemory = [&](double fraction)
  {
    if (fraction - lastSample >= 0.002 || fraction >= 1.0)
    {
      lastSample = fraction;
      const int stage = fraction < 0.45 ? 0 : (fraction < 0.7 ? 1 : 2);
      stagePeak[stage] = std::max(stagePeak[stage], ResidentMegabytes());
    }
    return true;
  };
  const auto start = Clock::now();
  const dmls::SmoothingResult r =
    dmls::SmoothPointCloud(xyz.data(), points.size(), parameters, sampleMemory);
  Output out;
  out.Seconds = SecondsSince(start);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const std::int64_t u = r.Cloud.InputToUnique[i];
    if (u >= 0 && r.Smoothed.Kept[u])
    {
      out.Points.push_back(r.Cloud.ToInputFrame(r.Smoothed.Positions[u]));
      out.Source.push_back(static_cast<std::uint32_t>(i));
    }
  }
  std::size_t outliersOnSurface = 0, outliersInSample = 0, clusteredOnSurface = 0,
              clusteredInSample = 0;
  std::vector<std::uint8_t> inSample(r.Cloud.Points.size(), 0);
  for (std::uint32_t v : r.Sample)
  {
    inSample[v] = 1;
  }
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const std::int64_t u = r.Cloud.InputToUnique[i];
    if (u >= 0 && (kind[i] == 1 || kind[i] == 2))
    {
      outliersOnSurface += r.Smoothed.OnSurface[u];
      outliersInSample += inSample[u];
      clusteredOnSurface += kind[i] == 2 && r.Smoothed.OnSurface[u];
      clusteredInSample += kind[i] == 2 && inSample[u];
    }
  }
  std::ostringstream note;
  note << "outliers_in_sample=" << outliersInSample << " outliers_on_surface=" << outliersOnSurface
       << " clustered_in_sample=" << clusteredInSample
       << " clustered_on_surface=" << clusteredOnSurface
       << " noise_spacing=" << r.Smoothed.NoiseToSpacing << " cap=" << r.Smoothed.SpreadCap
       << " floor=" << r.Smoothed.SpreadFloor << " ";
  note << "source=" << static_cast<int>(r.Source) << " inner=" << r.Balls.InnerCount
       << " outer=" << r.Balls.OuterCount << " small=" << r.Balls.SmallCount
       << " sample=" << r.Sample.size() << " sparse=" << r.Surface.SparseCount
       << " layer=" << r.Surface.SparseLayerCount << " tris=" << r.Surface.Triangles.size()
       << " t=" << r.Times.ClassificationSeconds << "/" << r.Times.SurfaceSeconds << "/"
       << r.Times.SmoothingSeconds << " mb=" << std::lround(stagePeak[0]) << "/"
       << std::lround(stagePeak[1]) << "/" << std::lround(stagePeak[2])
       << " classify=" << r.Balls.SpacingSeconds << "/" << r.Balls.DelaunaySeconds << "/"
       << r.Balls.BallsSeconds << "/" << r.Balls.LabelSeconds
       << " unresolved=" << r.Smoothed.Unresolved.Share << " warnings=" << r.Warnings.size();
  out.Note = note.str();
  return out;
}

Output RunKnnMLS(const std::vector<dmls::Vec3>& points, int k)
{
  const std::vector<double> xyz = Interleave(points);
  const auto start = Clock::now();
  const dmls::PreparedCloud cloud = dmls::PrepareCloud(xyz.data(), points.size());
  dmls::MlsParameters parameters;
  parameters.Passes = 1;
  const dmls::MlsResult r = dmls::SmoothWithNearestNeighbors(cloud.Points, k, parameters);
  Output out;
  out.Seconds = SecondsSince(start);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (cloud.InputToUnique[i] >= 0)
    {
      out.Points.push_back(cloud.ToInputFrame(r.Positions[cloud.InputToUnique[i]]));
      out.Source.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return out;
}

using IndexedPoint = std::pair<CgalPoint, std::uint32_t>;

std::vector<IndexedPoint> ToCgal(const std::vector<dmls::Vec3>& points)
{
  std::vector<IndexedPoint> result;
  result.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    result.emplace_back(
      CgalPoint(points[i][0], points[i][1], points[i][2]), static_cast<std::uint32_t>(i));
  }
  return result;
}

template<typename Range>
void FromCgal(const Range& points, Output& out)
{
  for (const auto& p : points)
  {
    const CgalPoint& q = std::get<0>(p);
    out.Points.push_back({ q.x(), q.y(), q.z() });
    out.Source.push_back(std::get<1>(p));
  }
}

Output RunJet(const std::vector<dmls::Vec3>& input, int k, bool removeOutliersFirst)
{
  std::vector<IndexedPoint> points = ToCgal(input);
  const auto map = CGAL::First_of_pair_property_map<IndexedPoint>();
  const auto start = Clock::now();
  if (removeOutliersFirst)
  {
    // CGAL's documented default: remove the 10 % of points with the largest kNN distance.
    auto first = CGAL::remove_outliers<CGAL::Parallel_if_available_tag>(
      points, k, CGAL::parameters::point_map(map).threshold_percent(10.0));
    points.erase(first, points.end());
  }
  CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(
    points, k, CGAL::parameters::point_map(map));
  Output out;
  out.Seconds = SecondsSince(start);
  FromCgal(points, out);
  return out;
}

/**
 * CGAL's bilateral smoothing as its manual runs it (sharpness 25 degrees, three
 * iterations), on jet normals oriented by a minimum spanning tree, since the
 * method needs oriented normals and the input has none.
 */
Output RunBilateral(const std::vector<dmls::Vec3>& input, int k, int iterations)
{
  using Item = std::tuple<CgalPoint, std::uint32_t, CgalVector>;
  std::vector<Item> points;
  points.reserve(input.size());
  for (std::size_t i = 0; i < input.size(); ++i)
  {
    points.emplace_back(CgalPoint(input[i][0], input[i][1], input[i][2]),
      static_cast<std::uint32_t>(i),
      CgalVector(0, 0, 1));
  }
  const auto pointMap = CGAL::Nth_of_tuple_property_map<0, Item>();
  const auto normalMap = CGAL::Nth_of_tuple_property_map<2, Item>();
  const int normalNeighbors = 24;
  const auto start = Clock::now();
  CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(
    points, normalNeighbors, CGAL::parameters::point_map(pointMap).normal_map(normalMap));
  const auto unoriented = CGAL::mst_orient_normals(
    points, normalNeighbors, CGAL::parameters::point_map(pointMap).normal_map(normalMap));
  const double normalSeconds = SecondsSince(start);
  double movement = 0.0;
  for (int i = 0; i < iterations; ++i)
  {
    movement = CGAL::bilateral_smooth_point_set<CGAL::Parallel_if_available_tag>(
      points, k, CGAL::parameters::point_map(pointMap).normal_map(normalMap).sharpness_angle(25.0));
  }
  Output out;
  out.Seconds = SecondsSince(start);
  FromCgal(points, out);
  std::ostringstream note;
  note << "normals_seconds=" << normalSeconds
       << " unoriented=" << std::distance(unoriented, points.end())
       << " last_movement=" << movement;
  out.Note = note.str();
  return out;
}

/** One plain CGAL Delaunay triangulation of the input: the yardstick for time. */
Output RunDelaunayOnly(const std::vector<dmls::Vec3>& input)
{
  std::vector<CgalPoint> points;
  points.reserve(input.size());
  for (const auto& p : input)
  {
    points.emplace_back(p[0], p[1], p[2]);
  }
  const auto start = Clock::now();
  const CGAL::Delaunay_triangulation_3<Kernel> triangulation(points.begin(), points.end());
  Output out;
  out.Seconds = SecondsSince(start);
  out.Note = "cells=" + std::to_string(triangulation.number_of_finite_cells());
  return out;
}

/** Number after a method name's prefix, e.g. 24 for jet24; `fallback` when absent. */
int Suffix(const std::string& method, std::size_t prefix, int fallback)
{
  const std::string digits = method.substr(prefix);
  if (digits.empty())
  {
    return fallback;
  }
  std::size_t used = 0;
  const int value = std::stoi(digits, &used);
  if (used != digits.size() || value < 2)
  {
    throw std::runtime_error("bad method " + method);
  }
  return value;
}

Output RunMethod(const std::string& method,
  const std::vector<dmls::Vec3>& points,
  const std::vector<std::uint8_t>& kind,
  const dmls::PipelineParameters& parameters)
{
  if (method == "dmls")
    return RunDelaunayMLS(points, kind, parameters);
  if (method.rfind("knn", 0) == 0)
    return RunKnnMLS(points, Suffix(method, 3, 20));
  if (method.rfind("sor+jet", 0) == 0)
    return RunJet(points, Suffix(method, 7, 24), true);
  if (method.rfind("jet", 0) == 0)
    return RunJet(points, Suffix(method, 3, 24), false);
  if (method.rfind("bilateral", 0) == 0)
    return RunBilateral(points, Suffix(method, 9, 120), 3);
  if (method == "delaunay")
    return RunDelaunayOnly(points);
  throw std::runtime_error("unknown method " + method);
}

/** Mean distance to the 5 nearest other points. */
double MeanSpacing(const std::vector<dmls::Vec3>& points)
{
  const dmls::KdTree tree(points);
  std::vector<double> sums(points.size(), 0.0);
  dmls::ParallelFor(points.size(),
    0,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, dmls::KdTree::Index>> nn;
      for (std::size_t i = begin; i < end; ++i)
      {
        tree.KNearest(points[i], 5, nn, static_cast<std::int64_t>(i));
        for (const auto& x : nn)
        {
          sums[i] += std::sqrt(x.first);
        }
      }
    },
    {});
  double sum = 0.0;
  for (double v : sums)
  {
    sum += v;
  }
  return sum / (5.0 * points.size());
}

/** What a CGAL user would call the spacing of a cloud: compute_average_spacing, k = 6. */
double CgalSpacing(const std::vector<dmls::Vec3>& input)
{
  std::vector<CgalPoint> points;
  points.reserve(input.size());
  for (const auto& p : input)
  {
    points.emplace_back(p[0], p[1], p[2]);
  }
  return CGAL::compute_average_spacing<CGAL::Parallel_if_available_tag>(points, 6);
}

constexpr double Nan = std::numeric_limits<double>::quiet_NaN();

/** Everything the accuracy columns need that depends on the case, not on the method. */
class Yardstick
{
public:
  /** A reference sample is thin below this many mean spacings of the noisy inliers. */
  static constexpr double ThinSpacings = 4.0;
  /** Outliers nearer the true surface than this many sigma pass for inliers. */
  static constexpr double NoiseBandSigmas = 3.0;

  /** `sigma` is the case's noise (NaN when unknown: no noise-band columns). */
  Yardstick(const dmlsbench::GroundTruth& truth,
    const std::vector<dmls::Vec3>& points,
    const std::vector<std::uint8_t>& kind,
    std::uint64_t seed,
    double sigma)
    : Truth(truth)
    , Kind(kind)
  {
    std::vector<dmls::Vec3> closest;
    const std::vector<double> distances = truth.Distances(points, 0, &closest);
    std::vector<dmls::Vec3> inliers;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      if (kind[i] == 0)
        inliers.push_back(points[i]);
      this->UniformCount += kind[i] == 1;
      this->ClusteredCount += kind[i] == 2;
    }
    this->InlierCount = inliers.size();
    std::vector<dmls::Vec3> referenceNormals;
    this->Reference = truth.Sample(inliers.size(), seed + 7, &referenceNormals);
    this->Spacing = MeanSpacing(this->Reference);

    // Thin parts: where the solid is thinner than a ball of a few spacings of
    // the data, so that a smoothing neighbourhood takes in the other side too.
    this->ReferenceTree.reset(new dmls::KdTree(this->Reference));
    this->ThinThreshold = ThinSpacings * (inliers.size() > 6 ? CgalSpacing(inliers) : 0.0);
    const std::vector<double> thickness =
      truth.Thickness(this->Reference, referenceNormals, this->ThinThreshold);
    this->ReferenceThin.resize(this->Reference.size());
    for (std::size_t i = 0; i < thickness.size(); ++i)
    {
      this->ReferenceThin[i] = thickness[i] < this->ThinThreshold;
    }
    this->ThinShare = this->Reference.empty()
      ? Nan
      : double(std::count(this->ReferenceThin.begin(), this->ReferenceThin.end(), 1)) /
        this->Reference.size();

    std::vector<double> inlierDistances, thinInlierDistances;
    const std::vector<std::uint8_t> thin = this->InThinPart(closest);
    std::size_t uniformInBand = 0;
    this->FarFromSurface.assign(points.size(), 0);
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      this->FarFromSurface[i] = distances[i] > NoiseBandSigmas * sigma;
      if (kind[i] == 0)
      {
        inlierDistances.push_back(distances[i]);
        if (thin[i])
          thinInlierDistances.push_back(distances[i]);
      }
      else if (kind[i] == 1)
      {
        uniformInBand += distances[i] <= NoiseBandSigmas * sigma;
        this->UniformFarCount += this->FarFromSurface[i];
      }
      else if (kind[i] == 2)
      {
        this->ClusteredFarCount += this->FarFromSurface[i];
      }
    }
    this->NoisyRms = dmlsbench::Summarize(inlierDistances).Rms;
    this->NoisyThinP99 = Percentile99(thinInlierDistances);
    this->UniformInBand =
      this->UniformCount && !std::isnan(sigma) ? double(uniformInBand) / this->UniformCount : Nan;
  }

  struct Row
  {
    dmlsbench::ErrorStats Error;
    double Ratio = 0, UniformSurviving = 0, ClusteredSurviving = 0, TrueLost = 0, Uncovered = 0;
    /** NaN where undefined: no thin part, no output point in one, no such outliers. */
    double ThinShare = Nan, ThinP99 = Nan, ThinRatio = Nan, UniformInBand = Nan,
           UniformLeftFar = Nan, ClusteredLeftFar = Nan;
  };

  Row Measure(const Output& out) const
  {
    Row row;
    std::size_t uniformLeft = 0, uniformLeftFar = 0, clusteredLeft = 0, clusteredLeftFar = 0,
                inliersKept = 0;
    for (std::uint32_t s : out.Source)
    {
      uniformLeft += this->Kind[s] == 1;
      uniformLeftFar += this->Kind[s] == 1 && this->FarFromSurface[s];
      clusteredLeft += this->Kind[s] == 2;
      clusteredLeftFar += this->Kind[s] == 2 && this->FarFromSurface[s];
      inliersKept += this->Kind[s] == 0;
    }
    std::vector<dmls::Vec3> closest;
    const std::vector<double> distances = this->Truth.Distances(out.Points, 0, &closest);
    row.Error = dmlsbench::Summarize(distances);
    // Coverage: true-surface samples farther than 2x the spacing from every output point.
    std::size_t uncovered = this->Reference.size();
    if (!out.Points.empty())
    {
      const dmls::KdTree outTree(out.Points);
      std::vector<std::uint8_t> far(this->Reference.size(), 0);
      dmls::ParallelFor(this->Reference.size(),
        0,
        [&](std::size_t begin, std::size_t end)
        {
          for (std::size_t i = begin; i < end; ++i)
          {
            double d2;
            outTree.Nearest(this->Reference[i], &d2);
            far[i] = d2 > 4.0 * this->Spacing * this->Spacing;
          }
        },
        {});
      uncovered = std::count(far.begin(), far.end(), std::uint8_t(1));
    }
    const std::vector<std::uint8_t> thin = this->InThinPart(closest);
    std::vector<double> thinDistances;
    for (std::size_t i = 0; i < distances.size(); ++i)
    {
      if (thin[i])
        thinDistances.push_back(distances[i]);
    }
    row.Ratio = out.Points.empty() ? 0.0 : row.Error.Rms / this->NoisyRms;
    row.UniformSurviving = this->UniformCount ? double(uniformLeft) / this->UniformCount : 0.0;
    row.ClusteredSurviving =
      this->ClusteredCount ? double(clusteredLeft) / this->ClusteredCount : 0.0;
    row.TrueLost = 1.0 - double(inliersKept) / this->InlierCount;
    row.Uncovered = double(uncovered) / this->Reference.size();
    row.ThinShare = this->ThinShare;
    row.ThinP99 = Percentile99(thinDistances);
    row.ThinRatio = this->NoisyThinP99 > 0.0 ? row.ThinP99 / this->NoisyThinP99 : Nan;
    row.UniformInBand = this->UniformInBand;
    row.UniformLeftFar = this->UniformFarCount && !std::isnan(this->UniformInBand)
      ? double(uniformLeftFar) / this->UniformFarCount
      : Nan;
    // A clustered group pushed off one part can land in the noise band of
    // another, where it is a sample like any other: only the rest is counted.
    row.ClusteredLeftFar = this->ClusteredFarCount && !std::isnan(this->UniformInBand)
      ? double(clusteredLeftFar) / this->ClusteredFarCount
      : Nan;
    return row;
  }

  double NoisyRms = 0.0;

private:
  static double Percentile99(const std::vector<double>& values)
  {
    return values.empty() ? Nan : dmlsbench::Summarize(values).P99;
  }

  /**
   * Whether each point of the true surface lies in a thin part: whether the
   * reference sample nearest to it is thin (the samples are as dense as the input).
   */
  std::vector<std::uint8_t> InThinPart(const std::vector<dmls::Vec3>& surfacePoints) const
  {
    std::vector<std::uint8_t> thin(surfacePoints.size(), 0);
    dmls::ParallelFor(surfacePoints.size(),
      0,
      [&](std::size_t begin, std::size_t end)
      {
        for (std::size_t i = begin; i < end; ++i)
        {
          const std::int64_t nearest = this->ReferenceTree->Nearest(surfacePoints[i]);
          thin[i] = nearest >= 0 && this->ReferenceThin[nearest];
        }
      },
      {});
    return thin;
  }

  const dmlsbench::GroundTruth& Truth;
  const std::vector<std::uint8_t>& Kind;
  std::vector<dmls::Vec3> Reference;
  std::unique_ptr<dmls::KdTree> ReferenceTree;
  std::vector<std::uint8_t> ReferenceThin, FarFromSurface;
  double Spacing = 0.0, ThinThreshold = 0.0, ThinShare = Nan, NoisyThinP99 = Nan,
         UniformInBand = Nan;
  std::size_t InlierCount = 0, UniformCount = 0, ClusteredCount = 0, UniformFarCount = 0,
              ClusteredFarCount = 0;
};

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

std::vector<dmls::Vec3> ToVec3(const std::vector<std::array<double, 3>>& points)
{
  return std::vector<dmls::Vec3>(points.begin(), points.end());
}

/** The command line: options with values, flags, and bare file names. */
struct Arguments
{
  std::map<std::string, std::string> Values;
  std::vector<std::pair<std::string, double>> Settings;
  std::vector<std::string> Files;
  bool Header = false;

  Arguments(int argc, char* argv[], int first)
  {
    for (int i = first; i < argc; ++i)
    {
      const std::string a = argv[i];
      if (a == "--header")
      {
        this->Header = true;
      }
      else if (a.rfind("--", 0) == 0)
      {
        if (i + 1 >= argc)
        {
          throw std::runtime_error("missing value for " + a);
        }
        const std::string v = argv[++i];
        if (a == "--set")
        {
          const auto eq = v.find('=');
          if (eq == std::string::npos)
          {
            throw std::runtime_error("--set wants key=value, not " + v);
          }
          this->Settings.emplace_back(v.substr(0, eq), std::stod(v.substr(eq + 1)));
        }
        else
        {
          this->Values[a.substr(2)] = v;
        }
      }
      else
      {
        this->Files.push_back(a);
      }
    }
  }

  std::string Get(const std::string& key, const std::string& fallback = std::string()) const
  {
    const auto it = this->Values.find(key);
    return it == this->Values.end() ? fallback : it->second;
  }

  std::string Require(const std::string& key) const
  {
    const std::string v = this->Get(key);
    if (v.empty())
    {
      throw std::runtime_error("--" + key + " is required");
    }
    return v;
  }

  void Only(std::initializer_list<const char*> allowed, bool files = false) const
  {
    for (const auto& kv : this->Values)
    {
      if (std::none_of(
            allowed.begin(), allowed.end(), [&](const char* a) { return kv.first == a; }))
      {
        throw std::runtime_error("unknown option --" + kv.first);
      }
    }
    if (!files && !this->Files.empty())
    {
      throw std::runtime_error("unexpected argument " + this->Files.front());
    }
  }

  dmlsbench::CaseSpec Spec() const
  {
    dmlsbench::CaseSpec spec;
    spec.Samples = std::stoul(this->Get("samples", "20000"));
    spec.NoiseFraction = std::stod(this->Get("noise", "0.005"));
    spec.UniformOutliers = std::stod(this->Get("uniform", "0"));
    spec.ClusteredOutliers = std::stod(this->Get("clustered", "0"));
    spec.Seed = std::stoull(this->Get("seed", "1"));
    return spec;
  }

  dmls::PipelineParameters Parameters() const
  {
    dmls::PipelineParameters parameters;
    parameters.Classifier.KeepBalls = false; // as the filters run without a balls output
    for (const auto& kv : this->Settings)
    {
      SetParameter(parameters, kv.first, kv.second);
    }
    return parameters;
  }
};

std::string BaseName(const std::string& path)
{
  return path.substr(path.find_last_of('/') + 1);
}

int Make(const Arguments& args)
{
  args.Only({ "mesh", "samples", "noise", "uniform", "clustered", "seed", "out" });
  const dmlsbench::GroundTruth truth(args.Require("mesh"));
  const dmlsbench::NoisyCase c = truth.Make(args.Spec());
  dmlsbench::files::Cloud cloud;
  cloud.Points.assign(c.Points.begin(), c.Points.end());
  cloud.Kind = c.Kind;
  dmlsbench::files::WriteCloud(args.Require("out"), cloud);
  std::printf("points=%zu\tspacing=%.9g\tsigma=%.9g\tdiagonal=%.9g\n",
    c.Points.size(),
    CgalSpacing(c.Points),
    c.Sigma,
    c.Diagonal);
  return 0;
}

int Info(const Arguments& args)
{
  args.Only({ "cloud" });
  const auto cloud = dmlsbench::files::ReadCloud(args.Require("cloud"));
  const auto points = ToVec3(cloud.Points);
  dmls::Vec3 low = points.empty() ? dmls::Vec3{ 0, 0, 0 } : points.front(), high = low;
  for (const auto& p : points)
  {
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min(low[a], p[a]);
      high[a] = std::max(high[a], p[a]);
    }
  }
  std::printf("points=%zu\tspacing=%.9g\tdiagonal=%.9g\n",
    points.size(),
    points.size() > 6 ? CgalSpacing(points) : 0.0,
    dmls::Distance(low, high));
  return 0;
}

int Run(const Arguments& args)
{
  args.Only({ "method", "cloud", "out" });
  const auto cloud = dmlsbench::files::ReadCloud(args.Require("cloud"));
  const std::string method = args.Require("method");
  const Output out = RunMethod(method, ToVec3(cloud.Points), cloud.Kind, args.Parameters());
  dmlsbench::files::Result result;
  result.Points.assign(out.Points.begin(), out.Points.end());
  result.Source = out.Source;
  dmlsbench::files::WriteResult(args.Require("out"), result);
  std::printf(
    "seconds=%.6f\tkept=%zu\tnote=%s\n", out.Seconds, out.Points.size(), out.Note.c_str());
  return 0;
}

int Measure(const Arguments& args)
{
  args.Only({ "mesh", "cloud", "seed", "noise" }, true);
  const auto cloud = dmlsbench::files::ReadCloud(args.Require("cloud"));
  const auto points = ToVec3(cloud.Points);
  std::unique_ptr<dmlsbench::GroundTruth> truth;
  std::unique_ptr<Yardstick> yardstick;
  if (!args.Get("mesh").empty())
  {
    truth.reset(new dmlsbench::GroundTruth(args.Get("mesh")));
    // The noise is a fraction of the diagonal, as in `make`; without it no noise band.
    const std::string noise = args.Get("noise");
    const double sigma = noise.empty() ? Nan : std::stod(noise) * truth->Diagonal();
    yardstick.reset(
      new Yardstick(*truth, points, cloud.Kind, std::stoull(args.Get("seed", "1")), sigma));
  }
  std::printf("file\tkept\tratio\trms\tmean\tp99\tmax\tuniform_surviving\tclustered_surviving\t"
              "true_lost\tuncovered\tthin_share\tthin_p99\tthin_ratio\tuniform_in_band\t"
              "uniform_left_far\tclustered_left_far\tmove_median\tmove_rms\tmove_p99\tmove_max\n");
  for (const std::string& file : args.Files)
  {
    const auto result = dmlsbench::files::ReadResult(file);
    Output out;
    out.Points = ToVec3(result.Points);
    out.Source = result.Source;
    for (std::uint32_t s : out.Source)
    {
      if (s >= points.size())
      {
        throw std::runtime_error(file + " refers to input point " + std::to_string(s));
      }
    }
    // How far each output point is from the input point it came from.
    std::vector<double> distances(out.Points.size());
    for (std::size_t i = 0; i < out.Points.size(); ++i)
    {
      distances[i] = dmls::Distance(out.Points[i], points[out.Source[i]]);
    }
    const auto moved = dmlsbench::Summarize(distances);
    std::printf("%s\t%zu\t", BaseName(file).c_str(), out.Points.size());
    if (yardstick)
    {
      const auto row = yardstick->Measure(out);
      std::printf("%.4f\t%.4g\t%.4g\t%.4g\t%.4g\t%.4f\t%.4f\t%.4f\t%.4f\t%.4f\t%.4g\t%.4f\t%.4f\t%."
                  "4f\t%.4f\t",
        row.Ratio,
        row.Error.Rms,
        row.Error.Mean,
        row.Error.P99,
        row.Error.Max,
        row.UniformSurviving,
        row.ClusteredSurviving,
        row.TrueLost,
        row.Uncovered,
        row.ThinShare,
        row.ThinP99,
        row.ThinRatio,
        row.UniformInBand,
        row.UniformLeftFar,
        row.ClusteredLeftFar);
    }
    else
    {
      for (int column = 0; column < 15; ++column)
      {
        std::printf("nan\t");
      }
    }
    std::printf("%.4g\t%.4g\t%.4g\t%.4g\n", Median(distances), moved.Rms, moved.P99, moved.Max);
    std::fflush(stdout);
  }
  return 0;
}

/** The original all-in-one mode. */
int Legacy(const Arguments& args)
{
  args.Only({ "mesh", "samples", "noise", "uniform", "clustered", "seed", "methods", "label" });
  const std::string mesh = args.Require("mesh");
  const dmlsbench::CaseSpec spec = args.Spec();
  const dmls::PipelineParameters parameters = args.Parameters();
  const dmlsbench::GroundTruth truth(mesh);
  const dmlsbench::NoisyCase c = truth.Make(spec);
  const Yardstick yardstick(truth, c.Points, c.Kind, spec.Seed, c.Sigma);
  if (args.Header)
  {
    std::cout
      << "label\tmesh\tsamples\tnoise\tuniform\tclustered\tmethod\tratio\trms\tp99\tmax\t"
         "uniform_surviving\tclustered_surviving\ttrue_lost\tuncovered\tthin_share\tthin_p99\t"
         "thin_ratio\tuniform_in_band\tuniform_left_far\tclustered_left_far\tseconds\tnote\n";
  }
  std::stringstream list(args.Get("methods", "dmls"));
  std::string method;
  while (std::getline(list, method, ','))
  {
    const Output out = RunMethod(method, c.Points, c.Kind, parameters);
    const auto row = yardstick.Measure(out);
    std::printf("%s\t%s\t%zu\t%.4f\t%.3f\t%.3f\t%s\t%.3f\t%.3g\t%.3g\t%.3g\t%.4f\t%.4f\t%.4f\t%."
                "4f\t%.4f\t%.3g\t%.3f\t%.4f\t%.4f\t%.4f\t%.3f\t%s\n",
      args.Get("label").c_str(),
      BaseName(mesh).c_str(),
      spec.Samples,
      spec.NoiseFraction,
      spec.UniformOutliers,
      spec.ClusteredOutliers,
      method.c_str(),
      row.Ratio,
      row.Error.Rms,
      row.Error.P99,
      row.Error.Max,
      row.UniformSurviving,
      row.ClusteredSurviving,
      method == "delaunay" ? 0.0 : row.TrueLost,
      row.Uncovered,
      row.ThinShare,
      row.ThinP99,
      row.ThinRatio,
      row.UniformInBand,
      row.UniformLeftFar,
      row.ClusteredLeftFar,
      out.Seconds,
      out.Note.c_str());
    std::fflush(stdout);
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  try
  {
    const std::string command = argc > 1 ? argv[1] : "";
    if (command == "make")
      return Make(Arguments(argc, argv, 2));
    if (command == "info")
      return Info(Arguments(argc, argv, 2));
    if (command == "run")
      return Run(Arguments(argc, argv, 2));
    if (command == "measure")
      return Measure(Arguments(argc, argv, 2));
    return Legacy(Arguments(argc, argv, 1));
  }
  catch (const std::exception& e)
  {
    std::cerr << "dmls_benchmark: error: " << e.what() << "\n";
    return 1;
  }
}
