// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * A small deterministic parallel-for. The algorithm layer stays free of VTK,
 * so it cannot use vtkSMPTools; ParaView's VTK also defaults to the sequential
 * SMP backend, which would leave the second core idle. Work items are
 * independent and write to their own slots, so results do not depend on the
 * thread count.
 */
#ifndef dmlsParallel_h
#define dmlsParallel_h

#include "dmlsTypes.h"

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <thread>
#include <vector>

namespace dmls
{
/**
 * Chunks begin at multiples of this: a body may carry a guess from one item to
 * the next within such a block (reset where a block starts) and still not
 * depend on the thread count.
 */
constexpr std::size_t ParallelBlockSize = 64;

/**
 * Run body(begin, end) over [0, count) in chunks on up to `threads` threads
 * (0 = hardware concurrency). The calling thread reports progress through
 * `progress` between chunks; when it returns false the remaining chunks are
 * skipped and AbortedError is thrown after all threads joined.
 */
void ParallelFor(std::size_t count,
  int threads,
  const std::function<void(std::size_t, std::size_t)>& body,
  const ProgressCallback& progress);

/**
 * Run body(r) for r in [0, runs), each on a thread of its own (run 0 on the
 * calling thread), for a few large independent jobs that ParallelFor's
 * chunking would put on one thread. The first exception thrown is rethrown
 * after all runs have ended.
 */
void ParallelRuns(std::size_t runs, const std::function<void(std::size_t)>& body);

/** Number of threads `threads` resolves to (0 = hardware concurrency, at least 1). */
int ResolveThreadCount(int threads);

/**
 * std::sort on up to `threads` threads: one run per thread, sorted at once,
 * then merged. `less` must order every two distinct elements (elements it
 * cannot tell apart are equal), so the result is std::sort's whatever the
 * thread count. `less` must not throw.
 */
template<typename Iterator, typename Less>
void ParallelSort(Iterator first, Iterator last, Less less, int threads)
{
  const std::size_t count = static_cast<std::size_t>(std::distance(first, last));
  constexpr std::size_t smallestRun = 1 << 16;
  const std::size_t runs = std::min<std::size_t>(
    static_cast<std::size_t>(ResolveThreadCount(threads)), count / smallestRun);
  if (runs < 2)
  {
    std::sort(first, last, less);
    return;
  }
  std::vector<Iterator> bounds;
  for (std::size_t r = 0; r <= runs; ++r)
  {
    bounds.push_back(first + static_cast<std::ptrdiff_t>(count * r / runs));
  }
  std::vector<std::thread> pool;
  for (std::size_t r = 1; r < runs; ++r)
  {
    pool.emplace_back([&bounds, &less, r] { std::sort(bounds[r], bounds[r + 1], less); });
  }
  std::sort(bounds[0], bounds[1], less);
  for (std::thread& thread : pool)
  {
    thread.join();
  }
  for (std::size_t r = 1; r < runs; ++r)
  {
    std::inplace_merge(first, bounds[r], bounds[r + 1], less);
  }
}
} // namespace dmls

#endif
