// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDelaunayBigBallClassifier
 * @brief   label the Delaunay balls of a point cloud small, outer or inner
 *
 * First stage of the DelaunayMLS method. The Delaunay triangulation of the
 * input points (CGAL, exact predicates) gives one ball per tetrahedron. A ball
 * is big when its radius exceeds Rho times the mean distance of its vertices
 * to their KNeighbors nearest neighbours (all four vertices, or any one, by
 * BigBallRule). Big balls reached from the unbounded side by a walk that
 * crosses only deep intersections (angle between the ball boundaries below
 * ThetaFF, or ThetaIF against the hull) are outer; the rest are inner.
 *
 * Output ports:
 * - 0 "Classified Points": the finite input points (one vertex cell each, all
 *   point data, `vtkOriginalPointIds`) with `MeanNeighborDistance`, `PointLabel`
 *   (0 only on small balls, 1 on an outer big ball, 2 on an inner big ball) and
 *   `InsideDirection` (unit vector towards the inner balls; zero when unknown).
 *   vtkDelaunayPreliminarySurface reads `PointLabel`, vtkDelaunayKernelMLS
 *   reads `InsideDirection` to orient normals.
 * - 1 "Balls": one point per usable Delaunay ball at its centre, with `Radius`
 *   and `BallLabel` (0 small, 1 outer, 2 inner): scale a sphere glyph or a
 *   Point Gaussian by `Radius` to see the paper's Fig. 1.
 *
 * Fewer than 5 distinct points, or a collinear/coplanar set, give labels 0,
 * no balls and a warning. Invalid parameters are errors, never clamped.
 *
 * @sa vtkDelaunayMLSSmoothing vtkDelaunayPreliminarySurface
 */
#ifndef vtkDelaunayBigBallClassifier_h
#define vtkDelaunayBigBallClassifier_h

#include "DelaunayMLSModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class DELAUNAYMLS_EXPORT vtkDelaunayBigBallClassifier : public vtkPolyDataAlgorithm
{
public:
  static vtkDelaunayBigBallClassifier* New();
  vtkTypeMacro(vtkDelaunayBigBallClassifier, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Big-ball ratio (default 1.5, > 0). */
  vtkSetMacro(Rho, double);
  vtkGetMacro(Rho, double);
  ///@}

  ///@{
  /** Neighbours of the mean neighbour distance (default 5, >= 1). */
  vtkSetMacro(KNeighbors, int);
  vtkGetMacro(KNeighbors, int);
  ///@}

  ///@{
  /** 0: the test holds for all vertices (default); 1: for any vertex. */
  vtkSetMacro(BigBallRule, int);
  vtkGetMacro(BigBallRule, int);
  ///@}

  ///@{
  /** Deep-intersection angles in degrees (defaults 10 and 5). */
  vtkSetMacro(ThetaFF, double);
  vtkGetMacro(ThetaFF, double);
  vtkSetMacro(ThetaIF, double);
  vtkGetMacro(ThetaIF, double);
  ///@}

  ///@{
  /** Let the walk cross cells touching sparse points (default on, factor 3). */
  vtkSetMacro(TraverseSparseCells, bool);
  vtkGetMacro(TraverseSparseCells, bool);
  vtkBooleanMacro(TraverseSparseCells, bool);
  vtkSetMacro(OutlierSpacingFactor, double);
  vtkGetMacro(OutlierSpacingFactor, double);
  ///@}

  ///@{
  /**
   * Leave the sparse points out of the triangulation (default on): they lie
   * on no ball (label neither). Skipped when more than a tenth of the points
   * are sparse (a sparser part of the scan rather than scattered outliers).
   */
  vtkSetMacro(LeaveOutSparsePoints, bool);
  vtkGetMacro(LeaveOutSparsePoints, bool);
  vtkBooleanMacro(LeaveOutSparsePoints, bool);
  ///@}

  ///@{
  /**
   * How big balls are split into inner and outer: WALK (0, default, the paper)
   * marks outer the balls reached from outside through deep intersections;
   * CONFIDENCE (1) propagates in/out confidences across deep and shallow
   * intersections and polar pairs. CONFIDENCE removes most clustered outliers
   * but loses thin parts whose inner balls are small (see Documentation/measurements.md).
   */
  vtkSetMacro(Labeling, int);
  vtkGetMacro(Labeling, int);
  ///@}

  ///@{
  /** Threads (0 = every core, default). */
  vtkSetMacro(NumberOfThreads, int);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /** Counts of the last run. */
  vtkGetMacro(NumberOfInnerBalls, vtkIdType);
  vtkGetMacro(NumberOfOuterBalls, vtkIdType);
  vtkGetMacro(NumberOfSmallBalls, vtkIdType);
  /** Sparse points left out of the triangulation (LeaveOutSparsePoints). */
  vtkGetMacro(NumberOfPointsLeftOut, vtkIdType);
  ///@}

protected:
  vtkDelaunayBigBallClassifier();
  ~vtkDelaunayBigBallClassifier() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Rho = 1.5;
  int KNeighbors = 5;
  int BigBallRule = 0;
  double ThetaFF = 10.0;
  double ThetaIF = 5.0;
  bool TraverseSparseCells = true;
  double OutlierSpacingFactor = 3.0;
  bool LeaveOutSparsePoints = true;
  int Labeling = 0;
  int NumberOfThreads = 0;
  vtkIdType NumberOfInnerBalls = 0;
  vtkIdType NumberOfOuterBalls = 0;
  vtkIdType NumberOfSmallBalls = 0;
  vtkIdType NumberOfPointsLeftOut = 0;

private:
  vtkDelaunayBigBallClassifier(const vtkDelaunayBigBallClassifier&) = delete;
  void operator=(const vtkDelaunayBigBallClassifier&) = delete;
};

#endif
