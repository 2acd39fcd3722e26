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

/** Spreads the low 21 bits of `v` to every third bit. */
std::uint64_t SpreadBits(std::uint64_t v)
{
  v &= 0x1fffffull;
  v = (v | (v << 32)) & 0x1f00000000ffffull;
  v = (v | (v << 16)) & 0x1f0000ff0000ffull;
  v = (v | (v << 8)) & 0x100f00f00f00f00full;
  v = (v | (v << 4)) & 0x10c30c30c30c30c3ull;
  v = (v | (v << 2)) & 0x1249249249249249ull;
  return v;
}

/**
 * Z-order of the points on a 2^21 grid over their box, ties by position in
 * `points`. Neighbours in space become neighbours in memory, which every
 * stage's searches and per-cell loops run faster on; the order depends on
 * the points alone, so results do not depend on the thread count.
 */
std::vector<std::uint32_t> ZOrder(const std::vector<Vec3>& points)
{
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
  if (points.empty())
  {
    return {};
  }
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  const double largest = std::max({ hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2] });
  const double cells = static_cast<double>((1u << 21) - 1);
  const double toGrid = largest > 0.0 ? cells / largest : 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    std::uint64_t code = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double g = std::min(cells, std::max(0.0, (points[i][a] - lo[a]) * toGrid));
      code |= SpreadBits(static_cast<std::uint64_t>(g)) << a;
    }
    keyed[i] = { code, static_cast<std::uint32_t>(i) };
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> order(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    order[i] = keyed[i].second;
  }
  return order;
}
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
  const double inv = 1.0 / cloud.Scale;
  for (Vec3& p : unique)
  {
    p = inv * (p - cloud.Origin);
  }
  // Unique points are numbered in Z-order, not in input order.
  const std::vector<std::uint32_t> order = ZOrder(unique);
  std::vector<std::int64_t> rank(unique.size());
  std::vector<std::int64_t> firstInput(unique.size());
  cloud.Points.resize(unique.size());
  for (std::size_t r = 0; r < order.size(); ++r)
  {
    cloud.Points[r] = unique[order[r]];
    firstInput[r] = cloud.UniqueToInput[order[r]];
    rank[order[r]] = static_cast<std::int64_t>(r);
  }
  cloud.UniqueToInput.swap(firstInput);
  for (std::int64_t& u : cloud.InputToUnique)
  {
    if (u >= 0)
    {
      u = rank[static_cast<std::size_t>(u)];
    }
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
