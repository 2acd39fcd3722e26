// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: vtkDelaunayMLSSmoothing on clouds made from the bytes (see
// FuzzCloudInput.h) as vtkPolyData or vtkUnstructuredGrid, float or double,
// with point data. With valid parameters the filter must report no error, and
// its outputs must account for every input point once, carry the input's
// point data for each, keep outliers at their input positions and give
// surfaces whose cells refer to their own points.
#include "FuzzCloudInput.h"
#include "FuzzSupport.h"

#include "vtkDelaunayMLSSmoothing.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{
using dmlsfuzz::Expect;
using dmlsfuzz::Fail;

bool SameCoordinate(double a, double b)
{
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

// Input ids of `port` after checking its point data against the input.
std::vector<vtkIdType> CheckPointPort(vtkPolyData* output, vtkPointSet* input, bool atInput)
{
  const vtkIdType count = output->GetNumberOfPoints();
  std::vector<vtkIdType> ids;
  if (count == 0)
  {
    return ids;
  }
  auto* original =
    vtkIdTypeArray::SafeDownCast(output->GetPointData()->GetArray("vtkOriginalPointIds"));
  Expect(original && original->GetNumberOfTuples() == count, "a point port without ids");
  auto* tag = vtkFloatArray::SafeDownCast(output->GetPointData()->GetArray("Tag"));
  Expect(tag && tag->GetNumberOfTuples() == count, "the input's point data is missing");
  auto* inputTag = vtkFloatArray::SafeDownCast(input->GetPointData()->GetArray("Tag"));
  for (vtkIdType o = 0; o < count; ++o)
  {
    const vtkIdType id = original->GetValue(o);
    Expect(id >= 0 && id < input->GetNumberOfPoints(), "an original id out of range");
    Expect(tag->GetValue(o) == inputTag->GetValue(id), "point data does not follow its point");
    if (atInput)
    {
      double p[3], q[3];
      output->GetPoint(o, p);
      input->GetPoint(id, q);
      Expect(SameCoordinate(p[0], q[0]) && SameCoordinate(p[1], q[1]) && SameCoordinate(p[2], q[2]),
        "an outlier is not at its input position");
    }
    else
    {
      double p[3];
      output->GetPoint(o, p);
      Expect(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]),
        "a smoothed point is not finite");
    }
    ids.push_back(id);
  }
  return ids;
}

void CheckSurface(vtkPolyData* surface, const char* what)
{
  vtkCellArray* polys = surface->GetPolys();
  if (!polys || polys->GetNumberOfCells() == 0)
  {
    return;
  }
  const vtkIdType points = surface->GetNumberOfPoints();
  vtkDataArray* connectivity = polys->GetConnectivityArray();
  for (vtkIdType k = 0; connectivity && k < connectivity->GetNumberOfValues(); ++k)
  {
    const double id = connectivity->GetComponent(k, 0);
    if (id < 0 || id >= points)
    {
      Fail(std::string(what) + ": a triangle refers to a point it does not have");
    }
  }
  Expect(polys->GetNumberOfConnectivityIds() == 3 * polys->GetNumberOfCells(),
    "surface cells are triangles");
}
} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkObject::GlobalWarningDisplayOff();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  dmlsfuzz::ByteReader input(data, size);
  const std::uint8_t form = input.Byte();
  int secondThreads = 0;
  const dmls::PipelineParameters parameters = dmlsfuzz::MakeParameters(input, secondThreads);
  std::vector<double> xyz = dmlsfuzz::MakeCoordinates(input);
  if (form & 1)
  {
    // Float points: the values the filter sees. A double beyond the float range
    // becomes an infinity here (converting it would be undefined behaviour).
    for (double& c : xyz)
    {
      const double largest = std::numeric_limits<float>::max();
      c = c > largest  ? std::numeric_limits<double>::infinity()
        : c < -largest ? -std::numeric_limits<double>::infinity()
                       : static_cast<double>(static_cast<float>(c));
    }
  }
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);

  vtkNew<vtkPoints> points;
  points->SetDataType((form & 1) ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> tag;
  tag->SetName("Tag");
  tag->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, &xyz[3 * i]);
    tag->SetValue(i, static_cast<float>(i));
  }
  vtkSmartPointer<vtkPointSet> cloud;
  if (form & 2)
  {
    cloud = vtkSmartPointer<vtkUnstructuredGrid>::New();
  }
  else
  {
    cloud = vtkSmartPointer<vtkPolyData>::New();
  }
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(tag);

  vtkNew<vtkDelaunayMLSSmoothing> filter;
  filter->SetInputData(cloud);
  filter->SetLabeling(static_cast<int>(parameters.Classifier.Labeling));
  filter->SetRho(parameters.Classifier.Rho);
  filter->SetKNeighbors(parameters.Classifier.KNeighbors);
  filter->SetBigBallRule(static_cast<int>(parameters.Classifier.Rule));
  filter->SetTraverseSparseCells(parameters.Classifier.TraverseSparseCells);
  filter->SetLeaveOutSparsePoints(parameters.Classifier.LeaveOutSparsePoints);
  filter->SetSampleSide(static_cast<int>(parameters.Side));
  filter->SetMaximumEdgeFactor(parameters.Cocone.MaximumEdgeFactor);
  filter->SetSparseSampleFactor(parameters.Cocone.SparseSampleFactor);
  filter->SetSparseLayerFactor(parameters.Cocone.SparseLayerFactor);
  filter->SetEdgeSpacingFactor(parameters.Cocone.EdgeSpacingFactor);
  filter->SetMinimumComponentFraction(parameters.Cocone.MinimumComponentFraction);
  filter->SetSpreadMode(static_cast<int>(parameters.Mls.Spread));
  filter->SetKernel(static_cast<int>(parameters.Mls.Kernel));
  filter->SetKeepRule(static_cast<int>(parameters.Mls.Keep));
  filter->SetSpreadCenter(static_cast<int>(parameters.Mls.Center));
  filter->SetPolynomialDegree(parameters.Mls.PolynomialDegree);
  filter->SetNumberOfPasses(parameters.Mls.Passes);
  filter->SetResidualThreshold(parameters.Mls.ResidualThreshold);
  filter->SetSameSideTolerance(parameters.Mls.SameSideTolerance);
  filter->SetSheetGapRatio(parameters.Mls.SheetGapRatio);
  filter->SetSheetGapNoiseWidths(parameters.Mls.SheetGapNoiseWidths);
  filter->SetMaximumSpreadSize(parameters.Mls.MaximumSpreadSize);
  filter->SetSpreadSizeNoiseFactor(parameters.Mls.SpreadSizeNoiseFactor);
  filter->SetKeepNoiseWidths(parameters.Mls.KeepNoiseWidths);
  filter->SetMaximumMoveNoiseWidths(parameters.Mls.MaximumMoveNoiseWidths);
  filter->SetIsolatedMoveNoiseWidths(parameters.Mls.IsolatedMoveNoiseWidths);
  filter->SetMaximumResidualNoiseWidths(parameters.Mls.MaximumResidualNoiseWidths);
  filter->SetDetailVarianceRatio(parameters.Mls.DetailVarianceRatio);
  filter->SetWideFitNoiseWidths(parameters.Mls.WideFitNoiseWidths);
  filter->SetMinimumSpreadSize(parameters.Mls.MinimumSpreadSize);
  filter->SetSpreadFloorNoiseFactor(parameters.Mls.SpreadFloorNoiseFactor);
  filter->SetRemoveFloatingPoints(parameters.Mls.RemoveFloatingPoints);
  filter->SetRadiusClamp(parameters.Mls.RadiusClamp);
  filter->SetDropOutliers(parameters.Mls.DropOutliers);
  filter->SetNumberOfThreads(parameters.Mls.Threads);
  filter->SetGenerateBalls((form & 4) != 0);
  filter->SetGenerateFinalSurface((form & 8) != 0);

  int errors = 0;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*) { ++*static_cast<int*>(client); });
  filter->AddObserver(vtkCommand::ErrorEvent, onError);
  filter->Update();
  Expect(errors == 0, "the filter reported an error for valid parameters");

  vtkPolyData* smoothed = filter->GetOutput(0);
  vtkPolyData* outliers = filter->GetOutput(2);
  if (n > 0 && !smoothed->GetPointData()->GetArray("SpreadRadius"))
  {
    // Passed through unchanged (degenerate input): the points at their input
    // positions, in input order. The README puts NaN/Inf points on the
    // Outliers port; today they stay on port 0 with the others (a known bug,
    // checked with DMLS_FUZZ_STRICT).
    std::vector<vtkIdType> all, finite, nonFinite;
    for (vtkIdType i = 0; i < n; ++i)
    {
      all.push_back(i);
      const bool ok = dmlsfuzz::Usable(&xyz[3 * i]);
      (ok ? finite : nonFinite).push_back(i);
    }
    const std::vector<vtkIdType> onZero = CheckPointPort(smoothed, cloud, true);
    const std::vector<vtkIdType> onTwo = CheckPointPort(outliers, cloud, true);
    const bool documented = onZero == finite && onTwo == nonFinite;
    const bool everything = onZero == all && onTwo.empty();
    Expect(documented || everything, "a passed-through output does not hold the input in order");
    Expect(
      documented || nonFinite.empty(), "a passed-through input keeps its NaN/Inf points on port 0");
    return 0;
  }
  const std::vector<vtkIdType> kept = CheckPointPort(smoothed, cloud, false);
  const std::vector<vtkIdType> removed = CheckPointPort(outliers, cloud, true);
  Expect(filter->GetNumberOfOutliers() == outliers->GetNumberOfPoints(),
    "NumberOfOutliers is the size of the outlier port");
  if (n > 0)
  {
    // Every point is on port 0 once; with DropOutliers also on port 2 if it
    // was removed, never on both.
    std::vector<int> seen(static_cast<std::size_t>(n), 0);
    for (vtkIdType id : kept)
    {
      seen[id] += 1;
    }
    for (vtkIdType id : removed)
    {
      seen[id] += parameters.Mls.DropOutliers ? 1 : 2;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      const bool finite = dmlsfuzz::Usable(&xyz[3 * i]);
      const int expected = seen[i];
      if (parameters.Mls.DropOutliers || !finite)
      {
        Expect(expected == (finite || parameters.Mls.DropOutliers ? 1 : 2),
          "an input point is not on exactly one of the point ports");
      }
      else
      {
        Expect(expected == 1 || expected == 3, "an input point is missing from port 0");
      }
    }
  }
  CheckSurface(filter->GetOutput(1), "smoothed surface");
  CheckSurface(filter->GetOutput(3), "preliminary surface");
  CheckSurface(filter->GetOutput(5), "final surface");
  Expect(filter->GetOutput(1)->GetNumberOfPolys() == filter->GetOutput(3)->GetNumberOfPolys(),
    "the smoothed surface keeps the preliminary surface's triangles");
  return 0;
}
