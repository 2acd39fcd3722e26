// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: dmls::SmoothPointCloud on point arrays made from the bytes (see
// FuzzCloudInput.h) with valid parameters chosen by the bytes. It must not
// crash, hang or throw, and its result must be consistent: every input point
// accounted for, indices in range, finite positions near the cloud, and the
// same result with another thread count.
#include "FuzzCloudInput.h"
#include "FuzzSupport.h"

#include "dmlsPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

namespace
{
using dmlsfuzz::Expect;
using dmlsfuzz::Fail;

bool Finite(const dmls::Vec3& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

void CheckResult(const dmls::SmoothingResult& result, const std::vector<double>& xyz)
{
  const std::size_t n = xyz.size() / 3;
  const dmls::PreparedCloud& cloud = result.Cloud;
  const std::size_t unique = cloud.Points.size();
  Expect(cloud.InputToUnique.size() == n, "InputToUnique has one entry per input point");
  Expect(cloud.UniqueToInput.size() == unique, "UniqueToInput has one entry per unique point");
  Expect(unique + cloud.NonFiniteCount + cloud.DuplicateCount == n,
    "unique + non-finite + duplicate points add up to the input");
  for (std::size_t i = 0; i < n; ++i)
  {
    const bool finite = dmlsfuzz::Usable(&xyz[3 * i]);
    const std::int64_t u = cloud.InputToUnique[i];
    Expect(finite == (u >= 0), "exactly the non-finite input points have no unique point");
    Expect(u < static_cast<std::int64_t>(unique), "InputToUnique in range");
  }
  for (std::size_t u = 0; u < unique; ++u)
  {
    Expect(Finite(cloud.Points[u]), "prepared points are finite");
    Expect(std::abs(cloud.Points[u][0]) <= 1.0 && std::abs(cloud.Points[u][1]) <= 1.0 &&
        std::abs(cloud.Points[u][2]) <= 1.0,
      "prepared points lie in the unit frame");
    const std::int64_t i = cloud.UniqueToInput[u];
    Expect(i >= 0 && static_cast<std::size_t>(i) < n &&
        cloud.InputToUnique[i] == static_cast<std::int64_t>(u),
      "UniqueToInput and InputToUnique agree");
  }
  if (result.Balls.Valid)
  {
    Expect(result.Balls.Labels.size() == unique &&
        result.Balls.MeanNeighborDistance.size() == unique &&
        result.Balls.InsideDirection.size() == unique,
      "one label, spacing and inside direction per point");
    for (const dmls::DelaunayBall& ball : result.Balls.Balls)
    {
      for (std::uint32_t v : ball.Vertices)
      {
        Expect(v < unique, "ball vertices in range");
      }
    }
  }
  for (std::uint32_t s : result.Sample)
  {
    Expect(s < unique, "sample indices in range");
  }
  for (const auto& t : result.Surface.Triangles)
  {
    Expect(t[0] < unique && t[1] < unique && t[2] < unique, "triangle indices in range");
    Expect(t[0] != t[1] && t[1] != t[2] && t[0] != t[2], "triangles have three distinct vertices");
  }
  if (!result.Processed)
  {
    return;
  }
  const dmls::MlsResult& mls = result.Smoothed;
  Expect(mls.Positions.size() == unique && mls.Normals.size() == unique &&
      mls.SpreadRadius.size() == unique && mls.SpreadSize.size() == unique &&
      mls.FitDegree.size() == unique && mls.Kept.size() == unique && mls.OnSurface.size() == unique,
    "one smoothing result per point");
  std::size_t outliers = 0;
  for (std::size_t u = 0; u < unique; ++u)
  {
    outliers += mls.Kept[u] ? 0 : 1;
    Expect(mls.FitDegree[u] <= 2, "fit degree in 0..2");
    Expect(Finite(mls.Normals[u]), "normals are finite");
    Expect(std::isfinite(mls.SpreadRadius[u]) && mls.SpreadRadius[u] >= 0.0,
      "spread radii are finite and >= 0");
    if (!Finite(mls.Positions[u]))
    {
      Fail("smoothed position " + std::to_string(u) + " is not finite");
    }
    // The cloud spans a box of diagonal 1 around the origin: a projection far
    // outside it is garbage, not smoothing.
    const double distance = dmls::Distance(mls.Positions[u], cloud.Points[u]);
    if (mls.Kept[u] && distance > 1.0)
    {
      Fail("kept point " + std::to_string(u) + " moved " + std::to_string(distance) +
        " diagonals of the cloud");
    }
  }
  Expect(outliers == mls.OutlierCount, "OutlierCount counts the points not kept");
}

template<typename T>
bool SameBits(const std::vector<T>& a, const std::vector<T>& b)
{
  return a.size() == b.size() &&
    (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Triangles as sorted vertex triples: their vertex order (orientation) is not
// reproducible yet (see reliability.soak.surface_order), the set must be.
std::vector<std::array<std::uint32_t, 3>> Unoriented(
  std::vector<std::array<std::uint32_t, 3>> triangles)
{
  for (auto& t : triangles)
  {
    std::sort(t.begin(), t.end());
  }
  std::sort(triangles.begin(), triangles.end());
  return triangles;
}

// A second run with another thread count gives the same result.
void CheckSame(const dmls::SmoothingResult& a, const dmls::SmoothingResult& b)
{
  Expect(a.Processed == b.Processed, "thread count changes whether the input is processed");
  Expect(Unoriented(a.Surface.Triangles) == Unoriented(b.Surface.Triangles),
    "thread count changes the preliminary surface");
  Expect(a.Surface.Triangles == b.Surface.Triangles,
    "a second run orients the preliminary surface's triangles differently");
  Expect(a.Sample == b.Sample, "thread count changes the sample");
  Expect(SameBits(a.Balls.MeanNeighborDistance, b.Balls.MeanNeighborDistance),
    "thread count changes the mean neighbour distances");
  Expect(a.Balls.Labels == b.Balls.Labels, "thread count changes the point labels");
  Expect(SameBits(a.Smoothed.Positions, b.Smoothed.Positions),
    "thread count changes the smoothed positions");
  Expect(a.Smoothed.Kept == b.Smoothed.Kept, "thread count changes the kept points");
}
} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  dmlsfuzz::ByteReader input(data, size);
  int secondThreads = 0;
  const dmls::PipelineParameters parameters = dmlsfuzz::MakeParameters(input, secondThreads);
  const std::vector<double> xyz = dmlsfuzz::MakeCoordinates(input);
  const std::size_t n = xyz.size() / 3;
  dmls::SmoothingResult result;
  try
  {
    result = dmls::SmoothPointCloud(xyz.data(), n, parameters);
  }
  catch (const std::exception& error)
  {
    Fail(std::string("SmoothPointCloud threw: ") + error.what());
  }
  CheckResult(result, xyz);
  static const bool verbose = std::getenv("DMLS_FUZZ_VERBOSE") != nullptr;
  if (verbose)
  {
    std::printf("  %zu points, %zu unique, processed %d, %zu triangles, %zu outliers\n",
      n,
      result.Cloud.Points.size(),
      result.Processed ? 1 : 0,
      result.Surface.Triangles.size(),
      result.Smoothed.OutlierCount);
  }
  if (secondThreads > 0)
  {
    dmls::PipelineParameters other = parameters;
    other.Classifier.Threads = other.Cocone.Threads = other.Mls.Threads = secondThreads;
    dmls::SmoothingResult again;
    try
    {
      again = dmls::SmoothPointCloud(xyz.data(), n, other);
    }
    catch (const std::exception& error)
    {
      Fail(std::string("SmoothPointCloud threw on the second run: ") + error.what());
    }
    CheckSame(result, again);
  }
  return 0;
}
