// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDelaunayKernelMLS.h"

#include "vtkDelaunayMLSConversion.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

vtkStandardNewMacro(vtkDelaunayKernelMLS);

namespace conversion = vtkDelaunayMLSConversion;

vtkDelaunayKernelMLS::vtkDelaunayKernelMLS()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
}

int vtkDelaunayKernelMLS::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPointSet" : "vtkPolyData");
  return 1;
}

int vtkDelaunayKernelMLS::RequestData(vtkInformation*,
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* surfaceInput = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* smoothed = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* smoothedSurface = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* outliers = vtkPolyData::GetData(outputVector, 2);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("empty input: nothing to smooth");
    return 1;
  }
  if (!surfaceInput)
  {
    vtkErrorMacro("no preliminary surface on input port 1");
    return 0;
  }

  dmls::MlsParameters parameters = conversion::MlsParametersOf(*this);

  const std::vector<double> xyz = conversion::Coordinates(input);
  const dmls::PreparedCloud cloud =
    dmls::PrepareCloud(xyz.data(), static_cast<std::size_t>(input->GetNumberOfPoints()));

  // Surface vertices -> unique points of input 0.
  const vtkIdType surfacePoints = surfaceInput->GetNumberOfPoints();
  std::vector<std::int64_t> vertexToUnique(static_cast<std::size_t>(surfacePoints), -1);
  vtkDataArray* ids = surfaceInput->GetPointData()->GetArray("vtkOriginalPointIds");
  vtkNew<vtkStaticPointLocator> locator;
  if (!ids)
  {
    locator->SetDataSet(input);
    locator->BuildLocator();
  }
  const double tolerance2 = std::pow(1e-9 * cloud.Scale, 2);
  for (vtkIdType v = 0; v < surfacePoints; ++v)
  {
    vtkIdType id = -1;
    if (ids)
    {
      id = static_cast<vtkIdType>(ids->GetComponent(v, 0));
    }
    else
    {
      double p[3], q[3];
      surfaceInput->GetPoint(v, p);
      id = locator->FindClosestPoint(p);
      input->GetPoint(id, q);
      if (vtkMath::Distance2BetweenPoints(p, q) > tolerance2)
      {
        id = -1;
      }
    }
    if (id >= 0 && id < input->GetNumberOfPoints())
    {
      vertexToUnique[v] = cloud.InputToUnique[id];
    }
  }
  std::vector<std::array<std::uint32_t, 3>> triangles;
  vtkCellArray* polys = surfaceInput->GetPolys();
  vtkNew<vtkIdList> cell;
  std::size_t unmatched = 0;
  for (polys->InitTraversal(); polys->GetNextCell(cell);)
  {
    // Polygons are fanned into triangles; only their edges matter for the kernel.
    for (vtkIdType k = 1; k + 1 < cell->GetNumberOfIds(); ++k)
    {
      const std::int64_t a = vertexToUnique[cell->GetId(0)];
      const std::int64_t b = vertexToUnique[cell->GetId(k)];
      const std::int64_t c = vertexToUnique[cell->GetId(k + 1)];
      if (a < 0 || b < 0 || c < 0)
      {
        ++unmatched;
        continue;
      }
      triangles.push_back({ static_cast<std::uint32_t>(a),
        static_cast<std::uint32_t>(b),
        static_cast<std::uint32_t>(c) });
    }
  }
  if (unmatched > 0)
  {
    vtkWarningMacro(<< unmatched
                    << " surface triangles name points absent from input 0 and were ignored");
  }

  const std::vector<dmls::Vec3> inside =
    conversion::UniquePointVectors(input, cloud, "InsideDirection");

  dmls::MlsResult result;
  try
  {
    result = dmls::SmoothWithDelaunayKernel(
      cloud.Points, triangles, inside, parameters, conversion::Progress(this, 0.0, 0.95));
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
  conversion::Warn(this, result.Warnings);
  if (triangles.empty())
  {
    conversion::PassThrough(input, cloud, smoothed, outliers);
    return 1;
  }
  conversion::BuildSmoothedOutputs(input, cloud, result, this->DropOutliers, smoothed, outliers);

  // Same connectivity as input 1, vertices moved to their smoothed positions.
  smoothedSurface->ShallowCopy(surfaceInput);
  vtkNew<vtkPoints> moved;
  moved->DeepCopy(surfaceInput->GetPoints());
  for (vtkIdType v = 0; v < surfacePoints; ++v)
  {
    if (vertexToUnique[v] >= 0)
    {
      moved->SetPoint(v, cloud.ToInputFrame(result.Positions[vertexToUnique[v]]).data());
    }
  }
  smoothedSurface->SetPoints(moved);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkDelaunayKernelMLS::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  conversion::PrintMlsProperties(os, indent, *this);
  os << indent << "SpreadScale: " << this->SpreadScale << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
