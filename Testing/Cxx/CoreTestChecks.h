// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The checks of the algorithm layer's tests: each prints one line (the value
 * against its limit or range) and counts the failures for the exit status.
 */
#ifndef CoreTestChecks_h
#define CoreTestChecks_h

#include <cstdio>
#include <string>

namespace coretest
{
inline int& Failures()
{
  static int count = 0;
  return count;
}

/** Passes when `condition` holds; `value` and `limit` are printed beside `what`. */
inline void Check(bool condition, const std::string& what, double value, double limit)
{
  std::printf(
    "%-64s %11.5f (limit %.5f) %s\n", what.c_str(), value, limit, condition ? "ok" : "FAILED");
  if (!condition)
  {
    ++Failures();
  }
}

/** The same against a range: passes when `condition` holds, printing [low, high]. */
inline void Check(bool condition, const std::string& what, double value, double low, double high)
{
  std::printf("%-64s %11.5f (in [%.5f, %.5f]) %s\n",
    what.c_str(),
    value,
    low,
    high,
    condition ? "ok" : "FAILED");
  if (!condition)
  {
    ++Failures();
  }
}

/** A check without a value. */
inline void Expect(bool condition, const std::string& what)
{
  std::printf("%-76s %s\n", what.c_str(), condition ? "ok" : "FAILED");
  if (!condition)
  {
    ++Failures();
  }
}

/** Prints the count of failed checks; the exit status of the test. */
inline int Finish()
{
  std::printf("%d check(s) failed\n", Failures());
  return Failures() == 0 ? 0 : 1;
}
} // namespace coretest

#endif
