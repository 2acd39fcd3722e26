// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsPreparedCloud.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace dmls
{
namespace
{
struct PointHash
{
  std::size_t operator()(const Vec3& p) const
  {
    std::size_t h = 1469598103934665603ull;
    for (double c : p)
    {
      if (c == 0.0)
      {
        c = 0.0; // -0 and +0 are the same point
      }
      std::uint64_t bits;
      std::memcpy(&bits, &c, sizeof(bits));
      h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return h;
  }
};
} // namespace

PreparedCloud PrepareCloud(const double* xyz, std::size_t count)
{
  PreparedCloud cloud;
  cloud.InputToUnique.assign(count, -1);
  std::unordered_map<Vec3, std::int64_t, PointHash> seen;
  seen.reserve(count);
  std::vector<Vec3> unique;
  unique.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    const Vec3 p{ xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] };
    // Beyond 1e300 the local frame (centre, diagonal) would overflow: such
    // coordinates are treated like NaN and reported.
    const double limit = 1e300;
    if (!(std::abs(p[0]) <= limit && std::abs(p[1]) <= limit && std::abs(p[2]) <= limit))
    {
      ++cloud.NonFiniteCount;
      continue;
    }
    const auto inserted = seen.emplace(p, static_cast<std::int64_t>(unique.size()));
    if (inserted.second)
    {
      unique.push_back(p);
      cloud.UniqueToInput.push_back(static_cast<std::int64_t>(i));
    }
    else
    {
      ++cloud.DuplicateCount;
    }
    cloud.InputToUnique[i] = inserted.first->second;
  }
  if (!unique.empty())
  {
    Vec3 lo = unique[0], hi = unique[0];
    for (const Vec3& p : unique)
    {
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
    // The box centre, not the mean: it is exact to compute and outlier-proof enough.
    cloud.Origin = 0.5 * lo + 0.5 * hi;
    // Scaled so that the squares cannot overflow for coordinates up to 1e300.
    const Vec3 extent = hi - lo;
    const double largest = std::max({ extent[0], extent[1], extent[2] });
    const double diagonal = largest > 0.0 ? largest * Norm((1.0 / largest) * extent) : 0.0;
    cloud.Scale = diagonal > 0.0 ? diagonal : 1.0;
  }
  cloud.Points.resize(unique.size());
  const double inv = 1.0 / cloud.Scale;
  for (std::size_t i = 0; i < unique.size(); ++i)
  {
    cloud.Points[i] = inv * (unique[i] - cloud.Origin);
  }
  return cloud;
}

int AffineDimension(const std::vector<Vec3>& points)
{
  if (points.empty())
  {
    return -1;
  }
  const Vec3& a = points[0];
  double extent2 = 0.0;
  std::size_t far = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    const double d2 = SquaredDistance(points[i], a);
    if (d2 > extent2)
    {
      extent2 = d2;
      far = i;
    }
  }
  if (extent2 == 0.0)
  {
    return 0;
  }
  const double extent = std::sqrt(extent2);
  const double tolerance = 1e-12 * extent;
  const Vec3 u = points[far] - a;
  double area = 0.0;
  std::size_t third = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    const double c = Norm(Cross(u, points[i] - a));
    if (c > area)
    {
      area = c;
      third = i;
    }
  }
  if (area <= tolerance * extent)
  {
    return 1;
  }
  const Vec3 n = Cross(u, points[third] - a);
  for (const Vec3& p : points)
  {
    if (std::abs(Dot(n, p - a)) > tolerance * area)
    {
      return 3;
    }
  }
  return 2;
}
} // namespace dmls
