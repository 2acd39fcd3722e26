// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Static kd-tree over a fixed set of 3D points: k-nearest, nearest and radius
 * queries. Queries are const and thread-safe; results are ordered by distance
 * (ties by index), so they are deterministic.
 */
#ifndef dmlsKdTree_h
#define dmlsKdTree_h

#include "dmlsTypes.h"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace dmls
{
class KdTree
{
public:
  using Index = std::uint32_t;

  KdTree() = default;
  /**
   * The tree keeps a reference: `points` must outlive it and stay unchanged.
   * `threads` (0 = all cores) build large trees in parallel; the tree is the same.
   */
  explicit KdTree(const std::vector<Vec3>& points, int threads = 1);

  std::size_t Size() const { return this->Points ? this->Points->size() : 0; }

  /**
   * The k nearest points to `query` as (squared distance, index) pairs sorted
   * by distance (ties by index), none farther than sqrt(maxSquaredDistance).
   * Index `exclude` (e.g. the query point itself) is skipped.
   */
  void KNearest(const Vec3& query,
    std::size_t k,
    std::vector<std::pair<double, Index>>& result,
    std::int64_t exclude = -1,
    double maxSquaredDistance = std::numeric_limits<double>::infinity()) const;

  /** Index of the nearest point, or -1 for an empty tree. */
  std::int64_t Nearest(const Vec3& query, double* squaredDistance = nullptr) const;

  /**
   * KNearest for queries in spatial order: `reach` (a squared distance, 0 at
   * first) is the k-th distance of the last query; a search bounded a little
   * beyond it prunes early and, when it finds k points, gives exactly
   * KNearest's answer (otherwise the unbounded search runs). Updates `reach`.
   */
  void KNearestNear(const Vec3& query,
    std::size_t k,
    std::vector<std::pair<double, Index>>& result,
    std::int64_t exclude,
    double& reach) const;

  /** All indices within `radius` (closed ball), sorted by index. */
  void WithinRadius(const Vec3& query, double radius, std::vector<Index>& result) const;

  /** The same indices in the tree's order, for callers that select or sort them anyway. */
  void WithinRadiusUnordered(const Vec3& query, double radius, std::vector<Index>& result) const;

  /**
   * The same, as (squared distance, index) pairs in the tree's order: for
   * callers that select the nearest of them, which would otherwise look every
   * point up again.
   */
  void WithinRadiusWithDistances(const Vec3& query,
    double radius,
    std::vector<std::pair<double, Index>>& result) const;

private:
  struct Node
  {
    double Split = 0.0;
    std::uint32_t Begin = 0, End = 0; // range in Order for leaves
    std::int32_t Left = -1, Right = -1;
    std::uint8_t Axis = 0;
  };
  /**
   * onBox(node, whollyInside) for each leaf, and each box wholly inside, that
   * the closed ball may reach, in the order of a depth-first walk (the range
   * queries' order); nothing for an empty tree or a radius that is negative
   * or NaN.
   */
  template<typename OnBox>
  void ForBoxesInBall(const Vec3& query, double radius, OnBox onBox) const;
  std::int32_t Build(std::uint32_t begin,
    std::uint32_t end,
    int depth,
    int parallelLevels,
    std::vector<Node>& nodes,
    std::vector<Vec3>& boxMin,
    std::vector<Vec3>& boxMax);

  const std::vector<Vec3>* Points = nullptr;
  std::vector<Index> Order;
  /** The points in tree order: leaves are scanned contiguously. */
  std::vector<Vec3> Ordered;
  std::vector<Node> Nodes;
  std::vector<Vec3> BoxMin, BoxMax;
};

} // namespace dmls

#endif
