// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsKdTree.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace dmls
{
namespace
{
// Leaves are scanned contiguously, so a large leaf costs less than the box
// tests it saves: the 96-point spreads and 5-nearest spacings of a million
// points run 10-30 % faster than with 12 (README, speed).
constexpr std::uint32_t LeafSize = 48;

double BoxDistanceSquared(const Vec3& q, const Vec3& lo, const Vec3& hi)
{
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double d = q[a] < lo[a] ? lo[a] - q[a] : (q[a] > hi[a] ? q[a] - hi[a] : 0.0);
    d2 += d * d;
  }
  return d2;
}

double BoxFarthestSquared(const Vec3& q, const Vec3& lo, const Vec3& hi)
{
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double d = std::max(q[a] - lo[a], hi[a] - q[a]);
    d2 += d * d;
  }
  return d2;
}
} // namespace

KdTree::KdTree(const std::vector<Vec3>& points)
  : Points(&points)
{
  this->Order.resize(points.size());
  std::iota(this->Order.begin(), this->Order.end(), Index(0));
  this->Nodes.reserve(2 * points.size() / LeafSize + 2);
  if (!points.empty())
  {
    this->Build(0, static_cast<std::uint32_t>(points.size()), 0);
  }
  this->Ordered.reserve(points.size());
  for (Index i : this->Order)
  {
    this->Ordered.push_back(points[i]);
  }
}

std::int32_t KdTree::Build(std::uint32_t begin, std::uint32_t end, int depth)
{
  const auto& pts = *this->Points;
  Vec3 lo{ std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  Vec3 hi{ -lo[0], -lo[1], -lo[2] };
  for (std::uint32_t i = begin; i < end; ++i)
  {
    const Vec3& p = pts[this->Order[i]];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  const std::int32_t id = static_cast<std::int32_t>(this->Nodes.size());
  this->Nodes.emplace_back();
  this->BoxMin.push_back(lo);
  this->BoxMax.push_back(hi);
  this->Nodes[id].Begin = begin;
  this->Nodes[id].End = end;
  if (end - begin <= LeafSize || depth > 64)
  {
    return id;
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (hi[a] - lo[a] > hi[axis] - lo[axis])
    {
      axis = a;
    }
  }
  const std::uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(this->Order.begin() + begin,
    this->Order.begin() + mid,
    this->Order.begin() + end,
    [&](Index a, Index b)
    { return pts[a][axis] < pts[b][axis] || (pts[a][axis] == pts[b][axis] && a < b); });
  this->Nodes[id].Axis = static_cast<std::uint8_t>(axis);
  this->Nodes[id].Split = pts[this->Order[mid]][axis];
  const std::int32_t left = this->Build(begin, mid, depth + 1);
  const std::int32_t right = this->Build(mid, end, depth + 1);
  this->Nodes[id].Left = left;
  this->Nodes[id].Right = right;
  return id;
}

void KdTree::KNearest(const Vec3& query,
  std::size_t k,
  std::vector<std::pair<double, Index>>& result,
  std::int64_t exclude,
  double maxSquaredDistance) const
{
  result.clear();
  if (k == 0 || this->Nodes.empty())
  {
    return;
  }
  // `result` is kept as a max-heap on (distance, index) while searching.
  auto worse = [](const std::pair<double, Index>& a, const std::pair<double, Index>& b)
  { return a < b; };
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const std::int32_t id = stack[--top];
    const double bound = result.size() == k ? result.front().first : maxSquaredDistance;
    if (BoxDistanceSquared(query, this->BoxMin[id], this->BoxMax[id]) > bound)
    {
      continue;
    }
    const Node& node = this->Nodes[id];
    if (node.Left < 0)
    {
      for (std::uint32_t i = node.Begin; i < node.End; ++i)
      {
        const Index idx = this->Order[i];
        if (static_cast<std::int64_t>(idx) == exclude)
        {
          continue;
        }
        const std::pair<double, Index> candidate(SquaredDistance(query, this->Ordered[i]), idx);
        if (candidate.first > maxSquaredDistance)
        {
          continue;
        }
        if (result.size() < k)
        {
          result.push_back(candidate);
          std::push_heap(result.begin(), result.end(), worse);
        }
        else if (candidate < result.front())
        {
          std::pop_heap(result.begin(), result.end(), worse);
          result.back() = candidate;
          std::push_heap(result.begin(), result.end(), worse);
        }
      }
      continue;
    }
    // Visit the nearer child first: push it last.
    const bool leftFirst = query[node.Axis] < node.Split;
    stack[top++] = leftFirst ? node.Right : node.Left;
    stack[top++] = leftFirst ? node.Left : node.Right;
  }
  std::sort_heap(result.begin(), result.end(), worse);
}

void KdTree::KNearestNear(const Vec3& query,
  std::size_t k,
  std::vector<std::pair<double, Index>>& result,
  std::int64_t exclude,
  double& reach) const
{
  if (reach > 0.0)
  {
    this->KNearest(query, k, result, exclude, 1.3225 * reach); // 1.15 times the distance
  }
  if (!(reach > 0.0) || result.size() < k)
  {
    this->KNearest(query, k, result, exclude);
  }
  reach = result.size() == k && k > 0 ? result.back().first : 0.0;
}

std::int64_t KdTree::Nearest(const Vec3& query, double* squaredDistance) const
{
  std::vector<std::pair<double, Index>> best;
  this->KNearest(query, 1, best);
  if (best.empty())
  {
    return -1;
  }
  if (squaredDistance)
  {
    *squaredDistance = best[0].first;
  }
  return best[0].second;
}

void KdTree::WithinRadius(const Vec3& query, double radius, std::vector<Index>& result) const
{
  this->WithinRadiusUnordered(query, radius, result);
  std::sort(result.begin(), result.end());
}

void KdTree::WithinRadiusUnordered(const Vec3& query,
  double radius,
  std::vector<Index>& result) const
{
  result.clear();
  if (this->Nodes.empty() || !(radius >= 0.0))
  {
    return;
  }
  const double r2 = radius * radius;
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const std::int32_t id = stack[--top];
    if (BoxDistanceSquared(query, this->BoxMin[id], this->BoxMax[id]) > r2)
    {
      continue;
    }
    const Node& node = this->Nodes[id];
    if (BoxFarthestSquared(query, this->BoxMin[id], this->BoxMax[id]) <= r2)
    {
      // The whole box lies in the ball.
      result.insert(result.end(), this->Order.begin() + node.Begin, this->Order.begin() + node.End);
      continue;
    }
    if (node.Left < 0)
    {
      for (std::uint32_t i = node.Begin; i < node.End; ++i)
      {
        if (SquaredDistance(query, this->Ordered[i]) <= r2)
        {
          result.push_back(this->Order[i]);
        }
      }
      continue;
    }
    stack[top++] = node.Left;
    stack[top++] = node.Right;
  }
}
} // namespace dmls
