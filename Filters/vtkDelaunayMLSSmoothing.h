// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDelaunayMLSSmoothing
 * @brief   clean and smooth a noisy point cloud: big Delaunay balls, preliminary surface,
 * Delaunay-kernel MLS
 *
 * vtkDelaunayMLSSmoothing runs the whole method of Dey, Goswami and Sun
 * ("Smoothing Noisy Point Clouds with Delaunay Preprocessing and MLS") on any
 * vtkPointSet, with no radius or neighbour count to guess:
 *
 * 1. The Delaunay triangulation of the points (CGAL, exact predicates) gives
 *    Delaunay balls. A ball is *big* when its radius exceeds Rho times the mean
 *    distance of its vertices to their KNeighbors nearest neighbours. Big balls
 *    reached from the unbounded side through deep intersections are *outer*,
 *    the others *inner*.
 * 2. The preliminary surface is reconstructed with Cocone from the points on
 *    inner big balls (outliers do not lie on them). Open scans have no inner
 *    balls; the points on outer big balls are then used, with a warning.
 * 3. Every surface vertex gets a spread radius (distance to its farthest
 *    neighbour on the preliminary surface). Points within no surface vertex's
 *    spread radius (nor KeepNoiseWidths noise widths) are outliers. Each kept
 *    point is projected onto a plane + quadratic fitted to its spread with a
 *    0/1 (Delaunay) kernel; a point that its fit moves, or that lies over the
 *    tangent planes of its three nearest surface vertices, farther than
 *    MaximumMoveNoiseWidths noise widths is an outlier too, as is one moved
 *    IsolatedMoveNoiseWidths local widths that is sparser than its whole
 *    spread (a scattered outlier), and one that lay that far outside the
 *    oriented tangent planes of OverSurfaceVotes of its 16 nearest surface
 *    vertices, but not three times as far (a group floating over the
 *    surface), or as far off LayerProbeVotes vertices of a denser sheet along
 *    its normal or theirs, or behind it and turned its way (a group that is a
 *    sheet of its own). Where the noise is thinner than 1.3 spacings, a point
 *    whose neighbours' offsets from their fits vary more than
 *    DetailVarianceRatio times the cloud's median keeps the excess share of
 *    its own offset (detail the fit flattens). Where the noise is thinner than
 *    about 0.75 spacings, each point also takes part of a fit to its 1.6 x
 *    MinimumSpreadSize nearest points, the more the nearer the two fits land
 *    (WideFitNoiseWidths).
 *
 * The triangulation of the points is built once.
 *
 * Output ports:
 * - 0 "Smoothed Points": the kept points at their smoothed positions, one vertex
 *   cell each, with all input point data, `vtkOriginalPointIds` (input ids),
 *   `SpreadRadius`, `SpreadSize`, `FitDegree` (2 quadratic, 1 plane, 0 unchanged),
 *   `OnPreliminarySurface` and outward `Normals` where inside/outside is known.
 *   With DropOutliers off every finite input point is kept and an `Outlier`
 *   array marks the removed ones instead. An input array named like one of
 *   these, and the input's active normals, are kept as `Input<Name>`. Field
 *   data `EstimatedNoise` (in the input's units), `NoiseToSpacing` and
 *   `SpreadSizeCap`: the cloud's noise, the same over its spacing and the
 *   spread cap it set (see SpreadSizeNoiseFactor, KeepNoiseWidths), and
 *   `EstimatedLocalNoise`, the noise read over fewer neighbours, which
 *   OverSurfaceVotes measures against and `SpreadSizeFloor` follows (see
 *   SpreadFloorNoiseFactor).
 * - 1 "Smoothed Surface": the preliminary surface with its vertices at their
 *   smoothed positions (same connectivity). The surface ports' triangles face
 *   outward, the way the normals do.
 * - 2 "Outliers": the removed input points at their input positions, with their
 *   point data and `vtkOriginalPointIds`; input points with NaN or infinite
 *   coordinates are reported here too.
 * - 3 "Preliminary Surface": the surface reconstructed from the inner-ball sample.
 * - 4 "Balls": the Delaunay balls as centre points with `Radius` and `BallLabel`
 *   (0 small, 1 outer, 2 inner); empty unless GenerateBalls is on.
 * - 5 "Final Surface": a Cocone surface of the smoothed points; empty unless
 *   GenerateFinalSurface is on.
 *
 * Degenerate input (fewer than 5 distinct points, all collinear or coplanar)
 * is passed through unchanged to port 0 with a warning. Invalid parameters are
 * reported as errors and produce empty outputs; they are never clamped.
 *
 * @warning The filter uses NumberOfThreads threads of its own (0 = all cores)
 * whatever the vtkSMPTools backend; results do not depend on the thread count.
 * Progress is reported through every stage and Abort is honoured.
 *
 * @sa vtkDelaunayBigBallClassifier vtkDelaunayPreliminarySurface vtkDelaunayKernelMLS
 * vtkPointCloudFilter
 */
#ifndef vtkDelaunayMLSSmoothing_h
#define vtkDelaunayMLSSmoothing_h

#include "DelaunayMLSModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class DELAUNAYMLS_EXPORT vtkDelaunayMLSSmoothing : public vtkPolyDataAlgorithm
{
public:
  static vtkDelaunayMLSSmoothing* New();
  vtkTypeMacro(vtkDelaunayMLSSmoothing, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum BigBallRules
  {
    ALL_VERTICES = 0,
    ANY_VERTEX = 1
  };
  enum SampleSides
  {
    INNER_BALLS = 0,
    OUTER_BALLS = 1
  };
  enum SpreadModes
  {
    ONE_RING = 0,
    BALL = 1
  };
  enum SpreadCenters
  {
    AT_POINT = 0,
    AT_SURFACE_VERTEX = 1
  };
  enum Kernels
  {
    BOX = 0,
    GAUSSIAN = 1
  };
  enum KeepRules
  {
    NEAR_ANY_SURFACE_VERTEX = 0,
    NEAR_NEAREST_SURFACE_VERTEX = 1
  };

  ///@{
  /**
   * Big-ball ratio: a Delaunay ball is big when its radius exceeds Rho times the
   * mean neighbour distance of its vertices. Default 1.5; must be > 0.
   */
  vtkSetMacro(Rho, double);
  vtkGetMacro(Rho, double);
  ///@}

  ///@{
  /** Neighbours averaged for the mean neighbour distance. Default 5; must be >= 1. */
  vtkSetMacro(KNeighbors, int);
  vtkGetMacro(KNeighbors, int);
  ///@}

  ///@{
  /**
   * Whether the big-ball test must hold for all four vertices (ALL_VERTICES,
   * default, the paper's reading) or for one (ANY_VERTEX, the authors' code).
   */
  vtkSetMacro(BigBallRule, int);
  vtkGetMacro(BigBallRule, int);
  void SetBigBallRuleToAllVertices() { this->SetBigBallRule(ALL_VERTICES); }
  void SetBigBallRuleToAnyVertex() { this->SetBigBallRule(ANY_VERTEX); }
  ///@}

  ///@{
  /**
   * Deep-intersection angles, in degrees: two adjacent big balls intersect
   * deeply when the angle between their boundaries is below ThetaFF; a big ball
   * and the unbounded side when it is below ThetaIF. Defaults 10 and 5.
   */
  vtkSetMacro(ThetaFF, double);
  vtkGetMacro(ThetaFF, double);
  vtkSetMacro(ThetaIF, double);
  vtkGetMacro(ThetaIF, double);
  ///@}

  ///@{
  /**
   * Let the outer walk cross cells that touch a sparse point (mean neighbour
   * distance above OutlierSpacingFactor times the median). Scattered outliers
   * otherwise cut the outside into pieces the walk cannot reach. Default on, 3.
   */
  vtkSetMacro(TraverseSparseCells, bool);
  vtkGetMacro(TraverseSparseCells, bool);
  vtkBooleanMacro(TraverseSparseCells, bool);
  vtkSetMacro(OutlierSpacingFactor, double);
  vtkGetMacro(OutlierSpacingFactor, double);
  ///@}

  ///@{
  /**
   * Leave the sparse points out of the Delaunay triangulation (default on).
   * They lie on no ball, so they are outliers unless they lie near the
   * preliminary surface, where the MLS stage keeps and projects them. Without
   * them the big balls span the space on both sides of the surface as in a
   * clean cloud; with them, scattered outliers cut it into small cells. Skipped
   * when more than a tenth of the points are sparse: that is a sparser part of
   * the scan, not scattered outliers.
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
  /** Sample of the preliminary surface: points on inner (default) or outer big balls. */
  vtkSetMacro(SampleSide, int);
  vtkGetMacro(SampleSide, int);
  ///@}

  ///@{
  /** Cocone half-angle in degrees (default 22.5). */
  vtkSetMacro(CoconeAngle, double);
  vtkGetMacro(CoconeAngle, double);
  ///@}

  ///@{
  /**
   * Drop preliminary-surface triangles whose longest edge exceeds this multiple
   * of the median (0 = keep all, default).
   */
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
   * first: an edge-manifold surface (default off for the preliminary surface,
   * whose edges only feed the kernel; the final surface is always manifold
   * or, with WatertightFinalSurface, closed).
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
   * Spread of a surface vertex: its 1-ring (ONE_RING, the paper's literal
   * reading) or every kept point within its spread radius (BALL, default).
   */
  vtkSetMacro(SpreadMode, int);
  vtkGetMacro(SpreadMode, int);
  ///@}

  ///@{
  /** Multiply spread radii by this factor for ball spreads (default 1, in [0.25, 10]). */
  vtkSetMacro(SpreadScale, double);
  vtkGetMacro(SpreadScale, double);
  ///@}

  ///@{
  /** Centre of the spread ball of a point that is not a surface vertex (default AT_POINT). */
  vtkSetMacro(SpreadCenter, int);
  vtkGetMacro(SpreadCenter, int);
  ///@}

  ///@{
  /** MLS kernel: BOX (0/1, the Delaunay kernel, default) or GAUSSIAN. */
  vtkSetMacro(Kernel, int);
  vtkGetMacro(Kernel, int);
  ///@}

  ///@{
  /**
   * Which points are kept: those within the spread radius of any surface
   * vertex (default, the paper) or of their nearest one (removes a few more
   * outliers but loses true points where the preliminary surface has gaps).
   */
  vtkSetMacro(KeepRule, int);
  vtkGetMacro(KeepRule, int);
  ///@}

  ///@{
  /** Degree of the height polynomial, 0..2 (default 2). */
  vtkSetMacro(PolynomialDegree, int);
  vtkGetMacro(PolynomialDegree, int);
  ///@}

  ///@{
  /** MLS passes, each fitting on the previous positions (default 2). */
  vtkSetMacro(NumberOfPasses, int);
  vtkGetMacro(NumberOfPasses, int);
  ///@}

  ///@{
  /** Smallest spread for a quadratic (default 6) and for a plane (default 3). */
  vtkSetMacro(MinimumPointsQuadratic, int);
  vtkGetMacro(MinimumPointsQuadratic, int);
  vtkSetMacro(MinimumPointsPlane, int);
  vtkGetMacro(MinimumPointsPlane, int);
  ///@}

  ///@{
  /** Clamp spread radii to this multiple of their median (0 = off, default). */
  vtkSetMacro(RadiusClamp, double);
  vtkGetMacro(RadiusClamp, double);
  ///@}

  ///@{
  /**
   * Remove kept points that moved more than this many robust deviations of
   * their spread's displacements (0 = off).
   */
  vtkSetMacro(ResidualThreshold, double);
  vtkGetMacro(ResidualThreshold, double);
  ///@}

  ///@{
  /**
   * From the second pass on, fit each point only to the spread points whose
   * last tangent plane passes within this many robust noise widths of it, so
   * that the far side of a thin part or the other face of a sharp edge does
   * not pull it (default 3; 0 = off, the paper's kernel).
   */
  vtkSetClampMacro(SameSideTolerance, double, 0.0, 100.0);
  vtkGetMacro(SameSideTolerance, double);
  ///@}

  ///@{
  /**
   * Two sheets in one spread (the faces of a thin part): when the spread's
   * heights over the point's plane, in increasing order, jump by more than
   * this factor past the nearest quarter, only the points below the jump are
   * fitted (default 2; 0 = off, the paper's kernel; otherwise above 1).
   */
  vtkSetClampMacro(SheetGapRatio, double, 0.0, 100.0);
  vtkGetMacro(SheetGapRatio, double);
  ///@}

  ///@{
  /**
   * The two-sheet test also splits at a smaller jump (above 1.5 times the
   * height below it) when the jump is wider than this many estimated noise
   * widths (default 0.75; 0 = the ratio alone). At low noise the far face of
   * a thin part lies only a factor 1.5 to 2 above the near one's points; one
   * noisy sheet never parts by that much.
   */
  vtkSetClampMacro(SheetGapNoiseWidths, double, 0.0, 100.0);
  vtkGetMacro(SheetGapNoiseWidths, double);
  ///@}

  ///@{
  /**
   * Keep only this many points of a ball spread, the nearest to its centre
   * (default 96; 0 = all). Dense scans with noise much thicker than the spacing
   * have spreads of hundreds of points: the nearest ones fit thin parts better
   * and cost less.
   */
  vtkSetMacro(MaximumSpreadSize, int);
  vtkGetMacro(MaximumSpreadSize, int);
  ///@}

  ///@{
  /**
   * Lower the spread cap to this factor times (noise / spacing)^2, never
   * below MinimumSpreadSize (default 20; 0 = the fixed MaximumSpreadSize).
   * The noise and the spacing are estimated from the cloud itself (quadratic
   * fits to the 128 nearest points of a sample), so a spread covers a disc of
   * about 2.5 noise widths: few points where the noise is thin, which keeps
   * thin parts and curvature, many where it is thick. The estimate and the
   * cap used are in the field data of Smoothed Points (EstimatedNoise,
   * NoiseToSpacing, SpreadSizeCap).
   */
  vtkSetClampMacro(SpreadSizeNoiseFactor, double, 0.0, 1000000.0);
  vtkGetMacro(SpreadSizeNoiseFactor, double);
  ///@}

  ///@{
  /**
   * Keep, besides the points within the spread radius of a surface vertex,
   * those within this many estimated noise widths of one (default 4; 0 = the
   * spread radius alone, the paper). Where the noise is thick against the
   * spacing, the tails of the noise band reach past the radius.
   */
  vtkSetClampMacro(KeepNoiseWidths, double, 0.0, 100.0);
  vtkGetMacro(KeepNoiseWidths, double);
  ///@}

  ///@{
  /**
   * Drop a kept point (to the outliers output) whose projection moves it
   * farther than this many estimated noise widths, or which lies that high
   * over the fitted tangent planes of its three nearest surface vertices
   * (default 4; 0 = off, the paper). A sample lies within a few noise widths
   * of the surface; an outlier that the keep margin or a long spread radius
   * let in does not, even inside a group of outliers whose own fits hardly
   * move them.
   */
  vtkSetClampMacro(MaximumMoveNoiseWidths, double, 0.0, 100.0);
  vtkGetMacro(MaximumMoveNoiseWidths, double);
  ///@}

  ///@{
  /**
   * Drop, too, a kept point (to the outliers output) that its fit moves
   * farther than this many local noise widths and that is isolated: its mean
   * distance to its 5 nearest points exceeds 1.25 times that of every other
   * point of its spread (default 3.5; 0 = off, the paper). A scattered outlier
   * a few noise widths off the surface can stay under the move test's limit,
   * whose noise curvature inflates, and its fit lands it on the surface; a
   * sample from the noise band's tail has spread mates nearly as sparse.
   */
  vtkSetClampMacro(IsolatedMoveNoiseWidths, double, 0.0, 100.0);
  vtkGetMacro(IsolatedMoveNoiseWidths, double);
  ///@}

  ///@{
  /**
   * Drop a kept point (to the outliers output) whose input position lies
   * between MaximumMoveNoiseWidths and three times as many local noise widths
   * (read over fewer neighbours than the move test's, so curvature inflates
   * them less) outside the oriented tangent planes of at least this many of
   * its 16 nearest surface vertices, no farther sideways from each than above
   * it, and whose smoothed position still lies half that limit outside them
   * (default 4; 0 = off, the paper).
   * Such a point floats over the surface on its outer side, like a clustered
   * group of outliers whose own surface vertices shelter it from the test
   * above; the fit pulls it toward the surface, so its input height tells.
   * Points higher up stand on the surface (the vegetation over an aerial
   * scan's ground) and are not asked. Needs the inside directions of the ball
   * classification (the classifier's InsideDirection array).
   */
  vtkSetClampMacro(OverSurfaceVotes, int, 0, 16);
  vtkGetMacro(OverSurfaceVotes, int);
  ///@}

  ///@{
  /**
   * Drop, too, a kept point whose normal line passes, 3 to 12 local noise
   * widths away on either side, within 2 widths of at least this many surface
   * vertices of a denser sheet: each sees the point as far off its tangent
   * plane as OverSurfaceVotes asks (on either side), and the point's spacing
   * is 1.3 times theirs, 1.5 where the vertex faces away from it (default 3;
   * 0 = off, the paper). In a dense cloud a clustered group becomes a sheet
   * of the preliminary surface that shelters its own points from the test
   * above; the surface beneath lies along their normals. The two faces of a
   * thin part lie so too, but are equally dense. The same number of surface
   * vertices also looks along their own normals, 4 to 12 widths out, within
   * 3 widths of the line: a point so seen by vertices of one side goes when
   * it is 1.4 times sparser than their median (1.5 facing away) and a gap
   * parts it from them, since a thick group's own normals tilt while the
   * sheet's beneath do not. And it looks behind the point, 4 to 12 widths
   * against its outward normal, within 2 widths or twice its spacing of the
   * line and no farther from it than behind: a point goes when that many
   * vertices there turn its way (normals within 53 degrees of its own, or
   * of the mean of those turned its way by less when that many are and its
   * own fit tilts), none turned away lies nearer, it is 1.15 times
   * sparser than their median and a gap parts it from them. Behind a surface
   * point lies the solid, whose far face turns the other way; behind a
   * floating group lies the surface it floats over. Needs what
   * OverSurfaceVotes needs.
   */
  vtkSetClampMacro(LayerProbeVotes, int, 0, 64);
  vtkGetMacro(LayerProbeVotes, int);
  ///@}

  ///@{
  /**
   * Drop a kept point (to the outliers output) whose last fit leaves an RMS
   * residual above this many estimated noise widths (default 0 = off, the
   * paper; 1.1 measured best on closed scans). The last pass fits positions
   * the pass before smoothed: a sheet of samples leaves a fraction of the
   * noise, a thick, sparse layer of outliers off the surface several times
   * that, but so do tree canopies in aerial scans. Needs two passes or more.
   */
  vtkSetClampMacro(MaximumResidualNoiseWidths, double, 0.0, 100.0);
  vtkGetMacro(MaximumResidualNoiseWidths, double);
  ///@}

  ///@{
  /**
   * Keep detail the fits flatten (default 1.5; 0 = off, the paper): where
   * the offsets of a point's 64 nearest neighbours on the smoothed surface
   * from their fits (along the normals) vary by more than this times the
   * median over the cloud, the point keeps the excess share of its own
   * offset, a Wiener shrink. Noise varies alike everywhere; detail flattened
   * by a fit varies more. Applies only where the estimated noise is below
   * 1.3 spacings: there each fit spans many noise widths, so its bias can
   * exceed the noise.
   */
  vtkSetClampMacro(DetailVarianceRatio, double, 0.0, 100.0);
  vtkGetMacro(DetailVarianceRatio, double);
  ///@}

  ///@{
  /**
   * Fit wider spreads where the noise is thin (default 1; 0 = off, the
   * paper). Where 1.6 x MinimumSpreadSize is at least 1.2 times the spread
   * floor (the local noise under about 0.75 spacings), every kept point is fitted
   * again, every pass, to its 1.6 x MinimumSpreadSize nearest kept points;
   * after the outlier tests, which measure the narrow fits, it moves toward
   * that wide fit by 1 - d / (this many local noise widths) of the way, d
   * being how far apart the two land. On flat and gently curved parts the
   * two agree and more points average more noise away; at detail the wide
   * fit flattens it, they part and the narrow fit stays.
   */
  vtkSetClampMacro(WideFitNoiseWidths, double, 0.0, 100.0);
  vtkGetMacro(WideFitNoiseWidths, double);
  ///@}

  ///@{
  /**
   * Extend a ball spread holding fewer points to this many nearest ones
   * (default 20; 0 = off), or more where the noise is thick (see
   * SpreadFloorNoiseFactor). At low noise the preliminary surface's edges are
   * short and the spread radius holds too few points to smooth.
   */
  vtkSetMacro(MinimumSpreadSize, int);
  vtkGetMacro(MinimumSpreadSize, int);
  ///@}

  ///@{
  /**
   * Raise MinimumSpreadSize to this factor times the local noise over the
   * spacing, by at most 60 % (default 34; 0 = the fixed floor). The local
   * noise is read over fewer neighbours than the noise the spread cap
   * follows, so curvature inflates it less: a detailed surface under thin
   * noise keeps the floor its fine parts want, while a band about a spacing
   * thick is averaged over more points. Above the limit the spread radius
   * decides, since larger floors shrink parts as thin as a spread. The floor
   * used is the field data SpreadSizeFloor of the smoothed points.
   */
  vtkSetClampMacro(SpreadFloorNoiseFactor, double, 0.0, 1000.0);
  vtkGetMacro(SpreadFloorNoiseFactor, double);
  ///@}

  ///@{
  /**
   * Also remove smoothed points that float a few noise widths off a denser
   * sheet of the surface, facing the same way (default off). Removes most of a
   * clustered group of outliers pushed off the surface, or a ghost layer; it
   * also removes about 1 % of the true points where noise and features are of
   * one size, and where the noise is thick against the spacing it multiplies
   * the time of the MLS stage (about 9x on 400K points; Documentation/measurements.md
   * gives the numbers).
   */
  vtkSetMacro(RemoveFloatingPoints, bool);
  vtkGetMacro(RemoveFloatingPoints, bool);
  vtkBooleanMacro(RemoveFloatingPoints, bool);
  ///@}

  ///@{
  /** Remove outliers from port 0 (default on) or keep them flagged. */
  vtkSetMacro(DropOutliers, bool);
  vtkGetMacro(DropOutliers, bool);
  vtkBooleanMacro(DropOutliers, bool);
  ///@}

  ///@{
  /** Fill port 4 with the Delaunay balls (default off: about 6.5 balls per point). */
  vtkSetMacro(GenerateBalls, bool);
  vtkGetMacro(GenerateBalls, bool);
  vtkBooleanMacro(GenerateBalls, bool);
  ///@}

  ///@{
  /** Fill port 5 with a Cocone surface of the smoothed points (default off). */
  vtkSetMacro(GenerateFinalSurface, bool);
  vtkGetMacro(GenerateFinalSurface, bool);
  vtkBooleanMacro(GenerateFinalSurface, bool);
  ///@}

  ///@{
  /**
   * Make the final surface closed (default off: edge-manifold Cocone with its
   * small holes closed): the boundary of the smoothed points' Delaunay cells
   * that lie inside, chosen by a minimum cut that weighs each cell's side, as
   * the oriented MLS normals of its vertices see it, against the area of the
   * triangles between the two sides. No edge borders a hole and every
   * triangle faces out; a few edges may be shared by four triangles where
   * two parts touch. Open scans are closed along their convex hull. Costs
   * about 1.2 KB per kept point more than the manifold surface.
   */
  vtkSetMacro(WatertightFinalSurface, bool);
  vtkGetMacro(WatertightFinalSurface, bool);
  vtkBooleanMacro(WatertightFinalSurface, bool);
  ///@}

  ///@{
  /**
   * Threads for the per-point stages and (with TBB, from 80,000 points) the
   * Delaunay insertion; 0 (default) uses every core. Below 80,000 points the
   * insertion runs on one thread while the noise estimate runs on a second
   * (the neighbour spacing goes before, on every thread). The result does not
   * depend on it.
   */
  vtkSetMacro(NumberOfThreads, int);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /** Seconds spent in each stage by the last run. */
  vtkGetMacro(ClassificationTime, double);
  vtkGetMacro(SurfaceTime, double);
  vtkGetMacro(SmoothingTime, double);
  ///@}

  /** Number of outliers removed by the last run (NaN/Inf points included). */
  vtkGetMacro(NumberOfOutliers, vtkIdType);

protected:
  vtkDelaunayMLSSmoothing();
  ~vtkDelaunayMLSSmoothing() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Rho = 1.5;
  int KNeighbors = 5;
  int BigBallRule = ALL_VERTICES;
  double ThetaFF = 10.0;
  double ThetaIF = 5.0;
  bool TraverseSparseCells = true;
  double OutlierSpacingFactor = 3.0;
  bool LeaveOutSparsePoints = true;
  int Labeling = 0;
  int SampleSide = INNER_BALLS;
  double SparseSampleFactor = 3.0;
  double SparseLayerFactor = 1.5;
  double EdgeSpacingFactor = 3.0;
  double MinimumComponentFraction = 0.05;
  double SpreadScale = 1.0;
  bool ManifoldSurface = false;
  int MaximumHoleEdges = 8;
  double CoconeAngle = 22.5;
  double MaximumEdgeFactor = 0.0;
  int SpreadMode = BALL;
  int SpreadCenter = AT_POINT;
  int Kernel = BOX;
  int KeepRule = NEAR_ANY_SURFACE_VERTEX;
  int PolynomialDegree = 2;
  int NumberOfPasses = 2;
  int MinimumPointsQuadratic = 6;
  int MinimumPointsPlane = 3;
  double RadiusClamp = 0.0;
  double ResidualThreshold = 0.0;
  double SameSideTolerance = 3.0;
  double SheetGapRatio = 2.0;
  double SheetGapNoiseWidths = 0.75;
  int MaximumSpreadSize = 96;
  double SpreadSizeNoiseFactor = 20.0;
  double KeepNoiseWidths = 4.0;
  double MaximumMoveNoiseWidths = 4.0;
  double IsolatedMoveNoiseWidths = 3.5;
  int OverSurfaceVotes = 4;
  int LayerProbeVotes = 3;
  double MaximumResidualNoiseWidths = 0.0;
  double DetailVarianceRatio = 1.5;
  double WideFitNoiseWidths = 1.0;
  int MinimumSpreadSize = 20;
  double SpreadFloorNoiseFactor = 34.0;
  bool RemoveFloatingPoints = false;
  bool DropOutliers = true;
  bool GenerateBalls = false;
  bool GenerateFinalSurface = false;
  bool WatertightFinalSurface = false;
  int NumberOfThreads = 0;

  double ClassificationTime = 0.0;
  double SurfaceTime = 0.0;
  double SmoothingTime = 0.0;
  vtkIdType NumberOfOutliers = 0;

private:
  vtkDelaunayMLSSmoothing(const vtkDelaunayMLSSmoothing&) = delete;
  void operator=(const vtkDelaunayMLSSmoothing&) = delete;
};

#endif
