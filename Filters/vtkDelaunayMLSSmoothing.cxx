// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDelaunayMLSSmoothing.h"

#include "vtkDelaunayMLSConversion.h"

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDelaunayMLSSmoothing);

namespace conversion = vtkDelaunayMLSConversion;

vtkDelaunayMLSSmoothing::vtkDelaunayMLSSmoothing()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(6);
}

int vtkDelaunayMLSSmoothing::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkDelaunayMLSSmoothing::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* smoothed = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* smoothedSurface = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* outliers = vtkPolyData::GetData(outputVector, 2);
  vtkPolyData* preliminary = vtkPolyData::GetData(outputVector, 3);
  vtkPolyData* balls = vtkPolyData::GetData(outputVector, 4);
  vtkPolyData* finalSurface = vtkPolyData::GetData(outputVector, 5);
  this->NumberOfOutliers = 0;
  this->ClassificationTime = this->SurfaceTime = this->SmoothingTime = 0.0;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("empty input: nothing to smooth");
    return 1;
  }

  dmls::PipelineParameters parameters;
  parameters.Classifier = conversion::ClassifierParametersOf(*this);
  parameters.Classifier.KeepBalls = this->GenerateBalls;
  parameters.Side = static_cast<dmls::SampleSide>(this->SampleSide != 0);
  parameters.Cocone = conversion::CoconeParametersOf(*this);
  parameters.Mls = conversion::MlsParametersOf(*this);

  const double finalShare = this->GenerateFinalSurface ? 0.85 : 0.97;
  dmls::SmoothingResult result;
  try
  {
    const std::vector<double> xyz = conversion::Coordinates(input);
    result = dmls::SmoothPointCloud(xyz.data(),
      static_cast<std::size_t>(input->GetNumberOfPoints()),
      parameters,
      conversion::Progress(this, 0.0, finalShare));
  }
  catch (const dmls::InvalidParameterError& error)
  {
    vtkErrorMacro("invalid parameter: " << error.what());
    return 0;
  }
  catch (const dmls::AbortedError&)
  {
    vtkWarningMacro("aborted: the outputs are empty");
    return 1;
  }
  catch (const std::exception& error)
  {
    vtkErrorMacro("smoothing failed: " << error.what());
    return 0;
  }
  conversion::Warn(this, result.Warnings);
  this->ClassificationTime = result.Times.ClassificationSeconds;
  this->SurfaceTime = result.Times.SurfaceSeconds;
  this->SmoothingTime = result.Times.SmoothingSeconds;

  if (!result.Processed)
  {
    vtkWarningMacro("the input was passed through unchanged");
    conversion::PassThrough(input, result.Cloud, smoothed, outliers);
    this->NumberOfOutliers = outliers->GetNumberOfPoints();
    return 1;
  }
  conversion::BuildSmoothedOutputs(
    input, result.Cloud, result.Smoothed, this->DropOutliers, smoothed, outliers);
  this->NumberOfOutliers = outliers->GetNumberOfPoints();
  conversion::BuildSurface(input, result.Cloud, nullptr, result.Surface.Triangles, preliminary);
  conversion::BuildSurface(
    input, result.Cloud, &result.Smoothed.Positions, result.Surface.Triangles, smoothedSurface);
  if (this->GenerateBalls)
  {
    conversion::BuildBalls(result.Cloud, result.Balls, balls);
  }
  this->UpdateProgress(finalShare);
  if (this->GenerateFinalSurface && !this->GetAbortExecute())
  {
    std::vector<std::uint32_t> kept;
    for (std::uint32_t i = 0; i < result.Smoothed.Kept.size(); ++i)
    {
      if (result.Smoothed.Kept[i])
      {
        kept.push_back(i);
      }
    }
    try
    {
      dmls::CoconeParameters finalParameters = parameters.Cocone;
      finalParameters.Manifold = true;
      // The smoothed points are a thin sheet without the outliers: a sparse
      // layer there is a sparsely sampled part of the surface, never a group
      // off it.
      finalParameters.SparseLayerFactor = 0.0;
      finalParameters.Watertight = this->WatertightFinalSurface;
      dmls::TriangleSurface surface = dmls::ReconstructCoconeSurface(result.Smoothed.Positions,
        kept,
        finalParameters,
        conversion::Progress(this, finalShare, 0.99),
        {},
        result.Smoothed.Normals);
      if (!finalParameters.Watertight)
      {
        // A closed surface already faces out.
        dmls::OrientTriangles(
          surface.Triangles, result.Smoothed.Positions, result.Smoothed.Normals);
      }
      conversion::Warn(this, surface.Warnings);
      conversion::BuildSurface(
        input, result.Cloud, &result.Smoothed.Positions, surface.Triangles, finalSurface);
    }
    catch (const dmls::AbortedError&)
    {
      vtkWarningMacro("aborted while reconstructing the final surface: it is empty");
    }
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDelaunayMLSSmoothing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Rho: " << this->Rho << "\n";
  os << indent << "KNeighbors: " << this->KNeighbors << "\n";
  os << indent
     << "BigBallRule: " << (this->BigBallRule == ALL_VERTICES ? "AllVertices" : "AnyVertex")
     << "\n";
  os << indent << "ThetaFF: " << this->ThetaFF << "\n";
  os << indent << "ThetaIF: " << this->ThetaIF << "\n";
  os << indent << "TraverseSparseCells: " << (this->TraverseSparseCells ? "On" : "Off") << "\n";
  os << indent << "LeaveOutSparsePoints: " << (this->LeaveOutSparsePoints ? "On" : "Off") << "\n";
  os << indent << "OutlierSpacingFactor: " << this->OutlierSpacingFactor << "\n";
  os << indent << "Labeling: " << (this->Labeling == 0 ? "Walk" : "Confidence") << "\n";
  os << indent << "SparseSampleFactor: " << this->SparseSampleFactor << "\n";
  os << indent << "SparseLayerFactor: " << this->SparseLayerFactor << "\n";
  os << indent << "EdgeSpacingFactor: " << this->EdgeSpacingFactor << "\n";
  os << indent << "MinimumComponentFraction: " << this->MinimumComponentFraction << "\n";
  os << indent << "ManifoldSurface: " << (this->ManifoldSurface ? "On" : "Off") << "\n";
  os << indent << "MaximumHoleEdges: " << this->MaximumHoleEdges << "\n";
  os << indent << "SpreadScale: " << this->SpreadScale << "\n";
  os << indent << "SampleSide: " << (this->SampleSide == INNER_BALLS ? "InnerBalls" : "OuterBalls")
     << "\n";
  os << indent << "CoconeAngle: " << this->CoconeAngle << "\n";
  os << indent << "MaximumEdgeFactor: " << this->MaximumEdgeFactor << "\n";
  conversion::PrintMlsProperties(os, indent, *this);
  os << indent << "GenerateBalls: " << (this->GenerateBalls ? "On" : "Off") << "\n";
  os << indent << "GenerateFinalSurface: " << (this->GenerateFinalSurface ? "On" : "Off") << "\n";
  os << indent << "WatertightFinalSurface: " << (this->WatertightFinalSurface ? "On" : "Off")
     << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "NumberOfOutliers: " << this->NumberOfOutliers << "\n";
}
