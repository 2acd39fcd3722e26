// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Stage 2 of the method: the preliminary surface, reconstructed with Cocone
 * from a sample of the points (the points on inner big balls). A second
 * Delaunay triangulation is built on the sample alone; the triangles whose
 * dual Voronoi edge meets the cocone of all three vertices are kept.
 */
#ifndef dmlsCoconeSurface_h
#define dmlsCoconeSurface_h

#include "dmlsTypes.h"

#include <array>
#include <cstdint>
#include <vector>

namespace dmls
{
struct CoconeParameters
{
  /** Half-width of the cocone around the plane orthogonal to the pole vector, degrees. */
  double CoconeAngle = 22.5;
  /**
   * Drop candidate triangles whose longest edge exceeds this multiple of the
   * median candidate edge (0 = keep all): such edges bridge gaps, not surface.
   */
  double MaximumEdgeFactor = 0.0;
  int Threads = 0;

  void Validate() const;
};

struct TriangleSurface
{
  /** Triangles as indices into the point array given to the reconstruction, canonical order. */
  std::vector<std::array<std::uint32_t, 3>> Triangles;
  WarningList Warnings;
};

/** Reconstruct from points[sample[i]]; indices of the result refer to `points`. */
TriangleSurface ReconstructCoconeSurface(const std::vector<Vec3>& points,
  const std::vector<std::uint32_t>& sample, const CoconeParameters& parameters,
  const ProgressCallback& progress = {});
} // namespace dmls

#endif
