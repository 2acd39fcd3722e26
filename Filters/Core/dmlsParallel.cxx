// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsParallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace dmls
{
int ResolveThreadCount(int threads)
{
  if (threads > 0)
  {
    return threads;
  }
  const unsigned int hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

void ParallelFor(std::size_t count,
  int threads,
  const std::function<void(std::size_t, std::size_t)>& body,
  const ProgressCallback& progress)
{
  if (count == 0)
  {
    return;
  }
  const int workers =
    std::max(1, std::min<int>(ResolveThreadCount(threads), static_cast<int>((count + 255) / 256)));
  // Small chunks keep progress and abort responsive; 64 chunks per worker at least.
  const std::size_t wanted = count / (static_cast<std::size_t>(workers) * 64);
  const std::size_t chunk =
    std::max<std::size_t>(1, (wanted + ParallelBlockSize - 1) / ParallelBlockSize) *
    ParallelBlockSize;
  std::atomic<std::size_t> next{ 0 };
  std::atomic<std::size_t> done{ 0 };
  std::atomic<bool> stop{ false };
  std::exception_ptr failure;
  std::mutex failureMutex;

  auto work = [&](bool reporter)
  {
    try
    {
      while (!stop.load(std::memory_order_relaxed))
      {
        const std::size_t begin = next.fetch_add(chunk);
        if (begin >= count)
        {
          break;
        }
        const std::size_t end = std::min(count, begin + chunk);
        body(begin, end);
        const std::size_t finished = done.fetch_add(end - begin) + (end - begin);
        if (reporter && progress && !progress(static_cast<double>(finished) / count))
        {
          stop = true;
        }
      }
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure)
      {
        failure = std::current_exception();
      }
      stop = true;
    }
  };

  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (int t = 1; t < workers; ++t)
  {
    pool.emplace_back(work, false);
  }
  work(true);
  for (auto& thread : pool)
  {
    thread.join();
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
  if (stop && done.load() < count)
  {
    throw AbortedError();
  }
}

void ParallelRuns(std::size_t runs, const std::function<void(std::size_t)>& body)
{
  std::vector<std::exception_ptr> failures(runs);
  auto run = [&](std::size_t r)
  {
    try
    {
      body(r);
    }
    catch (...)
    {
      failures[r] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t r = 1; r < runs; ++r)
  {
    pool.emplace_back(run, r);
  }
  if (runs > 0)
  {
    run(0);
  }
  for (auto& thread : pool)
  {
    thread.join();
  }
  for (const std::exception_ptr& failure : failures)
  {
    if (failure)
    {
      std::rethrow_exception(failure);
    }
  }
}
} // namespace dmls
