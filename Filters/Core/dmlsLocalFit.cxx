// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsLocalFit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace dmls
{
namespace
{
/**
 * Counts of `values` in 64 bins numbered down from the largest value; `binOf`
 * maps a value to its bin, values beyond the last bin are not counted.
 * Returns whether the bins from 0 down to the one holding the `from`-th
 * smallest value are all occupied; false when that value lies beyond the 64
 * bins. Values above the `from`-th smallest occupy no lower bin than it, so
 * the answer needs no partition of the values.
 */
template<typename BinOf>
bool BinsFilledDownTo(const std::vector<double>& values, std::size_t from, BinOf binOf)
{
  constexpr int bins = 64;
  std::array<std::uint32_t, bins> count{};
  for (double x : values)
  {
    const int bin = binOf(x);
    if (bin < bins)
    {
      ++count[static_cast<std::size_t>(bin)];
    }
  }
  // The `from`-th smallest is the (size - from)-th largest.
  const std::size_t wanted = values.size() - from;
  std::size_t seen = 0;
  for (int bin = 0; bin < bins; ++bin)
  {
    if (count[static_cast<std::size_t>(bin)] == 0)
    {
      return false;
    }
    seen += count[static_cast<std::size_t>(bin)];
    if (seen >= wanted)
    {
      return true;
    }
  }
  return false;
}

/**
 * Whether the values from the `from`-th smallest up, in increasing order, may
 * hold two neighbours more than a factor 2 apart; false is exact, true may be
 * a false alarm. Such a pair spans an empty half-octave bin of the squares
 * (their binary exponents differ by at least 2 with nothing between), so a
 * run of occupied bins rules it out in linear time, without the sort.
 */
bool MayHoldRatioTwoGap(const std::vector<double>& values, std::size_t from)
{
  auto exponent = [](double x)
  {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    return static_cast<int>((bits >> 52) & 0x7ff);
  };
  const double largest = *std::max_element(values.begin(), values.end());
  if (!(largest * largest >= std::numeric_limits<double>::min()))
  {
    return true; // zero or subnormal squares: no exponent bins
  }
  const int top = exponent(largest * largest);
  return !BinsFilledDownTo(values,
    from,
    [&](double x)
    {
      // Subnormal squares have no exponent bin of their own.
      return x * x >= std::numeric_limits<double>::min() ? top - exponent(x * x)
                                                         : std::numeric_limits<int>::max();
    });
}

/**
 * Whether the values from the `from`-th smallest up, in increasing order, may
 * hold two neighbours more than `gap` apart; false is exact. Such a pair
 * leaves a bin of width gap / 2 empty between them.
 */
bool MayHoldGapWiderThan(const std::vector<double>& values, std::size_t from, double gap)
{
  const double largest = *std::max_element(values.begin(), values.end());
  const double width = 0.5 * gap;
  return !BinsFilledDownTo(values,
    from,
    [&](double x)
    {
      const double bin = (largest - x) / width;
      return bin < 64.0 ? static_cast<int>(bin) : std::numeric_limits<int>::max();
    });
}

/** The smallest jump the noise rule of the two-sheet test accepts, as a ratio. */
constexpr double NoiseGapRatio = 1.5;

/** The least-squares plane of a spread: through its centroid, normal to its least variance. */
struct SpreadPlane
{
  Eigen::Vector3d Centroid;
  /** The eigenvector of the smallest variance: the plane's normal. */
  Eigen::Vector3d Normal;
  /** The eigenvector of the largest variance: the first axis of the local frame. */
  Eigen::Vector3d Major;
};

/**
 * The weighted plane of `neighbors` (positions in `source`); false for a
 * collinear spread or one without a dominant plane.
 */
template<typename Weight>
bool FitPlane(const Eigen::Vector3d& px,
  const std::vector<std::uint32_t>& neighbors,
  const std::vector<Vec3>& source,
  Weight weight,
  SpreadPlane& plane)
{
  // First and second moments in one pass, about x (offsets stay small, so the
  // moment form of the covariance loses no precision that matters here).
  double totalWeight = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  double xx = 0.0, xy = 0.0, xz = 0.0, yy = 0.0, yz = 0.0, zz = 0.0;
  for (std::uint32_t j : neighbors)
  {
    const Vec3& y = source[j];
    const Eigen::Vector3d d = Eigen::Vector3d(y[0], y[1], y[2]) - px;
    const double w = weight(d);
    const Eigen::Vector3d wd = w * d;
    totalWeight += w;
    first += wd;
    xx += wd(0) * d(0);
    xy += wd(1) * d(0);
    xz += wd(2) * d(0);
    yy += wd(1) * d(1);
    yz += wd(2) * d(1);
    zz += wd(2) * d(2);
  }
  Eigen::Matrix3d second;
  second << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  if (!(totalWeight > 0.0))
  {
    return false;
  }
  const Eigen::Vector3d mean = first / totalWeight;
  const Eigen::Matrix3d covariance = second - totalWeight * mean * mean.transpose();
  // The closed form (Eigen's computeDirect), a fraction of the iterative
  // solver's cost: it loses accuracy only where the two smallest eigenvalues
  // nearly meet, which the test below rejects anyway (outputs moved by at
  // most 7e-11 of the box on the benchmark's clouds, the same points kept).
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(covariance);
  const Eigen::Vector3d values = eigen.eigenvalues();
  if (!(values(2) > 0.0) || values(1) <= 1e-12 * values(2) ||
    values(1) - values(0) < 1e-6 * values(2))
  {
    return false; // collinear spread, or no dominant plane
  }
  plane.Centroid = px + mean;
  plane.Normal = eigen.eigenvectors().col(0);
  plane.Major = eigen.eigenvectors().col(2);
  return true;
}

/**
 * Two sheets in one spread (the faces of a thin part): heights over the
 * plane through x fall into two groups with a gap between them. Returns the
 * height of the first point above the gap (0: one sheet); `heights` holds
 * each spread point's height, in the spread's order.
 */
double NearSheetCut(const Eigen::Vector3d& px,
  const Eigen::Vector3d& n,
  const std::vector<std::uint32_t>& neighbors,
  const std::vector<Vec3>& source,
  const MlsParameters& parameters,
  double noise,
  std::vector<double>& heights)
{
  thread_local std::vector<double> sorted;
  const std::size_t m = neighbors.size();
  heights.clear();
  for (std::uint32_t j : neighbors)
  {
    const Vec3& y = source[j];
    heights.push_back(std::abs(n.dot(Eigen::Vector3d(y[0], y[1], y[2]) - px)));
  }
  const std::size_t smallest = std::max<std::size_t>(
    static_cast<std::size_t>(std::max(6, parameters.MinimumPointsQuadratic)), (m + 3) / 4);
  double cut = 0.0;
  double widest = parameters.SheetGapRatio;
  const double noiseGap = parameters.SheetGapNoiseWidths * noise;
  // The screens are exact (for ratios above 2 and for the noise gap); a
  // smaller ratio always sorts.
  if (smallest < m &&
    (parameters.SheetGapRatio < 2.0 || MayHoldRatioTwoGap(heights, smallest - 1) ||
      (noiseGap > 0.0 && MayHoldGapWiderThan(heights, smallest - 1, noiseGap))))
  {
    sorted = heights;
    std::sort(sorted.begin(), sorted.end());
    // The largest jump by the ratio; failing that, the widest one above
    // both the noise gap and the smaller ratio.
    double noiseCut = 0.0, widestGap = noiseGap;
    for (std::size_t k = smallest; k < m; ++k)
    {
      const double below = sorted[k - 1], above = sorted[k];
      if (below > 0.0 && above > widest * below)
      {
        widest = above / below;
        cut = above;
      }
      if (noiseGap > 0.0 && above > NoiseGapRatio * below && above - below > widestGap)
      {
        widestGap = above - below;
        noiseCut = above;
      }
    }
    cut = cut > 0.0 ? cut : noiseCut;
  }
  return cut;
}

/**
 * The height quadratic over the plane through q (normal n, frame e1 e2) by
 * weighted least squares, u and v scaled by `scale`: on success `fit` gets
 * degree 2, its residual and Hessian, and `position` and `normal` the
 * projection and the quadratic's normal there. Rank-deficient spreads leave
 * them unchanged (the plane).
 */
template<typename Weight>
void FitHeightQuadratic(const Eigen::Vector3d& px,
  const Eigen::Vector3d& q,
  const Eigen::Vector3d& n,
  const Eigen::Vector3d& e1,
  const Eigen::Vector3d& e2,
  double scale,
  const std::vector<std::uint32_t>& neighbors,
  const std::vector<Vec3>& source,
  Weight weight,
  LocalFit& fit,
  Eigen::Vector3d& position,
  Eigen::Vector3d& normal)
{
  // Normal equations of the scaled 6-column problem: the monomials
  // (1, u, v, u^2, uv, v^2) make the matrix from 15 weighted power sums of u
  // and v, accumulated in registers. A rank test on the 6x6 matrix replaces
  // the QR of the m x 6 one at a fraction of the cost. Rank-deficient
  // spreads fall back to the plane.
  const double inverseScale = 1.0 / scale;
  double s0 = 0.0, su = 0.0, sv = 0.0, suu = 0.0, suv = 0.0, svv = 0.0;
  double suuu = 0.0, suuv = 0.0, suvv = 0.0, svvv = 0.0;
  double suuuu = 0.0, suuuv = 0.0, suuvv = 0.0, suvvv = 0.0, svvvv = 0.0;
  double h0 = 0.0, hu = 0.0, hv = 0.0, huu = 0.0, huv = 0.0, hvv = 0.0, hh = 0.0;
  for (std::uint32_t j : neighbors)
  {
    const Vec3& y = source[j];
    const Eigen::Vector3d d = Eigen::Vector3d(y[0], y[1], y[2]) - q;
    const double w = weight(Eigen::Vector3d(y[0], y[1], y[2]) - px);
    const double u = d.dot(e1) * inverseScale, v = d.dot(e2) * inverseScale;
    const double h = d.dot(n);
    const double uu = u * u, uv = u * v, vv = v * v;
    const double wu = w * u, wv = w * v, wuu = w * uu, wuv = w * uv, wvv = w * vv;
    s0 += w;
    su += wu;
    sv += wv;
    suu += wuu;
    suv += wuv;
    svv += wvv;
    suuu += wuu * u;
    suuv += wuu * v;
    suvv += wvv * u;
    svvv += wvv * v;
    suuuu += wuu * uu;
    suuuv += wuu * uv;
    suuvv += wuu * vv;
    suvvv += wvv * uv;
    svvvv += wvv * vv;
    const double wh = w * h;
    h0 += wh;
    hu += wh * u;
    hv += wh * v;
    huu += wh * uu;
    huv += wh * uv;
    hvv += wh * vv;
    hh += wh * h;
  }
  Eigen::Matrix<double, 6, 6> normalMatrix = Eigen::Matrix<double, 6, 6>::Zero();
  normalMatrix.col(0) << s0, su, sv, suu, suv, svv;
  normalMatrix.col(1).tail<5>() << suu, suv, suuu, suuv, suvv;
  normalMatrix.col(2).tail<4>() << svv, suuv, suvv, svvv;
  normalMatrix.col(3).tail<3>() << suuuu, suuuv, suuvv;
  normalMatrix.col(4).tail<2>() << suuvv, suvvv;
  normalMatrix(5, 5) = svvvv;
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << h0, hu, hv, huu, huv, hvv;
  const double heightSquares = hh, weightSum = s0;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>, Eigen::Lower> ldlt(normalMatrix);
  // rcond() estimates the condition with several more solves. The pivoting
  // keeps |L_ij| <= 1, so cond(A) <= 192^2 max(D) / min(D) (infinity norm,
  // 6 x 6): a D whose entries lie within 1e5 of each other passes the bound
  // for sure (rcond above 2.7e-10), and most spreads need no estimate.
  auto wellConditioned = [&ldlt]()
  {
    const double smallest = ldlt.vectorD().minCoeff(), largest = ldlt.vectorD().maxCoeff();
    return smallest > 1e-5 * largest || ldlt.rcond() > 1e-12;
  };
  if (ldlt.info() == Eigen::Success && ldlt.isPositive() && wellConditioned())
  {
    const Eigen::Matrix<double, 6, 1> c = ldlt.solve(rhs);
    if (c.allFinite())
    {
      position = q + c(0) * n;
      normal = (n - (c(1) / scale) * e1 - (c(2) / scale) * e2).normalized();
      fit.Degree = 2;
      // Least squares: the residual sum is y'y - c'X'y.
      fit.Residual =
        std::sqrt(std::max(0.0, heightSquares - c.dot(rhs)) / std::max(1.0, weightSum - 6.0));
      const Eigen::Matrix3d hessian =
        (2.0 * c(3) * e1 * e1.transpose() + c(4) * (e1 * e2.transpose() + e2 * e1.transpose()) +
          2.0 * c(5) * e2 * e2.transpose()) /
        (scale * scale);
      fit.Hessian = {
        hessian(0, 0), hessian(0, 1), hessian(0, 2), hessian(1, 1), hessian(1, 2), hessian(2, 2)
      };
    }
  }
}
} // namespace

LocalFit FitAndProject(const Vec3& x,
  const std::vector<std::uint32_t>& neighbors,
  const std::vector<Vec3>& source,
  double radius,
  const MlsParameters& parameters,
  bool splitSheets,
  double noise)
{
  LocalFit fit;
  fit.Position = x;
  const std::size_t m = neighbors.size();
  if (m < static_cast<std::size_t>(std::max(3, parameters.MinimumPointsPlane)))
  {
    return fit;
  }
  const bool gaussian = parameters.Kernel == KernelShape::Gaussian && radius > 0.0;
  auto weight = [&](const Eigen::Vector3d& d)
  { return gaussian ? std::exp(-d.squaredNorm() / (radius * radius)) : 1.0; };
  const Eigen::Vector3d px(x[0], x[1], x[2]);
  SpreadPlane plane;
  if (!FitPlane(px, neighbors, source, weight, plane))
  {
    return fit;
  }
  const Eigen::Vector3d& n = plane.Normal;
  if (splitSheets && parameters.SheetGapRatio > 0.0)
  {
    // A single noisy sheet has no gap; of two, the near one is fitted alone.
    thread_local std::vector<double> heights;
    const double cut = NearSheetCut(px, n, neighbors, source, parameters, noise, heights);
    if (cut > 0.0)
    {
      // Exactly the heights below the jump, in the spread's order.
      std::vector<std::uint32_t> near;
      for (std::size_t t = 0; t < m; ++t)
      {
        if (heights[t] < cut)
        {
          near.push_back(neighbors[t]);
        }
      }
      return FitAndProject(x, near, source, radius, parameters, false);
    }
  }
  const Eigen::Vector3d& e1 = plane.Major;
  const Eigen::Vector3d e2 = n.cross(e1);
  const Eigen::Vector3d q = px - (n.dot(px - plane.Centroid)) * n;
  Eigen::Vector3d normal = n;
  Eigen::Vector3d result = q;
  fit.Degree = 1;
  const bool quadratic = parameters.PolynomialDegree >= 2 &&
    m >= static_cast<std::size_t>(std::max(6, parameters.MinimumPointsQuadratic));
  // (u, v) are scaled by the spread's extent so that they lie in about [-1, 1]
  // and the normal equations stay well conditioned; the fit itself does not
  // depend on the scale.
  double scale = radius;
  if (quadratic && !(scale > 0.0))
  {
    for (std::uint32_t j : neighbors)
    {
      const Vec3& y = source[j];
      const Eigen::Vector3d d = Eigen::Vector3d(y[0], y[1], y[2]) - q;
      scale = std::max(scale, (d - d.dot(n) * n).norm());
    }
  }
  if (quadratic && scale > 0.0)
  {
    FitHeightQuadratic(px, q, n, e1, e2, scale, neighbors, source, weight, fit, result, normal);
  }
  if (!result.allFinite() || !normal.allFinite())
  {
    fit.Degree = 0;
    return fit;
  }
  fit.Position = { result(0), result(1), result(2) };
  fit.Normal = { normal(0), normal(1), normal(2) };
  return fit;
}
} // namespace dmls
