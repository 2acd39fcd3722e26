// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Plain value types shared by the algorithm layer. No VTK, CGAL or Eigen type
 * appears here so that every stage can be tested and reused on its own.
 */
#ifndef dmlsTypes_h
#define dmlsTypes_h

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dmls
{
using Vec3 = std::array<double, 3>;

inline Vec3 operator+(const Vec3& a, const Vec3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}
inline Vec3 operator-(const Vec3& a, const Vec3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline Vec3 operator*(double s, const Vec3& a)
{
  return { s * a[0], s * a[1], s * a[2] };
}
inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double SquaredDistance(const Vec3& a, const Vec3& b)
{
  const Vec3 d = a - b;
  return Dot(d, d);
}
inline double Distance(const Vec3& a, const Vec3& b)
{
  return std::sqrt(SquaredDistance(a, b));
}
inline double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
/** Whether a normal was fitted: fits store unit normals, and zero where they fit nothing. */
inline bool IsFittedNormal(const Vec3& n)
{
  return Dot(n, n) > 0.5;
}

/**
 * Progress callback: receives the fraction done in [0,1] of the current stage
 * and returns false to request an abort. Always called from the thread that
 * started the stage.
 */
using ProgressCallback = std::function<bool(double)>;

/** Thrown by a stage when its progress callback asked to stop. */
class AbortedError : public std::runtime_error
{
public:
  AbortedError()
    : std::runtime_error("aborted by the caller")
  {
  }
};

/** The part [from, to] of the caller's progress bar, as a [0,1] callback of its own. */
inline ProgressCallback SubRange(const ProgressCallback& progress, double from, double to)
{
  if (!progress)
  {
    return {};
  }
  return [=](double f) { return progress(from + (to - from) * f); };
}

/** Report `fraction` done; throws AbortedError when the caller asks to stop. */
inline void Report(const ProgressCallback& progress, double fraction)
{
  if (progress && !progress(fraction))
  {
    throw AbortedError();
  }
}

/** Thrown for parameters that would make the method meaningless. */
class InvalidParameterError : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

/** Collects human-readable warnings for the caller to forward (vtkWarningMacro, stderr...). */
using WarningList = std::vector<std::string>;

/** Labels of Delaunay balls. */
enum class BallLabel : std::uint8_t
{
  Small = 0,
  Outer = 1,
  Inner = 2
};

/** Per-point summary of the balls a point lies on. */
enum class PointLabel : std::uint8_t
{
  SmallBallsOnly = 0,
  OnOuterBall = 1,
  OnInnerBall = 2
};
} // namespace dmls

#endif
