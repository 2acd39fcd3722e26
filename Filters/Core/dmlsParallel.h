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

#include <cstddef>

namespace dmls
{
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

/** Number of threads `threads` resolves to (0 = hardware concurrency, at least 1). */
int ResolveThreadCount(int threads);
} // namespace dmls

#endif
