// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Ground-truth cases for the accuracy benchmark and tests: points sampled on a
 * closed triangle mesh, Gaussian noise, uniform and clustered outliers, and the
 * distance of any point to the true surface.
 */
#ifndef BenchmarkCases_h
#define BenchmarkCases_h

#include "dmlsTypes.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dmlsbench
{
struct TrueSurface;

struct NoisyCase
{
  std::vector<dmls::Vec3> Points;
  /** 0 = inlier, 1 = uniform outlier, 2 = clustered outlier. */
  std::vector<std::uint8_t> Kind;
  double Diagonal = 1.0;
  double Sigma = 0.0;
};

struct CaseSpec
{
  std::size_t Samples = 20000;
  double NoiseFraction = 0.005;   // sigma / bounding-box diagonal
  double UniformOutliers = 0.0;   // share of the sample count
  double ClusteredOutliers = 0.0; // share of the sample count
  std::uint64_t Seed = 1;
};

class GroundTruth
{
public:
  /** Reads an OFF mesh; throws std::runtime_error on failure. */
  explicit GroundTruth(const std::string& offPath);
  ~GroundTruth();

  NoisyCase Make(const CaseSpec& spec) const;
  /**
   * Unsigned distance to the mesh for each point; `closest`, when given,
   * receives the nearest point of the mesh to each.
   */
  std::vector<double> Distances(const std::vector<dmls::Vec3>& points,
    int threads = 0,
    std::vector<dmls::Vec3>* closest = nullptr) const;
  /**
   * Unit outward normal of the triangle nearest to each point (outward: the
   * side that makes the mesh's signed volume positive).
   */
  std::vector<dmls::Vec3> OutwardNormals(const std::vector<dmls::Vec3>& points) const;
  /**
   * Local thickness of the solid at points on its surface, given the outward
   * normal there: the distance along the inward normal to where that line
   * leaves the solid again; infinity where that is farther than `reach` (or
   * never, through a hole of an imperfect mesh).
   */
  std::vector<double> Thickness(const std::vector<dmls::Vec3>& surfacePoints,
    const std::vector<dmls::Vec3>& outwardNormals,
    double reach,
    int threads = 0) const;
  /**
   * Area-uniform samples of the true surface (for coverage); `outwardNormals`,
   * when given, receives the unit outward normal of each sample's triangle.
   */
  std::vector<dmls::Vec3> Sample(std::size_t count,
    std::uint64_t seed,
    std::vector<dmls::Vec3>* outwardNormals = nullptr) const;
  double Diagonal() const;

private:
  std::unique_ptr<TrueSurface> Surface;
};

struct ErrorStats
{
  double Rms = 0, Mean = 0, P99 = 0, Max = 0;
};
ErrorStats Summarize(std::vector<double> distances);
} // namespace dmlsbench

#endif
