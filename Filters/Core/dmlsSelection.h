// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Exact selections over the short arrays every point's spread gives (tens to
 * a hundred values). A partition (std::nth_element) mispredicts about every
 * other comparison on such data; these find the bin of a 64-bin histogram
 * the wanted rank falls in and only select within it, in linear passes
 * without a branch on the values.
 */
#ifndef dmlsSelection_h
#define dmlsSelection_h

#include "dmlsKdTree.h"

#include <cstddef>
#include <utility>
#include <vector>

namespace dmls
{
/**
 * Keeps the `count` smallest of `pairs` (squared distance, index; ties by
 * index) and returns the largest squared distance kept (0 when none). Every
 * squared distance must lie in [0, bound], as a range query's do for bound =
 * its radius squared. The kept pairs are those below the bin the count ends
 * in, in the input's order, then that bin's smallest, sorted.
 */
double KeepNearest(std::vector<std::pair<double, KdTree::Index>>& pairs,
  std::size_t count,
  double bound);

/**
 * The value std::nth_element would put at `nth` (< values.size()); the values
 * must be finite and are left in an unspecified order.
 */
double NthSmallest(std::vector<double>& values, std::size_t nth);

/** The upper median (NthSmallest at size / 2), 0 for no values. */
double Median(std::vector<double>& values);
} // namespace dmls

#endif
