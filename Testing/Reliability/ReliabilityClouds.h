// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Clouds with a known truth for the reliability tests: noisy spheres, tori,
 * caps and sheets, with the distance of any point to the true surface; and the
 * Check() that counts failures.
 */
#ifndef dmlsreliability_ReliabilityClouds_h
#define dmlsreliability_ReliabilityClouds_h

#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace dmlsreliability
{
using Point = std::array<double, 3>;

inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline bool Check(bool ok, const std::string& what)
{
  std::printf("%-78s %s\n", what.c_str(), ok ? "ok" : "FAILED");
  std::fflush(stdout);
  Failures() += ok ? 0 : 1;
  return ok;
}

inline int Finish()
{
  std::printf("%d failed\n", Failures());
  return Failures() == 0 ? 0 : 1;
}

constexpr double Pi = 3.14159265358979323846;

/** Points uniform on a sphere, moved along the normal by N(0, sigma). */
inline std::vector<Point> Sphere(std::mt19937& random,
  int count,
  const Point& center,
  double radius,
  double sigma)
{
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Point> points;
  for (int i = 0; i < count; ++i)
  {
    Point d{ gauss(random), gauss(random), gauss(random) };
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double r = radius + sigma * gauss(random);
    points.push_back(
      { center[0] + r * d[0] / n, center[1] + r * d[1] / n, center[2] + r * d[2] / n });
  }
  return points;
}

/**
 * Points uniform on the cap of the unit sphere around +z whose area is
 * `fraction` of the sphere's, moved along the normal by N(0, sigma).
 */
inline std::vector<Point> Cap(std::mt19937& random, int count, double fraction, double sigma)
{
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Point> points;
  for (int i = 0; i < count; ++i)
  {
    // Area is uniform in z on a sphere: z in [1 - 2 fraction, 1].
    const double z = 1.0 - 2.0 * fraction * uniform(random);
    const double phi = 2.0 * Pi * uniform(random);
    const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double r = 1.0 + sigma * gauss(random);
    points.push_back({ r * s * std::cos(phi), r * s * std::sin(phi), r * z });
  }
  return points;
}

/** Points uniform by area on the torus of radii major, minor around z, noise along the normal. */
inline std::vector<Point> Torus(std::mt19937& random,
  int count,
  double major,
  double minor,
  double sigma)
{
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Point> points;
  while (static_cast<int>(points.size()) < count)
  {
    const double u = 2.0 * Pi * uniform(random);
    const double v = 2.0 * Pi * uniform(random);
    // Area element (major + minor cos v): rejection sampling.
    if (uniform(random) * (major + minor) > major + minor * std::cos(v))
    {
      continue;
    }
    const double r = minor + sigma * gauss(random);
    points.push_back({ (major + r * std::cos(v)) * std::cos(u),
      (major + r * std::cos(v)) * std::sin(u),
      r * std::sin(v) });
  }
  return points;
}

inline double SphereDistance(const Point& p, const Point& center, double radius)
{
  const double dx = p[0] - center[0], dy = p[1] - center[1], dz = p[2] - center[2];
  return std::abs(std::sqrt(dx * dx + dy * dy + dz * dz) - radius);
}

inline double TorusDistance(const Point& p, double major, double minor)
{
  const double ring = std::sqrt(p[0] * p[0] + p[1] * p[1]) - major;
  return std::abs(std::sqrt(ring * ring + p[2] * p[2]) - minor);
}

/** Uniform points in the box [lo, hi]^3 at least `gap` from every surface of `distance`. */
template<typename Distance>
std::vector<Point> Outliers(std::mt19937& random,
  int count,
  double lo,
  double hi,
  double gap,
  Distance distance)
{
  std::uniform_real_distribution<double> uniform(lo, hi);
  std::vector<Point> points;
  while (static_cast<int>(points.size()) < count)
  {
    const Point p{ uniform(random), uniform(random), uniform(random) };
    if (distance(p) > gap)
    {
      points.push_back(p);
    }
  }
  return points;
}

inline vtkSmartPointer<vtkPoints> MakePoints(const std::vector<Point>& xyz, int type = VTK_DOUBLE)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataType(type);
  points->SetNumberOfPoints(static_cast<vtkIdType>(xyz.size()));
  for (std::size_t i = 0; i < xyz.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), xyz[i].data());
  }
  return points;
}

inline vtkSmartPointer<vtkPolyData> MakeCloud(const std::vector<Point>& xyz, int type = VTK_DOUBLE)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(MakePoints(xyz, type));
  return cloud;
}

inline std::vector<Point> Concatenate(std::vector<Point> a, const std::vector<Point>& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}
} // namespace dmlsreliability

#endif
