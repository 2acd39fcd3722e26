// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// The search and ordering primitives every stage relies on, against brute
// force: kd-tree range and k-nearest queries, the kd-tree's parallel build,
// the selections (the nearest of a range query's hits, a rank), the parallel sort, the Z-order
// numbering of the prepared cloud, and the parallel Delaunay insertion against the sequential one.
#include "CoreTestChecks.h"
#include "dmlsDelaunay.h"
#include "dmlsKdTree.h"
#include "dmlsParallel.h"
#include "dmlsPreparedCloud.h"
#include "dmlsSelection.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace
{
using coretest::Expect;

std::vector<dmls::Vec3> RandomPoints(std::size_t n, std::mt19937_64& random)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<dmls::Vec3> points(n);
  for (dmls::Vec3& p : points)
  {
    p = { unit(random), unit(random), 0.1 * unit(random) };
  }
  return points;
}

void TestRangeAndNearest(std::mt19937_64& random)
{
  const std::vector<dmls::Vec3> points = RandomPoints(20000, random);
  const dmls::KdTree tree(points);
  bool rangeSame = true, unorderedSame = true, nearestSame = true, cappedSame = true;
  std::vector<dmls::KdTree::Index> sorted, unordered, brute;
  std::vector<std::pair<double, dmls::KdTree::Index>> nearest, bruteNearest, withDistances;
  bool distancesSame = true;
  for (int q = 0; q < 200; ++q)
  {
    const dmls::Vec3 query = RandomPoints(1, random)[0];
    const double radius = 0.02 + 0.001 * q;
    brute.clear();
    bruteNearest.clear();
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      const double d2 = dmls::SquaredDistance(query, points[i]);
      if (d2 <= radius * radius)
      {
        brute.push_back(static_cast<dmls::KdTree::Index>(i));
      }
      bruteNearest.emplace_back(d2, static_cast<dmls::KdTree::Index>(i));
    }
    tree.WithinRadius(query, radius, sorted);
    rangeSame = rangeSame && sorted == brute;
    tree.WithinRadiusUnordered(query, radius, unordered);
    // With distances: the unordered query's indices in its order, each with
    // its exact squared distance (callers select the nearest from them).
    tree.WithinRadiusWithDistances(query, radius, withDistances);
    bool pairsSame = withDistances.size() == unordered.size();
    for (std::size_t t = 0; pairsSame && t < unordered.size(); ++t)
    {
      pairsSame = withDistances[t].second == unordered[t] &&
        withDistances[t].first == dmls::SquaredDistance(query, points[unordered[t]]);
    }
    distancesSame = distancesSame && pairsSame;
    std::sort(unordered.begin(), unordered.end());
    unorderedSame = unorderedSame && unordered == brute;

    const std::size_t k = 1 + static_cast<std::size_t>(q % 97);
    std::sort(bruteNearest.begin(), bruteNearest.end());
    tree.KNearest(query, k, nearest);
    nearestSame = nearestSame && std::equal(nearest.begin(), nearest.end(), bruteNearest.begin()) &&
      nearest.size() == k;
    // Capped by distance: the k nearest within the radius.
    tree.KNearest(query, k, nearest, -1, radius * radius);
    std::vector<std::pair<double, dmls::KdTree::Index>> expected;
    for (const auto& candidate : bruteNearest)
    {
      if (expected.size() < k && candidate.first <= radius * radius)
      {
        expected.push_back(candidate);
      }
    }
    cappedSame = cappedSame && nearest == expected;
  }
  // Hinted searches along a walk of nearby queries (and random jumps) give
  // exactly the unhinted answer, whether the bounded search suffices or not.
  bool hintedSame = true;
  double reach = 0.0;
  std::vector<std::pair<double, dmls::KdTree::Index>> hinted;
  dmls::Vec3 walker{ 0.0, 0.0, 0.0 };
  std::normal_distribution<double> step(0.0, 0.01);
  for (int q = 0; q < 2000; ++q)
  {
    walker = q % 100 == 99 ? RandomPoints(1, random)[0]
                           : dmls::Vec3{ walker[0] + step(random),
                               walker[1] + step(random),
                               walker[2] + 0.1 * step(random) };
    // Few neighbours and many (the detail step asks for 64).
    const std::size_t k =
      q % 5 == 4 ? 40 + static_cast<std::size_t>(q % 30) : 1 + static_cast<std::size_t>(q % 8);
    tree.KNearestNear(walker, k, hinted, q % 3 == 0 ? -1 : q, reach);
    tree.KNearest(walker, k, nearest, q % 3 == 0 ? -1 : q);
    hintedSame = hintedSame && hinted == nearest;
  }
  Expect(hintedSame, "KNearestNear equals KNearest along a walk (2000 queries)");
  Expect(rangeSame, "WithinRadius equals brute force (200 queries, sorted by index)");
  Expect(unorderedSame, "WithinRadiusUnordered returns the same indices");
  Expect(distancesSame,
    "WithinRadiusWithDistances returns WithinRadiusUnordered's indices, in its order, with their "
    "squared distances");
  Expect(nearestSame, "KNearest equals brute force, nearest first, ties by index");
  Expect(cappedSame, "KNearest with a distance bound equals brute force");

  // Ties: on a lattice many points lie at the same distance; the k nearest
  // break them by index.
  std::vector<dmls::Vec3> lattice;
  for (int x = 0; x < 12; ++x)
  {
    for (int y = 0; y < 12; ++y)
    {
      for (int z = 0; z < 4; ++z)
      {
        lattice.push_back(
          { static_cast<double>(x), static_cast<double>(y), static_cast<double>(z) });
      }
    }
  }
  const dmls::KdTree latticeTree(lattice);
  bool tiesSame = true;
  for (std::size_t q = 0; q < lattice.size(); q += 7)
  {
    const std::size_t k = 1 + q % 90;
    bruteNearest.clear();
    for (std::size_t i = 0; i < lattice.size(); ++i)
    {
      if (i != q)
      {
        bruteNearest.emplace_back(
          dmls::SquaredDistance(lattice[q], lattice[i]), static_cast<dmls::KdTree::Index>(i));
      }
    }
    std::sort(bruteNearest.begin(), bruteNearest.end());
    latticeTree.KNearest(lattice[q], k, nearest, static_cast<std::int64_t>(q));
    tiesSame = tiesSame && nearest.size() == k &&
      std::equal(nearest.begin(), nearest.end(), bruteNearest.begin());
  }
  Expect(tiesSame, "KNearest breaks ties by index (lattice, 1-90 neighbours, query excluded)");
}

// The histogram selections give exactly what a partition gives: the same
// pairs kept by (distance, index), the same value at a rank.
void TestSelection(std::mt19937_64& random)
{
  using Pair = std::pair<double, dmls::KdTree::Index>;
  bool same = true, largestSame = true;
  for (int trial = 0; trial < 400; ++trial)
  {
    const double bound = trial % 7 == 0 ? 0.0 : 0.5 + 0.01 * trial;
    const std::size_t size = 1 + static_cast<std::size_t>(random() % 300);
    // Few distinct distances in some trials: ties at the cut; the bound itself in others.
    const int distinct = trial % 3 == 0 ? 4 : 1 << 20;
    std::vector<Pair> pairs;
    for (std::size_t t = 0; t < size; ++t)
    {
      const double level =
        static_cast<double>(random() % distinct) / (distinct - 1 > 0 ? distinct - 1 : 1);
      pairs.emplace_back(bound * level, static_cast<dmls::KdTree::Index>(random() % 100000));
    }
    const std::size_t count = static_cast<std::size_t>(random() % (size + 10));
    std::vector<Pair> expected = pairs;
    std::sort(expected.begin(), expected.end());
    expected.resize(std::min(count, expected.size()));
    const double largest = dmls::KeepNearest(pairs, count, bound);
    std::sort(pairs.begin(), pairs.end());
    same = same && pairs == expected;
    largestSame = largestSame && largest == (expected.empty() ? 0.0 : expected.back().first);
  }
  Expect(same, "KeepNearest keeps the count smallest by distance, ties by index (400 sets)");
  Expect(largestSame, "KeepNearest returns the largest squared distance kept");

  // NthSmallest against std::nth_element: short and long arrays, ties,
  // negative values, one value repeated, every rank of some arrays.
  bool nthSame = true;
  for (int trial = 0; trial < 400; ++trial)
  {
    const std::size_t size = 1 + static_cast<std::size_t>(random() % 200);
    const int distinct = trial % 4 == 0 ? 3 : (trial % 4 == 1 ? 1 : 1 << 20);
    std::vector<double> values;
    for (std::size_t t = 0; t < size; ++t)
    {
      values.push_back(-5.0 + 0.001 * static_cast<double>(random() % distinct));
    }
    const std::size_t ranks = trial % 10 == 0 ? size : 1;
    for (std::size_t r = 0; r < ranks; ++r)
    {
      const std::size_t nth = ranks == 1 ? static_cast<std::size_t>(random() % size) : r;
      std::vector<double> expected = values, work = values;
      std::nth_element(
        expected.begin(), expected.begin() + static_cast<std::ptrdiff_t>(nth), expected.end());
      nthSame = nthSame && dmls::NthSmallest(work, nth) == expected[nth];
    }
  }
  Expect(nthSame, "NthSmallest equals std::nth_element (400 arrays, ties, every rank of 40)");
  // Ranges so narrow that the histogram's scale overflows (denormal spans).
  const double tiny = std::numeric_limits<double>::denorm_min();
  std::vector<double> narrow(40, 0.0);
  for (std::size_t t = 0; t < narrow.size(); t += 3)
  {
    narrow[t] = tiny;
  }
  std::vector<double> narrowExpected = narrow;
  std::nth_element(narrowExpected.begin(), narrowExpected.begin() + 20, narrowExpected.end());
  std::vector<Pair> narrowPairs;
  for (std::size_t t = 0; t < narrow.size(); ++t)
  {
    narrowPairs.emplace_back(narrow[t], static_cast<dmls::KdTree::Index>(t));
  }
  std::vector<Pair> narrowKept = narrowPairs;
  std::sort(narrowPairs.begin(), narrowPairs.end());
  narrowPairs.resize(30);
  const double narrowLargest = dmls::KeepNearest(narrowKept, 30, tiny);
  std::sort(narrowKept.begin(), narrowKept.end());
  Expect(dmls::NthSmallest(narrow, 20) == narrowExpected[20] && narrowKept == narrowPairs &&
      narrowLargest == narrowPairs.back().first,
    "NthSmallest and KeepNearest over a denormal span");
  std::vector<double> none;
  std::vector<double> odd{ 3.0, 1.0, 2.0 }, even{ 4.0, 1.0, 3.0, 2.0 };
  Expect(dmls::Median(none) == 0.0 && dmls::Median(odd) == 2.0 && dmls::Median(even) == 3.0,
    "Median: 0 for none, the middle of three, the upper middle of four");
}

void TestParallelSort(std::mt19937_64& random)
{
  std::uniform_int_distribution<int> small(0, 999);
  std::vector<std::pair<int, int>> values(300000);
  for (auto& v : values)
  {
    v = { small(random), small(random) };
  }
  std::vector<std::pair<int, int>> expected = values;
  std::sort(expected.begin(), expected.end());
  bool same = true;
  for (int threads : { 1, 2, 3, 8 })
  {
    std::vector<std::pair<int, int>> sorted = values;
    dmls::ParallelSort(sorted.begin(), sorted.end(), std::less<std::pair<int, int>>(), threads);
    same = same && sorted == expected;
  }
  Expect(same, "ParallelSort equals std::sort for 1, 2, 3 and 8 threads (300K, duplicates)");
  std::vector<std::pair<int, int>> few(values.begin(), values.begin() + 10);
  std::vector<std::pair<int, int>> fewExpected = few;
  std::sort(fewExpected.begin(), fewExpected.end());
  dmls::ParallelSort(few.begin(), few.end(), std::less<std::pair<int, int>>(), 2);
  Expect(few == fewExpected, "ParallelSort of 10 elements");
}

void TestZOrder(std::mt19937_64& random)
{
  const std::vector<dmls::Vec3> points = RandomPoints(50000, random);
  std::vector<double> xyz;
  for (const dmls::Vec3& p : points)
  {
    xyz.insert(xyz.end(), p.begin(), p.end());
  }
  // A duplicate and a NaN: the maps must skip and merge them.
  xyz.insert(xyz.end(), points[7].begin(), points[7].end());
  xyz.insert(xyz.end(), { 0.0, std::numeric_limits<double>::quiet_NaN(), 0.0 });
  const dmls::PreparedCloud cloud = dmls::PrepareCloud(xyz.data(), xyz.size() / 3);
  bool mapsAgree = cloud.Points.size() == points.size() && cloud.DuplicateCount == 1 &&
    cloud.NonFiniteCount == 1 && cloud.InputToUnique[points.size()] == cloud.InputToUnique[7] &&
    cloud.InputToUnique[points.size() + 1] == -1;
  for (std::size_t i = 0; i < points.size() && mapsAgree; ++i)
  {
    const std::int64_t u = cloud.InputToUnique[i];
    const dmls::Vec3 back = cloud.ToInputFrame(cloud.Points[u]);
    mapsAgree = cloud.UniqueToInput[u] == static_cast<std::int64_t>(i) &&
      dmls::Distance(back, points[i]) < 1e-12;
  }
  Expect(mapsAgree, "PrepareCloud: input and unique maps agree, duplicate merged, NaN set aside");
  // Consecutive unique points are near each other: far nearer than in input order.
  double inputOrder = 0.0, zOrder = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    inputOrder += dmls::Distance(points[i], points[i - 1]);
    zOrder += dmls::Distance(cloud.Points[i], cloud.Points[i - 1]) * cloud.Scale;
  }
  std::printf("mean step: input order %.4f, Z-order %.4f\n",
    inputOrder / points.size(),
    zOrder / points.size());
  Expect(
    zOrder < 0.1 * inputOrder, "unique points follow a Z-order (steps < 10 % of input order's)");
}

// Trees of more than 2 x 65,536 points are built on several threads; the
// spreads rely on the result being the same tree, down to the order in which
// a range query meets the points.
void TestParallelBuild(std::mt19937_64& random)
{
  const std::vector<dmls::Vec3> points = RandomPoints(200000, random);
  const dmls::KdTree sequential(points, 1);
  const dmls::KdTree twoThreads(points, 2);
  const dmls::KdTree fourThreads(points, 4);
  bool unorderedSame = true, nearestSame = true, bruteSame = true;
  std::vector<dmls::KdTree::Index> a, b, c;
  std::vector<std::pair<double, dmls::KdTree::Index>> na, nb, nc;
  for (int q = 0; q < 300; ++q)
  {
    const dmls::Vec3 query = RandomPoints(1, random)[0];
    const double radius = 0.01 + 0.0001 * q;
    sequential.WithinRadiusUnordered(query, radius, a);
    twoThreads.WithinRadiusUnordered(query, radius, b);
    fourThreads.WithinRadiusUnordered(query, radius, c);
    unorderedSame = unorderedSame && a == b && a == c;
    sequential.KNearest(query, 24, na);
    twoThreads.KNearest(query, 24, nb);
    fourThreads.KNearest(query, 24, nc);
    nearestSame = nearestSame && na == nb && na == nc;
    if (q < 20)
    {
      std::vector<std::pair<double, dmls::KdTree::Index>> brute;
      for (std::size_t i = 0; i < points.size(); ++i)
      {
        brute.emplace_back(
          dmls::SquaredDistance(query, points[i]), static_cast<dmls::KdTree::Index>(i));
      }
      std::partial_sort(brute.begin(), brute.begin() + 24, brute.end());
      brute.resize(24);
      bruteSame = bruteSame && nb == brute;
    }
  }
  Expect(unorderedSame, "kd-tree built on 1, 2, 4 threads: range queries meet points alike");
  Expect(nearestSame, "kd-tree built on 1, 2, 4 threads: the same 24 nearest");
  Expect(bruteSame, "kd-tree built on 2 threads: 24 nearest equal brute force");
}
} // namespace

/** The canonical cells of the Delaunay of `points`, built in a `Triangulation`. */
template<typename Triangulation>
std::vector<std::array<std::uint32_t, 4>> CanonicalCells(const std::vector<dmls::Vec3>& points,
  int threads,
  const dmls::ProgressCallback& progress = {})
{
  Triangulation triangulation;
  dmls::cgal::Triangulate(points, triangulation, threads, progress);
  std::vector<std::array<std::uint32_t, 4>> cells;
  dmls::cgal::NumberFiniteCells(triangulation, threads, &cells);
  return cells;
}

void TestTriangulations(std::mt19937_64& random)
{
#ifdef CGAL_LINKED_WITH_TBB
  // Random points, and a regular grid whose cubes are cospherical: CGAL's
  // symbolic perturbation must give the parallel insertion the same cells.
  std::vector<dmls::Vec3> grid;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      for (int k = 0; k < 30; ++k)
        grid.push_back({ 0.1 * i, 0.1 * j, 0.1 * k });
  const std::vector<dmls::Vec3> scattered = RandomPoints(30000, random);
  const std::vector<dmls::Vec3>* const clouds[] = { &scattered, &grid };
  for (const std::vector<dmls::Vec3>* points : clouds)
  {
    const auto sequential = CanonicalCells<dmls::cgal::SequentialDelaunay>(*points, 1);
    const auto parallel = CanonicalCells<dmls::cgal::ParallelDelaunay>(*points, 2);
    Expect(!sequential.empty() && sequential == parallel,
      std::string("parallel Delaunay insertion gives the sequential cells (") +
        (points == &grid ? "27K grid" : "30K random") + ")");
  }

  // With a progress callback TBB's workers insert while the calling thread
  // reports and watches for an abort.
  const auto sequential = CanonicalCells<dmls::cgal::SequentialDelaunay>(scattered, 1);
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<double> reported;
  bool onCaller = true;
  const dmls::ProgressCallback record = [&](double fraction)
  {
    onCaller = onCaller && std::this_thread::get_id() == caller;
    reported.push_back(fraction);
    return true;
  };
  Expect(CanonicalCells<dmls::cgal::ParallelDelaunay>(scattered, 2, record) == sequential,
    "parallel insertion with progress gives the sequential cells");
  Expect(!reported.empty() && onCaller && std::is_sorted(reported.begin(), reported.end()) &&
      reported.front() >= 0.0 && reported.back() <= 1.0,
    "parallel insertion reports rising progress in [0, 1] on the calling thread (" +
      std::to_string(reported.size()) + " reports)");
  bool aborted = false;
  std::size_t insertedBeforeAbort = 0;
  {
    dmls::cgal::ParallelDelaunay triangulation;
    try
    {
      dmls::cgal::Triangulate(scattered, triangulation, 2, [](double) { return false; });
    }
    catch (const dmls::AbortedError&)
    {
      aborted = true;
    }
    insertedBeforeAbort = triangulation.number_of_vertices();
  }
  Expect(aborted && insertedBeforeAbort < scattered.size(),
    "an abort stops the parallel insertion (" + std::to_string(insertedBeforeAbort) + " of " +
      std::to_string(scattered.size()) + " points inserted)");
  {
    // A host that caps TBB at one thread: the caller joins instead of watching.
    const tbb::global_control cap(tbb::global_control::max_allowed_parallelism, 1);
    Expect(CanonicalCells<dmls::cgal::ParallelDelaunay>(scattered, 2, record) == sequential,
      "parallel insertion under a host's cap of one TBB thread gives the sequential cells");
  }
#else
  (void)random;
#endif
}

int main()
{
  std::mt19937_64 random(20261217);
  TestRangeAndNearest(random);
  TestParallelBuild(random);
  TestSelection(random);
  TestParallelSort(random);
  TestZOrder(random);
  TestTriangulations(random);
  return coretest::Finish();
}
