// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * CGAL types of the algorithm layer. Private to the .cxx files of Filters/Core:
 * no public header includes this.
 */
#ifndef dmlsDelaunay_h
#define dmlsDelaunay_h

#include "dmlsParallel.h"
#include "dmlsTypes.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace dmls
{
namespace cgal
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
using CellBase = CGAL::Triangulation_cell_base_with_info_3<std::int64_t, Kernel>;
using SequentialDelaunay = CGAL::Delaunay_triangulation_3<Kernel,
  CGAL::Triangulation_data_structure_3<VertexBase, CellBase>>;
#ifdef CGAL_LINKED_WITH_TBB
// Several threads insert points (CGAL's lock grid). The triangulation is the
// same either way (CGAL perturbs degenerate cases symbolically), and every use
// of it below is independent of CGAL's storage order, so the result does not
// depend on the thread count.
using ParallelDelaunay = CGAL::Delaunay_triangulation_3<Kernel,
  CGAL::Triangulation_data_structure_3<VertexBase, CellBase, CGAL::Parallel_tag>,
  CGAL::Default,
  CGAL::Spatial_lock_grid_3<CGAL::Tag_priority_blocking>>;
#endif
using Point = Kernel::Point_3;

/**
 * From this many points on, the parallel insertion beats one thread on two
 * cores in the whole pipeline (dragon at σ = 0.5 %, medians of interleaved
 * runs: 100K 1.30 s against 1.40 s, 400K 5.2 against 5.6 s, on a slower
 * day 2.02 against 2.15 s and 8.5 against 9.5 s; 70K even, 50K 0.78 against
 * 0.74 s): the concurrent containers cost the later stages
 * some time, and one thread leaves the other free for the noise estimate.
 */
constexpr std::size_t ParallelInsertionFrom = 80000;

/**
 * Whether WithTriangulation inserts `count` points on several threads; when it
 * does not, the other cores are free for work that can run beside it.
 */
inline bool InsertsInParallel(std::size_t count, int threads)
{
#ifdef CGAL_LINKED_WITH_TBB
  return count >= ParallelInsertionFrom && ResolveThreadCount(threads) > 1;
#else
  (void)count;
  (void)threads;
  return false;
#endif
}

/**
 * Call body(triangulation) on an empty triangulation of the type that inserts
 * `count` points fastest on `threads` threads (0 = all).
 */
template<typename Body>
void WithTriangulation(std::size_t count, int threads, Body&& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if (InsertsInParallel(count, threads))
  {
    ParallelDelaunay triangulation;
    body(triangulation);
    return;
  }
#else
  (void)count;
  (void)threads;
#endif
  SequentialDelaunay triangulation;
  body(triangulation);
}

/**
 * Triangulate `points` (vertex info = point index), in parallel when the
 * triangulation is a ParallelDelaunay, reporting progress in [0,1] on the
 * calling thread every few thousand insertions (in parallel an estimate from
 * the time, every 50 ms); throws AbortedError when asked to stop. Points
 * whose entry in `leaveOut` is nonzero are not inserted (nullptr: every
 * point is).
 */
template<typename Triangulation>
void Triangulate(const std::vector<Vec3>& points,
  Triangulation& triangulation,
  int threads,
  const ProgressCallback& progress = {},
  const std::vector<std::uint8_t>* leaveOut = nullptr);

/**
 * Number the finite cells in a canonical order (by sorted vertex ids) on up to
 * `threads` threads; returns their handles and, when asked, each one's vertex
 * ids in increasing order (reading them from the cells again costs as much).
 */
template<typename Triangulation>
std::vector<typename Triangulation::Cell_handle> NumberFiniteCells(Triangulation& triangulation,
  int threads,
  std::vector<std::array<std::uint32_t, 4>>* sortedVertices = nullptr);

/**
 * Circumcentre of a finite cell from its four points, given in increasing
 * vertex-id order, recomputed with exact arithmetic when the cell is nearly
 * flat. Returns false when no usable centre exists.
 */
bool RobustCircumcenter(const Point& a,
  const Point& b,
  const Point& c,
  const Point& d,
  Vec3& center,
  double& radius);

/** The same for a cell of either triangulation. */
template<typename CellHandle>
bool RobustCircumcenter(const CellHandle& cell, Vec3& center, double& radius)
{
  // Vertices in index order: the same cell gives bit-identical centres whatever
  // the order CGAL stores its vertices in (which depends on insertion order).
  std::array<std::decay_t<decltype(cell->vertex(0))>, 4> sorted{
    cell->vertex(0), cell->vertex(1), cell->vertex(2), cell->vertex(3)
  };
  std::sort(sorted.begin(),
    sorted.end(),
    [](const auto& x, const auto& y) { return x->info() < y->info(); });
  return RobustCircumcenter(
    sorted[0]->point(), sorted[1]->point(), sorted[2]->point(), sorted[3]->point(), center, radius);
}

/** The vertices of the facet of `cell` opposite vertex i, in index order. */
template<typename CellHandle>
auto SortedFacet(const CellHandle& cell, int i)
{
  std::array<std::decay_t<decltype(cell->vertex(0))>, 3> f{
    cell->vertex((i + 1) % 4), cell->vertex((i + 2) % 4), cell->vertex((i + 3) % 4)
  };
  std::sort(f.begin(), f.end(), [](const auto& x, const auto& y) { return x->info() < y->info(); });
  return f;
}

inline Vec3 ToVec(const Point& p)
{
  return { p.x(), p.y(), p.z() };
}

/** Unit normal of the facet of `cell` opposite vertex i, pointing away from that vertex. */
template<typename CellHandle>
Vec3 FacetNormalAwayFrom(const CellHandle& cell, int i)
{
  const auto f = SortedFacet(cell, i);
  const Vec3 a = ToVec(f[0]->point()), b = ToVec(f[1]->point()), c = ToVec(f[2]->point());
  Vec3 n = Cross(b - a, c - a);
  const double length = Norm(n);
  if (!(length > 0.0))
  {
    return { 0.0, 0.0, 0.0 };
  }
  n = (1.0 / length) * n;
  return Dot(n, ToVec(cell->vertex(i)->point()) - a) > 0.0 ? -1.0 * n : n;
}

inline Point ToPoint(const Vec3& v)
{
  return { v[0], v[1], v[2] };
}
} // namespace cgal
} // namespace dmls

#endif
