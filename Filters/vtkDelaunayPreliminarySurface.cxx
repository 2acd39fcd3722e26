// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDelaunayPreliminarySurface.h"

#include "vtkDelaunayMLSConversion.h"

#include "vtkDataArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDelaunayPreliminarySurface);

namespace conversion = vtkDelaunayMLSConversion;

vtkDelaunayPreliminarySurface::vtkDelaunayPreliminarySurface()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

int vtkDelaunayPreliminarySurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkDelaunayPreliminarySurface::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("empty input: no surface");
    return 1;
  }
  if (this->SampleSelection != BALL_LABELS && this->SampleSelection != ALL_POINTS)
  {
    vtkErrorMacro("invalid parameter: SampleSelection must be 0 (ball labels) or 1 (all points)");
    return 0;
  }
  dmls::CoconeParameters parameters = conversion::CoconeParametersOf(*this);
  parameters.Watertight = this->Watertight;
  try
  {
    parameters.Validate();
    const std::vector<double> xyz = conversion::Coordinates(input);
    const dmls::PreparedCloud cloud =
      dmls::PrepareCloud(xyz.data(), static_cast<std::size_t>(input->GetNumberOfPoints()));
    std::vector<std::uint32_t> sample;
    // Outward per point (minus the classifier's inside direction), to orient
    // the triangles, or to find the closed surface's inside.
    std::vector<dmls::Vec3> outward =
      conversion::UniquePointVectors(input, cloud, "InsideDirection");
    for (dmls::Vec3& direction : outward)
    {
      direction = dmls::operator*(-1.0, direction);
    }
    if (this->SampleSelection == ALL_POINTS)
    {
      for (std::uint32_t i = 0; i < cloud.Points.size(); ++i)
      {
        sample.push_back(i);
      }
    }
    else
    {
      dmls::Classification labels;
      vtkDataArray* pointLabel = input->GetPointData()->GetArray("PointLabel");
      if (pointLabel && pointLabel->GetNumberOfComponents() == 1)
      {
        labels.Labels.resize(cloud.Points.size());
        for (std::size_t u = 0; u < cloud.Points.size(); ++u)
        {
          const double value = pointLabel->GetComponent(cloud.UniqueToInput[u], 0);
          labels.Labels[u] = static_cast<dmls::PointLabel>(value >= 2 ? 2 : (value >= 1 ? 1 : 0));
        }
      }
      else
      {
        dmls::ClassifierParameters defaults;
        defaults.KeepBalls = false; // only the labels and inside directions are used
        labels =
          dmls::ClassifyBigBalls(cloud.Points, defaults, conversion::Progress(this, 0.0, 0.5));
        conversion::Warn(this, labels.Warnings);
        if (outward.empty())
        {
          outward = labels.InsideDirection;
          for (dmls::Vec3& direction : outward)
          {
            direction = dmls::operator*(-1.0, direction);
          }
        }
      }
      dmls::SampleSource source;
      dmls::WarningList warnings;
      sample = dmls::SelectSample(
        labels, static_cast<dmls::SampleSide>(this->SampleSide != 0), source, warnings);
      conversion::Warn(this, warnings);
    }
    if (parameters.Watertight)
    {
      // The input's own normals, where it has them, know its sides best.
      std::vector<dmls::Vec3> normals = conversion::UniquePointVectors(input, cloud, "Normals");
      if (!normals.empty())
      {
        outward.swap(normals);
      }
    }
    dmls::TriangleSurface surface = dmls::ReconstructCoconeSurface(
      cloud.Points, sample, parameters, conversion::Progress(this, 0.5, 0.98), {}, outward);
    if (!parameters.Watertight || outward.size() != cloud.Points.size())
    {
      // A closed surface already faces out.
      dmls::OrientTriangles(surface.Triangles, cloud.Points, outward);
    }
    conversion::Warn(this, surface.Warnings);
    conversion::BuildSurface(input, cloud, nullptr, surface.Triangles, output);
  }
  catch (const dmls::InvalidParameterError& error)
  {
    vtkErrorMacro("invalid parameter: " << error.what());
    return 0;
  }
  catch (const dmls::AbortedError&)
  {
    vtkWarningMacro("aborted: the output is empty");
    output->Initialize();
    return 1;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDelaunayPreliminarySurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "SampleSelection: " << (this->SampleSelection == BALL_LABELS ? "BallLabels" : "AllPoints")
     << "\n";
  os << indent << "SampleSide: " << (this->SampleSide == 0 ? "InnerBalls" : "OuterBalls") << "\n";
  os << indent << "CoconeAngle: " << this->CoconeAngle << "\n";
  os << indent << "MaximumEdgeFactor: " << this->MaximumEdgeFactor << "\n";
  os << indent << "SparseSampleFactor: " << this->SparseSampleFactor << "\n";
  os << indent << "SparseLayerFactor: " << this->SparseLayerFactor << "\n";
  os << indent << "EdgeSpacingFactor: " << this->EdgeSpacingFactor << "\n";
  os << indent << "MinimumComponentFraction: " << this->MinimumComponentFraction << "\n";
  os << indent << "ManifoldSurface: " << (this->ManifoldSurface ? "On" : "Off") << "\n";
  os << indent << "MaximumHoleEdges: " << this->MaximumHoleEdges << "\n";
  os << indent << "Watertight: " << (this->Watertight ? "On" : "Off") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
