// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Accuracy and speed of DelaunayMLS against peers on ground-truth cases.
 * One line per (case, method) in tab-separated form on stdout:
 *   dmls_benchmark --mesh M.off [--samples N] [--noise F] [--uniform F] [--clustered F]
 *                  [--seed S] [--methods dmls,knn20,jet24,sor+jet24,delaunay] [--set key=value]...
 */
#include "BenchmarkCases.h"

#include "dmlsDelaunay.h"
#include "dmlsKdTree.h"
#include "dmlsPipeline.h"

#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/remove_outliers.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace
{
using Clock = std::chrono::steady_clock;

struct Output
{
  std::vector<dmls::Vec3> Points;
  std::vector<std::uint8_t> Kind; // kind of the input point each output point came from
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
      { "sparsefactor", [](auto& q, double x) { q.Classifier.OutlierSpacingFactor = x; } },
      { "side", [](auto& q, double x) { q.Side = static_cast<dmls::SampleSide>(x != 0); } },
      { "cocone", [](auto& q, double x) { q.Cocone.CoconeAngle = x; } },
      { "edgespacing", [](auto& q, double x) { q.Cocone.EdgeSpacingFactor = x; } },
      { "component", [](auto& q, double x) { q.Cocone.MinimumComponentFraction = x; } },
      { "sparsesample", [](auto& q, double x) { q.Cocone.SparseSampleFactor = x; } },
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
    };
  const auto it = setters.find(key);
  if (it == setters.end())
  {
    throw std::runtime_error("unknown parameter " + key);
  }
  it->second(p, v);
}

Output RunDelaunayMLS(const dmlsbench::NoisyCase& c, const dmls::PipelineParameters& parameters)
{
  std::vector<double> xyz;
  for (const auto& p : c.Points)
  {
    xyz.insert(xyz.end(), p.begin(), p.end());
  }
  const auto start = Clock::now();
  const dmls::SmoothingResult r = dmls::SmoothPointCloud(xyz.data(), c.Points.size(), parameters);
  Output out;
  out.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
  for (std::size_t i = 0; i < c.Points.size(); ++i)
  {
    const std::int64_t u = r.Cloud.InputToUnique[i];
    if (u >= 0 && r.Smoothed.Kept[u])
    {
      out.Points.push_back(r.Cloud.ToInputFrame(r.Smoothed.Positions[u]));
      out.Kind.push_back(c.Kind[i]);
    }
  }
  std::size_t outliersOnSurface = 0, outliersInSample = 0;
  std::vector<std::uint8_t> inSample(r.Cloud.Points.size(), 0);
  for (std::uint32_t v : r.Sample)
  {
    inSample[v] = 1;
  }
  for (std::size_t i = 0; i < c.Points.size(); ++i)
  {
    const std::int64_t u = r.Cloud.InputToUnique[i];
    if (u >= 0 && c.Kind[i] != 0)
    {
      outliersOnSurface += r.Smoothed.OnSurface[u];
      outliersInSample += inSample[u];
    }
  }
  std::ostringstream note;
  note << "outliers_in_sample=" << outliersInSample << " outliers_on_surface=" << outliersOnSurface
       << " ";
  note << "source=" << static_cast<int>(r.Source) << " inner=" << r.Balls.InnerCount
       << " outer=" << r.Balls.OuterCount << " small=" << r.Balls.SmallCount
       << " sample=" << r.Sample.size() << " tris=" << r.Surface.Triangles.size()
       << " t=" << r.Times.ClassificationSeconds << "/" << r.Times.SurfaceSeconds << "/"
       << r.Times.SmoothingSeconds;
  out.Note = note.str();
  return out;
}

Output RunKnnMLS(const dmlsbench::NoisyCase& c, int k)
{
  dmls::PreparedCloud cloud;
  std::vector<double> xyz;
  for (const auto& p : c.Points)
  {
    xyz.insert(xyz.end(), p.begin(), p.end());
  }
  const auto start = Clock::now();
  cloud = dmls::PrepareCloud(xyz.data(), c.Points.size());
  dmls::MlsParameters parameters;
  parameters.Passes = 1;
  const dmls::MlsResult r = dmls::SmoothWithNearestNeighbors(cloud.Points, k, parameters);
  Output out;
  out.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
  for (std::size_t i = 0; i < c.Points.size(); ++i)
  {
    out.Points.push_back(cloud.ToInputFrame(r.Positions[cloud.InputToUnique[i]]));
    out.Kind.push_back(c.Kind[i]);
  }
  return out;
}

using CgalPoint = dmls::cgal::Kernel::Point_3;

Output RunJet(const dmlsbench::NoisyCase& c, int k, bool removeOutliersFirst)
{
  std::vector<std::pair<CgalPoint, std::uint8_t>> points;
  for (std::size_t i = 0; i < c.Points.size(); ++i)
  {
    points.emplace_back(CgalPoint(c.Points[i][0], c.Points[i][1], c.Points[i][2]), c.Kind[i]);
  }
  const auto map = CGAL::First_of_pair_property_map<std::pair<CgalPoint, std::uint8_t>>();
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
  out.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
  for (const auto& p : points)
  {
    out.Points.push_back({ p.first.x(), p.first.y(), p.first.z() });
    out.Kind.push_back(p.second);
  }
  return out;
}

Output RunDelaunayOnly(const dmlsbench::NoisyCase& c)
{
  dmls::cgal::Delaunay triangulation;
  const auto start = Clock::now();
  dmls::cgal::Triangulate(c.Points, triangulation);
  Output out;
  out.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
  out.Note = "cells=" + std::to_string(triangulation.number_of_finite_cells());
  return out;
}

double MeanSpacing(const std::vector<dmls::Vec3>& points)
{
  const dmls::KdTree tree(points);
  double sum = 0.0;
  std::vector<std::pair<double, dmls::KdTree::Index>> nn;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    tree.KNearest(points[i], 5, nn, static_cast<std::int64_t>(i));
    for (const auto& x : nn)
    {
      sum += std::sqrt(x.first);
    }
  }
  return sum / (5.0 * points.size());
}
} // namespace

int main(int argc, char* argv[])
{
  std::string mesh, methods = "dmls", label;
  dmlsbench::CaseSpec spec;
  dmls::PipelineParameters parameters;
  bool header = false;
  try
  {
    for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      auto value = [&]() -> std::string
      {
        if (i + 1 >= argc)
        {
          throw std::runtime_error("missing value for " + a);
        }
        return argv[++i];
      };
      if (a == "--mesh")
        mesh = value();
      else if (a == "--samples")
        spec.Samples = std::stoul(value());
      else if (a == "--noise")
        spec.NoiseFraction = std::stod(value());
      else if (a == "--uniform")
        spec.UniformOutliers = std::stod(value());
      else if (a == "--clustered")
        spec.ClusteredOutliers = std::stod(value());
      else if (a == "--seed")
        spec.Seed = std::stoull(value());
      else if (a == "--methods")
        methods = value();
      else if (a == "--label")
        label = value();
      else if (a == "--header")
        header = true;
      else if (a == "--set")
      {
        const std::string kv = value();
        const auto eq = kv.find('=');
        SetParameter(parameters, kv.substr(0, eq), std::stod(kv.substr(eq + 1)));
      }
      else
        throw std::runtime_error("unknown argument " + a);
    }
    if (mesh.empty())
    {
      throw std::runtime_error("--mesh is required");
    }
    const dmlsbench::GroundTruth truth(mesh);
    const dmlsbench::NoisyCase c = truth.Make(spec);
    std::vector<dmls::Vec3> inliers;
    std::size_t uniformCount = 0, clusteredCount = 0;
    for (std::size_t i = 0; i < c.Points.size(); ++i)
    {
      if (c.Kind[i] == 0)
        inliers.push_back(c.Points[i]);
      uniformCount += c.Kind[i] == 1;
      clusteredCount += c.Kind[i] == 2;
    }
    const double noisyRms = dmlsbench::Summarize(truth.Distances(inliers)).Rms;
    const std::vector<dmls::Vec3> reference = truth.Sample(spec.Samples, spec.Seed + 7);
    const double spacing = MeanSpacing(reference);
    const dmls::KdTree referenceTree(reference);
    if (header)
    {
      std::cout << "label\tmesh\tsamples\tnoise\tuniform\tclustered\tmethod\tratio\trms\tp99\tmax\t"
                   "uniform_surviving\tclustered_surviving\ttrue_lost\tuncovered\tseconds\tnote\n";
    }
    std::stringstream list(methods);
    std::string method;
    while (std::getline(list, method, ','))
    {
      Output out;
      if (method == "dmls")
        out = RunDelaunayMLS(c, parameters);
      else if (method.rfind("knn", 0) == 0)
        out = RunKnnMLS(c, std::stoi(method.substr(3)));
      else if (method.rfind("sor+jet", 0) == 0)
        out = RunJet(c, std::stoi(method.substr(7)), true);
      else if (method.rfind("jet", 0) == 0)
        out = RunJet(c, std::stoi(method.substr(3)), false);
      else if (method == "delaunay")
        out = RunDelaunayOnly(c);
      else
        throw std::runtime_error("unknown method " + method);
      std::size_t uniformLeft = 0, clusteredLeft = 0, inliersKept = 0;
      for (std::uint8_t k : out.Kind)
      {
        uniformLeft += k == 1;
        clusteredLeft += k == 2;
        inliersKept += k == 0;
      }
      const auto stats = dmlsbench::Summarize(truth.Distances(out.Points));
      // Coverage: true-surface samples farther than 2x the spacing from every output point.
      std::size_t uncovered = 0;
      if (!out.Points.empty())
      {
        const dmls::KdTree outTree(out.Points);
        for (const auto& r : reference)
        {
          double d2;
          outTree.Nearest(r, &d2);
          uncovered += d2 > 4.0 * spacing * spacing;
        }
      }
      else
      {
        uncovered = reference.size();
      }
      std::printf("%s\t%s\t%zu\t%.4f\t%.3f\t%.3f\t%s\t%.3f\t%.3g\t%.3g\t%.3g\t%.4f\t%.4f\t%.4f\t%."
                  "4f\t%.3f\t%s\n",
        label.c_str(),
        mesh.substr(mesh.find_last_of('/') + 1).c_str(),
        spec.Samples,
        spec.NoiseFraction,
        spec.UniformOutliers,
        spec.ClusteredOutliers,
        method.c_str(),
        out.Points.empty() ? 0.0 : stats.Rms / noisyRms,
        stats.Rms,
        stats.P99,
        stats.Max,
        uniformCount ? double(uniformLeft) / uniformCount : 0.0,
        clusteredCount ? double(clusteredLeft) / clusteredCount : 0.0,
        method == "delaunay" ? 0.0 : 1.0 - double(inliersKept) / inliers.size(),
        double(uncovered) / reference.size(),
        out.Seconds,
        out.Note.c_str());
      std::fflush(stdout);
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "dmls_benchmark: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
