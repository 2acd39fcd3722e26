// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDelaunayBigBallClassifier.h"

#include "vtkDelaunayMLSConversion.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkDelaunayBigBallClassifier);

namespace conversion = vtkDelaunayMLSConversion;

vtkDelaunayBigBallClassifier::vtkDelaunayBigBallClassifier()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

int vtkDelaunayBigBallClassifier::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

int vtkDelaunayBigBallClassifier::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* points = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* balls = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfInnerBalls = this->NumberOfOuterBalls = this->NumberOfSmallBalls = 0;
  this->NumberOfPointsLeftOut = 0;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("empty input: nothing to classify");
    return 1;
  }
  const dmls::ClassifierParameters parameters = conversion::ClassifierParametersOf(*this);
  try
  {
    const std::vector<double> xyz = conversion::Coordinates(input);
    const dmls::PreparedCloud cloud =
      dmls::PrepareCloud(xyz.data(), static_cast<std::size_t>(input->GetNumberOfPoints()));
    const dmls::Classification result =
      dmls::ClassifyBigBalls(cloud.Points, parameters, conversion::Progress(this, 0.0, 0.95));
    conversion::Warn(this, result.Warnings);
    conversion::BuildClassifiedPoints(input, cloud, result, points);
    conversion::BuildBalls(cloud, result, balls);
    this->NumberOfInnerBalls = static_cast<vtkIdType>(result.InnerCount);
    this->NumberOfOuterBalls = static_cast<vtkIdType>(result.OuterCount);
    this->NumberOfSmallBalls = static_cast<vtkIdType>(result.SmallCount);
    this->NumberOfPointsLeftOut = static_cast<vtkIdType>(result.LeftOutCount);
  }
  catch (const dmls::InvalidParameterError& error)
  {
    vtkErrorMacro("invalid parameter: " << error.what());
    return 0;
  }
  catch (const dmls::AbortedError&)
  {
    vtkWarningMacro("aborted: the outputs are empty");
    points->Initialize();
    balls->Initialize();
    return 1;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDelaunayBigBallClassifier::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Rho: " << this->Rho << "\n";
  os << indent << "KNeighbors: " << this->KNeighbors << "\n";
  os << indent << "BigBallRule: " << (this->BigBallRule == 0 ? "AllVertices" : "AnyVertex") << "\n";
  os << indent << "ThetaFF: " << this->ThetaFF << "\n";
  os << indent << "ThetaIF: " << this->ThetaIF << "\n";
  os << indent << "TraverseSparseCells: " << (this->TraverseSparseCells ? "On" : "Off") << "\n";
  os << indent << "LeaveOutSparsePoints: " << (this->LeaveOutSparsePoints ? "On" : "Off") << "\n";
  os << indent << "OutlierSpacingFactor: " << this->OutlierSpacingFactor << "\n";
  os << indent << "Labeling: " << (this->Labeling == 0 ? "Walk" : "Confidence") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "NumberOfInnerBalls: " << this->NumberOfInnerBalls << "\n";
  os << indent << "NumberOfOuterBalls: " << this->NumberOfOuterBalls << "\n";
  os << indent << "NumberOfSmallBalls: " << this->NumberOfSmallBalls << "\n";
  os << indent << "NumberOfPointsLeftOut: " << this->NumberOfPointsLeftOut << "\n";
}
