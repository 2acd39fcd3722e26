// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsKdTree.h"

#include "dmlsParallel.h"

#include <algorithm>
#include <exception>
#include <limits>
#include <numeric>
#include <thread>

namespace dmls
{
namespace
{
// Leaves are scanned contiguously, so a large leaf costs less than the box
// tests it saves: the 96-point spreads and 5-nearest spacings of a million
// points run 10-30 % faster than with 12 (Documentation/measurements.md, speed).
constexpr std::uint32_t LeafSize = 48;

// Subtrees smaller than this are built on the calling thread.
constexpr std::uint32_t ParallelBuildMinimum = 1u << 16;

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

KdTree::KdTree(const std::vector<Vec3>& points, int threads)
  : Points(&points)
{
  this->Order.resize(points.size());
  std::iota(this->Order.begin(), this->Order.end(), Index(0));
  this->Nodes.reserve(2 * points.size() / LeafSize + 2);
  this->BoxMin.reserve(this->Nodes.capacity());
  this->BoxMax.reserve(this->Nodes.capacity());
  // The two halves of a split are built on two threads, each level down as long
  // as threads remain; the nodes end up in the sequential build's order.
  int parallelLevels = 0;
  for (int t = ResolveThreadCount(threads); t > 1; t /= 2)
  {
    ++parallelLevels;
  }
  if (!points.empty())
  {
    this->Build(0,
      static_cast<std::uint32_t>(points.size()),
      0,
      parallelLevels,
      this->Nodes,
      this->BoxMin,
      this->BoxMax);
  }
  this->Ordered.reserve(points.size());
  for (Index i : this->Order)
  {
    this->Ordered.push_back(points[i]);
  }
}

std::int32_t KdTree::Build(std::uint32_t begin,
  std::uint32_t end,
  int depth,
  int parallelLevels,
  std::vector<Node>& nodes,
  std::vector<Vec3>& boxMin,
  std::vector<Vec3>& boxMax)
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
  const std::int32_t id = static_cast<std::int32_t>(nodes.size());
  nodes.emplace_back();
  boxMin.push_back(lo);
  boxMax.push_back(hi);
  nodes[id].Begin = begin;
  nodes[id].End = end;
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
  nodes[id].Axis = static_cast<std::uint8_t>(axis);
  nodes[id].Split = pts[this->Order[mid]][axis];
  std::int32_t left = -1, right = -1;
  if (parallelLevels > 0 && end - mid >= ParallelBuildMinimum)
  {
    // The right half into arrays of its own, appended after the left half.
    std::vector<Node> rightNodes;
    std::vector<Vec3> rightMin, rightMax;
    std::exception_ptr failure;
    std::thread worker(
      [&]()
      {
        try
        {
          this->Build(mid, end, depth + 1, parallelLevels - 1, rightNodes, rightMin, rightMax);
        }
        catch (...)
        {
          failure = std::current_exception();
        }
      });
    try
    {
      left = this->Build(begin, mid, depth + 1, parallelLevels - 1, nodes, boxMin, boxMax);
    }
    catch (...)
    {
      worker.join();
      throw;
    }
    worker.join();
    if (failure)
    {
      std::rethrow_exception(failure);
    }
    const auto offset = static_cast<std::int32_t>(nodes.size());
    for (Node node : rightNodes)
    {
      if (node.Left >= 0)
      {
        node.Left += offset;
        node.Right += offset;
      }
      nodes.push_back(node);
    }
    boxMin.insert(boxMin.end(), rightMin.begin(), rightMin.end());
    boxMax.insert(boxMax.end(), rightMax.begin(), rightMax.end());
    right = offset;
  }
  else
  {
    left = this->Build(begin, mid, depth + 1, 0, nodes, boxMin, boxMax);
    right = this->Build(mid, end, depth + 1, 0, nodes, boxMin, boxMax);
  }
  nodes[id].Left = left;
  nodes[id].Right = right;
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
  // `result` stays sorted while searching: for the few neighbours asked for,
  // shifting a short array costs less than a heap. `bound` is the distance a
  // candidate (or a box) must not exceed: ties stay in, for the index order.
  double bound = maxSquaredDistance;
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const std::int32_t id = stack[--top];
    if (BoxDistanceSquared(query, this->BoxMin[id], this->BoxMax[id]) > bound)
    {
      continue;
    }
    const Node& node = this->Nodes[id];
    if (node.Left < 0)
    {
      for (std::uint32_t i = node.Begin; i < node.End; ++i)
      {
        const double d2 = SquaredDistance(query, this->Ordered[i]);
        if (d2 > bound)
        {
          continue;
        }
        const Index idx = this->Order[i];
        if (static_cast<std::int64_t>(idx) == exclude)
        {
          continue;
        }
        const std::pair<double, Index> candidate(d2, idx);
        if (result.size() == k)
        {
          if (!(candidate < result.back()))
          {
            continue;
          }
          result.pop_back();
        }
        result.push_back(candidate);
        std::size_t at = result.size() - 1;
        while (at > 0 && candidate < result[at - 1])
        {
          result[at] = result[at - 1];
          --at;
        }
        result[at] = candidate;
        if (result.size() == k)
        {
          bound = result.back().first;
        }
      }
      continue;
    }
    // Visit the nearer child first: push it last.
    const bool leftFirst = query[node.Axis] < node.Split;
    stack[top++] = leftFirst ? node.Right : node.Left;
    stack[top++] = leftFirst ? node.Left : node.Right;
  }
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

template<typename OnBox>
void KdTree::ForBoxesInBall(const Vec3& query, double radius, OnBox onBox) const
{
  if (this->Nodes.empty() || !(radius >= 0.0))
  {
    return;
  }
  const double squaredRadius = radius * radius;
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const std::int32_t id = stack[--top];
    if (BoxDistanceSquared(query, this->BoxMin[id], this->BoxMax[id]) > squaredRadius)
    {
      continue;
    }
    const Node& node = this->Nodes[id];
    const bool inside =
      BoxFarthestSquared(query, this->BoxMin[id], this->BoxMax[id]) <= squaredRadius;
    if (inside || node.Left < 0)
    {
      onBox(node, inside);
      continue;
    }
    stack[top++] = node.Left;
    stack[top++] = node.Right;
  }
}

void KdTree::WithinRadiusUnordered(const Vec3& query,
  double radius,
  std::vector<Index>& result) const
{
  result.clear();
  const double r2 = radius * radius;
  this->ForBoxesInBall(query,
    radius,
    [&](const Node& node, bool inside)
    {
      if (inside)
      {
        result.insert(
          result.end(), this->Order.begin() + node.Begin, this->Order.begin() + node.End);
        return;
      }
      // Every index is written and kept only when inside: a branch on the
      // distance would be mispredicted for about every other point.
      std::size_t count = result.size();
      result.resize(count + (node.End - node.Begin));
      for (std::uint32_t i = node.Begin; i < node.End; ++i)
      {
        result[count] = this->Order[i];
        count += SquaredDistance(query, this->Ordered[i]) <= r2 ? 1 : 0;
      }
      result.resize(count);
    });
}

void KdTree::WithinRadiusWithDistances(const Vec3& query,
  double radius,
  std::vector<std::pair<double, Index>>& result) const
{
  result.clear();
  const double r2 = radius * radius;
  // Boxes wholly inside and leaves alike: every distance is wanted.
  this->ForBoxesInBall(query,
    radius,
    [&](const Node& node, bool)
    {
      std::size_t count = result.size();
      result.resize(count + (node.End - node.Begin));
      for (std::uint32_t i = node.Begin; i < node.End; ++i)
      {
        const double d2 = SquaredDistance(query, this->Ordered[i]);
        result[count] = { d2, this->Order[i] };
        count += d2 <= r2 ? 1 : 0;
      }
      result.resize(count);
    });
}
} // namespace dmls
