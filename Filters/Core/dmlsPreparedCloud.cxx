// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsPreparedCloud.h"

#include "dmlsParallel.h"

#include <algorithm>
#include <functional>
#include <limits>

namespace dmls
{
namespace
{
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

bool IsFinitePoint(const double* p)
{
  // Beyond 1e300 the local frame (centre, diagonal) would overflow: such
  // coordinates are treated like NaN and reported.
  const double limit = 1e300;
  return std::abs(p[0]) <= limit && std::abs(p[1]) <= limit && std::abs(p[2]) <= limit;
}

/** Input coordinates in lexicographic order (-0 and +0 compare equal). */
bool LessInput(const double* a, const double* b)
{
  for (int k = 0; k < 3; ++k)
  {
    if (a[k] != b[k])
    {
      return a[k] < b[k];
    }
  }
  return false;
}

bool SameInput(const double* a, const double* b)
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}
} // namespace

PreparedCloud PrepareCloud(const double* xyz, std::size_t count, int threads)
{
  if (count > std::numeric_limits<std::uint32_t>::max())
  {
    throw InvalidParameterError("more than 2^32 - 1 points: split the cloud");
  }
  PreparedCloud cloud;
  cloud.InputToUnique.assign(count, -1);
  std::vector<std::uint32_t> finite;
  finite.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    if (IsFinitePoint(xyz + 3 * i))
    {
      finite.push_back(static_cast<std::uint32_t>(i));
    }
  }
  cloud.NonFiniteCount = count - finite.size();
  if (finite.empty())
  {
    return cloud;
  }
  // Duplicates do not change the box, so the frame of the unique points is
  // that of all finite ones.
  Vec3 lo{ xyz[3 * finite[0]], xyz[3 * finite[0] + 1], xyz[3 * finite[0] + 2] }, hi = lo;
  for (std::uint32_t i : finite)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], xyz[3 * i + a]);
      hi[a] = std::max(hi[a], xyz[3 * i + a]);
    }
  }
  // The box centre, not the mean: it is exact to compute and outlier-proof enough.
  cloud.Origin = 0.5 * lo + 0.5 * hi;
  // Scaled so that the squares cannot overflow for coordinates up to 1e300.
  const Vec3 extent = hi - lo;
  const double largest = std::max({ extent[0], extent[1], extent[2] });
  const double diagonal = largest > 0.0 ? largest * Norm((1.0 / largest) * extent) : 0.0;
  cloud.Scale = diagonal > 0.0 ? diagonal : 1.0;
  const double inv = 1.0 / cloud.Scale;
  auto local = [&](std::uint32_t i)
  {
    const Vec3 p{ xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] };
    return inv * (p - cloud.Origin);
  };

  // Z-order on a 2^21 grid over the box of the local points (computed from
  // them, not mapped from the input box, which could differ in the last bit),
  // ties by input
  // position. Neighbours in space become neighbours in memory, which every
  // stage's searches and per-cell loops run faster on; the order depends on
  // the points alone, so results do not depend on the thread count. Exact
  // duplicates share a grid cell, so one sort also brings them together.
  Vec3 localLo = local(finite[0]), localHi = localLo;
  for (std::uint32_t i : finite)
  {
    const Vec3 q = local(i);
    for (int a = 0; a < 3; ++a)
    {
      localLo[a] = std::min(localLo[a], q[a]);
      localHi[a] = std::max(localHi[a], q[a]);
    }
  }
  const double localLargest =
    std::max({ localHi[0] - localLo[0], localHi[1] - localLo[1], localHi[2] - localLo[2] });
  const double cells = static_cast<double>((1u << 21) - 1);
  const double toGrid = localLargest > 0.0 ? cells / localLargest : 0.0;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(finite.size());
  ParallelFor(finite.size(),
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t k = begin; k < end; ++k)
      {
        const Vec3 q = local(finite[k]);
        std::uint64_t code = 0;
        for (int a = 0; a < 3; ++a)
        {
          const double g = std::min(cells, std::max(0.0, (q[a] - localLo[a]) * toGrid));
          code |= SpreadBits(static_cast<std::uint64_t>(g)) << a;
        }
        keyed[k] = { code, finite[k] };
      }
    },
    {});
  std::vector<std::uint32_t>().swap(finite);
  ParallelSort(keyed.begin(), keyed.end(), std::less<>(), threads);

  // Each run of one grid cell: its first input point of each distinct
  // position represents the others and keeps its place in the order.
  cloud.Points.reserve(keyed.size());
  cloud.UniqueToInput.reserve(keyed.size());
  auto keepAsUnique = [&](std::uint32_t i)
  {
    cloud.InputToUnique[i] = static_cast<std::int64_t>(cloud.Points.size());
    cloud.Points.push_back(local(i));
    cloud.UniqueToInput.push_back(i);
  };
  std::vector<std::uint32_t> byPosition;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> group; // (input, its representative)
  for (std::size_t begin = 0; begin < keyed.size();)
  {
    std::size_t end = begin + 1;
    while (end < keyed.size() && keyed[end].first == keyed[begin].first)
    {
      ++end;
    }
    if (end - begin == 1)
    {
      keepAsUnique(keyed[begin].second);
      begin = end;
      continue;
    }
    byPosition.clear();
    for (std::size_t k = begin; k < end; ++k)
    {
      byPosition.push_back(keyed[k].second);
    }
    std::stable_sort(byPosition.begin(),
      byPosition.end(),
      [xyz](std::uint32_t a, std::uint32_t b) { return LessInput(xyz + 3 * a, xyz + 3 * b); });
    group.clear();
    for (std::size_t k = 0; k < byPosition.size(); ++k)
    {
      const bool repeats = k > 0 && SameInput(xyz + 3 * byPosition[k], xyz + 3 * byPosition[k - 1]);
      group.push_back({ byPosition[k], repeats ? group.back().second : byPosition[k] });
    }
    // Back to input order: a representative comes before its duplicates.
    std::sort(group.begin(), group.end());
    for (const auto& [i, first] : group)
    {
      if (first == i)
      {
        keepAsUnique(i);
      }
      else
      {
        cloud.InputToUnique[i] = cloud.InputToUnique[first];
        ++cloud.DuplicateCount;
      }
    }
    begin = end;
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
