// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "BenchmarkCases.h"

#include "dmlsParallel.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>

namespace dmlsbench
{
using dmls::operator+;
using dmls::operator-;
using dmls::operator*;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

struct TrueSurface
{
  std::vector<Triangle> Triangles;
  std::vector<double> CumulativeArea;
  std::unique_ptr<Tree> AabbTree;
  dmls::Vec3 Low, High;
  /** +1 when the triangles' winding makes the signed volume positive, else -1. */
  double Side = 1.0;
};

GroundTruth::GroundTruth(const std::string& offPath)
  : Surface(new TrueSurface)
{
  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(offPath, points, polygons) || polygons.empty())
  {
    throw std::runtime_error("cannot read mesh " + offPath);
  }
  for (const auto& polygon : polygons)
  {
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    {
      Triangle t(points[polygon[0]], points[polygon[k]], points[polygon[k + 1]]);
      if (!t.is_degenerate())
      {
        this->Surface->Triangles.push_back(t);
      }
    }
  }
  double total = 0.0;
  for (const auto& t : this->Surface->Triangles)
  {
    total += std::sqrt(t.squared_area());
    this->Surface->CumulativeArea.push_back(total);
  }
  const auto box = CGAL::bbox_3(points.begin(), points.end());
  this->Surface->Low = { box.xmin(), box.ymin(), box.zmin() };
  this->Surface->High = { box.xmax(), box.ymax(), box.zmax() };
  double volume = 0.0; // six times the signed volume
  for (const auto& t : this->Surface->Triangles)
  {
    volume += CGAL::scalar_product(
      t[0] - CGAL::ORIGIN, CGAL::cross_product(t[1] - CGAL::ORIGIN, t[2] - CGAL::ORIGIN));
  }
  this->Surface->Side = volume < 0.0 ? -1.0 : 1.0;
  this->Surface->AabbTree.reset(
    new Tree(this->Surface->Triangles.begin(), this->Surface->Triangles.end()));
  this->Surface->AabbTree->accelerate_distance_queries();
}

GroundTruth::~GroundTruth() = default;

double GroundTruth::Diagonal() const
{
  return dmls::Distance(this->Surface->Low, this->Surface->High);
}

namespace
{
// A uniform point on the mesh and the unit normal of its triangle.
void SamplePoint(const TrueSurface& s,
  std::mt19937_64& random,
  dmls::Vec3& point,
  dmls::Vec3& normal)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double pick = unit(random) * s.CumulativeArea.back();
  const std::size_t t = std::lower_bound(s.CumulativeArea.begin(), s.CumulativeArea.end(), pick) -
    s.CumulativeArea.begin();
  const Triangle& tri = s.Triangles[std::min(t, s.Triangles.size() - 1)];
  double a = unit(random), b = unit(random);
  if (a + b > 1.0)
  {
    a = 1.0 - a;
    b = 1.0 - b;
  }
  const auto p = tri[0] + a * (tri[1] - tri[0]) + b * (tri[2] - tri[0]);
  point = { p.x(), p.y(), p.z() };
  const auto n = CGAL::cross_product(tri[1] - tri[0], tri[2] - tri[0]);
  const double length = std::sqrt(n.squared_length());
  normal = { n.x() / length, n.y() / length, n.z() / length };
}

/** Unit outward normal of a triangle (zero for a degenerate one). */
Kernel::Vector_3 OutwardNormal(const Triangle& t, double side)
{
  const Kernel::Vector_3 n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
  const double length = std::sqrt(n.squared_length());
  return length > 0.0 ? (side / length) * n : Kernel::Vector_3(0.0, 0.0, 0.0);
}
} // namespace

std::vector<dmls::Vec3> GroundTruth::Sample(std::size_t count,
  std::uint64_t seed,
  std::vector<dmls::Vec3>* outwardNormals) const
{
  std::mt19937_64 random(seed);
  std::vector<dmls::Vec3> points(count);
  if (outwardNormals)
  {
    outwardNormals->resize(count);
  }
  dmls::Vec3 normal;
  for (std::size_t i = 0; i < count; ++i)
  {
    SamplePoint(*this->Surface, random, points[i], normal);
    if (outwardNormals)
    {
      (*outwardNormals)[i] = this->Surface->Side * normal;
    }
  }
  return points;
}

NoisyCase GroundTruth::Make(const CaseSpec& spec) const
{
  NoisyCase result;
  result.Diagonal = this->Diagonal();
  result.Sigma = spec.NoiseFraction * result.Diagonal;
  std::mt19937_64 random(spec.Seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  dmls::Vec3 p, n;
  for (std::size_t i = 0; i < spec.Samples; ++i)
  {
    SamplePoint(*this->Surface, random, p, n);
    result.Points.push_back({ p[0] + result.Sigma * gauss(random),
      p[1] + result.Sigma * gauss(random),
      p[2] + result.Sigma * gauss(random) });
    result.Kind.push_back(0);
  }
  // Uniform outliers in the bounding box enlarged by 10 %.
  const dmls::Vec3 extent = this->Surface->High - this->Surface->Low;
  const std::size_t uniform = static_cast<std::size_t>(spec.UniformOutliers * spec.Samples);
  for (std::size_t i = 0; i < uniform; ++i)
  {
    dmls::Vec3 q;
    for (int a = 0; a < 3; ++a)
    {
      q[a] = this->Surface->Low[a] - 0.05 * extent[a] + 1.1 * extent[a] * unit(random);
    }
    result.Points.push_back(q);
    result.Kind.push_back(1);
  }
  // Clustered outliers: surface points of one region pushed 5-10 sigma along the normal
  // (the paper's Fig. 8 perturbs the bottom of a model like this).
  const std::size_t clustered = static_cast<std::size_t>(spec.ClusteredOutliers * spec.Samples);
  if (clustered > 0)
  {
    dmls::Vec3 center, centerNormal;
    SamplePoint(*this->Surface, random, center, centerNormal);
    const double regionRadius = 0.08 * result.Diagonal;
    std::size_t made = 0, tries = 0;
    while (made < clustered && tries < 1000 * clustered)
    {
      ++tries;
      SamplePoint(*this->Surface, random, p, n);
      if (dmls::Distance(p, center) > regionRadius)
      {
        continue;
      }
      const double offset = (5.0 + 5.0 * unit(random)) * result.Sigma;
      result.Points.push_back(p + offset * n);
      result.Kind.push_back(2);
      ++made;
    }
  }
  return result;
}

std::vector<double> GroundTruth::Distances(const std::vector<dmls::Vec3>& points,
  int threads,
  std::vector<dmls::Vec3>* closest) const
{
  std::vector<double> distances(points.size(), 0.0);
  if (closest)
  {
    closest->assign(points.size(), dmls::Vec3{ 0.0, 0.0, 0.0 });
  }
  const Tree& tree = *this->Surface->AabbTree;
  dmls::ParallelFor(points.size(),
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t i = begin; i < end; ++i)
      {
        const Kernel::Point_3 q(points[i][0], points[i][1], points[i][2]);
        // What the tree's squared_distance does, keeping the point it finds.
        const Kernel::Point_3 c = tree.closest_point(q);
        distances[i] = std::sqrt(CGAL::squared_distance(q, c));
        if (closest)
        {
          (*closest)[i] = { c.x(), c.y(), c.z() };
        }
      }
    },
    {});
  return distances;
}

std::vector<double> GroundTruth::Thickness(const std::vector<dmls::Vec3>& surfacePoints,
  const std::vector<dmls::Vec3>& outwardNormals,
  double reach,
  int threads) const
{
  if (outwardNormals.size() != surfacePoints.size())
  {
    throw std::invalid_argument("Thickness wants one normal per point");
  }
  std::vector<double> thickness(surfacePoints.size(), std::numeric_limits<double>::infinity());
  const Tree& tree = *this->Surface->AabbTree;
  // The query starts a hair inside, so that it cannot meet the triangle it starts on.
  const double offset = 1e-7 * this->Diagonal();
  if (!(reach > offset))
  {
    return thickness;
  }
  using Hit = Tree::Intersection_and_primitive_id<Kernel::Segment_3>::Type;
  dmls::ParallelFor(surfacePoints.size(),
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<Hit> hits;
      for (std::size_t i = begin; i < end; ++i)
      {
        const dmls::Vec3& p = surfacePoints[i];
        const dmls::Vec3& n = outwardNormals[i];
        const Kernel::Point_3 q(p[0], p[1], p[2]);
        const Kernel::Vector_3 inward(-n[0], -n[1], -n[2]);
        if (inward == CGAL::NULL_VECTOR)
        {
          continue;
        }
        // A segment as long as the reach, not a ray: the tree prunes far boxes at once.
        const Kernel::Point_3 start = q + offset * inward;
        hits.clear();
        tree.all_intersections(
          Kernel::Segment_3(start, q + reach * inward), std::back_inserter(hits));
        double d2 = std::numeric_limits<double>::infinity();
        for (const Hit& hit : hits)
        {
          // A segment in the plane of a triangle meets it in a segment: its nearer end counts.
          if (const auto* point = boost::get<Kernel::Point_3>(&hit.first))
          {
            d2 = std::min(d2, CGAL::squared_distance(start, *point));
          }
          else if (const auto* piece = boost::get<Kernel::Segment_3>(&hit.first))
          {
            d2 = std::min({ d2,
              CGAL::squared_distance(start, piece->source()),
              CGAL::squared_distance(start, piece->target()) });
          }
        }
        if (d2 < std::numeric_limits<double>::infinity())
        {
          thickness[i] = offset + std::sqrt(d2);
        }
      }
    },
    {});
  return thickness;
}

std::vector<dmls::Vec3> GroundTruth::OutwardNormals(const std::vector<dmls::Vec3>& points) const
{
  std::vector<dmls::Vec3> normals(points.size(), dmls::Vec3{ 0.0, 0.0, 0.0 });
  const Tree& tree = *this->Surface->AabbTree;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Kernel::Point_3 q(points[i][0], points[i][1], points[i][2]);
    const Kernel::Vector_3 n =
      OutwardNormal(*tree.closest_point_and_primitive(q).second, this->Surface->Side);
    normals[i] = { n.x(), n.y(), n.z() };
  }
  return normals;
}

ErrorStats Summarize(std::vector<double> distances)
{
  ErrorStats stats;
  if (distances.empty())
  {
    return stats;
  }
  double sum = 0.0, sum2 = 0.0;
  for (double d : distances)
  {
    sum += d;
    sum2 += d * d;
  }
  stats.Mean = sum / distances.size();
  stats.Rms = std::sqrt(sum2 / distances.size());
  std::sort(distances.begin(), distances.end());
  stats.P99 =
    distances[std::min(distances.size() - 1, static_cast<std::size_t>(0.99 * distances.size()))];
  stats.Max = distances.back();
  return stats;
}
} // namespace dmlsbench
