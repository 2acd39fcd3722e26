// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * CGAL types of the algorithm layer. Private to the .cxx files of Filters/Core:
 * no public header includes this.
 */
#ifndef dmlsDelaunay_h
#define dmlsDelaunay_h

#include "dmlsTypes.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <array>
#include <cstdint>
#include <vector>

namespace dmls
{
namespace cgal
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, Kernel>;
using CellBase = CGAL::Triangulation_cell_base_with_info_3<std::int64_t, Kernel>;
#ifdef CGAL_LINKED_WITH_TBB
// Both cores insert points (CGAL's lock grid); the triangulation is unique, and
// every use of it below is independent of CGAL's storage order, so the result
// does not depend on the thread count.
using DataStructure =
  CGAL::Triangulation_data_structure_3<VertexBase, CellBase, CGAL::Parallel_tag>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel,
  DataStructure,
  CGAL::Default,
  CGAL::Spatial_lock_grid_3<CGAL::Tag_priority_blocking>>;
#else
using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;
#endif
using Point = Kernel::Point_3;

/**
 * Triangulate `points` (vertex info = point index) on `threads` threads (0 =
 * all), reporting progress in [0,1] every few thousand insertions (after each
 * eighth in parallel); throws AbortedError when asked to stop.
 */
void Triangulate(const std::vector<Vec3>& points,
  Delaunay& triangulation,
  int threads,
  const ProgressCallback& progress = {});

/**
 * Number the finite cells in a canonical order (by sorted vertex ids) on up to
 * `threads` threads; returns their handles and, when asked, each one's vertex
 * ids in increasing order (reading them from the cells again costs as much).
 */
std::vector<Delaunay::Cell_handle> NumberFiniteCells(Delaunay& triangulation,
  int threads,
  std::vector<std::array<std::uint32_t, 4>>* sortedVertices = nullptr);

/**
 * Circumcentre of a finite cell, recomputed with exact arithmetic when the cell
 * is nearly flat. Returns false when no usable centre exists.
 */
bool RobustCircumcenter(const Delaunay::Cell_handle& cell, Vec3& center, double& radius);

/** The same from the cell's four points, given in increasing vertex-id order. */
bool RobustCircumcenter(const Point& a,
  const Point& b,
  const Point& c,
  const Point& d,
  Vec3& center,
  double& radius);

/** The vertices of the facet of `cell` opposite vertex i, in index order. */
std::array<Delaunay::Vertex_handle, 3> SortedFacet(const Delaunay::Cell_handle& cell, int i);

/** Unit normal of the facet of `cell` opposite vertex i, pointing away from that vertex. */
Vec3 FacetNormalAwayFrom(const Delaunay::Cell_handle& cell, int i);

inline Vec3 ToVec(const Point& p)
{
  return { p.x(), p.y(), p.z() };
}

inline Point ToPoint(const Vec3& v)
{
  return { v[0], v[1], v[2] };
}
} // namespace cgal
} // namespace dmls

#endif
