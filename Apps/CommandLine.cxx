// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "CommandLine.h"

#include "NumberText.h"

#include "vtkDelaunayMLSSmoothing.h"
#include "vtkNew.h"

#include <cctype>
#include <climits>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <vector>

namespace dmlscli
{
namespace
{
using Filter = vtkDelaunayMLSSmoothing;

struct Option
{
  const char* Name;
  const char* Short; // or nullptr
  const char* Value; // placeholder of the value, nullptr for a flag
  const char* Help;
  // Words by which the filter's messages name the parameter the option sets.
  const char* Parameters;
  std::function<std::string(Filter*)> Shown; // the default, or nullptr
  std::function<void(const std::string& option, const std::string& value, Filter*, Settings&)> Set;
};

struct Group
{
  const char* Title;
  std::vector<Option> Options;
};

double Real(const std::string& option, const std::string& text)
{
  double value = 0.0;
  bool outOfRange = false;
  if (!ParseReal(text, value, &outOfRange))
  {
    throw UsageError(option + ": " + Quote(text) +
      (outOfRange ? " is out of the range of a double" : " is not a number"));
  }
  if (!std::isfinite(value))
  {
    throw UsageError(option + ": expects a finite number, not " + Quote(text));
  }
  return value;
}

int Integer(const std::string& option, const std::string& text, long long lowest, long long highest)
{
  long long value = 0;
  bool outOfRange = false;
  if (!ParseInteger(text, value, &outOfRange))
  {
    double real;
    if (outOfRange)
    {
      throw UsageError(option + ": " + Quote(text) + " is out of range");
    }
    throw UsageError(option + ": " + Quote(text) +
      (ParseReal(text, real) ? " is not an integer" : " is not a number"));
  }
  if (value < lowest || value > highest)
  {
    const std::string range = highest == INT_MAX
      ? ">= " + std::to_string(lowest)
      : "in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "]";
    throw UsageError(option + ": must be " + range + ", not " + Quote(text));
  }
  return static_cast<int>(value);
}

void Require(bool valid, const std::string& option, const std::string& text, const char* what)
{
  if (!valid)
  {
    throw UsageError(option + ": must be " + what + ", not " + Quote(text));
  }
}

int Choice(const std::string& option,
  const std::string& text,
  std::initializer_list<const char*> words)
{
  int index = 0;
  std::string list;
  for (const char* word : words)
  {
    if (text == word)
    {
      return index;
    }
    list += (index ? (index + 1 == static_cast<int>(words.size()) ? " or " : ", ") : "") +
      std::string(word);
    ++index;
  }
  throw UsageError(option + ": expects " + list + ", not " + Quote(text));
}

std::string Word(int value, std::initializer_list<const char*> words)
{
  int index = 0;
  for (const char* word : words)
  {
    if (index++ == value)
    {
      return word;
    }
  }
  return std::to_string(value);
}

std::string Shown(double value)
{
  return FormatReal(value);
}

const std::vector<Group>& Groups()
{
  static const std::vector<Group> groups = {
    { "Output",
      {
        { "--output",
          "-o",
          "FILE",
          "the smoothed points (required)",
          nullptr,
          nullptr,
          [](const std::string&, const std::string& v, Filter*, Settings& s) { s.Output = v; } },
        { "--outliers",
          nullptr,
          "FILE",
          "the removed points at their input positions, with vtkOriginalPointIds",
          nullptr,
          nullptr,
          [](const std::string&, const std::string& v, Filter*, Settings& s) { s.Outliers = v; } },
        { "--surface",
          nullptr,
          "FILE",
          "the preliminary surface with its vertices at their smoothed positions (.ply, .vtp or "
          ".vtk)",
          nullptr,
          nullptr,
          [](const std::string&, const std::string& v, Filter*, Settings& s) { s.Surface = v; } },
        { "--preliminary-surface",
          nullptr,
          "FILE",
          "the surface reconstructed from the points on big balls, before smoothing",
          nullptr,
          nullptr,
          [](const std::string&, const std::string& v, Filter*, Settings& s)
          { s.PreliminarySurface = v; } },
        { "--final-surface",
          nullptr,
          "FILE",
          "reconstruct a Cocone surface of the smoothed points and write it",
          nullptr,
          nullptr,
          [](const std::string&, const std::string& v, Filter* f, Settings& s)
          {
            s.FinalSurface = v;
            f->GenerateFinalSurfaceOn();
          } },
        { "--watertight",
          nullptr,
          nullptr,
          "make the final surface closed: the boundary of the inside Delaunay cells of the "
          "smoothed points, by a minimum cut (open scans are closed along their convex hull)",
          "WatertightFinalSurface",
          nullptr,
          [](const std::string&, const std::string&, Filter* f, Settings&)
          { f->WatertightFinalSurfaceOn(); } },
        { "--balls",
          nullptr,
          "FILE",
          "the Delaunay balls as centres with Radius and BallLabel (about 6.5 per point)",
          nullptr,
          nullptr,
          [](const std::string&, const std::string& v, Filter* f, Settings& s)
          {
            s.Balls = v;
            f->GenerateBallsOn();
          } },
        { "--force",
          nullptr,
          nullptr,
          "allow an output to replace the input file",
          nullptr,
          nullptr,
          [](const std::string&, const std::string&, Filter*, Settings& s) { s.Force = true; } },
        { "--quiet",
          "-q",
          nullptr,
          "print only warnings and errors",
          nullptr,
          nullptr,
          [](const std::string&, const std::string&, Filter*, Settings& s) { s.Quiet = true; } },
      } },
    { "Outliers (big Delaunay balls)",
      {
        { "--rho",
          nullptr,
          "R",
          "a Delaunay ball is big when its radius exceeds R times the mean neighbour distance of "
          "its vertices; > 0",
          "Rho",
          [](Filter* f) { return Shown(f->GetRho()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double r = Real(o, v);
            Require(r > 0.0, o, v, "> 0");
            f->SetRho(r);
          } },
        { "--k-neighbors",
          nullptr,
          "K",
          "neighbours averaged for the mean neighbour distance; >= 1",
          "KNeighbors",
          [](Filter* f) { return std::to_string(f->GetKNeighbors()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          { f->SetKNeighbors(Integer(o, v, 1, INT_MAX)); } },
        { "--big-ball-rule",
          nullptr,
          "all|any",
          "the big-ball test must hold for all four vertices of a ball, or for any one",
          "BigBallRule",
          [](Filter* f) {
            return Word(f->GetBigBallRule(), { "all", "any" });
          },
          [](const std::string& o, const std::string& v, Filter* f, Settings&) {
            f->SetBigBallRule(Choice(o, v, { "all", "any" }));
          } },
        { "--theta-ff",
          nullptr,
          "DEG",
          "two adjacent big balls intersect deeply when their boundaries meet at less than DEG "
          "degrees; in (0, 180)",
          "ThetaFF",
          [](Filter* f) { return Shown(f->GetThetaFF()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double a = Real(o, v);
            Require(a > 0.0 && a < 180.0, o, v, "in (0, 180)");
            f->SetThetaFF(a);
          } },
        { "--theta-if",
          nullptr,
          "DEG",
          "a big ball and the outside intersect deeply below DEG degrees; in (0, 90)",
          "ThetaIF",
          [](Filter* f) { return Shown(f->GetThetaIF()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double a = Real(o, v);
            Require(a > 0.0 && a < 90.0, o, v, "in (0, 90)");
            f->SetThetaIF(a);
          } },
        { "--no-traverse-sparse-cells",
          nullptr,
          nullptr,
          "do not let the walk from the outside cross cells that touch sparse points (by default "
          "it does, so scattered outliers cannot cut the outside into pieces)",
          "TraverseSparseCells",
          nullptr,
          [](const std::string&, const std::string&, Filter* f, Settings&)
          { f->TraverseSparseCellsOff(); } },
        { "--outlier-spacing-factor",
          nullptr,
          "F",
          "a point is sparse when its mean neighbour distance exceeds F times the median; >= 1",
          "OutlierSpacingFactor",
          [](Filter* f) { return Shown(f->GetOutlierSpacingFactor()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 1.0, o, v, ">= 1");
            f->SetOutlierSpacingFactor(x);
          } },
        { "--triangulate-sparse-points",
          nullptr,
          nullptr,
          "triangulate the sparse points too (by default they are left out of the Delaunay "
          "triangulation unless more than a tenth of the points are sparse, so that scattered "
          "outliers do not cut the space around the surface into small cells)",
          "LeaveOutSparsePoints",
          nullptr,
          [](const std::string&, const std::string&, Filter* f, Settings&)
          { f->LeaveOutSparsePointsOff(); } },
        { "--labeling",
          nullptr,
          "walk|confidence",
          "how big balls are split into inner and outer: the walk from the outside (the paper) or "
          "propagated in/out confidences (removes clustered outliers, loses thin parts)",
          "Labeling",
          [](Filter* f) {
            return Word(f->GetLabeling(), { "walk", "confidence" });
          },
          [](const std::string& o, const std::string& v, Filter* f, Settings&) {
            f->SetLabeling(Choice(o, v, { "walk", "confidence" }));
          } },
        { "--keep-outliers",
          nullptr,
          nullptr,
          "keep every input point in the output and mark the outliers in an Outlier array (by "
          "default they are removed)",
          "DropOutliers",
          nullptr,
          [](const std::string&, const std::string&, Filter* f, Settings&)
          { f->DropOutliersOff(); } },
      } },
    { "Preliminary surface (Cocone)",
      {
        { "--sample-side",
          nullptr,
          "inner|outer",
          "the points on inner or on outer big balls make the preliminary surface",
          "SampleSide",
          [](Filter* f) {
            return Word(f->GetSampleSide(), { "inner", "outer" });
          },
          [](const std::string& o, const std::string& v, Filter* f, Settings&) {
            f->SetSampleSide(Choice(o, v, { "inner", "outer" }));
          } },
        { "--cocone-angle",
          nullptr,
          "DEG",
          "Cocone half-angle in degrees; in (0, 90)",
          "CoconeAngle",
          [](Filter* f) { return Shown(f->GetCoconeAngle()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double a = Real(o, v);
            Require(a > 0.0 && a < 90.0, o, v, "in (0, 90)");
            f->SetCoconeAngle(a);
          } },
        { "--maximum-edge-factor",
          nullptr,
          "F",
          "drop triangles whose longest edge exceeds F times the median edge, 0 keeps all; >= 0",
          "MaximumEdgeFactor",
          [](Filter* f) { return Shown(f->GetMaximumEdgeFactor()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0, o, v, ">= 0");
            f->SetMaximumEdgeFactor(x);
          } },
        { "--manifold-surface",
          nullptr,
          nullptr,
          "keep at most two triangles per edge of the preliminary surface (the final surface "
          "always "
          "is)",
          "ManifoldSurface",
          nullptr,
          [](const std::string&, const std::string&, Filter* f, Settings&)
          { f->ManifoldSurfaceOn(); } },
        { "--maximum-hole-edges",
          nullptr,
          "N",
          "close the holes of a manifold surface (the final surface, or with --manifold-surface) "
          "bounded by at most N edges; 0 = none",
          "MaximumHoleEdges",
          [](Filter* f) { return Shown(f->GetMaximumHoleEdges()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          { f->SetMaximumHoleEdges(Integer(o, v, 0, 1000)); } },
        { "--sparse-sample-factor",
          nullptr,
          "F",
          "leave out of the surface sample points whose spacing exceeds F times the median, 0 = "
          "off; 0 or >= 1",
          "SparseSampleFactor",
          [](Filter* f) { return Shown(f->GetSparseSampleFactor()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x == 0.0 || x >= 1.0, o, v, "0 or >= 1");
            f->SetSparseSampleFactor(x);
          } },
        { "--sparse-layer-factor",
          nullptr,
          "F",
          "leave out of the surface sample points of a layer F times sparser than the sheet within "
          "6 spacings / 10 noise widths of them (clustered outliers), 0 = off; 0 or >= 1",
          "SparseLayerFactor",
          [](Filter* f) { return Shown(f->GetSparseLayerFactor()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x == 0.0 || x >= 1.0, o, v, "0 or >= 1");
            f->SetSparseLayerFactor(x);
          } },
        { "--edge-spacing-factor",
          nullptr,
          "F",
          "drop triangles with an edge longer than F times the smaller spacing of its ends, 0 = "
          "off; >= 0",
          "EdgeSpacingFactor",
          [](Filter* f) { return Shown(f->GetEdgeSpacingFactor()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0, o, v, ">= 0");
            f->SetEdgeSpacingFactor(x);
          } },
        { "--minimum-component-fraction",
          nullptr,
          "F",
          "drop surface pieces with fewer vertices than F times the largest piece and edges over "
          "twice as long, 0 = off; in [0, 1]",
          "MinimumComponentFraction",
          [](Filter* f) { return Shown(f->GetMinimumComponentFraction()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 1.0, o, v, "in [0, 1]");
            f->SetMinimumComponentFraction(x);
          } },
      } },
    { "Smoothing (Delaunay-kernel MLS)",
      {
        { "--spread",
          nullptr,
          "one-ring|ball",
          "the spread of a surface vertex: its 1-ring, or every kept point within its spread "
          "radius",
          "SpreadMode",
          [](Filter* f) {
            return Word(f->GetSpreadMode(), { "one-ring", "ball" });
          },
          [](const std::string& o, const std::string& v, Filter* f, Settings&) {
            f->SetSpreadMode(Choice(o, v, { "one-ring", "ball" }));
          } },
        { "--spread-scale",
          nullptr,
          "F",
          "multiply spread radii by F for ball spreads; in [0.25, 10]",
          "SpreadScale",
          [](Filter* f) { return Shown(f->GetSpreadScale()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.25 && x <= 10.0, o, v, "in [0.25, 10]");
            f->SetSpreadScale(x);
          } },
        { "--spread-center",
          nullptr,
          "point|surface-vertex",
          "centre of the spread ball of a point that is not a surface vertex",
          "SpreadCenter",
          [](Filter* f) {
            return Word(f->GetSpreadCenter(), { "point", "surface-vertex" });
          },
          [](const std::string& o, const std::string& v, Filter* f, Settings&) {
            f->SetSpreadCenter(Choice(o, v, { "point", "surface-vertex" }));
          } },
        { "--kernel",
          nullptr,
          "box|gaussian",
          "MLS weights: 0/1 (the Delaunay kernel) or Gaussian",
          "Kernel",
          [](Filter* f) {
            return Word(f->GetKernel(), { "box", "gaussian" });
          },
          [](const std::string& o, const std::string& v, Filter* f, Settings&) {
            f->SetKernel(Choice(o, v, { "box", "gaussian" }));
          } },
        { "--keep-rule",
          nullptr,
          "any|nearest",
          "keep the points within the spread radius of any surface vertex, or of their nearest one",
          "KeepRule",
          [](Filter* f) {
            return Word(f->GetKeepRule(), { "any", "nearest" });
          },
          [](const std::string& o, const std::string& v, Filter* f, Settings&) {
            f->SetKeepRule(Choice(o, v, { "any", "nearest" }));
          } },
        { "--degree",
          nullptr,
          "0|1|2",
          "degree of the fitted height polynomial",
          "PolynomialDegree",
          [](Filter* f) { return std::to_string(f->GetPolynomialDegree()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          { f->SetPolynomialDegree(Integer(o, v, 0, 2)); } },
        { "--passes",
          nullptr,
          "N",
          "MLS passes, each fitting on the previous positions; in [1, 100]",
          "NumberOfPasses Passes",
          [](Filter* f) { return std::to_string(f->GetNumberOfPasses()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          { f->SetNumberOfPasses(Integer(o, v, 1, 100)); } },
        { "--min-points-quadratic",
          nullptr,
          "N",
          "smallest spread fitted with a quadratic; >= 6",
          "MinimumPointsQuadratic",
          [](Filter* f) { return std::to_string(f->GetMinimumPointsQuadratic()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          { f->SetMinimumPointsQuadratic(Integer(o, v, 6, INT_MAX)); } },
        { "--min-points-plane",
          nullptr,
          "N",
          "smallest spread fitted with a plane; >= 3",
          "MinimumPointsPlane",
          [](Filter* f) { return std::to_string(f->GetMinimumPointsPlane()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          { f->SetMinimumPointsPlane(Integer(o, v, 3, INT_MAX)); } },
        { "--radius-clamp",
          nullptr,
          "F",
          "clamp spread radii to F times their median; 0 (off) or >= 1",
          "RadiusClamp",
          [](Filter* f) { return Shown(f->GetRadiusClamp()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x == 0.0 || x >= 1.0, o, v, "0 or >= 1");
            f->SetRadiusClamp(x);
          } },
        { "--residual-threshold",
          nullptr,
          "F",
          "remove kept points that moved more than F robust deviations of their spread's "
          "displacements; 0 (off) or > 0",
          "ResidualThreshold",
          [](Filter* f) { return Shown(f->GetResidualThreshold()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0, o, v, ">= 0");
            f->SetResidualThreshold(x);
          } },
        { "--same-side-tolerance",
          nullptr,
          "F",
          "from the second pass on, fit a point only to the spread points whose last tangent "
          "plane passes within F noise widths of it (thin parts, sharp edges); 0 (off) or > 0",
          "SameSideTolerance",
          [](Filter* f) { return Shown(f->GetSameSideTolerance()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 100.0, o, v, "in [0, 100]");
            f->SetSameSideTolerance(x);
          } },
        { "--sheet-gap-ratio",
          nullptr,
          "F",
          "fit only the near sheet of a spread whose heights over the point's plane jump by more "
          "than F (the faces of a thin part); 0 (off) or > 1",
          "SheetGapRatio",
          [](Filter* f) { return Shown(f->GetSheetGapRatio()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x == 0.0 || (x > 1.0 && x <= 100.0), o, v, "0 or in (1, 100]");
            f->SetSheetGapRatio(x);
          } },
        { "--sheet-gap-noise-widths",
          nullptr,
          "F",
          "also split a spread at a jump above 1.5 x the height below it and wider than F "
          "estimated noise widths; 0 = the ratio alone",
          "SheetGapNoiseWidths",
          [](Filter* f) { return Shown(f->GetSheetGapNoiseWidths()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 100.0, o, v, "in [0, 100]");
            f->SetSheetGapNoiseWidths(x);
          } },
        { "--maximum-spread-size",
          nullptr,
          "N",
          "keep only the N points of a ball spread nearest to its centre; 0 (all) or >= 6",
          "MaximumSpreadSize",
          [](Filter* f) { return Shown(f->GetMaximumSpreadSize()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const int x = Integer(o, v, 0, 1000000);
            Require(x == 0 || x >= 6, o, v, "0 or in [6, 1000000]");
            f->SetMaximumSpreadSize(x);
          } },
        { "--spread-size-noise-factor",
          nullptr,
          "F",
          "lower that cap to F x (noise / spacing)^2, both estimated from the cloud, never below "
          "the minimum spread size; 0 = the fixed cap",
          "SpreadSizeNoiseFactor",
          [](Filter* f) { return Shown(f->GetSpreadSizeNoiseFactor()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 1000000.0, o, v, "in [0, 1000000]");
            f->SetSpreadSizeNoiseFactor(x);
          } },
        { "--keep-noise-widths",
          nullptr,
          "F",
          "also keep the points within F estimated noise widths of a surface vertex (the tails of "
          "a thick noise band); 0 = the spread radius alone",
          "KeepNoiseWidths",
          [](Filter* f) { return Shown(f->GetKeepNoiseWidths()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 100.0, o, v, "in [0, 100]");
            f->SetKeepNoiseWidths(x);
          } },
        { "--maximum-move-noise-widths",
          nullptr,
          "F",
          "drop, as an outlier, a kept point that its fit moves, or that lies over the tangent "
          "planes of its three nearest surface vertices, farther than F estimated noise widths; 0 "
          "= off",
          "MaximumMoveNoiseWidths",
          [](Filter* f) { return Shown(f->GetMaximumMoveNoiseWidths()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 100.0, o, v, "in [0, 100]");
            f->SetMaximumMoveNoiseWidths(x);
          } },
        { "--isolated-move-noise-widths",
          nullptr,
          "F",
          "drop, as an outlier, a kept point that its fit moves farther than F local noise "
          "widths and whose 5-nearest spacing exceeds 1.25 times that of every other point of "
          "its spread (a scattered outlier near the surface); 0 = off",
          "IsolatedMoveNoiseWidths",
          [](Filter* f) { return Shown(f->GetIsolatedMoveNoiseWidths()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 100.0, o, v, "in [0, 100]");
            f->SetIsolatedMoveNoiseWidths(x);
          } },
        { "--over-surface-votes",
          nullptr,
          "N",
          "drop, as an outlier, a kept point lying between --maximum-move-noise-widths and "
          "three times as many local noise widths (read over fewer neighbours, so curvature "
          "inflates them less) outside the oriented tangent planes of N of its 16 nearest "
          "surface vertices, and still half that limit out once smoothed (a group floating "
          "over the surface); 0 = off",
          "OverSurfaceVotes",
          [](Filter* f) { return std::to_string(f->GetOverSurfaceVotes()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          { f->SetOverSurfaceVotes(Integer(o, v, 0, 16)); } },
        { "--layer-probe-votes",
          nullptr,
          "N",
          "drop, as an outlier, a kept point whose normal line passes, 3 to 12 local noise widths "
          "away on either side, within 2 widths of N surface vertices of a sheet 1.3 times denser "
          "(1.5 where it faces away) that see it that far off their tangent planes (a group that "
          "is a sheet of its own in a dense cloud), or whose input position lies 4 to 12 widths "
          "out within 3 widths of the normal lines of N vertices of a sheet 1.4 times denser (1.5 "
          "facing away), a gap between, or that has N vertices 4 to 12 widths behind it, turned "
          "its way, of a sheet 1.15 times denser, a gap between; 0 = off",
          "LayerProbeVotes",
          [](Filter* f) { return std::to_string(f->GetLayerProbeVotes()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          { f->SetLayerProbeVotes(Integer(o, v, 0, 64)); } },
        { "--maximum-residual-noise-widths",
          nullptr,
          "F",
          "drop, as an outlier, a kept point whose last fit leaves an RMS residual above F "
          "estimated noise widths (needs two passes; 1.1 suits closed scans, not aerial ones); "
          "0 = off",
          "MaximumResidualNoiseWidths",
          [](Filter* f) { return Shown(f->GetMaximumResidualNoiseWidths()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 100.0, o, v, "in [0, 100]");
            f->SetMaximumResidualNoiseWidths(x);
          } },
        { "--detail-variance-ratio",
          nullptr,
          "R",
          "keep detail the fits flatten: where the offsets of a point's 64 nearest smoothed "
          "neighbours from their fits vary by more than R times the cloud's median, the point "
          "keeps the excess share of its offset (only where the noise is below 1.3 spacings); "
          "0 = off",
          "DetailVarianceRatio",
          [](Filter* f) { return Shown(f->GetDetailVarianceRatio()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 100.0, o, v, "in [0, 100]");
            f->SetDetailVarianceRatio(x);
          } },
        { "--wide-fit-noise-widths",
          nullptr,
          "W",
          "where the noise is thinner than about 0.75 spacings, also fit each point to 1.6 times "
          "the spread floor's nearest points and move it toward that fit by 1 - d / (W local "
          "noise widths) of the way, d being how far apart the two fits land; 0 = off",
          "WideFitNoiseWidths",
          [](Filter* f) { return Shown(f->GetWideFitNoiseWidths()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 100.0, o, v, "in [0, 100]");
            f->SetWideFitNoiseWidths(x);
          } },
        { "--minimum-spread-size",
          nullptr,
          "N",
          "extend a ball spread holding fewer than N points to the N nearest; 0 (off) or >= 6",
          "MinimumSpreadSize",
          [](Filter* f) { return Shown(f->GetMinimumSpreadSize()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const int x = Integer(o, v, 0, 1000000);
            Require(x == 0 || x >= 6, o, v, "0 or in [6, 1000000]");
            f->SetMinimumSpreadSize(x);
          } },
        { "--spread-floor-noise-factor",
          nullptr,
          "F",
          "raise that floor to F x (local noise / spacing), estimated from the cloud, by at most "
          "60 %; 0 = the fixed floor",
          "SpreadFloorNoiseFactor",
          [](Filter* f) { return Shown(f->GetSpreadFloorNoiseFactor()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          {
            const double x = Real(o, v);
            Require(x >= 0.0 && x <= 1000.0, o, v, "in [0, 1000]");
            f->SetSpreadFloorNoiseFactor(x);
          } },
        { "--remove-floating",
          nullptr,
          nullptr,
          "also remove smoothed points floating a few noise widths off a denser sheet facing the "
          "same way (clustered outliers, ghost layers; costs about 1 % of the true points)",
          "RemoveFloatingPoints",
          nullptr,
          [](const std::string&, const std::string&, Filter* f, Settings&)
          { f->RemoveFloatingPointsOn(); } },
      } },
    { "Other",
      {
        { "--threads",
          nullptr,
          "N",
          "threads for the per-point stages and (from 80,000 points) the Delaunay "
          "insertion, 0 uses every core; below 80,000 points the noise estimate runs "
          "beside the insertion's one thread",
          "NumberOfThreads",
          [](Filter* f) { return std::to_string(f->GetNumberOfThreads()); },
          [](const std::string& o, const std::string& v, Filter* f, Settings&)
          { f->SetNumberOfThreads(Integer(o, v, 0, 4096)); } },
        { "--help",
          "-h",
          nullptr,
          "print this help and exit",
          nullptr,
          nullptr,
          [](const std::string&, const std::string&, Filter*, Settings& s) { s.Help = true; } },
        { "--version",
          nullptr,
          nullptr,
          "print the version and exit",
          nullptr,
          nullptr,
          [](const std::string&, const std::string&, Filter*, Settings& s) { s.Version = true; } },
      } },
  };
  return groups;
}

const Option* Find(const std::string& name)
{
  for (const Group& group : Groups())
  {
    for (const Option& option : group.Options)
    {
      if (name == option.Name || (option.Short && name == option.Short))
      {
        return &option;
      }
    }
  }
  return nullptr;
}

void Wrap(std::ostringstream& out, const std::string& head, const std::string& text)
{
  constexpr std::size_t indent = 34;
  constexpr std::size_t width = 100;
  std::string line = head;
  if (line.size() + 1 >= indent)
  {
    out << line << "\n";
    line.clear();
  }
  line.resize(indent, ' ');
  std::istringstream words(text);
  std::string word;
  bool first = true;
  while (words >> word)
  {
    if (!first && line.size() + 1 + word.size() > width)
    {
      out << line << "\n";
      line.assign(indent, ' ');
      first = true;
    }
    line += (first ? "" : " ") + word;
    first = false;
  }
  out << line << "\n";
}

bool ContainsWord(const std::string& text, const std::string& word)
{
  std::size_t at = text.find(word);
  while (at != std::string::npos)
  {
    const bool before = at == 0 || !std::isalnum(static_cast<unsigned char>(text[at - 1]));
    const std::size_t after = at + word.size();
    const bool behind =
      after == text.size() || !std::isalnum(static_cast<unsigned char>(text[after]));
    if (before && behind)
    {
      return true;
    }
    at = text.find(word, at + 1);
  }
  return false;
}
} // namespace

void ParseCommandLine(int argc,
  const char* const* argv,
  vtkDelaunayMLSSmoothing* filter,
  Settings& settings)
{
  // --help and --version answer whatever else is wrong with the line.
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--")
    {
      break;
    }
    settings.Help = settings.Help || argument == "--help" || argument == "-h";
    settings.Version = settings.Version || argument == "--version";
  }
  if (settings.Help || settings.Version)
  {
    return;
  }

  bool optionsEnded = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (!optionsEnded && argument == "--")
    {
      optionsEnded = true;
      continue;
    }
    if (optionsEnded || argument.size() < 2 || argument[0] != '-')
    {
      if (!settings.Input.empty())
      {
        throw UsageError("more than one input file: " + Quote(settings.Input, 1000) + " and " +
          Quote(argument, 1000));
      }
      settings.Input = argument;
      continue;
    }
    std::string name = argument;
    std::string value;
    bool inlineValue = false;
    const std::size_t equals = argument.find('=');
    if (argument.compare(0, 2, "--") == 0 && equals != std::string::npos)
    {
      name = argument.substr(0, equals);
      value = argument.substr(equals + 1);
      inlineValue = true;
    }
    const Option* option = Find(name);
    if (!option)
    {
      throw UsageError("unknown option " + Quote(name));
    }
    if (option->Value && !inlineValue)
    {
      if (i + 1 >= argc)
      {
        throw UsageError(name + ": needs a value (" + option->Value + ")");
      }
      value = argv[++i];
    }
    else if (!option->Value && inlineValue)
    {
      throw UsageError(name + ": takes no value");
    }
    option->Set(name, value, filter, settings);
  }
  if (settings.Input.empty())
  {
    throw UsageError("no input file given");
  }
  if (settings.Output.empty())
  {
    throw UsageError("no output file given (-o OUTPUT)");
  }
}

std::string Usage()
{
  vtkNew<vtkDelaunayMLSSmoothing> defaults;
  std::ostringstream out;
  out << "usage: delaunaymls INPUT -o OUTPUT [options]\n\n"
         "Cleans and smooths a noisy point cloud: big Delaunay balls find the outliers and a\n"
         "preliminary surface, then every kept point is projected onto a Delaunay-kernel MLS\n"
         "surface (Dey, Goswami and Sun).\n\n"
         "Formats, by extension (case-insensitive):\n"
         "  read   .ply (ASCII or binary), .xyz .txt .csv (x y z [more columns]), .vtp, .vtk\n"
         "  write  .ply (binary little-endian), .vtp, .vtk, .xyz .txt (x y z [nx ny nz]), .csv\n"
         "Outputs are written to temporary files and moved into place only on success.\n";
  for (const Group& group : Groups())
  {
    out << "\n" << group.Title << ":\n";
    for (const Option& option : group.Options)
    {
      std::string head = "  ";
      if (option.Short)
      {
        head += std::string(option.Short) + ", ";
      }
      head += option.Name;
      if (option.Value)
      {
        head += std::string(" ") + option.Value;
      }
      std::string help = option.Help;
      if (option.Shown)
      {
        help += " (default " + option.Shown(defaults) + ")";
      }
      Wrap(out, head, help);
    }
  }
  out
    << "\nEnvironment: unless GLIBC_TUNABLES is set, the program starts itself again with\n"
       "GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (huge pages for its large arrays, about 12 % faster\n"
       "on a million points); GLIBC_TUNABLES= (empty) keeps the C library's defaults.\n";
  out << "\nExit status: 0 on success, 1 when the work failed, 2 for a bad command line.\n";
  return out.str();
}

std::string WithOptionName(const std::string& message)
{
  for (const Group& group : Groups())
  {
    for (const Option& option : group.Options)
    {
      if (!option.Parameters)
      {
        continue;
      }
      std::istringstream words(option.Parameters);
      std::string word;
      while (words >> word)
      {
        if (ContainsWord(message, word))
        {
          return message + " (option " + option.Name + ")";
        }
      }
    }
  }
  return message;
}
} // namespace dmlscli
