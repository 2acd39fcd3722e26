// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The MLS stage's outlier tests that need the sides of the surface: the
 * over-surface test (MlsParameters::OverSurfaceVotes) and the layer probe
 * (MlsParameters::LayerProbeVotes: along the point's normal, along the
 * surface vertices' normals and behind the point). Both run after the
 * passes, on normals oriented outward.
 */
#ifndef dmlsSideTests_h
#define dmlsSideTests_h

#include "dmlsKdTree.h"
#include "dmlsMlsParameters.h"
#include "dmlsTypes.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace dmls
{
/** What the side tests read of the MLS stage; per point unless said otherwise. */
struct SideTestInput
{
  /** The input positions. */
  const std::vector<Vec3>& Points;
  /** The positions after the passes. */
  const std::vector<Vec3>& Smoothed;
  /** The fitted normals, oriented outward; zero where nothing was fitted. */
  const std::vector<Vec3>& Normals;
  const std::vector<std::uint8_t>& OnSurface;
  const std::vector<std::uint8_t>& Kept;
  /** The nearest preliminary-surface vertex of each point. */
  const std::vector<std::uint32_t>& NearestSurface;
  /** The preliminary-surface vertices and their input positions, which SurfaceTree holds. */
  const std::vector<std::uint32_t>& SurfaceVertices;
  const std::vector<Vec3>& SurfacePoints;
  const KdTree& SurfaceTree;
  /** The kept points; KeptTree holds their input positions. */
  const std::vector<std::uint32_t>& KeptIndices;
  const KdTree& KeptTree;
  /** Per kept point (as KeptIndices orders them): its spread, as point indices. */
  const std::vector<std::vector<std::uint32_t>>& Spreads;
  /** The whole cloud's 5-nearest spacing (CloudSpacing); empty = measured when needed. */
  const std::vector<double>& CloudSpacing;
};

class SideTests
{
public:
  /** One thread's scratch space. */
  struct Scratch
  {
    std::vector<std::pair<double, KdTree::Index>> Nearest;
    std::vector<KdTree::Index> Hits;
    std::vector<double> Values;
    /** The probe behind a point: (depth, surface vertex slot) of the vertices turned its way. */
    std::vector<std::pair<double, KdTree::Index>> Behind;
  };

  /**
   * `limit` is MaximumMoveNoiseWidths local noise widths; a test switched
   * off here answers false. Finds what the tests share (each surface
   * vertex's nearest ones, the spacings, the probe along the vertices'
   * normals) on parameters.Threads threads.
   */
  SideTests(const SideTestInput& input,
    const MlsParameters& parameters,
    double limit,
    bool overSurfaceTest,
    bool layerProbe);
  // The spacing pointer may point into the object itself.
  SideTests(const SideTests&) = delete;
  SideTests& operator=(const SideTests&) = delete;

  /** The over-surface test of point i. */
  bool FloatsOverSurface(std::uint32_t i, Scratch& scratch) const;
  /** The layer probe of the k-th kept point: along its normal, along the vertices', behind it. */
  bool BesideDenserSheet(std::size_t k, Scratch& scratch) const;

private:
  bool HasNormal(std::uint32_t v) const;
  /**
   * +1 when surface vertex v sees point i outside its plane as the
   * over-surface test asks, -1 so inside, 0 otherwise.
   */
  int SideOf(std::uint32_t i, std::uint32_t v) const;
  /** The median cloud spacing over point i's spread, cached per kept point. */
  double SpreadSpacing(std::uint32_t i, std::vector<double>& values) const;
  bool NextToDenserSheet(std::uint32_t i, Scratch& scratch) const;
  /**
   * Into scratch.Behind, the surface vertices behind point i along `axis`
   * turned its way and nearer than any turned away; `tiltedNormals` sums the
   * normals of those turned its way by less (tiltedCount of them).
   */
  void GatherBehind(std::uint32_t i,
    const Vec3& axis,
    Scratch& scratch,
    Vec3& tiltedNormals,
    std::size_t& tiltedCount) const;
  bool BacksOntoDenserSheet(std::uint32_t i, Scratch& scratch) const;
  bool PartedByGap(std::uint32_t v, std::uint32_t i, std::vector<KdTree::Index>& found) const;
  void ProbeAlongVertexNormals();

  const SideTestInput In;
  const MlsParameters& Parameters;
  const double Limit;
  const bool OverSurfaceTest;
  const bool LayerProbe;
  /** Per surface vertex (by its slot in SurfaceVertices): its nearest surface vertices. */
  std::size_t AskedVertices = 0;
  std::vector<std::uint32_t> VertexNeighbors;
  /** Per point: its slot in SurfaceVertices (surface vertices only). */
  std::vector<std::uint32_t> SurfaceIndex;
  std::vector<double> MeasuredSpacing;
  const std::vector<double>* AllSpacing = nullptr;
  /** Per point: its slot in KeptIndices (kept points only). */
  std::vector<std::uint32_t> KeptSlot;
  /** Per surface vertex slot: SpreadSpacing, infinite when the vertex was not kept. */
  std::vector<double> VertexSpacing;
  /** Per kept slot: SpreadSpacing, -1 until asked; only the thread handling a point writes its
   * slot. */
  mutable std::vector<double> KeptSpacing;
  /** Per kept slot: the probe along the surface vertices' normals found it over a denser sheet. */
  std::vector<std::uint8_t> OverDenserSheet;
};
} // namespace dmls

#endif
