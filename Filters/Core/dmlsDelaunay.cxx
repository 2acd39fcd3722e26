// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsDelaunay.h"

#include "dmlsParallel.h"

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <type_traits>
#include <utility>

namespace dmls
{
namespace cgal
{
#ifdef CGAL_LINKED_WITH_TBB
namespace
{
/**
 * CGAL's parallel insertion of the whole range at once, with the lock grid:
 * in chunks (to report progress between them) it took longer, on dragon 400K
 * 16 chunks 1.9-2.6 s (4 chunks 1.3-1.5 s) against one call's 1.1-1.3 s one
 * day, 1.9-2.4 against 1.6-2.1 s on a slower one. So TBB's workers insert
 * while this thread, which the progress callback may need (a GUI's), reports
 * an estimate and cancels the insertion on an abort.
 */
void InsertInParallel(const std::vector<Point>& points,
  const std::vector<std::size_t>& order,
  ParallelDelaunay& triangulation,
  int threads,
  const ProgressCallback& progress)
{
  CGAL::Bbox_3 box = points.front().bbox();
  for (const Point& p : points)
  {
    box += p.bbox();
  }
  ParallelDelaunay::Lock_data_structure locks(box, 50);
  // The grid lives only here: detach it however the insertion ends.
  struct Detach
  {
    ParallelDelaunay& Target;
    ~Detach() { this->Target.set_lock_data_structure(nullptr); }
  } detach{ triangulation };
  triangulation.set_lock_data_structure(&locks);
  std::vector<std::pair<Point, std::uint32_t>> indexed;
  indexed.reserve(order.size());
  for (std::size_t k : order)
  {
    indexed.emplace_back(points[k], static_cast<std::uint32_t>(k));
  }
  const auto insertAll = [&]() { triangulation.insert(indexed.begin(), indexed.end()); };
  const int workers = ResolveThreadCount(threads);
  // TBB keeps one worker fewer than the cores, counting on the calling thread
  // to join; this one watches instead, so the workers get one more. A host
  // that capped TBB's threads keeps its cap (the smallest cap wins): then this
  // thread joins and reports nothing until the end.
  const auto wanted = static_cast<std::size_t>(workers) + 1;
  const tbb::global_control moreWorkers(tbb::global_control::max_allowed_parallelism, wanted);
  if (!progress ||
    tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) < wanted)
  {
    tbb::task_arena arena(workers);
    arena.execute(insertAll);
    return;
  }
  tbb::task_arena arena(workers, 0);
  tbb::task_group group;
  std::mutex mutex;
  std::condition_variable ended;
  bool finished = false;
  arena.execute(
    [&]()
    {
      group.run(
        [&]()
        {
          struct Signal
          {
            std::mutex& Mutex;
            std::condition_variable& Ended;
            bool& Finished;
            ~Signal()
            {
              {
                const std::lock_guard<std::mutex> lock(this->Mutex);
                this->Finished = true;
              }
              this->Ended.notify_one();
            }
          } signal{ mutex, ended, finished };
          insertAll();
        });
    });
  // Progress as an estimate that approaches 1: the insertion's count of
  // vertices cannot be read while it runs. Two workers took 5-11 us a point
  // each (dragon 100K-1M); the time constant of half of 8 us leaves the bar
  // at about 0.85 when the insertion ends, neither stalling long nor jumping.
  const double expectedSeconds = 4e-6 * static_cast<double>(order.size()) / workers;
  const auto start = std::chrono::steady_clock::now();
  bool aborted = false;
  const auto ask = [&](double fraction)
  {
    if (!aborted && !progress(fraction))
    {
      aborted = true;
      group.cancel();
    }
  };
  try
  {
    ask(0.0);
    std::unique_lock<std::mutex> lock(mutex);
    // After an abort the group's cancelled tasks never run (nor signal): the
    // wait below joins what still runs.
    while (
      !aborted && !ended.wait_for(lock, std::chrono::milliseconds(50), [&]() { return finished; }))
    {
      lock.unlock();
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      ask(1.0 - std::exp(-seconds / expectedSeconds));
      lock.lock();
    }
  }
  catch (...)
  {
    // The callback threw: the workers must not outlive what they read.
    group.cancel();
    try
    {
      arena.execute([&]() { group.wait(); });
    }
    catch (...)
    {
      // The callback's exception is the one to pass on.
    }
    throw;
  }
  // Rethrows what the insertion threw.
  arena.execute([&]() { group.wait(); });
  if (aborted)
  {
    throw AbortedError();
  }
}
} // namespace
#endif

template<typename Triangulation>
void Triangulate(const std::vector<Vec3>& points,
  Triangulation& triangulation,
  int threads,
  const ProgressCallback& progress,
  const std::vector<std::uint8_t>* leaveOut)
{
  std::vector<Point> cgalPoints;
  cgalPoints.reserve(points.size());
  for (const Vec3& p : points)
  {
    cgalPoints.push_back(ToPoint(p));
  }
  std::vector<std::size_t> order;
  order.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (!leaveOut || !(*leaveOut)[i])
    {
      order.push_back(i);
    }
  }
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr (std::is_same_v<Triangulation, ParallelDelaunay>)
  {
    // CGAL's range insertion sorts the points itself.
    InsertInParallel(cgalPoints, order, triangulation, threads, progress);
    return;
  }
#endif
  // Insert along a spatial sort, one point at a time with the previous cell as
  // hint (what the range insert does), so that progress and abort can be
  // honoured inside the longest step of the method.
  using Traits =
    CGAL::Spatial_sort_traits_adapter_3<Kernel, CGAL::Pointer_property_map<Point>::const_type>;
  const std::vector<Point>& sorted = cgalPoints;
  CGAL::spatial_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(sorted)));
  (void)threads;
  typename Triangulation::Cell_handle hint;
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    const typename Triangulation::Vertex_handle v =
      triangulation.insert(cgalPoints[order[k]], hint);
    v->info() = static_cast<std::uint32_t>(order[k]);
    hint = v->cell();
    if ((k & 0x1fff) == 0x1fff && progress && !progress(static_cast<double>(k) / order.size()))
    {
      throw AbortedError();
    }
  }
}

template<typename Triangulation>
std::vector<typename Triangulation::Cell_handle> NumberFiniteCells(Triangulation& triangulation,
  int threads,
  std::vector<std::array<std::uint32_t, 4>>* sortedVertices)
{
  // CGAL's spatial sort shuffles with a process-wide random state, so the cell
  // order of two identical runs can differ; ordering by sorted vertex ids makes
  // every per-cell output reproducible.
  std::vector<typename Triangulation::Cell_handle> finite;
  finite.reserve(triangulation.number_of_finite_cells());
  for (auto cell = triangulation.all_cells_begin(); cell != triangulation.all_cells_end(); ++cell)
  {
    cell->info() = -1;
    if (!triangulation.is_infinite(cell))
    {
      finite.push_back(cell);
    }
  }
  const std::size_t count = finite.size();
  std::vector<std::array<std::uint32_t, 4>> keys(count);
  ParallelFor(count,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t c = begin; c < end; ++c)
      {
        std::array<std::uint32_t, 4>& key = keys[c];
        for (int i = 0; i < 4; ++i)
        {
          key[i] = finite[c]->vertex(i)->info();
        }
        std::sort(key.begin(), key.end());
      }
    },
    {});
  // Lexicographic order of the keys (distinct: no two cells share their four
  // vertices): a counting sort by the smallest vertex, then the few cells of
  // each vertex by the other three. Linear, where a comparison sort of the
  // seven million cells of a million points took most of a second.
  std::uint32_t largest = 0;
  for (const auto& key : keys)
  {
    largest = std::max(largest, key[0]);
  }
  std::vector<std::size_t> offset(static_cast<std::size_t>(largest) + 2, 0);
  for (const auto& key : keys)
  {
    ++offset[key[0] + 1];
  }
  for (std::size_t v = 1; v < offset.size(); ++v)
  {
    offset[v] += offset[v - 1];
  }
  std::vector<std::uint32_t> order(count);
  {
    std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
    for (std::size_t c = 0; c < count; ++c)
    {
      order[fill[keys[c][0]]++] = static_cast<std::uint32_t>(c);
    }
  }
  std::vector<typename Triangulation::Cell_handle> cells(count);
  if (sortedVertices)
  {
    sortedVertices->resize(count);
  }
  ParallelFor(offset.size() - 1,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t v = begin; v < end; ++v)
      {
        std::sort(order.begin() + static_cast<std::ptrdiff_t>(offset[v]),
          order.begin() + static_cast<std::ptrdiff_t>(offset[v + 1]),
          [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
        for (std::size_t k = offset[v]; k < offset[v + 1]; ++k)
        {
          cells[k] = finite[order[k]];
          cells[k]->info() = static_cast<std::int64_t>(k);
          if (sortedVertices)
          {
            (*sortedVertices)[k] = keys[order[k]];
          }
        }
      }
    },
    {});
  return cells;
}

bool RobustCircumcenter(const Point& a,
  const Point& b,
  const Point& c,
  const Point& d,
  Vec3& center,
  double& radius)
{
  const Vec3 u = ToVec(b) - ToVec(a), v = ToVec(c) - ToVec(a), w = ToVec(d) - ToVec(a);
  const double longest = std::sqrt(std::max({ Dot(u, u),
    Dot(v, v),
    Dot(w, w),
    SquaredDistance(ToVec(b), ToVec(c)),
    SquaredDistance(ToVec(b), ToVec(d)),
    SquaredDistance(ToVec(c), ToVec(d)) }));
  const double volume6 = Dot(u, Cross(v, w));
  if (std::abs(volume6) > 1e-12 * longest * longest * longest)
  {
    center = ToVec(CGAL::circumcenter(a, b, c, d));
  }
  else
  {
    using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
    CGAL::Cartesian_converter<Kernel, Exact> toExact;
    CGAL::Cartesian_converter<Exact, Kernel> toInexact;
    if (CGAL::orientation(a, b, c, d) == CGAL::COPLANAR)
    {
      return false;
    }
    center = ToVec(toInexact(CGAL::circumcenter(toExact(a), toExact(b), toExact(c), toExact(d))));
  }
  radius = Distance(center, ToVec(a));
  return std::isfinite(center[0]) && std::isfinite(center[1]) && std::isfinite(center[2]) &&
    std::isfinite(radius);
}
template void Triangulate(const std::vector<Vec3>&,
  SequentialDelaunay&,
  int,
  const ProgressCallback&,
  const std::vector<std::uint8_t>*);
template std::vector<SequentialDelaunay::Cell_handle> NumberFiniteCells(SequentialDelaunay&,
  int,
  std::vector<std::array<std::uint32_t, 4>>*);
#ifdef CGAL_LINKED_WITH_TBB
template void Triangulate(const std::vector<Vec3>&,
  ParallelDelaunay&,
  int,
  const ProgressCallback&,
  const std::vector<std::uint8_t>*);
template std::vector<ParallelDelaunay::Cell_handle> NumberFiniteCells(ParallelDelaunay&,
  int,
  std::vector<std::array<std::uint32_t, 4>>*);
#endif
} // namespace cgal
} // namespace dmls
