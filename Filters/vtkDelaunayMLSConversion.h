// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Private helpers shared by the DelaunayMLS filters: VTK data <-> the plain
 * arrays of the algorithm layer, output assembly and progress forwarding.
 * Not installed, not wrapped.
 */
#ifndef vtkDelaunayMLSConversion_h
#define vtkDelaunayMLSConversion_h

#include "dmlsPipeline.h"
#include "vtkIndent.h" // For vtkIndent
#include "vtkType.h"   // For vtkIdType

#include <cstdint>
#include <vector>

class vtkAlgorithm;
class vtkPointSet;
class vtkPolyData;

namespace vtkDelaunayMLSConversion
{
/** Interleaved double coordinates of every point of `input`. */
std::vector<double> Coordinates(vtkPointSet* input);

/**
 * The 3-component point array `name` of `input` for each unique point of
 * `cloud`; empty when `input` has no such array (e.g. "InsideDirection").
 */
std::vector<dmls::Vec3> UniquePointVectors(vtkPointSet* input,
  const dmls::PreparedCloud& cloud,
  const char* name);

/** Progress of `algorithm` from `from` to `to`; returns false once Abort was requested. */
dmls::ProgressCallback Progress(vtkAlgorithm* algorithm, double from, double to);

/** Forward the algorithm layer's warnings through vtkWarningMacro. */
void Warn(vtkAlgorithm* algorithm, const dmls::WarningList& warnings);

/**
 * Fill `output` with the input points `inputIds` at `positions` (one per id),
 * all input point data copied, a vtkOriginalPointIds array and one vertex cell
 * per point.
 */
void BuildPointOutput(vtkPointSet* input,
  const std::vector<vtkIdType>& inputIds,
  const std::vector<dmls::Vec3>& positions,
  vtkPolyData* output);

/** The input points (finite ones) with the classifier's per-point arrays. */
void BuildClassifiedPoints(vtkPointSet* input,
  const dmls::PreparedCloud& cloud,
  const dmls::Classification& balls,
  vtkPolyData* output);

/** The Delaunay balls: centres as points with Radius and BallLabel arrays. */
void BuildBalls(const dmls::PreparedCloud& cloud,
  const dmls::Classification& balls,
  vtkPolyData* output);

/**
 * A triangle surface over unique points: the used vertices only, input point
 * data and vtkOriginalPointIds of their representatives. Vertices are placed at
 * `localPositions` (local frame), or at their exact input coordinates when it is null.
 */
void BuildSurface(vtkPointSet* input,
  const dmls::PreparedCloud& cloud,
  const std::vector<dmls::Vec3>* localPositions,
  const std::vector<std::array<std::uint32_t, 3>>& triangles,
  vtkPolyData* output);

/**
 * Smoothed points (port 0 of the MLS filters) and outliers (port 2) from an MLS
 * result over `cloud`. Input points with non-finite coordinates go to the outliers.
 */
void BuildSmoothedOutputs(vtkPointSet* input,
  const dmls::PreparedCloud& cloud,
  const dmls::MlsResult& mls,
  bool dropOutliers,
  vtkPolyData* smoothed,
  vtkPolyData* outliers);

/**
 * The documented pass-through: every input point with usable coordinates on
 * `output` unchanged, the others (NaN, Inf, beyond 1e300) on `outliers`.
 */
void PassThrough(vtkPointSet* input,
  const dmls::PreparedCloud& cloud,
  vtkPolyData* output,
  vtkPolyData* outliers);
/**
 * The classifier's parameters set on a filter with its properties
 * (vtkDelaunayBigBallClassifier, vtkDelaunayMLSSmoothing).
 */
template<typename Filter>
dmls::ClassifierParameters ClassifierParametersOf(Filter& filter)
{
  dmls::ClassifierParameters parameters;
  parameters.Rho = filter.GetRho();
  parameters.KNeighbors = filter.GetKNeighbors();
  parameters.Rule = static_cast<dmls::BigBallRule>(filter.GetBigBallRule() != 0);
  parameters.ThetaFF = filter.GetThetaFF();
  parameters.ThetaIF = filter.GetThetaIF();
  parameters.TraverseSparseCells = filter.GetTraverseSparseCells();
  parameters.OutlierSpacingFactor = filter.GetOutlierSpacingFactor();
  parameters.LeaveOutSparsePoints = filter.GetLeaveOutSparsePoints();
  parameters.Labeling = static_cast<dmls::LabelingMethod>(filter.GetLabeling() != 0);
  parameters.Threads = filter.GetNumberOfThreads();
  return parameters;
}

/**
 * The Cocone parameters set on a filter with its properties
 * (vtkDelaunayPreliminarySurface, vtkDelaunayMLSSmoothing).
 */
template<typename Filter>
dmls::CoconeParameters CoconeParametersOf(Filter& filter)
{
  dmls::CoconeParameters parameters;
  parameters.CoconeAngle = filter.GetCoconeAngle();
  parameters.MaximumEdgeFactor = filter.GetMaximumEdgeFactor();
  parameters.SparseSampleFactor = filter.GetSparseSampleFactor();
  parameters.SparseLayerFactor = filter.GetSparseLayerFactor();
  parameters.EdgeSpacingFactor = filter.GetEdgeSpacingFactor();
  parameters.MinimumComponentFraction = filter.GetMinimumComponentFraction();
  parameters.Manifold = filter.GetManifoldSurface();
  parameters.MaximumHoleEdges = filter.GetMaximumHoleEdges();
  parameters.Threads = filter.GetNumberOfThreads();
  return parameters;
}

/**
 * The MLS parameters set on a filter with the MLS properties
 * (vtkDelaunayKernelMLS, vtkDelaunayMLSSmoothing), which share their names.
 */
template<typename Filter>
dmls::MlsParameters MlsParametersOf(Filter& filter)
{
  dmls::MlsParameters parameters;
  parameters.Spread = static_cast<dmls::SpreadMode>(filter.GetSpreadMode() != 0);
  parameters.Center = static_cast<dmls::SpreadCenter>(filter.GetSpreadCenter() != 0);
  parameters.Kernel = static_cast<dmls::KernelShape>(filter.GetKernel() != 0);
  parameters.Keep = static_cast<dmls::KeepRule>(filter.GetKeepRule() != 0);
  parameters.PolynomialDegree = filter.GetPolynomialDegree();
  parameters.Passes = filter.GetNumberOfPasses();
  parameters.MinimumPointsQuadratic = filter.GetMinimumPointsQuadratic();
  parameters.MinimumPointsPlane = filter.GetMinimumPointsPlane();
  parameters.RadiusClamp = filter.GetRadiusClamp();
  parameters.ResidualThreshold = filter.GetResidualThreshold();
  parameters.SameSideTolerance = filter.GetSameSideTolerance();
  parameters.SheetGapRatio = filter.GetSheetGapRatio();
  parameters.SheetGapNoiseWidths = filter.GetSheetGapNoiseWidths();
  parameters.MaximumSpreadSize = filter.GetMaximumSpreadSize();
  parameters.SpreadSizeNoiseFactor = filter.GetSpreadSizeNoiseFactor();
  parameters.KeepNoiseWidths = filter.GetKeepNoiseWidths();
  parameters.MaximumMoveNoiseWidths = filter.GetMaximumMoveNoiseWidths();
  parameters.IsolatedMoveNoiseWidths = filter.GetIsolatedMoveNoiseWidths();
  parameters.OverSurfaceVotes = filter.GetOverSurfaceVotes();
  parameters.LayerProbeVotes = filter.GetLayerProbeVotes();
  parameters.MaximumResidualNoiseWidths = filter.GetMaximumResidualNoiseWidths();
  parameters.DetailVarianceRatio = filter.GetDetailVarianceRatio();
  parameters.WideFitNoiseWidths = filter.GetWideFitNoiseWidths();
  parameters.MinimumSpreadSize = filter.GetMinimumSpreadSize();
  parameters.SpreadFloorNoiseFactor = filter.GetSpreadFloorNoiseFactor();
  parameters.RemoveFloatingPoints = filter.GetRemoveFloatingPoints();
  parameters.DropOutliers = filter.GetDropOutliers();
  parameters.SpreadScale = filter.GetSpreadScale();
  parameters.Threads = filter.GetNumberOfThreads();
  return parameters;
}
/** PrintSelf's lines for the MLS properties of such a filter. */
template<typename Filter>
void PrintMlsProperties(ostream& os, vtkIndent indent, Filter& filter)
{
  os << indent << "SpreadMode: " << (filter.GetSpreadMode() == 0 ? "OneRing" : "Ball") << "\n";
  os << indent
     << "SpreadCenter: " << (filter.GetSpreadCenter() == 0 ? "AtPoint" : "AtSurfaceVertex") << "\n";
  os << indent << "Kernel: " << (filter.GetKernel() == 0 ? "Box" : "Gaussian") << "\n";
  os << indent << "KeepRule: "
     << (filter.GetKeepRule() == 0 ? "NearAnySurfaceVertex" : "NearNearestSurfaceVertex") << "\n";
  os << indent << "PolynomialDegree: " << filter.GetPolynomialDegree() << "\n";
  os << indent << "NumberOfPasses: " << filter.GetNumberOfPasses() << "\n";
  os << indent << "MinimumPointsQuadratic: " << filter.GetMinimumPointsQuadratic() << "\n";
  os << indent << "MinimumPointsPlane: " << filter.GetMinimumPointsPlane() << "\n";
  os << indent << "RadiusClamp: " << filter.GetRadiusClamp() << "\n";
  os << indent << "ResidualThreshold: " << filter.GetResidualThreshold() << "\n";
  os << indent << "SameSideTolerance: " << filter.GetSameSideTolerance() << "\n";
  os << indent << "SheetGapRatio: " << filter.GetSheetGapRatio() << "\n";
  os << indent << "SheetGapNoiseWidths: " << filter.GetSheetGapNoiseWidths() << "\n";
  os << indent << "MaximumSpreadSize: " << filter.GetMaximumSpreadSize() << "\n";
  os << indent << "SpreadSizeNoiseFactor: " << filter.GetSpreadSizeNoiseFactor() << "\n";
  os << indent << "KeepNoiseWidths: " << filter.GetKeepNoiseWidths() << "\n";
  os << indent << "MaximumMoveNoiseWidths: " << filter.GetMaximumMoveNoiseWidths() << "\n";
  os << indent << "IsolatedMoveNoiseWidths: " << filter.GetIsolatedMoveNoiseWidths() << "\n";
  os << indent << "OverSurfaceVotes: " << filter.GetOverSurfaceVotes() << "\n";
  os << indent << "LayerProbeVotes: " << filter.GetLayerProbeVotes() << "\n";
  os << indent << "MaximumResidualNoiseWidths: " << filter.GetMaximumResidualNoiseWidths() << "\n";
  os << indent << "DetailVarianceRatio: " << filter.GetDetailVarianceRatio() << "\n";
  os << indent << "WideFitNoiseWidths: " << filter.GetWideFitNoiseWidths() << "\n";
  os << indent << "MinimumSpreadSize: " << filter.GetMinimumSpreadSize() << "\n";
  os << indent << "SpreadFloorNoiseFactor: " << filter.GetSpreadFloorNoiseFactor() << "\n";
  os << indent << "RemoveFloatingPoints: " << (filter.GetRemoveFloatingPoints() ? "On" : "Off")
     << "\n";
  os << indent << "DropOutliers: " << (filter.GetDropOutliers() ? "On" : "Off") << "\n";
}
} // namespace vtkDelaunayMLSConversion

#endif
