// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsSelection.h"

#include <algorithm>
#include <array>

namespace dmls
{
namespace
{
constexpr int Bins = 64;
// Below this many values a partition is cheaper than the histogram's passes.
constexpr std::size_t HistogramFrom = 24;

// The bin of a scaled value in [0, Bins], compared before the conversion: a
// range so narrow that its scale overflows gives inf or NaN (0 x inf), which
// go to the last bin with the rest instead of into an undefined conversion.
int BinOf(double scaled)
{
  return scaled < Bins - 1 ? static_cast<int>(scaled) : Bins - 1;
}

// The bin the rank-th smallest (from 0) falls in, with how many values lie
// in the bins below it and in it.
template<typename Values, typename BinOfValue>
int BinOfRank(const Values& values,
  BinOfValue binOf,
  std::size_t rank,
  std::size_t& below,
  std::size_t& inBin)
{
  std::array<std::size_t, Bins> histogram{};
  for (const auto& value : values)
  {
    ++histogram[binOf(value)];
  }
  int bin = 0;
  below = 0;
  while (below + histogram[bin] <= rank)
  {
    below += histogram[bin++];
  }
  inBin = histogram[bin];
  return bin;
}
} // namespace

double KeepNearest(std::vector<std::pair<double, KdTree::Index>>& pairs,
  std::size_t count,
  double bound)
{
  if (pairs.size() <= count)
  {
    double largest = 0.0;
    for (const auto& pair : pairs)
    {
      largest = std::max(largest, pair.first);
    }
    return largest;
  }
  if (count == 0)
  {
    pairs.clear();
    return 0.0;
  }
  const double scale = bound > 0.0 ? Bins / bound : 0.0;
  auto binOf = [scale](const std::pair<double, KdTree::Index>& pair)
  { return BinOf(pair.first * scale); };
  std::size_t below = 0, lastSize = 0;
  const int last = BinOfRank(pairs, binOf, count - 1, below, lastSize);
  // Both compactions write every pair and advance only past those they keep.
  thread_local std::vector<std::pair<double, KdTree::Index>> lastBin;
  lastBin.resize(lastSize + 1);
  std::size_t kept = 0, inLast = 0;
  for (const auto& pair : pairs)
  {
    const int bin = binOf(pair);
    lastBin[inLast] = pair;
    inLast += bin == last ? 1 : 0;
    pairs[kept] = pair;
    kept += bin < last ? 1 : 0;
  }
  const std::size_t more = count - below;
  std::partial_sort(lastBin.begin(),
    lastBin.begin() + static_cast<std::ptrdiff_t>(more),
    lastBin.begin() + static_cast<std::ptrdiff_t>(inLast));
  pairs.resize(below);
  pairs.insert(pairs.end(), lastBin.begin(), lastBin.begin() + static_cast<std::ptrdiff_t>(more));
  return pairs.back().first;
}

double NthSmallest(std::vector<double>& values, std::size_t nth)
{
  if (values.size() < HistogramFrom)
  {
    std::nth_element(
      values.begin(), values.begin() + static_cast<std::ptrdiff_t>(nth), values.end());
    return values[nth];
  }
  double low = values[0], high = values[0];
  for (double value : values)
  {
    low = std::min(low, value);
    high = std::max(high, value);
  }
  const double scale = high > low ? Bins / (high - low) : 0.0;
  // Monotone in the value (a difference and a product by positive constants
  // round monotonically), so the bins keep the order.
  auto binOf = [low, scale](double value) { return BinOf((value - low) * scale); };
  std::size_t below = 0, atSize = 0;
  const int at = BinOfRank(values, binOf, nth, below, atSize);
  thread_local std::vector<double> inBin;
  inBin.resize(atSize + 1);
  std::size_t filled = 0;
  for (double value : values)
  {
    inBin[filled] = value;
    filled += binOf(value) == at ? 1 : 0;
  }
  const auto rank = static_cast<std::ptrdiff_t>(nth - below);
  std::nth_element(
    inBin.begin(), inBin.begin() + rank, inBin.begin() + static_cast<std::ptrdiff_t>(filled));
  return inBin[static_cast<std::size_t>(rank)];
}

double Median(std::vector<double>& values)
{
  return values.empty() ? 0.0 : NthSmallest(values, values.size() / 2);
}
} // namespace dmls
