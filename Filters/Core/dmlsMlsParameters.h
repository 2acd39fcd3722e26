// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The parameters of the Delaunay-kernel MLS projection (stage 3), with the
 * measured reasons for their defaults.
 */
#ifndef dmlsMlsParameters_h
#define dmlsMlsParameters_h

#include "dmlsNoiseEstimate.h"

#include <cstdint>

namespace dmls
{
enum class SpreadMode : std::uint8_t
{
  OneRing = 0, // surface vertices: themselves and their 1-ring (the paper)
  Ball = 1     // every point: the kept points within the spread radius
};

enum class SpreadCenter : std::uint8_t
{
  AtPoint = 0,        // ball of radius r_s around the point itself
  AtSurfaceVertex = 1 // ball of radius r_s around its nearest surface vertex s
};

enum class KernelShape : std::uint8_t
{
  Box = 0,     // the Delaunay kernel: weight 1 inside the spread
  Gaussian = 1 // exp(-d^2 / r^2)
};

enum class KeepRule : std::uint8_t
{
  NearAnySurfaceVertex = 0,    // the paper: within r_q of some surface vertex q
  NearNearestSurfaceVertex = 1 // within r_s of the nearest surface vertex s
};

struct MlsParameters
{
  SpreadMode Spread = SpreadMode::Ball;
  SpreadCenter Center = SpreadCenter::AtPoint;
  KernelShape Kernel = KernelShape::Box;
  KeepRule Keep = KeepRule::NearAnySurfaceVertex;
  int PolynomialDegree = 2; // 0 or 1: plane only, 2: quadratic
  int Passes = 2;
  int MinimumPointsQuadratic = 6;
  int MinimumPointsPlane = 3;
  /**
   * Multiply the spread radius by this factor when collecting ball spreads
   * (1 = the Delaunay radius itself). The outlier test always uses the radius itself.
   */
  double SpreadScale = 1.0;
  /** Clamp every spread radius to this multiple of the median (0 = off). */
  double RadiusClamp = 0.0;
  /**
   * Remove kept points farther than this many robust residual deviations from
   * their fitted surface (0 = off).
   */
  double ResidualThreshold = 0.0;
  /**
   * Keep only this many points of a ball spread, the nearest to its centre
   * (0 = all). Where the noisy band is much thicker than the spacing, spreads
   * hold hundreds of points; the nearest ones fit thin parts better and cost less.
   */
  int MaximumSpreadSize = 96;
  /**
   * Lower that cap to this factor times (noise / spacing)^2, never below
   * MinimumSpreadSize; 0 = the fixed cap. Both are estimated from a sample
   * of the points: the RMS residual of a quadratic fit to each one's 128
   * nearest, and the spacing their disc implies. A spread then covers a disc
   * of about 2.5 noise widths: few points where the noise is thin, which
   * keeps thin parts and high curvature. Measured in Documentation/measurements.md.
   */
  double SpreadSizeNoiseFactor = 20.0;
  /**
   * Keep, besides the points within the spread radius of a surface vertex,
   * those within this many estimated noise widths of one (0 = the spread
   * radius alone, the paper). Where the noise is thick against the spacing the
   * band's tails reach past the radius. Measured in Documentation/measurements.md.
   */
  double KeepNoiseWidths = 4.0;
  /**
   * Extend a ball spread holding fewer points to this many nearest (0 = off;
   * raised by SpreadFloorNoiseFactor). At low noise the preliminary surface's
   * edges are short and a ball of the spread radius holds a handful of
   * points, too few to smooth.
   */
  int MinimumSpreadSize = 20;
  /**
   * Raise that floor to this factor times (local noise / spacing), by at most
   * SpreadFloorRaiseLimit, and the spread cap to the floor where it is lower
   * (0 = the fixed floor). The local noise is
   * NoiseEstimate::LocalNoise, which curvature inflates less than the
   * 128-point noise the cap follows, so a detailed surface under thin noise
   * keeps the small floor its fine parts want, while a band near a spacing
   * thick averages over more points. Above the limit the spread radius
   * decides: larger floors shrink parts as thin as a spread. Measured in
   * Documentation/measurements.md.
   */
  double SpreadFloorNoiseFactor = 34.0;
  static constexpr double SpreadFloorRaiseLimit = 1.6;
  /**
   * Drop smoothed points that float a few noise widths off a denser sheet of
   * the surface (clustered outliers, ghost layers). Measured: fewer outliers
   * survive but about 1 % of the true points go with them (Documentation/measurements.md).
   */
  bool RemoveFloatingPoints = false;
  /**
   * From the second pass on, fit each point only to the spread points whose
   * tangent plane of the last pass passes within this many robust noise widths
   * of it (the spread's median movement so far), so that the far side of a
   * thin part or the other face of a sharp edge does not pull it (0 = off:
   * the paper's kernel). Measured in Documentation/measurements.md: slightly better everywhere.
   */
  double SameSideTolerance = 3.0;
  /**
   * Two sheets in one spread (the faces of a thin part): when the heights of
   * the spread over the point's plane, in increasing order, jump by more than
   * this factor past the nearest quarter, only the points below the jump are
   * fitted (0 = off: the paper's kernel). Measured in Documentation/measurements.md.
   */
  double SheetGapRatio = 2.0;
  /**
   * The same test also splits at a smaller jump, above 1.5 times the height
   * below it, when the jump is wider than this many estimated noise widths
   * (0 = the ratio alone). Within one noisy sheet the sorted heights never
   * part by that much; at low noise the far face of a thin part lies only a
   * factor 1.5 to 2 above the near one's highest points. Needs SheetGapRatio.
   */
  double SheetGapNoiseWidths = 0.75;
  /**
   * Drop a kept point whose projection moves it farther than this many
   * estimated noise widths, or, when it is not a surface vertex, which lies
   * that high over the fitted tangent planes of each of its three nearest
   * surface vertices (0 = off, the paper). A sample lies within a few noise
   * widths of the surface it was taken from; an outlier that the keep margin
   * or a long spread radius let in does not, even when its neighbours are
   * outliers too and its own fit hardly moves it. Measured in Documentation/measurements.md.
   */
  double MaximumMoveNoiseWidths = 4.0;
  /**
   * Drop, too, a kept point that its fit moves farther than this many local
   * noise widths (NoiseEstimate::LocalNoise) and that is isolated: its
   * 5-nearest spacing exceeds IsolatedSpacingRatio times that of every other
   * point of its spread (0 = off, the paper). A scattered outlier a few noise
   * widths off the surface lies under the move test's limit where curvature
   * inflates the 128-point noise, and its fit lands it on the surface. A
   * sample of the noise band's tail is not so isolated: over a thin band it
   * lies within the spacing of its neighbours, and in a thick one its spread
   * mates in the tail are nearly as sparse. Measured in Documentation/measurements.md.
   */
  double IsolatedMoveNoiseWidths = 3.5;
  static constexpr double IsolatedSpacingRatio = 1.25;
  /**
   * Drop a kept point whose input position lies more than
   * MaximumMoveNoiseWidths local noise widths (NoiseEstimate::LocalNoise,
   * which curvature inflates less), but less than OverSurfaceHeightRange
   * times that, outside the oriented tangent planes of at least this many of
   * its 16 nearest surface vertices, no farther sideways from each than above
   * it, and whose smoothed position still lies half the limit outside them
   * (0 = off, the paper). It floats over the surface on its outer side: a
   * clustered group of outliers, whose own surface vertices shelter it from
   * the test above. The fit pulls such a point toward the surface beneath
   * (smoothed heights are about half the input ones), so the input height is
   * the one that tells. The groups' points that survive the other tests lie
   * 4.5-8.5 local widths out; the low vegetation over an aerial scan's ground
   * that these votes would take lies 13-36 widths up, hence the range. Needs
   * the inside directions of the ball classification, and is skipped where
   * the noise hides the sides (UnresolvedNoise::WarningShare). Fewer votes
   * remove more of the groups and more true points where the noise is thick
   * (Documentation/measurements.md).
   */
  int OverSurfaceVotes = 4;
  static constexpr int OverSurfaceNeighbors = 16;
  static constexpr double OverSurfaceHeightRange = 3.0;
  /**
   * Drop, too, a kept point whose normal line passes, 3 to
   * OverSurfaceHeightRange x MaximumMoveNoiseWidths local noise widths away on
   * either side, within 2 widths of at least this many surface vertices of a
   * denser sheet (0 = off): each sees the point's input position off its
   * tangent plane as the over-surface test asks, on either side, and the
   * point's spacing is LayerProbeDensityRatio times theirs
   * (LayerProbeFacingAwayDensityRatio where the vertex faces away from it).
   * Where the cloud is dense, a clustered group becomes a sheet of the
   * preliminary surface whose points have only its own vertices nearest; the
   * denser sheet beneath lies along their normals. The two faces of a thin
   * part lie so too, but are equally dense. Where the group seals the gap
   * under it, the labelling turns the surface beneath away from it, hence
   * both sides and the stricter ratio there. The spacing is each point's
   * mean distance to its 5 nearest over the whole cloud, its median over the
   * point's spread. The same votes probe along the surface vertices' own
   * normals as well: a point whose input position lies within
   * LayerNormalRadiusWidths of the normal lines of this many vertices of one
   * side, seen as above, goes when its spacing is LayerNormalDensityRatio
   * times their median (LayerProbeFacingAwayDensityRatio facing away) and a
   * gap parts it from this many of them (the kept points within a width of
   * the midpoint at most LayerNormalGapShare of those within a width of the
   * vertex): a thick layer's own normals tilt, the sheet's beneath do not,
   * and a crease or fold of the surface fills the space between. And the
   * same votes probe behind the point: a point goes when this many surface
   * vertices lie 1 to OverSurfaceHeightRange times the limit behind its input
   * position (against its outward normal), within LayerProbeRadiusWidths
   * widths or LayerBackRadiusSpacings of its 5-nearest spacing of its normal
   * line and no farther from it than behind, with normals within
   * LayerBackCosine of its own and nearer than any vertex whose normal
   * opposes its own (where its own fit tilts, this many vertices there
   * turned its way by less, the probe runs again along their mean normal),
   * its spacing is LayerBackDensityRatio times their median and a gap parts
   * it from this many of them (as above). Behind a surface point lies the
   * solid, whose far face turns the other way; behind a layer lies the sheet
   * it floats over, turned its way; the two faces of a thin part over another
   * part come closer than the noise and count twice the density, and the
   * sparse tail of a thick band has its own points between it and its sheet.
   * Needs what the over-surface test needs. Measured in Documentation/measurements.md.
   */
  int LayerProbeVotes = 3;
  static constexpr double LayerProbeNearWidths = 3.0;
  static constexpr double LayerProbeRadiusWidths = 2.0;
  static constexpr double LayerProbeDensityRatio = 1.3;
  static constexpr double LayerProbeFacingAwayDensityRatio = 1.5;
  static constexpr double LayerNormalRadiusWidths = 3.0;
  static constexpr double LayerNormalDensityRatio = 1.4;
  static constexpr double LayerNormalGapShare = 0.12;
  static constexpr double LayerBackRadiusSpacings = 2.0;
  static constexpr double LayerBackCosine = 0.6;
  static constexpr double LayerBackDensityRatio = 1.15;
  /**
   * Drop a kept point whose last fit leaves an RMS residual above this many
   * estimated noise widths (0 = off, the paper). The last pass fits the
   * positions the pass before smoothed, so a sheet of samples leaves a small
   * fraction of the noise (a median of 0.2-0.3); a layer of outliers off the
   * surface, thick and sparse, leaves 3-5 times that. Needs Passes >= 2 and
   * a quadratic fit. Off by default: tree canopies in aerial scans leave such
   * residuals too (Documentation/measurements.md); 1.1 is the measured choice for closed scans.
   */
  double MaximumResidualNoiseWidths = 0.0;
  /**
   * Where the offsets of a point's 64 nearest neighbours on the smoothed
   * surface from their fits (along the normals, after every pass and test)
   * vary by more than this times the median over the cloud, the point keeps
   * the excess share of its own offset instead of landing on its fit (a
   * Wiener shrink; 0 = off, the paper). Noise varies alike everywhere; fine
   * detail that a fit flattens varies more. Only where the noise lies below
   * DetailNoiseSpacingLimit spacings: there each fit spans a disc many noise
   * widths wide, so its bias can exceed the noise; where the noise is wider
   * the fits follow the detail, and the excess comes from parts thinner than
   * the noise, where keeping offsets brings noise back. Measured in Documentation/measurements.md.
   */
  double DetailVarianceRatio = 1.5;
  static constexpr double DetailNoiseSpacingLimit = 1.3;
  /**
   * Where SpreadFloorRaiseLimit x MinimumSpreadSize (32) is at least 1.2
   * times the spread floor (the local noise under about 0.75 spacings), every
   * kept point is fitted again, every pass, to that many nearest kept points;
   * after the outlier tests, which measure the narrow fits, it moves
   * toward that wide fit by 1 - d / (this many local noise widths) of the
   * way, d being how far apart the two land (0 = off, the paper). On flat and
   * gently curved parts the two agree and more points average more noise
   * away; at detail the wide fit flattens it, they part and the narrow one
   * stays. Measured in Documentation/measurements.md.
   */
  double WideFitNoiseWidths = 1.0;
  bool DropOutliers = true;
  /** The cloud's noise when already estimated (EstimateNoise); Noise 0 = estimate it here. */
  NoiseEstimate KnownNoise;
  int Threads = 0;

  void Validate() const;
};
} // namespace dmls

#endif
