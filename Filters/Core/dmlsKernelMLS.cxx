// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsKernelMLS.h"

#include "dmlsBigBallClassifier.h"
#include "dmlsKdTree.h"
#include "dmlsParallel.h"
#include "dmlsSelection.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numeric>
#include <queue>
#include <string>

namespace dmls
{
namespace
{
struct Fit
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

/**
 * Plane + height-polynomial fit to `neighbors` (positions in `source`), projecting x.
 * With equal weights the plane is the exact minimiser of the MLS plane energy,
 * so no non-linear iteration is needed.
 */
Fit FitAndProject(const Vec3& x,
  const std::vector<std::uint32_t>& neighbors,
  const std::vector<Vec3>& source,
  double radius,
  const MlsParameters& parameters,
  bool splitSheets = true,
  double noise = 0.0)
{
  Fit fit;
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
    return fit;
  }
  const Eigen::Vector3d mean = first / totalWeight;
  const Eigen::Vector3d centroid = px + mean;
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
    return fit; // collinear spread, or no dominant plane
  }
  const Eigen::Vector3d n = eigen.eigenvectors().col(0);
  if (splitSheets && parameters.SheetGapRatio > 0.0)
  {
    // Two sheets in one spread (the faces of a thin part): heights over the
    // plane through x fall into two groups with a gap between them; fit the
    // near group alone. A single noisy sheet has no such gap.
    thread_local std::vector<double> heights, sorted;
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
  const Eigen::Vector3d e1 = eigen.eigenvectors().col(2);
  const Eigen::Vector3d e2 = n.cross(e1);
  const Eigen::Vector3d q = px - (n.dot(px - centroid)) * n;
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
        result = q + c(0) * n;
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
  if (!result.allFinite() || !normal.allFinite())
  {
    fit.Degree = 0;
    return fit;
  }
  fit.Position = { result(0), result(1), result(2) };
  fit.Normal = { normal(0), normal(1), normal(2) };
  return fit;
}

/**
 * Consistent outward orientation. Signs are propagated along a spanning tree of
 * the k-nearest-neighbour graph that prefers the most parallel normals (Hoppe
 * et al. 1992), then each piece of the tree takes the side that most of its
 * inside directions agree with. Mislabelled balls thus cannot flip a patch on
 * their own; only the majority of a piece decides its side. `tree` holds
 * `nodePositions`, the positions of `nodes`; returns per node whether its
 * normal was flipped.
 */
std::vector<std::uint8_t> OrientAlongSpanningTree(const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& nodePositions,
  const KdTree& tree,
  std::vector<Vec3>& normals,
  const std::vector<Vec3>& inside,
  int threads)
{
  const std::size_t m = nodes.size();
  std::vector<std::uint8_t> flipped(m, 0);
  if (m < 2)
  {
    return flipped;
  }
  constexpr std::size_t neighborCount = 8;
  const std::size_t k = std::min(neighborCount, m - 1);
  std::vector<std::uint32_t> nearest(m * k);
  ParallelFor(m,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> found;
      double reach = 0.0;
      for (std::size_t a = begin; a < end; ++a)
      {
        tree.KNearestNear(nodePositions[a], k, found, static_cast<std::int64_t>(a), reach);
        for (std::size_t t = 0; t < k; ++t)
        {
          nearest[a * k + t] = t < found.size() ? found[t].second : static_cast<std::uint32_t>(a);
        }
      }
    },
    {});
  // Maximum spanning forest of the k-nearest graph weighted by |cos| between
  // normals (Kruskal). Edges are ordered by weight, ties by their ends, so the
  // forest does not depend on the thread count.
  struct Edge
  {
    double Weight;
    std::uint32_t A, B;
  };
  auto isNeighbor = [&](std::size_t of, std::size_t other)
  {
    const auto begin = nearest.begin() + static_cast<std::ptrdiff_t>(of * k);
    return std::find(begin, begin + static_cast<std::ptrdiff_t>(k), other) !=
      begin + static_cast<std::ptrdiff_t>(k);
  };
  auto heavier = [](const Edge& x, const Edge& y)
  {
    if (x.Weight != y.Weight)
    {
      return x.Weight > y.Weight;
    }
    return x.A != y.A ? x.A < y.A : x.B < y.B;
  };
  // Heaviest first: a radix sort on the leading 32 bits of the weights (in
  // [0, 1], where larger doubles have larger bit patterns), then each run of
  // equal leading bits by the full order. The same sequence as std::sort
  // with `heavier`, without its comparisons of random weights, whose
  // branches mispredict.
  auto sortHeaviestFirst = [&heavier](std::vector<Edge>& edges)
  {
    auto key = [](const Edge& edge)
    {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &edge.Weight, sizeof bits);
      return ~static_cast<std::uint32_t>(bits >> 32); // descending
    };
    std::vector<Edge> buffer(edges.size());
    for (int shift = 0; shift < 32; shift += 8)
    {
      std::array<std::size_t, 257> start{};
      for (const Edge& edge : edges)
      {
        ++start[((key(edge) >> shift) & 0xff) + 1];
      }
      if (std::find(start.begin() + 1, start.end(), edges.size()) != start.end())
      {
        continue; // one byte value for all: the pass would not move anything
      }
      std::partial_sum(start.begin(), start.end(), start.begin());
      for (const Edge& edge : edges)
      {
        buffer[start[(key(edge) >> shift) & 0xff]++] = edge;
      }
      edges.swap(buffer);
    }
    for (std::size_t first = 0; first < edges.size();)
    {
      std::size_t last = first + 1;
      while (last < edges.size() && key(edges[last]) == key(edges[first]))
      {
        ++last;
      }
      if (last - first > 1)
      {
        std::sort(edges.begin() + static_cast<std::ptrdiff_t>(first),
          edges.begin() + static_cast<std::ptrdiff_t>(last),
          heavier);
      }
      first = last;
    }
  };
  // Each thread gathers and sorts the edges of its own nodes; Kruskal below
  // merges the sorted runs as it goes. The order is total, so the merged
  // sequence is the same whatever the thread count.
  const std::size_t runs = std::max<std::size_t>(
    1, std::min<std::size_t>(static_cast<std::size_t>(ResolveThreadCount(threads)), m / 65536));
  std::vector<std::vector<Edge>> runEdges(runs);
  ParallelRuns(runs,
    [&](std::size_t r)
    {
      std::vector<Edge>& own = runEdges[r];
      own.reserve((m * (r + 1) / runs - m * r / runs) * k);
      for (std::size_t a = m * r / runs; a < m * (r + 1) / runs; ++a)
      {
        const Vec3& na = normals[nodes[a]];
        for (std::size_t t = 0; t < k; ++t)
        {
          const std::uint32_t b = nearest[a * k + t];
          // A pair that are each other's neighbours enters once, from its lower end.
          if (b != a && (b > a || !isNeighbor(b, a)))
          {
            own.push_back({ std::abs(Dot(na, normals[nodes[b]])),
              static_cast<std::uint32_t>(std::min<std::size_t>(a, b)),
              static_cast<std::uint32_t>(std::max<std::size_t>(a, b)) });
          }
        }
      }
      sortHeaviestFirst(own);
    });
  std::vector<std::size_t> runNext(runs, 0);
  // The heaviest edge not yet taken from any run, or null when all are taken.
  auto nextEdge = [&]() -> const Edge*
  {
    std::size_t best = runs;
    for (std::size_t r = 0; r < runs; ++r)
    {
      if (runNext[r] < runEdges[r].size() &&
        (best == runs || heavier(runEdges[r][runNext[r]], runEdges[best][runNext[best]])))
      {
        best = r;
      }
    }
    return best == runs ? nullptr : &runEdges[best][runNext[best]++];
  };
  std::vector<std::uint32_t> forest(m), pieceOf(m);
  std::iota(forest.begin(), forest.end(), 0u);
  std::iota(pieceOf.begin(), pieceOf.end(), 0u);
  auto find = [](std::vector<std::uint32_t>& parent, std::uint32_t x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  // The tree is cut into pieces where it has to cross a bend (sharp edges, thin
  // parts, unreliable normals): each piece is voted on separately, so a wrong
  // sign cannot travel far. Measured: lower cuts flip more normals (README).
  constexpr double cut = 0.95;
  std::vector<std::size_t> treeOffset(m + 1, 0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> treeEdges;
  treeEdges.reserve(m);
  for (const Edge* edge = nextEdge(); edge; edge = nextEdge())
  {
    const std::uint32_t ra = find(forest, edge->A), rb = find(forest, edge->B);
    if (ra == rb)
    {
      continue;
    }
    forest[std::max(ra, rb)] = std::min(ra, rb);
    treeEdges.emplace_back(edge->A, edge->B);
    const bool spanning = treeEdges.size() + 1 == m; // the lighter edges add nothing
    ++treeOffset[edge->A + 1];
    ++treeOffset[edge->B + 1];
    if (edge->Weight >= cut)
    {
      const std::uint32_t pa = find(pieceOf, edge->A), pb = find(pieceOf, edge->B);
      pieceOf[std::max(pa, pb)] = std::min(pa, pb);
    }
    if (spanning)
    {
      break;
    }
  }
  std::vector<std::vector<Edge>>().swap(runEdges);
  for (std::size_t a = 0; a < m; ++a)
  {
    treeOffset[a + 1] += treeOffset[a];
  }
  std::vector<std::uint32_t> treeAdjacent(treeOffset[m]);
  {
    std::vector<std::size_t> fill(treeOffset.begin(), treeOffset.end() - 1);
    for (const auto& te : treeEdges)
    {
      treeAdjacent[fill[te.first]++] = te.second;
      treeAdjacent[fill[te.second]++] = te.first;
    }
  }
  // Signs along the tree from the lowest index of each tree; pieces numbered.
  std::vector<std::int8_t> sign(m, 0);
  std::vector<std::uint32_t> piece(m, 0), pieceNumber(m, std::numeric_limits<std::uint32_t>::max());
  std::uint32_t pieces = 0;
  std::vector<std::uint32_t> stack;
  for (std::uint32_t root = 0; root < m; ++root)
  {
    if (sign[root] != 0)
    {
      continue;
    }
    sign[root] = 1;
    stack.push_back(root);
    while (!stack.empty())
    {
      const std::uint32_t from = stack.back();
      stack.pop_back();
      for (std::size_t e = treeOffset[from]; e < treeOffset[from + 1]; ++e)
      {
        const std::uint32_t to = treeAdjacent[e];
        if (sign[to] == 0)
        {
          const bool agree = Dot(normals[nodes[from]], normals[nodes[to]]) >= 0.0;
          sign[to] = static_cast<std::int8_t>(agree ? sign[from] : -sign[from]);
          stack.push_back(to);
        }
      }
    }
  }
  for (std::uint32_t a = 0; a < m; ++a)
  {
    std::uint32_t& number = pieceNumber[find(pieceOf, a)];
    if (number == std::numeric_limits<std::uint32_t>::max())
    {
      number = pieces++;
    }
    piece[a] = number;
  }
  std::vector<double> vote(pieces, 0.0);
  for (std::size_t a = 0; a < m; ++a)
  {
    vote[piece[a]] += sign[a] * Dot(normals[nodes[a]], inside[nodes[a]]);
  }
  for (std::size_t a = 0; a < m; ++a)
  {
    // Normals must point away from the inside: a piece voting "inward" flips.
    if ((sign[a] < 0) != (vote[piece[a]] > 0.0))
    {
      normals[nodes[a]] = -1.0 * normals[nodes[a]];
      flipped[a] = 1;
    }
  }
  return flipped;
}

/**
 * Points floating off a sheet of the smoothed surface. Each point with a normal
 * looks along it, within its spread radius sideways: the points of its own
 * sheet (within the noise, facing the same way) are vouched for; points a few
 * noise widths off the fitted quadratic that do not face back at it (a sheet
 * facing back is the other side of a thin part) are voted against when there
 * are fewer of them than of the sheet. A point voted against more often than
 * vouched for is dropped: a clustered group pushed off the surface, whose
 * spreads are too thick to give a plane, a ghost layer, a stray outlier.
 * `noise[i]` is the robust scale of how far the spread of point i moved.
 */
std::vector<std::uint8_t> FindFloatingPoints(const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& nodePositions,
  const KdTree& tree,
  const std::vector<Vec3>& normals,
  const std::vector<std::array<double, 6>>& hessians,
  const std::vector<double>& noise,
  const std::vector<double>& reach,
  int threads,
  const ProgressCallback& progress)
{
  const std::size_t m = nodes.size();
  // Integer counts: the sums do not depend on the order the threads add them.
  std::vector<std::atomic<std::uint32_t>> vouched(m), against(m);
  ParallelFor(
    m,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<KdTree::Index> hits;
      std::vector<std::uint32_t> own, above, below;
      for (std::size_t a = begin; a < end; ++a)
      {
        const std::uint32_t i = nodes[a];
        const Vec3& na = normals[i];
        const std::array<double, 6>& hh = hessians[i];
        const double lateral = reach[i];
        const double gap = 2.5 * noise[i];
        const double height = std::min(12.0 * noise[i], 4.0 * lateral);
        if (!(lateral > 0.0) || !(height > gap))
        {
          continue;
        }
        tree.WithinRadius(nodePositions[a], std::sqrt(lateral * lateral + height * height), hits);
        own.clear();
        above.clear();
        below.clear();
        for (KdTree::Index h : hits)
        {
          const std::uint32_t j = nodes[h];
          const Vec3 d = nodePositions[h] - nodePositions[a];
          const Vec3 t = d - Dot(d, na) * na;
          if (Dot(t, t) > lateral * lateral)
          {
            continue;
          }
          // Height above the fitted quadratic: the sheet's own bending is no gap.
          const double bend = 0.5 *
            (hh[0] * t[0] * t[0] + hh[3] * t[1] * t[1] + hh[5] * t[2] * t[2] +
              2.0 * (hh[1] * t[0] * t[1] + hh[2] * t[0] * t[2] + hh[4] * t[1] * t[2]));
          const double along = Dot(d, na) - bend;
          const double facing = Dot(normals[j], na);
          const double off = std::abs(along);
          if (off <= 0.8 * gap && facing > 0.8)
          {
            own.push_back(static_cast<std::uint32_t>(h));
          }
          else if (off > gap && off <= height && facing > -0.5)
          {
            (along > 0.0 ? above : below).push_back(static_cast<std::uint32_t>(h));
          }
        }
        for (std::uint32_t h : own)
        {
          vouched[h].fetch_add(1, std::memory_order_relaxed);
        }
        for (const std::vector<std::uint32_t>* side : { &above, &below })
        {
          if (5 * side->size() < 4 * own.size())
          {
            for (std::uint32_t h : *side)
            {
              against[h].fetch_add(1, std::memory_order_relaxed);
            }
          }
        }
      }
    },
    progress);
  std::vector<std::uint8_t> floating(m, 0);
  for (std::size_t a = 0; a < m; ++a)
  {
    const std::uint32_t no = against[a].load();
    floating[a] = no >= 3 && no > vouched[a].load();
  }
  return floating;
}

/**
 * How far each kept point moved, and per kept point 1.4826 x the median of
 * that over its spread: a robust scale of the noise where it lies.
 */
void MeasureMovement(const std::vector<Vec3>& points,
  const std::vector<Vec3>& smoothed,
  const std::vector<std::uint32_t>& keptIndices,
  const std::vector<std::vector<std::uint32_t>>& spreads,
  int threads,
  std::vector<double>& displacement,
  std::vector<double>& spreadMovement)
{
  displacement.assign(points.size(), 0.0);
  spreadMovement.assign(points.size(), 0.0);
  for (std::uint32_t i : keptIndices)
  {
    displacement[i] = Distance(points[i], smoothed[i]);
  }
  ParallelFor(keptIndices.size(),
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<double> moved;
      for (std::size_t k = begin; k < end; ++k)
      {
        moved.clear();
        for (std::uint32_t j : spreads[k])
        {
          moved.push_back(displacement[j]);
        }
        spreadMovement[keptIndices[k]] = 1.4826 * Median(moved);
      }
    },
    {});
}

std::string FormatPercent(double share)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.2g %%", 100.0 * share);
  return text;
}

double BoxDiagonal(const std::vector<Vec3>& points)
{
  Vec3 low = points.front(), high = points.front();
  for (const Vec3& p : points)
  {
    for (int a = 0; a < 3; ++a)
    {
      low[a] = std::min(low[a], p[a]);
      high[a] = std::max(high[a], p[a]);
    }
  }
  return Distance(low, high);
}

/**
 * Share of the oriented points that have an oppositely facing point of the
 * smoothed surface closer than twice their noise: there the noise exceeds the
 * feature (the two sides of a part thinner than the noise, or a body smaller
 * than it) and the smoothing cannot resolve it. The noise of a point is the
 * robust scale of how far its 32 nearest oriented points moved. Between 5,000
 * and 10,000 evenly strided points are probed: the share is known to about a
 * percent, at a small cost.
 */
UnresolvedNoise MeasureUnresolvedNoise(const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& nodePositions,
  const KdTree& tree,
  const std::vector<Vec3>& normals,
  const std::vector<Vec3>& inputPositions,
  int threads)
{
  UnresolvedNoise measured;
  const std::size_t m = nodes.size();
  constexpr std::size_t neighborCount = 32;
  if (m <= neighborCount)
  {
    return measured;
  }
  const std::size_t stride = std::max<std::size_t>(1, m / 5000);
  const std::size_t probes = (m + stride - 1) / stride;
  std::vector<std::uint8_t> unresolved(probes, 0);
  std::vector<double> noise(probes, 0.0);
  ParallelFor(probes,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> nearest;
      std::vector<KdTree::Index> within;
      std::vector<double> moved;
      for (std::size_t p = begin; p < end; ++p)
      {
        const std::size_t a = p * stride;
        const Vec3& normal = normals[nodes[a]];
        tree.KNearest(nodePositions[a], neighborCount, nearest);
        moved.clear();
        for (const auto& hit : nearest)
        {
          const std::uint32_t j = nodes[hit.second];
          moved.push_back(Distance(inputPositions[j], nodePositions[hit.second]));
        }
        noise[p] = 1.4826 * Median(moved);
        const double reach = 2.0 * noise[p];
        // The other side of a thin part lies behind the point, mostly along
        // the normal, and faces back; a flipped neighbour on the same sheet
        // lies beside it.
        auto facesBack = [&](KdTree::Index b)
        {
          const Vec3 offset = nodePositions[b] - nodePositions[a];
          return Dot(normals[nodes[b]], normal) < -0.5 && -Dot(offset, normal) > 0.5 * Norm(offset);
        };
        bool found = false;
        for (const auto& hit : nearest)
        {
          if (hit.first < reach * reach && facesBack(hit.second))
          {
            found = true;
            break;
          }
        }
        if (!found && !nearest.empty() && nearest.back().first < reach * reach)
        {
          tree.WithinRadius(nodePositions[a], reach, within);
          found = std::any_of(within.begin(), within.end(), facesBack);
        }
        unresolved[p] = found ? 1 : 0;
      }
    },
    {});
  std::size_t count = 0;
  for (std::uint8_t u : unresolved)
  {
    count += u;
  }
  measured.Share = static_cast<double>(count) / static_cast<double>(probes);
  measured.Noise = Median(noise);
  return measured;
}

constexpr double Pi = 3.14159265358979323846;

} // namespace

NoiseEstimate EstimateNoise(const std::vector<Vec3>& points, int threads)
{
  constexpr std::size_t fitNeighbors = 128;
  constexpr std::size_t sampleCount = 4096;
  // Fewer nearest follow a curved surface better, but a ball not much wider
  // than the noise holds mostly points at its centre's own height and reads
  // too little: the local estimate takes the fewest whose ball reaches
  // reachNoiseWidths of their own estimate, else all fitNeighbors.
  constexpr std::array<std::size_t, 5> localSizes{ 24, 32, 48, 64, 96 };
  constexpr double reachNoiseWidths = 5.0;
  NoiseEstimate estimate;
  if (points.size() <= fitNeighbors)
  {
    return estimate;
  }
  const KdTree tree(points, threads);
  // In Z-order (as PrepareCloud numbers them) a fixed stride spreads the
  // sample over the whole surface; in any order it stays deterministic.
  const std::size_t stride = std::max<std::size_t>(1, points.size() / sampleCount);
  const std::size_t count = (points.size() + stride - 1) / stride;
  std::vector<std::uint32_t> nearestIds(count * fitNeighbors, 0);
  std::vector<double> reaches(count * localSizes.size(), 0.0), spacings(count, 0.0);
  ParallelFor(count,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> nearest;
      for (std::size_t t = begin; t < end; ++t)
      {
        // More than 128 points, so the query always finds 128.
        tree.KNearest(points[t * stride], fitNeighbors, nearest);
        for (std::size_t h = 0; h < fitNeighbors; ++h)
        {
          nearestIds[t * fitNeighbors + h] = nearest[h].second;
        }
        for (std::size_t j = 0; j < localSizes.size(); ++j)
        {
          reaches[t * localSizes.size() + j] = std::sqrt(nearest[localSizes[j] - 1].first);
        }
        // Spacing over the surface: the k nearest cover a disc of radius r_k.
        spacings[t] = std::sqrt(nearest.back().first * Pi / static_cast<double>(fitNeighbors));
      }
    },
    {});
  MlsParameters plain; // box kernel, quadratic
  plain.Threads = threads;
  // Median RMS residual of the fits to each sample point's `size` nearest.
  auto medianResidual = [&](std::size_t size)
  {
    std::vector<double> residuals(count, -1.0);
    ParallelFor(count,
      threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<std::uint32_t> neighbors;
        for (std::size_t t = begin; t < end; ++t)
        {
          neighbors.assign(nearestIds.begin() + static_cast<std::ptrdiff_t>(t * fitNeighbors),
            nearestIds.begin() + static_cast<std::ptrdiff_t>(t * fitNeighbors + size));
          residuals[t] =
            FitAndProject(points[t * stride], neighbors, points, 0.0, plain, false).Residual;
        }
      },
      {});
    residuals.erase(
      std::remove_if(residuals.begin(), residuals.end(), [](double r) { return r < 0.0; }),
      residuals.end());
    return Median(residuals);
  };
  const double spacing = Median(spacings);
  const double noise = medianResidual(fitNeighbors);
  if (!(noise > 0.0) || !(spacing > 0.0))
  {
    return estimate;
  }
  estimate.Noise = noise;
  estimate.Spacing = spacing;
  estimate.LocalNoise = noise;
  for (std::size_t j = 0; j < localSizes.size(); ++j)
  {
    const double local = medianResidual(localSizes[j]);
    std::vector<double> reach(count);
    for (std::size_t t = 0; t < count; ++t)
    {
      reach[t] = reaches[t * localSizes.size() + j];
    }
    if (Median(reach) >= reachNoiseWidths * local)
    {
      estimate.LocalNoise = local;
      break;
    }
  }
  return estimate;
}

void MlsParameters::Validate() const
{
  if (this->PolynomialDegree < 0 || this->PolynomialDegree > 2)
  {
    throw InvalidParameterError("PolynomialDegree must be 0, 1 or 2");
  }
  if (this->Passes < 1 || this->Passes > 100)
  {
    throw InvalidParameterError("Passes must lie in [1, 100]");
  }
  if (this->MinimumPointsPlane < 3 || this->MinimumPointsQuadratic < 6)
  {
    throw InvalidParameterError("MinimumPointsPlane must be >= 3 and MinimumPointsQuadratic >= 6");
  }
  if (!(this->RadiusClamp >= 0.0) || !std::isfinite(this->RadiusClamp) ||
    (this->RadiusClamp > 0.0 && this->RadiusClamp < 1.0))
  {
    throw InvalidParameterError("RadiusClamp must be 0 (off) or a finite number >= 1");
  }
  if (!(this->SpreadScale >= 0.25 && this->SpreadScale <= 10.0))
  {
    throw InvalidParameterError("SpreadScale must lie in [0.25, 10]");
  }
  if (!(this->SheetGapRatio == 0.0 || this->SheetGapRatio > 1.0) ||
    !std::isfinite(this->SheetGapRatio))
  {
    throw InvalidParameterError("SheetGapRatio must be 0 (off) or a finite number > 1");
  }
  if (!(this->SheetGapNoiseWidths >= 0.0 && this->SheetGapNoiseWidths <= 100.0))
  {
    throw InvalidParameterError("SheetGapNoiseWidths must lie in [0, 100]");
  }
  if (!(this->MaximumResidualNoiseWidths >= 0.0 && this->MaximumResidualNoiseWidths <= 100.0))
  {
    throw InvalidParameterError("MaximumResidualNoiseWidths must lie in [0, 100]");
  }
  if (!(this->MaximumMoveNoiseWidths >= 0.0 && this->MaximumMoveNoiseWidths <= 100.0))
  {
    throw InvalidParameterError("MaximumMoveNoiseWidths must lie in [0, 100]");
  }
  if (this->OverSurfaceVotes < 0 || this->OverSurfaceVotes > OverSurfaceNeighbors)
  {
    throw InvalidParameterError("OverSurfaceVotes must lie in [0, 16]");
  }
  if (this->LayerProbeVotes < 0 || this->LayerProbeVotes > 64)
  {
    throw InvalidParameterError("LayerProbeVotes must lie in [0, 64]");
  }
  if (!(this->KeepNoiseWidths >= 0.0 && this->KeepNoiseWidths <= 100.0))
  {
    throw InvalidParameterError("KeepNoiseWidths must lie in [0, 100]");
  }
  if (!(this->SpreadSizeNoiseFactor >= 0.0 && this->SpreadSizeNoiseFactor <= 1.0e6))
  {
    throw InvalidParameterError("SpreadSizeNoiseFactor must lie in [0, 1000000]");
  }
  if (!(this->SameSideTolerance >= 0.0) || !std::isfinite(this->SameSideTolerance))
  {
    throw InvalidParameterError("SameSideTolerance must be a finite number >= 0");
  }
  if (!(this->ResidualThreshold >= 0.0) || !std::isfinite(this->ResidualThreshold))
  {
    throw InvalidParameterError("ResidualThreshold must be a finite number >= 0");
  }
  if (!(this->KnownNoise.Noise >= 0.0) || !std::isfinite(this->KnownNoise.Noise) ||
    !(this->KnownNoise.Spacing >= 0.0) || !std::isfinite(this->KnownNoise.Spacing) ||
    !(this->KnownNoise.LocalNoise >= 0.0) || !std::isfinite(this->KnownNoise.LocalNoise))
  {
    throw InvalidParameterError("KnownNoise must hold finite numbers >= 0");
  }
  if (this->MinimumSpreadSize != 0 &&
    (this->MinimumSpreadSize < 6 || this->MinimumSpreadSize > 1000000 ||
      (this->MaximumSpreadSize != 0 && this->MinimumSpreadSize > this->MaximumSpreadSize)))
  {
    throw InvalidParameterError(
      "MinimumSpreadSize must be 0 (off) or lie in [6, 1000000] and not exceed MaximumSpreadSize");
  }
  if (this->MaximumSpreadSize != 0 &&
    (this->MaximumSpreadSize < 6 || this->MaximumSpreadSize > 1000000))
  {
    throw InvalidParameterError("MaximumSpreadSize must be 0 (all) or lie in [6, 1000000]");
  }
}

MlsResult SmoothWithDelaunayKernel(const std::vector<Vec3>& points,
  const std::vector<std::array<std::uint32_t, 3>>& triangles,
  const std::vector<Vec3>& insideDirection,
  const MlsParameters& parameters,
  const ProgressCallback& progress,
  const std::vector<double>& cloudSpacing)
{
  parameters.Validate();
  const std::size_t n = points.size();
  MlsResult result;
  result.Positions = points;
  result.Normals.assign(n, Vec3{ 0.0, 0.0, 0.0 });
  result.SpreadRadius.assign(n, 0.0);
  result.SpreadSize.assign(n, 0);
  result.FitDegree.assign(n, 0);
  result.Kept.assign(n, 0);
  result.OnSurface.assign(n, 0);

  // 1-rings and spread radii of the surface vertices.
  std::vector<std::vector<std::uint32_t>> ring(n);
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ring[t[k]].push_back(t[(k + 1) % 3]);
      ring[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  std::vector<std::uint32_t> surfaceVertices;
  for (std::uint32_t v = 0; v < n; ++v)
  {
    auto& r = ring[v];
    if (r.empty())
    {
      continue;
    }
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    double farthest = 0.0;
    for (std::uint32_t w : r)
    {
      farthest = std::max(farthest, Distance(points[v], points[w]));
    }
    if (farthest > 0.0)
    {
      result.SpreadRadius[v] = farthest;
      result.OnSurface[v] = 1;
      surfaceVertices.push_back(v);
    }
  }
  if (surfaceVertices.empty())
  {
    result.Warnings.push_back("the preliminary surface has no edge: the points are left unchanged");
    return result;
  }
  if (parameters.RadiusClamp > 0.0)
  {
    std::vector<double> radii;
    for (std::uint32_t v : surfaceVertices)
    {
      radii.push_back(result.SpreadRadius[v]);
    }
    const double limit = parameters.RadiusClamp * Median(radii);
    for (std::uint32_t v : surfaceVertices)
    {
      result.SpreadRadius[v] = std::min(result.SpreadRadius[v], limit);
    }
  }

  // The cloud's noise sets the keep margin and the spread cap.
  NoiseEstimate noise;
  std::size_t cap = static_cast<std::size_t>(parameters.MaximumSpreadSize);
  const bool capFollowsNoise = cap > 0 && parameters.SpreadSizeNoiseFactor > 0.0;
  const bool residualTest = parameters.MaximumResidualNoiseWidths > 0.0 && parameters.Passes >= 2;
  if (capFollowsNoise || parameters.KeepNoiseWidths > 0.0 ||
    parameters.MaximumMoveNoiseWidths > 0.0 || residualTest ||
    (parameters.SheetGapRatio > 0.0 && parameters.SheetGapNoiseWidths > 0.0))
  {
    noise = parameters.KnownNoise.Noise > 0.0 ? parameters.KnownNoise
                                              : EstimateNoise(points, parameters.Threads);
    result.Noise = noise.Noise;
    result.LocalNoise = noise.LocalNoise;
    result.NoiseToSpacing = noise.Spacing > 0.0 ? noise.Noise / noise.Spacing : 0.0;
  }
  // A band a few spacings thick needs many points to average, a thin one is
  // smoothed best by few (measured in the README).
  if (capFollowsNoise)
  {
    const double wanted =
      std::round(parameters.SpreadSizeNoiseFactor * result.NoiseToSpacing * result.NoiseToSpacing);
    const double lowest = std::max(6, parameters.MinimumSpreadSize);
    cap = static_cast<std::size_t>(std::max(lowest, std::min(static_cast<double>(cap), wanted)));
  }
  result.SpreadCap = cap;
  // Where the noise is thick against the spacing, the band reaches beyond the
  // spread radius of its surface vertex; the margin keeps its tails.
  const double margin = parameters.KeepNoiseWidths * noise.Noise;
  auto keepRadius = [&](std::uint32_t v) { return std::max(result.SpreadRadius[v], margin); };

  // P': the points near the preliminary surface.
  std::vector<Vec3> surfacePoints;
  for (std::uint32_t v : surfaceVertices)
  {
    surfacePoints.push_back(points[v]);
  }
  const KdTree surfaceTree(surfacePoints, parameters.Threads);
  double largestRadius = 0.0;
  for (std::uint32_t v : surfaceVertices)
  {
    largestRadius = std::max(largestRadius, keepRadius(v));
  }
  std::vector<std::uint32_t> nearestSurface(n, 0);
  ParallelFor(
    n,
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<KdTree::Index> hits;
      std::vector<std::pair<double, KdTree::Index>> nearest;
      double reach = 0.0;
      for (std::size_t i = begin; i < end; ++i)
      {
        surfaceTree.KNearestNear(points[i], 1, nearest, -1, reach);
        const double d2 = nearest[0].first;
        nearestSurface[i] = surfaceVertices[nearest[0].second];
        const double r = keepRadius(nearestSurface[i]);
        if (result.OnSurface[i] || d2 <= r * r)
        {
          result.Kept[i] = 1;
        }
        else if (parameters.Keep == KeepRule::NearAnySurfaceVertex)
        {
          // Another surface vertex with a larger radius may still reach the
          // point; every such vertex lies within the largest radius.
          surfaceTree.WithinRadiusUnordered(points[i], largestRadius, hits);
          for (KdTree::Index h : hits)
          {
            const std::uint32_t v = surfaceVertices[h];
            const double rv = keepRadius(v);
            if (SquaredDistance(points[v], points[i]) <= rv * rv)
            {
              result.Kept[i] = 1;
              break;
            }
          }
        }
      }
    },
    SubRange(progress, 0.0, 0.2));
  std::vector<std::uint32_t> keptIndices;
  for (std::uint32_t i = 0; i < n; ++i)
  {
    if (result.Kept[i])
    {
      keptIndices.push_back(i);
    }
  }
  std::vector<Vec3> keptPoints;
  keptPoints.reserve(keptIndices.size());
  for (std::uint32_t i : keptIndices)
  {
    keptPoints.push_back(points[i]);
  }
  const KdTree keptTree(keptPoints, parameters.Threads);

  // Jacobi passes: every fit of a pass reads the positions of the previous one.
  std::vector<Vec3> current = points;
  std::vector<Vec3> next = points;
  std::vector<std::array<double, 6>> hessians(
    parameters.RemoveFloatingPoints ? n : 0, std::array<double, 6>{});
  std::vector<double> lastResidual(residualTest ? n : 0, -1.0);
  const double passShare = 0.6 / parameters.Passes;
  const bool sameSide = parameters.SameSideTolerance > 0.0;
  // Spreads (as indices into `points`), stored once and reused by every pass.
  std::vector<std::vector<std::uint32_t>> spreads(keptIndices.size());
  auto storeFit = [&](std::size_t k, const Fit& fit)
  {
    const std::uint32_t i = keptIndices[k];
    next[i] = fit.Position;
    result.Normals[i] = fit.Normal;
    result.FitDegree[i] = fit.Degree;
    if (residualTest)
    {
      lastResidual[i] = fit.Residual;
    }
    result.SpreadSize[i] = static_cast<std::int32_t>(spreads[k].size());
    if (!hessians.empty())
    {
      hessians[i] = fit.Hessian;
    }
  };
  // The first pass fits each spread as soon as it is gathered, while its
  // points are still in cache; it reads the input positions.
  auto firstPass = [&](std::size_t k, std::uint32_t i, std::uint32_t s)
  {
    storeFit(k,
      FitAndProject(
        points[i], spreads[k], points, result.SpreadRadius[s], parameters, true, noise.Noise));
  };
  ParallelFor(
    keptIndices.size(),
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<KdTree::Index> hits;
      std::vector<std::pair<double, KdTree::Index>> nearest;
      // Distance to the cap-th nearest point of the last crowded spread (0 = none).
      double lastReach = 0.0;
      for (std::size_t k = begin; k < end; ++k)
      {
        const std::uint32_t i = keptIndices[k];
        std::vector<std::uint32_t>& spread = spreads[k];
        if (result.OnSurface[i] && parameters.Spread == SpreadMode::OneRing)
        {
          spread.push_back(i);
          for (std::uint32_t w : ring[i])
          {
            if (result.Kept[w])
            {
              spread.push_back(w);
            }
          }
          std::sort(spread.begin(), spread.end());
          firstPass(k, i, i);
          continue;
        }
        const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
        const Vec3& center = parameters.Center == SpreadCenter::AtPoint ? points[i] : points[s];
        const double radius = parameters.SpreadScale * result.SpreadRadius[s];
        // The cap nearest of the ball (ties by index). Points are in Z-order,
        // so the last spread's reach is a close guess of this one's: a range
        // query to a little beyond it (grown until it holds the cap) and a
        // selection give the cap nearest exactly, at a fraction of a k-nearest
        // search's cost. The guess restarts with each parallel block, so the
        // order the query and the selection leave (that of the fit's sums)
        // does not depend on the thread count.
        auto takeNearest = [&]()
        {
          hits.clear();
          for (const auto& hit : nearest)
          {
            hits.push_back(hit.second);
          }
        };
        if (k % ParallelBlockSize == 0)
        {
          lastReach = 0.0;
        }
        double reach = cap > 0 && lastReach > 0.0 ? std::min(radius, 1.15 * lastReach) : radius;
        for (;;)
        {
          keptTree.WithinRadiusWithDistances(center, reach, nearest);
          if (cap == 0 || nearest.size() >= cap || reach >= radius)
          {
            break;
          }
          reach = std::min(radius, 1.5 * reach);
        }
        lastReach = 0.0;
        if (cap > 0 && nearest.size() > cap)
        {
          lastReach = std::sqrt(KeepNearest(nearest, cap, reach * reach));
        }
        takeNearest();
        const auto floorSize = static_cast<std::size_t>(parameters.MinimumSpreadSize);
        if (hits.size() < floorSize)
        {
          // Where the surface's edges are short (low noise) the ball holds a
          // handful of points, which a quadratic nearly interpolates.
          keptTree.KNearest(center, floorSize, nearest);
          takeNearest();
        }
        spread.reserve(hits.size());
        for (KdTree::Index h : hits)
        {
          spread.push_back(keptIndices[h]);
        }
        firstPass(k, i, s);
      }
    },
    SubRange(progress, 0.2, 0.3 + passShare));
  current.swap(next);

  std::vector<Vec3> previousNormals;
  std::vector<double> movedSoFar;
  for (int pass = 1; pass < parameters.Passes; ++pass)
  {
    if (sameSide)
    {
      previousNormals = result.Normals;
      movedSoFar.assign(n, 0.0);
      for (std::uint32_t i : keptIndices)
      {
        movedSoFar[i] = Distance(current[i], points[i]);
      }
    }
    ParallelFor(
      keptIndices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<std::uint32_t> sameSideSpread;
        std::vector<double> moved, heights;
        for (std::size_t k = begin; k < end; ++k)
        {
          const std::uint32_t i = keptIndices[k];
          const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
          const std::vector<std::uint32_t>* spread = &spreads[k];
          if (sameSide)
          {
            // Points whose tangent plane of the last pass passes far from
            // this point lie across a thin part or a sharp edge: leave them out.
            // Heights of this point over the spread's last tangent planes; -1
            // for a point without a normal, which always stays.
            moved.clear();
            heights.clear();
            double farthest = 0.0;
            for (std::uint32_t j : spreads[k])
            {
              moved.push_back(movedSoFar[j]);
              const Vec3& nj = previousNormals[j];
              heights.push_back(
                Dot(nj, nj) < 0.5 ? -1.0 : std::abs(Dot(nj, current[i] - current[j])));
              farthest = std::max(farthest, heights.back());
            }
            // The tolerance is scale x the median movement. When at least the
            // upper half of the movements reach the farthest plane, so does
            // the median and every point stays (away from bends and thin
            // parts, most spreads): no selection is needed.
            const double scale = parameters.SameSideTolerance * 1.4826;
            const auto reaching = static_cast<std::size_t>(std::count_if(
              moved.begin(), moved.end(), [&](double m) { return scale * m >= farthest; }));
            if (reaching < moved.size() - moved.size() / 2)
            {
              const double tolerance = scale * Median(moved);
              sameSideSpread.clear();
              for (std::size_t t = 0; t < heights.size(); ++t)
              {
                if (heights[t] < 0.0 || heights[t] <= tolerance)
                {
                  sameSideSpread.push_back(spreads[k][t]);
                }
              }
              if (sameSideSpread.size() >=
                  static_cast<std::size_t>(parameters.MinimumPointsQuadratic) &&
                2 * sameSideSpread.size() >= spreads[k].size())
              {
                spread = &sameSideSpread;
              }
            }
          }
          storeFit(k,
            FitAndProject(
              current[i], *spread, current, result.SpreadRadius[s], parameters, true, noise.Noise));
        }
      },
      SubRange(progress, 0.3 + pass * passShare, 0.3 + (pass + 1) * passShare));
    current.swap(next);
  }

  std::vector<double> displacement, spreadMovement;
  if (parameters.ResidualThreshold > 0.0 || parameters.RemoveFloatingPoints)
  {
    MeasureMovement(
      points, current, keptIndices, spreads, parameters.Threads, displacement, spreadMovement);
  }
  // Outlier tests against the fits, each off at 0.
  const bool noiseKnown = noise.Noise > 0.0;
  const double residualLimit = parameters.MaximumResidualNoiseWidths * noise.Noise;
  const double moveLimit = parameters.MaximumMoveNoiseWidths * noise.Noise;
  // The over-surface test asks many vertices, so it can measure against the
  // smaller local noise: where 128 points span curvature (dragon, 20K points at
  // 0.25 % noise, reads 2.3 times the noise, the local estimate 1.0), a layer
  // 5-10 noise widths off hides under the larger one.
  const double overSurfaceLimit =
    parameters.MaximumMoveNoiseWidths * (noise.LocalNoise > 0.0 ? noise.LocalNoise : noise.Noise);
  std::vector<Vec3> inside(insideDirection.empty() ? 0 : n, Vec3{ 0.0, 0.0, 0.0 });
  if (!insideDirection.empty())
  {
    for (std::uint32_t i : keptIndices)
    {
      const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
      inside[i] = Norm(insideDirection[i]) > 0.0 ? insideDirection[i] : insideDirection[s];
    }
  }
  auto hasNormal = [&](std::uint32_t v) { return Dot(result.Normals[v], result.Normals[v]) > 0.5; };
  // The graph the orientation runs on: the kept points with a fitted normal,
  // at their smoothed positions.
  auto gatherNodes = [&](std::vector<std::uint32_t>& nodes, std::vector<Vec3>& nodePositions)
  {
    for (std::uint32_t i : keptIndices)
    {
      if (result.Kept[i] && hasNormal(i))
      {
        nodes.push_back(i);
        nodePositions.push_back(current[i]);
      }
    }
  };
  // The over-surface test and the layer probe need the sides, so the normals
  // are oriented before the tests, among every kept point, and stay so.
  bool sideTests = (parameters.OverSurfaceVotes > 0 || parameters.LayerProbeVotes > 0) &&
    parameters.MaximumMoveNoiseWidths > 0.0 && noiseKnown && !insideDirection.empty();
  std::vector<std::uint8_t> flippedEarly;
  if (sideTests)
  {
    std::vector<std::uint32_t> nodes;
    std::vector<Vec3> nodePositions;
    gatherNodes(nodes, nodePositions);
    const KdTree nodeTree(nodePositions, parameters.Threads);
    const std::vector<std::uint8_t> flipped = OrientAlongSpanningTree(
      nodes, nodePositions, nodeTree, result.Normals, inside, parameters.Threads);
    flippedEarly.assign(n, 0);
    for (std::size_t a = 0; a < nodes.size(); ++a)
    {
      flippedEarly[nodes[a]] = flipped[a];
    }
    // Where the noise hides the sides (a blob, a needle), outside means nothing.
    result.Unresolved = MeasureUnresolvedNoise(
      nodes, nodePositions, nodeTree, result.Normals, points, parameters.Threads);
    sideTests = result.Unresolved.Share <= UnresolvedNoise::WarningShare;
  }
  const bool orientedEarly = !flippedEarly.empty();
  const bool overSurfaceTest = sideTests && parameters.OverSurfaceVotes > 0;
  const bool layerProbe = sideTests && parameters.LayerProbeVotes > 0;
  if (progress && !progress(0.9))
  {
    throw AbortedError();
  }
  // Each surface vertex's nearest surface vertices, found once: those of a
  // point's nearest surface vertex screen it at a query per vertex, not per point.
  const std::size_t askedVertices = std::min<std::size_t>(
    static_cast<std::size_t>(MlsParameters::OverSurfaceNeighbors), surfaceVertices.size() - 1);
  std::vector<std::uint32_t> vertexNeighbors, surfaceIndex;
  if (overSurfaceTest)
  {
    surfaceIndex.assign(n, 0);
    for (std::size_t a = 0; a < surfaceVertices.size(); ++a)
    {
      surfaceIndex[surfaceVertices[a]] = static_cast<std::uint32_t>(a);
    }
    vertexNeighbors.assign(surfaceVertices.size() * askedVertices, 0);
    ParallelFor(surfaceVertices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<std::pair<double, KdTree::Index>> found;
        double reach = 0.0;
        for (std::size_t a = begin; a < end; ++a)
        {
          surfaceTree.KNearestNear(
            surfacePoints[a], askedVertices, found, static_cast<std::int64_t>(a), reach);
          for (std::size_t t = 0; t < askedVertices; ++t)
          {
            vertexNeighbors[a * askedVertices + t] =
              surfaceVertices[t < found.size() ? found[t].second : a];
          }
        }
      },
      {});
  }
  // Over the surface: outside the tangent planes of many surface vertices
  // near it. Its input position lies between one and
  // OverSurfaceHeightRange times the limit out, each vertex seeing it more
  // above than beside it (a plane's sag over a curved surface grows sideways,
  // a floating point's height does not); its smoothed position still lies
  // half the limit out, since the fit pulls a layer toward the sheet beneath.
  // sideOf is +1 when vertex v sees point i so outside its plane, -1 so inside
  // (the layer probe asks both), 0 otherwise.
  auto sideOf = [&](std::uint32_t i, std::uint32_t v)
  {
    if (v == i || !hasNormal(v))
    {
      return 0;
    }
    const Vec3 offset = points[i] - current[v];
    const double signedHeight = Dot(result.Normals[v], offset);
    const double side = signedHeight < 0.0 ? -1.0 : 1.0;
    const double height = side * signedHeight;
    return height > overSurfaceLimit &&
        height < MlsParameters::OverSurfaceHeightRange * overSurfaceLimit &&
        Dot(offset, offset) <= 2.0 * height * height &&
        side * Dot(result.Normals[v], current[i] - current[v]) > 0.5 * overSurfaceLimit
      ? static_cast<int>(side)
      : 0;
  };
  auto votesOver = [&](std::uint32_t i, std::uint32_t v) { return sideOf(i, v) > 0; };
  // The neighbours of the point's nearest surface vertex screen first (half
  // the votes among them); only the few points that pass search their own.
  auto floatsOverSurface =
    [&](std::uint32_t i, std::vector<std::pair<double, KdTree::Index>>& nearestVertices)
  {
    const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
    const std::size_t a = surfaceIndex[s];
    int screen = votesOver(i, s) ? 1 : 0;
    for (std::size_t t = 0; t < askedVertices; ++t)
    {
      screen += votesOver(i, vertexNeighbors[a * askedVertices + t]) ? 1 : 0;
    }
    if (2 * screen < parameters.OverSurfaceVotes)
    {
      return false;
    }
    surfaceTree.KNearest(current[i],
      static_cast<std::size_t>(MlsParameters::OverSurfaceNeighbors) + (result.OnSurface[i] ? 1 : 0),
      nearestVertices);
    int votes = 0;
    for (const auto& hit : nearestVertices)
    {
      if (votesOver(i, surfaceVertices[hit.second]) && ++votes >= parameters.OverSurfaceVotes)
      {
        return true;
      }
    }
    return false;
  };
  // The layer probe's spacing: the whole cloud's 5-nearest spacing, as a
  // median over each surface vertex's spread (a point's own is taken the
  // same way, once, when a probe first asks for it).
  std::vector<double> measuredSpacing;
  const std::vector<double>& allSpacing = layerProbe
    ? CloudSpacing(points, cloudSpacing, parameters.Threads, measuredSpacing)
    : cloudSpacing;
  std::vector<std::uint32_t> keptSlot;
  std::vector<double> vertexSpacing;
  // Each kept point's, cached: both probes ask for it, and the surface
  // vertices' are all taken. Only the thread handling a point writes its slot.
  std::vector<double> keptSpacing;
  auto spreadSpacing = [&](std::uint32_t i, std::vector<double>& values)
  {
    double& spacing = keptSpacing[keptSlot[i]];
    if (spacing < 0.0)
    {
      values.clear();
      for (std::uint32_t j : spreads[keptSlot[i]])
      {
        values.push_back(allSpacing[j]);
      }
      spacing = values.empty() ? allSpacing[i] : Median(values);
    }
    return spacing;
  };
  if (layerProbe)
  {
    keptSpacing.assign(keptIndices.size(), -1.0);
    keptSlot.assign(n, 0);
    for (std::size_t k = 0; k < keptIndices.size(); ++k)
    {
      keptSlot[keptIndices[k]] = static_cast<std::uint32_t>(k);
    }
    vertexSpacing.assign(surfaceVertices.size(), 0.0);
    ParallelFor(surfaceVertices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<double> values;
        for (std::size_t a = begin; a < end; ++a)
        {
          vertexSpacing[a] = result.Kept[surfaceVertices[a]]
            ? spreadSpacing(surfaceVertices[a], values)
            : std::numeric_limits<double>::infinity();
        }
      },
      {});
  }
  // The surface vertices near the point's normal line, a few widths away on
  // either side, in one range query per side around the middle of the span.
  auto nextToDenserSheet =
    [&](std::uint32_t i, std::vector<KdTree::Index>& hits, std::vector<double>& values)
  {
    if (!hasNormal(i))
    {
      return false;
    }
    const double width = overSurfaceLimit / parameters.MaximumMoveNoiseWidths;
    const double nearest = MlsParameters::LayerProbeNearWidths * width;
    const double farthest = MlsParameters::OverSurfaceHeightRange * overSurfaceLimit;
    const double lateral = MlsParameters::LayerProbeRadiusWidths * width;
    const double half = 0.5 * (farthest - nearest);
    double ownSpacing = -1.0;
    for (double way : { -1.0, 1.0 })
    {
      const Vec3 along = way * result.Normals[i];
      surfaceTree.WithinRadiusUnordered(current[i] + (0.5 * (nearest + farthest)) * along,
        std::sqrt(half * half + lateral * lateral),
        hits);
      int votes = 0;
      for (KdTree::Index h : hits)
      {
        const std::uint32_t v = surfaceVertices[h];
        const Vec3 d = current[v] - current[i];
        const double depth = Dot(d, along);
        const int side =
          depth < nearest || depth > farthest || Dot(d, d) - depth * depth > lateral * lateral
          ? 0
          : sideOf(i, v);
        if (side == 0)
        {
          continue;
        }
        if (ownSpacing < 0.0)
        {
          ownSpacing = spreadSpacing(i, values);
        }
        const double ratio = side > 0 ? MlsParameters::LayerProbeDensityRatio
                                      : MlsParameters::LayerProbeFacingAwayDensityRatio;
        if (ownSpacing > ratio * vertexSpacing[h] && ++votes >= parameters.LayerProbeVotes)
        {
          return true;
        }
      }
    }
    return false;
  };
  // The same probe along the surface vertices' own normals: a layer's points
  // fit a thick sheet, so their normals tilt, but those of the sheet beneath
  // do not. Each vertex looks out both ways along its normal for the kept
  // points whose input position its normal line passes within
  // LayerNormalRadiusWidths, one to OverSurfaceHeightRange times the limit
  // away (as sideOf asks). A point that enough vertices of one side see so
  // goes when it is sparser than their median spacing by the side's ratio,
  // and when a gap parts it from them: a layer floats, while a crease or a
  // fold of the surface reaches the point through the space between.
  std::vector<std::uint8_t> overDenserSheet;
  if (layerProbe)
  {
    const double width = overSurfaceLimit / parameters.MaximumMoveNoiseWidths;
    const double lateral = MlsParameters::LayerNormalRadiusWidths * width;
    const double middle = 0.5 * (1.0 + MlsParameters::OverSurfaceHeightRange) * overSurfaceLimit;
    const double halfSpan = 0.5 * (MlsParameters::OverSurfaceHeightRange - 1.0) * overSurfaceLimit;
    const double reach = std::sqrt(halfSpan * halfSpan + lateral * lateral);
    // seen[a]: the kept points (slot, side) that surface vertex a sees so.
    std::vector<std::vector<std::pair<std::uint32_t, std::int8_t>>> seen(surfaceVertices.size());
    ParallelFor(surfaceVertices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<KdTree::Index> hits;
        for (std::size_t a = begin; a < end; ++a)
        {
          const std::uint32_t v = surfaceVertices[a];
          if (!hasNormal(v))
          {
            continue;
          }
          for (const int way : { -1, 1 })
          {
            keptTree.WithinRadiusUnordered(
              current[v] + (way * middle) * result.Normals[v], reach, hits);
            for (KdTree::Index k : hits)
            {
              const Vec3 offset = points[keptIndices[k]] - current[v];
              const double height = Dot(offset, result.Normals[v]);
              if (Dot(offset, offset) - height * height <= lateral * lateral &&
                sideOf(keptIndices[k], v) == way)
              {
                seen[a].emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int8_t>(way));
              }
            }
          }
        }
      },
      {});
    // Regrouped per point and side (slot 2k + 1 when outside), in vertex order.
    auto slotOf = [](const std::pair<std::uint32_t, std::int8_t>& hit)
    { return 2 * static_cast<std::size_t>(hit.first) + (hit.second > 0 ? 1 : 0); };
    std::vector<std::uint32_t> first(2 * keptIndices.size() + 1, 0);
    for (const auto& list : seen)
    {
      for (const auto& hit : list)
      {
        ++first[slotOf(hit) + 1];
      }
    }
    for (std::size_t c = 1; c < first.size(); ++c)
    {
      first[c] += first[c - 1];
    }
    std::vector<std::uint32_t> seers(first.back());
    {
      std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
      for (std::size_t a = 0; a < seen.size(); ++a)
      {
        for (const auto& hit : seen[a])
        {
          seers[fill[slotOf(hit)]++] = static_cast<std::uint32_t>(a);
        }
      }
    }
    seen = {};
    // The gap: the kept points within one width of the midpoint between
    // vertex and point, against those within one width of the vertex.
    auto partedByGap = [&](std::uint32_t v, std::uint32_t i, std::vector<KdTree::Index>& found)
    {
      keptTree.WithinRadiusUnordered(0.5 * (current[v] + points[i]), width, found);
      const double between = static_cast<double>(found.size());
      keptTree.WithinRadiusUnordered(current[v], width, found);
      return between <= MlsParameters::LayerNormalGapShare * static_cast<double>(found.size());
    };
    overDenserSheet.assign(keptIndices.size(), 0);
    ParallelFor(keptIndices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<double> values, theirs;
        std::vector<KdTree::Index> found;
        const auto votes = static_cast<std::uint32_t>(parameters.LayerProbeVotes);
        for (std::size_t k = begin; k < end; ++k)
        {
          const std::uint32_t i = keptIndices[k];
          double ownSpacing = -1.0;
          for (std::size_t outside = 0; outside < 2 && !overDenserSheet[k]; ++outside)
          {
            const std::uint32_t from = first[2 * k + outside], to = first[2 * k + outside + 1];
            if (to - from < votes)
            {
              continue;
            }
            if (ownSpacing < 0.0)
            {
              ownSpacing = spreadSpacing(i, values);
            }
            theirs.clear();
            for (std::uint32_t c = from; c < to; ++c)
            {
              theirs.push_back(vertexSpacing[seers[c]]);
            }
            const double ratio = outside ? MlsParameters::LayerNormalDensityRatio
                                         : MlsParameters::LayerProbeFacingAwayDensityRatio;
            if (!(ownSpacing > ratio * Median(theirs)))
            {
              continue;
            }
            std::uint32_t parted = 0;
            for (std::uint32_t c = from; c < to && parted < votes; ++c)
            {
              parted += partedByGap(surfaceVertices[seers[c]], i, found) ? 1 : 0;
            }
            overDenserSheet[k] = parted >= votes ? 1 : 0;
          }
        }
      },
      {});
  }
  std::vector<std::uint8_t> removed(keptIndices.size(), 0);
  ParallelFor(keptIndices.size(),
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> nearestVertices;
      std::vector<KdTree::Index> probeHits;
      std::vector<double> probeValues;
      for (std::size_t k = begin; k < end; ++k)
      {
        const std::uint32_t i = keptIndices[k];
        // Far off its own fit, relative to how far its spread moved (optional).
        const bool offItsFit = parameters.ResidualThreshold > 0.0 && result.FitDegree[i] != 0 &&
          spreads[k].size() >= 6 && spreadMovement[i] > 0.0 &&
          displacement[i] > parameters.ResidualThreshold * spreadMovement[i];
        // In a thick, sparse layer off the surface that the first pass could not
        // smooth into a sheet (clustered outliers, ghost layers).
        const bool inThickLayer = residualTest && noiseKnown && lastResidual[i] > residualLimit;
        // Near the surface, but farther from it than a sample could be: moved that
        // far by its own fit, or lying that high over the fitted tangent planes of
        // its nearest surface vertices. The second catches a layer off the surface
        // whose points fit a sheet of their own and hardly move; asking three
        // vertices spares a point next to one whose normal is off.
        bool movedTooFar = false;
        if (parameters.MaximumMoveNoiseWidths > 0.0 && noiseKnown)
        {
          movedTooFar = SquaredDistance(current[i], points[i]) > moveLimit * moveLimit;
          auto farAbove = [&](std::uint32_t v)
          { return std::abs(Dot(result.Normals[v], points[i] - current[v])) > moveLimit; };
          const std::uint32_t nearest = nearestSurface[i];
          if (!movedTooFar && !result.OnSurface[i] && hasNormal(nearest) && farAbove(nearest))
          {
            // A vertex without a fitted normal has no say.
            surfaceTree.KNearest(points[i], 3, nearestVertices);
            movedTooFar = std::all_of(nearestVertices.begin(),
              nearestVertices.end(),
              [&](const std::pair<double, KdTree::Index>& hit)
              {
                const std::uint32_t v = surfaceVertices[hit.second];
                return !hasNormal(v) || farAbove(v);
              });
          }
        }
        const bool overSurface =
          !movedTooFar && overSurfaceTest && floatsOverSurface(i, nearestVertices);
        const bool besideDenserSheet = !movedTooFar && !overSurface && layerProbe &&
          (overDenserSheet[k] || nextToDenserSheet(i, probeHits, probeValues));
        removed[k] =
          offItsFit || inThickLayer || movedTooFar || overSurface || besideDenserSheet ? 1 : 0;
      }
    },
    {});
  for (std::size_t k = 0; k < keptIndices.size(); ++k)
  {
    if (removed[k])
    {
      result.Kept[keptIndices[k]] = 0;
    }
  }
  if (progress && !progress(0.93))
  {
    throw AbortedError();
  }

  for (std::uint32_t i : keptIndices)
  {
    if (!result.Kept[i])
    {
      continue;
    }
    result.Positions[i] = current[i];
    const std::uint32_t s = result.OnSurface[i] ? i : nearestSurface[i];
    if (result.OnSurface[i] == 0)
    {
      result.SpreadRadius[i] = result.SpreadRadius[s];
    }
  }
  if (parameters.RemoveFloatingPoints && insideDirection.empty())
  {
    result.Warnings.push_back("RemoveFloatingPoints needs the inside directions of the ball "
                              "classification to orient the normals: no point was removed by it");
  }
  // The points left after the tests: the orientation (unless it ran before
  // them), the noise measure (likewise) and the floating-point test search
  // the same tree. The few points the tests removed do not change the share
  // measured before them, so it is not measured again.
  const bool graphAfterTests =
    !insideDirection.empty() && (!orientedEarly || parameters.RemoveFloatingPoints);
  std::vector<std::uint32_t> nodes;
  std::vector<Vec3> nodePositions;
  if (graphAfterTests)
  {
    gatherNodes(nodes, nodePositions);
  }
  const KdTree nodeTree(nodePositions, parameters.Threads);
  if (!insideDirection.empty())
  {
    std::vector<std::uint8_t> flipped(nodes.size(), 0);
    if (!orientedEarly)
    {
      flipped = OrientAlongSpanningTree(
        nodes, nodePositions, nodeTree, result.Normals, inside, parameters.Threads);
    }
    else
    {
      for (std::size_t a = 0; a < nodes.size(); ++a)
      {
        flipped[a] = flippedEarly[nodes[a]];
      }
    }
    if (!orientedEarly)
    {
      result.Unresolved = MeasureUnresolvedNoise(
        nodes, nodePositions, nodeTree, result.Normals, points, parameters.Threads);
    }
    if (result.Unresolved.Share > UnresolvedNoise::WarningShare)
    {
      const double diagonal = BoxDiagonal(points);
      result.Warnings.push_back("the noise (about " +
        FormatPercent(diagonal > 0.0 ? result.Unresolved.Noise / diagonal : 0.0) +
        " of the bounding-box diagonal) is larger than the features of the surface: " +
        FormatPercent(result.Unresolved.Share) +
        " of the smoothed points have an opposite side of the surface within two noise widths; "
        "parts thinner and details smaller than the noise are not resolved");
    }
    if (parameters.RemoveFloatingPoints)
    {
      for (std::size_t a = 0; a < nodes.size(); ++a)
      {
        if (flipped[a])
        {
          for (double& h : hessians[nodes[a]])
          {
            h = -h; // the height is measured along the flipped normal now
          }
        }
      }
      const std::vector<std::uint8_t> floating = FindFloatingPoints(nodes,
        nodePositions,
        nodeTree,
        result.Normals,
        hessians,
        spreadMovement,
        result.SpreadRadius,
        parameters.Threads,
        SubRange(progress, 0.97, 0.995));
      for (std::size_t a = 0; a < nodes.size(); ++a)
      {
        if (floating[a])
        {
          result.Kept[nodes[a]] = 0;
        }
      }
    }
  }
  // Every point removed by any test leaves unmoved, without a fit.
  for (std::uint32_t i = 0; i < n; ++i)
  {
    if (!result.Kept[i])
    {
      ++result.OutlierCount;
      result.Positions[i] = points[i];
      result.Normals[i] = { 0.0, 0.0, 0.0 };
      result.FitDegree[i] = 0;
    }
  }
  if (progress && !progress(1.0))
  {
    throw AbortedError();
  }
  return result;
}

MlsResult SmoothWithNearestNeighbors(const std::vector<Vec3>& points,
  int k,
  const MlsParameters& parameters,
  const ProgressCallback& progress)
{
  parameters.Validate();
  if (k < 3)
  {
    throw InvalidParameterError("k must be >= 3");
  }
  const std::size_t n = points.size();
  MlsResult result;
  result.Positions = points;
  result.Normals.assign(n, Vec3{ 0.0, 0.0, 0.0 });
  result.SpreadRadius.assign(n, 0.0);
  result.SpreadSize.assign(n, 0);
  result.FitDegree.assign(n, 0);
  result.Kept.assign(n, 1);
  result.OnSurface.assign(n, 0);
  const KdTree tree(points, parameters.Threads);
  std::vector<Vec3> current = points, next = points;
  for (int pass = 0; pass < parameters.Passes; ++pass)
  {
    ParallelFor(
      n,
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<std::pair<double, KdTree::Index>> neighbors;
        std::vector<std::uint32_t> spread;
        for (std::size_t i = begin; i < end; ++i)
        {
          tree.KNearest(points[i], static_cast<std::size_t>(k), neighbors);
          spread.clear();
          for (const auto& nb : neighbors)
          {
            spread.push_back(nb.second);
          }
          const double radius = neighbors.empty() ? 0.0 : std::sqrt(neighbors.back().first);
          const Fit fit = FitAndProject(current[i], spread, current, radius, parameters);
          next[i] = fit.Position;
          result.Normals[i] = fit.Normal;
          result.FitDegree[i] = fit.Degree;
          result.SpreadRadius[i] = radius;
          result.SpreadSize[i] = static_cast<std::int32_t>(spread.size());
        }
      },
      progress);
    current.swap(next);
  }
  result.Positions = current;
  return result;
}
} // namespace dmls
