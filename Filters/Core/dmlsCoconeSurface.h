// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Stage 2 of the method: the preliminary surface, reconstructed with Cocone
 * from a sample of the points (the points on inner big balls). A second
 * Delaunay triangulation is built on the sample alone; the triangles whose
 * dual Voronoi edge meets the cocone of all three vertices are kept, or, for
 * a closed surface (Watertight), those between its inside and outside cells.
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
  /**
   * Drop triangles with an edge longer than this multiple of the smaller mean
   * neighbour distance of its two ends (0 = off): an edge from a surface point
   * to a stray point is long compared with the surface point's own spacing.
   */
  double EdgeSpacingFactor = 3.0;
  /**
   * Drop connected pieces of the surface with fewer vertices than this share
   * of the largest piece (0 = off): clusters of outliers form small sheets of
   * their own once their bridges are cut.
   */
  double MinimumComponentFraction = 0.05;
  /**
   * ... but only those whose median edge is longer than this multiple of the
   * largest piece's (0 = every small piece). Measured median-edge ratios:
   * pieces of outliers 2.5-28, separate trees and roofs of an aerial scan
   * 0.9-1.8.
   */
  double SparseComponentEdgeFactor = 2.0;
  /**
   * Leave out of the triangulation sample points whose mean neighbour distance
   * (within the sample) exceeds this multiple of a local reference spacing
   * (0 = off): an outlier on an inner big ball is sparse next to the surface
   * points around it.
   */
  double SparseSampleFactor = 3.0;
  /**
   * The reference is the 10th percentile of the spacings of this many nearest
   * sample points: local, so that a sparsely sampled region next to a much
   * denser one keeps its points, and a low percentile, so that outliers
   * crowding inside a solid do not set their own reference. 0 = the median
   * of the whole sample (a 100 times denser patch then prunes the rest).
   */
  int SparseSampleNeighbors = 32;
  /**
   * Leave out, too, sample points of a sparse layer (0 = off): those whose
   * spacing (their mean distance to their 5 nearest among all points, as a
   * median over their 8 nearest sample points) exceeds this
   * multiple of the 10th percentile of such spacings within reach, but not
   * within 4 noise widths (where the tails of a noisy band, sparse too, see
   * its middle). A group of outliers hovering a few noise widths over the
   * surface is such a layer, 1.5-2 times sparser than the sheet below it; its
   * own balls are small, so the walk cannot label it outer. The reach is the
   * smaller of 6 spacings and SparseLayerReachNoiseWidths estimated noise
   * widths: far enough to see the sheet under such a group, mostly too short
   * for trees over the ground of an aerial scan. Skipped, with a warning, when
   * it would take more than 30 % of the sample: then there is no denser sheet.
   * Measured in Documentation/measurements.md.
   */
  double SparseLayerFactor = 1.5;
  double SparseLayerReachNoiseWidths = 10.0;
  /** The cloud's noise width when already estimated (EstimateNoise); 0 = estimate it here. */
  double NoiseWidth = 0.0;
  /**
   * Keep at most two triangles per edge, preferring those whose normal agrees
   * best with the pole vectors of their vertices: an edge-manifold surface.
   */
  bool Manifold = false;
  /**
   * With Manifold: close the holes bounded by at most this many edges (0 =
   * none). The greedy selection leaves small holes where no candidate fits
   * both neighbours; each closed hole is triangulated by its shortest
   * diagonals, never reusing an edge of the surface.
   */
  int MaximumHoleEdges = 8;
  /**
   * Instead of the candidates, the boundary of the sample's Delaunay cells
   * that lie inside by the given outward directions: a closed surface, with
   * no boundary edge, each triangle facing out (needs those directions;
   * without them the candidates are returned, with a warning). Replaces
   * Manifold and the pruning of long edges and small pieces; closed pieces
   * of fewer than 64 triangles and 1 % of the largest one's are dropped.
   */
  bool Watertight = false;
  int Threads = 0;

  void Validate() const;
};

struct TriangleSurface
{
  /** Triangles as indices into the point array given to the reconstruction, canonical order. */
  std::vector<std::array<std::uint32_t, 3>> Triangles;
  /** Sample points left out as sparse (SparseSampleFactor) and as a sparse layer. */
  std::size_t SparseCount = 0, SparseLayerCount = 0;
  WarningList Warnings;
};

/**
 * Reconstruct from points[sample[i]]; indices of the result refer to `points`.
 * `cloudSpacing`, per point of `points`, is its mean distance to its 5 nearest
 * among all of them (ClassifyBigBalls's MeanNeighborDistance), which the
 * sparse-layer test reads; empty = measured here when that test runs.
 * `outward`, per point of `points`, are unit outward directions (oriented
 * normals) for Watertight.
 */
TriangleSurface ReconstructCoconeSurface(const std::vector<Vec3>& points,
  const std::vector<std::uint32_t>& sample,
  const CoconeParameters& parameters,
  const ProgressCallback& progress = {},
  const std::vector<double>& cloudSpacing = {},
  const std::vector<Vec3>& outward = {});

/**
 * Give each triangle the vertex order whose normal agrees with the summed
 * `outward` vectors of its vertices (per point, e.g. oriented normals); a
 * triangle whose vertices carry no direction keeps its order.
 */
void OrientTriangles(std::vector<std::array<std::uint32_t, 3>>& triangles,
  const std::vector<Vec3>& points,
  const std::vector<Vec3>& outward);
} // namespace dmls

#endif
