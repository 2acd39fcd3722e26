// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDelaunayKernelMLS
 * @brief   MLS projection of a point cloud with the Delaunay kernel of a preliminary surface
 *
 * Third stage of the DelaunayMLS method. Input 0 is the point cloud; input 1
 * the preliminary surface (vtkDelaunayPreliminarySurface), whose
 * `vtkOriginalPointIds` name its vertices among the points of input 0 (without
 * that array vertices are matched by position).
 *
 * The spread radius of a surface vertex is its distance to its farthest
 * neighbour on the surface; a point not on the surface takes the radius of its
 * nearest surface vertex. Points within no surface vertex's radius (nor
 * KeepNoiseWidths noise widths) are outliers (KeepRule), and so are points
 * their fit moves, or that lie over the tangent planes of their three nearest
 * surface vertices, farther than MaximumMoveNoiseWidths noise widths, or that
 * their fit moves IsolatedMoveNoiseWidths local widths while sparser than
 * their whole spread, or that lay as far, but not three times as far, outside
 * the oriented tangent planes of OverSurfaceVotes of their 16 nearest surface
 * vertices, or a few widths off LayerProbeVotes vertices of a denser sheet
 * along their normal or the vertices', or behind them and turned their way.
 * Each kept point is projected onto a
 * plane + polynomial fitted, with the Box (0/1) or Gaussian kernel, to its
 * spread: its 1-ring (ONE_RING) or the kept points within its spread radius
 * (BALL, default). NumberOfPasses Jacobi passes are made. Where the noise is
 * thinner than 1.3 spacings, a point whose neighbours' offsets from their fits
 * vary more than DetailVarianceRatio times the cloud's median keeps the excess
 * share of its own offset. Where the noise is thinner than about 0.75
 * spacings, each point also takes part of a fit to its 1.6 x
 * MinimumSpreadSize nearest points, the more the nearer the two fits land
 * (WideFitNoiseWidths).
 * Normals are oriented outward when input 0 carries
 * the classifier's `InsideDirection` array.
 *
 * Output ports: 0 "Smoothed Points" (as vtkDelaunayMLSSmoothing port 0),
 * 1 "Smoothed Surface" (input 1's connectivity, smoothed vertices),
 * 2 "Outliers" (removed points at their input positions).
 *
 * @sa vtkDelaunayMLSSmoothing vtkDelaunayPreliminarySurface
 */
#ifndef vtkDelaunayKernelMLS_h
#define vtkDelaunayKernelMLS_h

#include "DelaunayMLSModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class DELAUNAYMLS_EXPORT vtkDelaunayKernelMLS : public vtkPolyDataAlgorithm
{
public:
  static vtkDelaunayKernelMLS* New();
  vtkTypeMacro(vtkDelaunayKernelMLS, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The preliminary surface (input port 1). */
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSurfaceData(vtkDataObject* surface) { this->SetInputData(1, surface); }

  ///@{
  /** 0: 1-ring spreads (the paper); 1: ball spreads (default). */
  vtkSetMacro(SpreadMode, int);
  vtkGetMacro(SpreadMode, int);
  ///@}

  ///@{
  /** Centre of the spread ball of a non-surface point: 0 the point (default), 1 its surface vertex.
   */
  vtkSetMacro(SpreadCenter, int);
  vtkGetMacro(SpreadCenter, int);
  ///@}

  ///@{
  /** 0: Box (Delaunay) kernel (default); 1: Gaussian. */
  vtkSetMacro(Kernel, int);
  vtkGetMacro(Kernel, int);
  ///@}

  ///@{
  /** 0: keep points near any surface vertex (default, the paper); 1: near the nearest one. */
  vtkSetMacro(KeepRule, int);
  vtkGetMacro(KeepRule, int);
  ///@}

  ///@{
  /** Degree of the height polynomial, 0..2 (default 2). */
  vtkSetMacro(PolynomialDegree, int);
  vtkGetMacro(PolynomialDegree, int);
  ///@}

  ///@{
  /** Jacobi passes (default 2). */
  vtkSetMacro(NumberOfPasses, int);
  vtkGetMacro(NumberOfPasses, int);
  ///@}

  ///@{
  /** Smallest spread for a quadratic (6) and for a plane (3). */
  vtkSetMacro(MinimumPointsQuadratic, int);
  vtkGetMacro(MinimumPointsQuadratic, int);
  vtkSetMacro(MinimumPointsPlane, int);
  vtkGetMacro(MinimumPointsPlane, int);
  ///@}

  ///@{
  /** Clamp spread radii to this multiple of their median (0 = off). */
  vtkSetMacro(RadiusClamp, double);
  vtkGetMacro(RadiusClamp, double);
  ///@}

  ///@{
  /** Residual outlier test threshold in robust deviations (0 = off). */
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
  /** Most points of a ball spread, the nearest to its centre (default 96; 0 = all). */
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
   * Fewest points of a ball spread, the nearest to its centre (default 20;
   * 0 = off), raised where the noise is thick (see SpreadFloorNoiseFactor).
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
   * Also remove smoothed points floating a few noise widths off a denser sheet
   * facing the same way (default off; needs the classifier's InsideDirection).
   */
  vtkSetMacro(RemoveFloatingPoints, bool);
  vtkGetMacro(RemoveFloatingPoints, bool);
  vtkBooleanMacro(RemoveFloatingPoints, bool);
  ///@}

  ///@{
  /** Remove outliers from port 0 (default) or keep them flagged. */
  vtkSetMacro(DropOutliers, bool);
  vtkGetMacro(DropOutliers, bool);
  vtkBooleanMacro(DropOutliers, bool);
  ///@}

  ///@{
  /** Multiply spread radii by this factor for ball spreads (default 1, in [0.25, 10]). */
  vtkSetMacro(SpreadScale, double);
  vtkGetMacro(SpreadScale, double);
  ///@}

  ///@{
  /** Threads (0 = every core, default). */
  vtkSetMacro(NumberOfThreads, int);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

protected:
  vtkDelaunayKernelMLS();
  ~vtkDelaunayKernelMLS() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SpreadMode = 1;
  int SpreadCenter = 0;
  int Kernel = 0;
  int KeepRule = 0;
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
  double SpreadScale = 1.0;
  int NumberOfThreads = 0;

private:
  vtkDelaunayKernelMLS(const vtkDelaunayKernelMLS&) = delete;
  void operator=(const vtkDelaunayKernelMLS&) = delete;
};

#endif
