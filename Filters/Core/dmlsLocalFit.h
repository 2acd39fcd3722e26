// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The local fit of the MLS projection: a plane, then a height polynomial over
 * it, fitted to a point's spread and projecting the point onto it.
 */
#ifndef dmlsLocalFit_h
#define dmlsLocalFit_h

#include "dmlsMlsParameters.h"
#include "dmlsTypes.h"

#include <array>
#include <cstdint>
#include <vector>

namespace dmls
{
/** The fitted surface at a point and the point projected onto it. */
struct LocalFit
{
  Vec3 Position;
  Vec3 Normal{ 0.0, 0.0, 0.0 };
  std::uint8_t Degree = 0;
  /** Second derivatives of the fitted height along Normal: xx xy xz yy yz zz. */
  std::array<double, 6> Hessian{};
  /** RMS of the quadratic's height residuals (degree 2 only; -1 otherwise). */
  double Residual = -1.0;
};

/**
 * Plane + height-polynomial fit to `neighbors` (positions in `source`), projecting x.
 * With equal weights the plane is the exact minimiser of the MLS plane energy,
 * so no non-linear iteration is needed.
 * `radius` scales the Gaussian kernel (unused by the box kernel); with
 * `splitSheets` the two-sheet test of MlsParameters::SheetGapRatio applies,
 * its noise rule measured against `noise` (0 = the ratio alone).
 */
LocalFit FitAndProject(const Vec3& x,
  const std::vector<std::uint32_t>& neighbors,
  const std::vector<Vec3>& source,
  double radius,
  const MlsParameters& parameters,
  bool splitSheets = true,
  double noise = 0.0);
} // namespace dmls

#endif
