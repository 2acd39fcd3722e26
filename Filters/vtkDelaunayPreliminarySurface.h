// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDelaunayPreliminarySurface
 * @brief   Cocone surface of the points on inner big Delaunay balls
 *
 * Second stage of the DelaunayMLS method. The sample is read from the
 * `PointLabel` array written by vtkDelaunayBigBallClassifier (points on inner
 * big balls, or on outer ones with SampleSide = OUTER_BALLS); without that
 * array the filter classifies the input itself with the default parameters.
 * With SampleSelection = ALL_POINTS every point is the sample: that is the
 * final reconstruction of already smoothed points (the paper's Fig. 9).
 *
 * The sample is triangulated on its own (CGAL) and Cocone keeps the triangles
 * whose dual Voronoi edge meets the cocone (half-angle CoconeAngle) of all
 * three vertices.
 *
 * Output: the triangles over the used vertices, with all their input point
 * data and `vtkOriginalPointIds` (ids into this filter's input), as
 * vtkDelaunayKernelMLS expects on its second input. When an inner sample is
 * missing (open scans have no inside) the outer sample, then all points, are
 * used, with a warning.
 *
 * @sa vtkDelaunayBigBallClassifier vtkDelaunayKernelMLS vtkDelaunayMLSSmoothing
 */
#ifndef vtkDelaunayPreliminarySurface_h
#define vtkDelaunayPreliminarySurface_h

#include "DelaunayMLSModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class DELAUNAYMLS_EXPORT vtkDelaunayPreliminarySurface : public vtkPolyDataAlgorithm
{
public:
  static vtkDelaunayPreliminarySurface* New();
  vtkTypeMacro(vtkDelaunayPreliminarySurface, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SampleSelections
  {
    BALL_LABELS = 0,
    ALL_POINTS = 1
  };

  ///@{
  /** Where the sample comes from: BALL_LABELS (default) or ALL_POINTS. */
  vtkSetMacro(SampleSelection, int);
  vtkGetMacro(SampleSelection, int);
  ///@}

  ///@{
  /** With BALL_LABELS: points on inner (0, default) or outer (1) big balls. */
  vtkSetMacro(SampleSide, int);
  vtkGetMacro(SampleSide, int);
  ///@}

  ///@{
  /** Cocone half-angle in degrees (default 22.5, in (0, 90)). */
  vtkSetMacro(CoconeAngle, double);
  vtkGetMacro(CoconeAngle, double);
  ///@}

  ///@{
  /** Drop triangles whose longest edge exceeds this multiple of the median (0 = off). */
  vtkSetMacro(MaximumEdgeFactor, double);
  vtkGetMacro(MaximumEdgeFactor, double);
  ///@}

  ///@{
  /**
   * Leave out of the preliminary surface's sample the points of a sparse
   * layer: those whose spacing (the mean distance to their 5 nearest among
   * all points, as a median over their 8 nearest sample points: the sample
   * holds a larger share of a layer's points than of a sheet's) exceeds
   * SparseLayerFactor times the 10th percentile of those
   * spacings within reach (the smaller of 6 spacings and 10 estimated noise
   * widths) but not within 4 noise widths, where the tails of a noisy band
   * lie (default 1.5, 0 = off, else >= 1). A group of outliers hovering a few
   * noise widths over the surface is such a layer; its own Delaunay balls are
   * small, so the walk cannot label it outer. Trees over the ground of an
   * aerial scan mostly stand farther off than the reach; a scan with sparse
   * vegetation close to denser ground may want 0. When more than 30 % of the
   * sample would go, the cloud has no denser sheet and the test is skipped
   * with a warning.
   */
  vtkSetClampMacro(SparseLayerFactor, double, 0.0, 100.0);
  vtkGetMacro(SparseLayerFactor, double);
  ///@}

  ///@{
  /**
   * Preliminary-surface pruning: sample points whose mean neighbour distance
   * exceeds SparseSampleFactor times the spacing around them (the 10th
   * percentile over their 32 nearest sample points, so a sparse region next
   * to a dense one keeps its points) are left out (default 3, 0 = off);
   * triangles with an edge longer than EdgeSpacingFactor times the smaller
   * spacing of its ends are dropped (default 3, 0 = off); pieces with fewer
   * vertices than MinimumComponentFraction of the largest and a median edge
   * over twice the largest's are dropped (default 0.05, 0 = off): pieces of
   * outliers are sparse, a separate tree or small object is not.
   */
  vtkSetMacro(SparseSampleFactor, double);
  vtkGetMacro(SparseSampleFactor, double);
  vtkSetMacro(EdgeSpacingFactor, double);
  vtkGetMacro(EdgeSpacingFactor, double);
  vtkSetMacro(MinimumComponentFraction, double);
  vtkGetMacro(MinimumComponentFraction, double);
  ///@}

  ///@{
  /**
   * Keep at most two triangles per edge, best aligned with the pole vectors
   * first: an edge-manifold surface (default off: the preliminary surface's edges
   * only feed the kernel; turn it on for a final reconstruction).
   */
  vtkSetMacro(ManifoldSurface, bool);
  vtkGetMacro(ManifoldSurface, bool);
  vtkBooleanMacro(ManifoldSurface, bool);
  ///@}

  ///@{
  /**
   * With a manifold surface (ManifoldSurface, and always for the final
   * surface): close the holes bounded by at most this many edges, each by its
   * shortest diagonals (default 8; 0 = none). The greedy selection leaves
   * small holes where no candidate triangle fits both neighbours.
   */
  vtkSetClampMacro(MaximumHoleEdges, int, 0, 1000);
  vtkGetMacro(MaximumHoleEdges, int);
  ///@}

  ///@{
  /**
   * Output a closed surface instead of the Cocone candidates (default off):
   * the boundary of the sample's Delaunay cells that lie inside, chosen by a
   * minimum cut that weighs each cell's side, as the outward directions of its
   * vertices see it, against the area of the triangles between the two
   * sides. No edge borders a hole and every triangle faces out. The outward
   * directions are the input's point normals (e.g. the MLS output's), or
   * minus its InsideDirection, or the classifier's; without any, the Cocone
   * candidates are returned with a warning. Open scans are closed along their
   * convex hull. Costs about 1.2 KB per sample point more than the Cocone
   * surface. Replaces ManifoldSurface and the long-edge pruning.
   */
  vtkSetMacro(Watertight, bool);
  vtkGetMacro(Watertight, bool);
  vtkBooleanMacro(Watertight, bool);
  ///@}

  ///@{
  /** Threads (0 = every core, default). */
  vtkSetMacro(NumberOfThreads, int);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkDelaunayPreliminarySurface();
  ~vtkDelaunayPreliminarySurface() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SampleSelection = BALL_LABELS;
  int SampleSide = 0;
  double CoconeAngle = 22.5;
  double MaximumEdgeFactor = 0.0;
  double SparseSampleFactor = 3.0;
  double SparseLayerFactor = 1.5;
  double EdgeSpacingFactor = 3.0;
  double MinimumComponentFraction = 0.05;
  bool ManifoldSurface = false;
  int MaximumHoleEdges = 8;
  bool Watertight = false;
  int NumberOfThreads = 0;

private:
  vtkDelaunayPreliminarySurface(const vtkDelaunayPreliminarySurface&) = delete;
  void operator=(const vtkDelaunayPreliminarySurface&) = delete;
};

#endif
