// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDelaunayMLSConversion.h"

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <string>

namespace vtkDelaunayMLSConversion
{
namespace
{
vtkNew<vtkPoints> MakePoints(vtkPointSet* input, vtkIdType count)
{
  vtkNew<vtkPoints> points;
  const int type = input && input->GetPoints() ? input->GetPoints()->GetDataType() : VTK_DOUBLE;
  points->SetDataType(type == VTK_FLOAT ? VTK_FLOAT : VTK_DOUBLE);
  points->SetNumberOfPoints(count);
  return points;
}

void AddVertexCells(vtkPolyData* output)
{
  const vtkIdType count = output->GetNumberOfPoints();
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfValues(count + 1);
  connectivity->SetNumberOfValues(count);
  for (vtkIdType i = 0; i < count; ++i)
  {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(count, count);
  vtkNew<vtkCellArray> vertices;
  vertices->SetData(offsets, connectivity);
  output->SetVerts(vertices);
}

template<typename ArrayType>
vtkNew<ArrayType> MakeArray(const char* name, vtkIdType tuples, int components = 1)
{
  vtkNew<ArrayType> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}
/**
 * Input arrays that would be replaced by the filter's own are kept under
 * "Input" + name instead; the input's active normals lose only their attribute
 * flag (setting ours as normals would otherwise delete them).
 */
void SetAsideInputArrays(vtkPointData* pd, std::initializer_list<const char*> ours)
{
  std::vector<vtkSmartPointer<vtkAbstractArray>> moved;
  if (vtkDataArray* normals = pd->GetNormals())
  {
    moved.emplace_back(normals);
    pd->RemoveArray(normals->GetName());
  }
  for (const char* name : ours)
  {
    if (vtkAbstractArray* array = pd->GetAbstractArray(name))
    {
      moved.emplace_back(array);
      pd->RemoveArray(name);
    }
  }
  for (const auto& array : moved)
  {
    const std::string name = array->GetName() ? array->GetName() : "";
    const bool clashes = name.empty() ||
      std::any_of(ours.begin(), ours.end(), [&](const char* o) { return name == o; });
    if (clashes)
    {
      array->SetName(("Input" + name).c_str());
    }
    pd->AddArray(array);
  }
}
} // namespace

std::vector<dmls::Vec3> UniquePointVectors(vtkPointSet* input,
  const dmls::PreparedCloud& cloud,
  const char* name)
{
  std::vector<dmls::Vec3> vectors;
  vtkDataArray* array = input->GetPointData()->GetArray(name);
  if (array && array->GetNumberOfComponents() == 3)
  {
    vectors.resize(cloud.Points.size());
    for (std::size_t u = 0; u < cloud.Points.size(); ++u)
    {
      array->GetTuple(cloud.UniqueToInput[u], vectors[u].data());
    }
  }
  return vectors;
}

std::vector<double> Coordinates(vtkPointSet* input)
{
  const vtkIdType count = input ? input->GetNumberOfPoints() : 0;
  std::vector<double> xyz(3 * static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    input->GetPoint(i, &xyz[3 * i]);
  }
  return xyz;
}

dmls::ProgressCallback Progress(vtkAlgorithm* algorithm, double from, double to)
{
  return [=](double fraction)
  {
    algorithm->UpdateProgress(from + (to - from) * fraction);
    return algorithm->GetAbortExecute() == 0;
  };
}

void Warn(vtkAlgorithm* algorithm, const dmls::WarningList& warnings)
{
  for (const auto& warning : warnings)
  {
    vtkWarningWithObjectMacro(algorithm, << warning);
  }
}

void BuildPointOutput(vtkPointSet* input,
  const std::vector<vtkIdType>& inputIds,
  const std::vector<dmls::Vec3>& positions,
  vtkPolyData* output)
{
  const vtkIdType count = static_cast<vtkIdType>(inputIds.size());
  auto points = MakePoints(input, count);
  auto originalIds = MakeArray<vtkIdTypeArray>("vtkOriginalPointIds", count);
  vtkPointData* inPD = input->GetPointData();
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(inPD, count);
  for (vtkIdType o = 0; o < count; ++o)
  {
    points->SetPoint(o, positions[o].data());
    originalIds->SetValue(o, inputIds[o]);
    outPD->CopyData(inPD, inputIds[o], o);
  }
  output->SetPoints(points);
  outPD->AddArray(originalIds);
  AddVertexCells(output);
}

void BuildClassifiedPoints(vtkPointSet* input,
  const dmls::PreparedCloud& cloud,
  const dmls::Classification& balls,
  vtkPolyData* output)
{
  std::vector<vtkIdType> ids;
  std::vector<dmls::Vec3> positions;
  std::vector<std::int64_t> unique;
  for (std::size_t i = 0; i < cloud.InputToUnique.size(); ++i)
  {
    if (cloud.InputToUnique[i] >= 0)
    {
      ids.push_back(static_cast<vtkIdType>(i));
      dmls::Vec3 p;
      input->GetPoint(static_cast<vtkIdType>(i), p.data());
      positions.push_back(p);
      unique.push_back(cloud.InputToUnique[i]);
    }
  }
  BuildPointOutput(input, ids, positions, output);
  SetAsideInputArrays(
    output->GetPointData(), { "MeanNeighborDistance", "PointLabel", "InsideDirection" });
  const vtkIdType count = static_cast<vtkIdType>(ids.size());
  auto spacing = MakeArray<vtkDoubleArray>("MeanNeighborDistance", count);
  auto label = MakeArray<vtkUnsignedCharArray>("PointLabel", count);
  auto inside = MakeArray<vtkDoubleArray>("InsideDirection", count, 3);
  for (vtkIdType o = 0; o < count; ++o)
  {
    const std::int64_t u = unique[o];
    spacing->SetValue(
      o, balls.MeanNeighborDistance.empty() ? 0.0 : balls.MeanNeighborDistance[u] * cloud.Scale);
    label->SetValue(o,
      static_cast<unsigned char>(
        balls.Labels.empty() ? dmls::PointLabel::SmallBallsOnly : balls.Labels[u]));
    inside->SetTuple(o,
      balls.InsideDirection.empty() ? dmls::Vec3{ 0, 0, 0 }.data()
                                    : balls.InsideDirection[u].data());
  }
  output->GetPointData()->AddArray(spacing);
  output->GetPointData()->AddArray(label);
  output->GetPointData()->AddArray(inside);
  output->GetPointData()->SetActiveScalars("PointLabel");
}

void BuildBalls(const dmls::PreparedCloud& cloud,
  const dmls::Classification& balls,
  vtkPolyData* output)
{
  const vtkIdType count = static_cast<vtkIdType>(balls.Balls.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  auto radius = MakeArray<vtkDoubleArray>("Radius", count);
  auto label = MakeArray<vtkUnsignedCharArray>("BallLabel", count);
  for (vtkIdType b = 0; b < count; ++b)
  {
    const dmls::DelaunayBall& ball = balls.Balls[b];
    points->SetPoint(b, cloud.ToInputFrame(ball.Center).data());
    radius->SetValue(b, ball.Radius * cloud.Scale);
    label->SetValue(b, static_cast<unsigned char>(ball.Label));
  }
  output->SetPoints(points);
  output->GetPointData()->AddArray(radius);
  output->GetPointData()->AddArray(label);
  output->GetPointData()->SetActiveScalars("BallLabel");
  AddVertexCells(output);
}

void BuildSurface(vtkPointSet* input,
  const dmls::PreparedCloud& cloud,
  const std::vector<dmls::Vec3>* localPositions,
  const std::vector<std::array<std::uint32_t, 3>>& triangles,
  vtkPolyData* output)
{
  std::vector<vtkIdType> compact(cloud.Points.size(), -1);
  std::vector<vtkIdType> ids;
  std::vector<dmls::Vec3> positions;
  for (const auto& t : triangles)
  {
    for (std::uint32_t v : t)
    {
      if (compact[v] < 0)
      {
        compact[v] = static_cast<vtkIdType>(ids.size());
        ids.push_back(static_cast<vtkIdType>(cloud.UniqueToInput[v]));
        dmls::Vec3 p;
        if (localPositions)
        {
          p = cloud.ToInputFrame((*localPositions)[v]);
        }
        else
        {
          input->GetPoint(ids.back(), p.data());
        }
        positions.push_back(p);
      }
    }
  }
  BuildPointOutput(input, ids, positions, output);
  output->SetVerts(nullptr);
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(
    static_cast<vtkIdType>(triangles.size()), 3 * static_cast<vtkIdType>(triangles.size()));
  for (const auto& t : triangles)
  {
    const vtkIdType cell[3] = { compact[t[0]], compact[t[1]], compact[t[2]] };
    polys->InsertNextCell(3, cell);
  }
  output->SetPolys(polys);
}

void BuildSmoothedOutputs(vtkPointSet* input,
  const dmls::PreparedCloud& cloud,
  const dmls::MlsResult& mls,
  bool dropOutliers,
  vtkPolyData* smoothed,
  vtkPolyData* outliers)
{
  std::vector<vtkIdType> keptIds, outlierIds;
  std::vector<dmls::Vec3> keptPositions, outlierPositions;
  std::vector<std::int64_t> keptUnique;
  const vtkIdType inputCount = input->GetNumberOfPoints();
  for (vtkIdType i = 0; i < inputCount; ++i)
  {
    const std::int64_t u = cloud.InputToUnique[i];
    const bool kept = u >= 0 && (mls.Kept[u] || !dropOutliers);
    if (kept)
    {
      keptIds.push_back(i);
      keptPositions.push_back(cloud.ToInputFrame(mls.Positions[u]));
      keptUnique.push_back(u);
    }
    if (u < 0 || !mls.Kept[u])
    {
      dmls::Vec3 p;
      input->GetPoint(i, p.data());
      outlierIds.push_back(i);
      outlierPositions.push_back(p);
    }
  }
  BuildPointOutput(input, keptIds, keptPositions, smoothed);
  SetAsideInputArrays(smoothed->GetPointData(),
    { "SpreadRadius", "SpreadSize", "FitDegree", "OnPreliminarySurface", "Outlier", "Normals" });
  const vtkIdType count = static_cast<vtkIdType>(keptIds.size());
  auto radius = MakeArray<vtkDoubleArray>("SpreadRadius", count);
  auto size = MakeArray<vtkIntArray>("SpreadSize", count);
  auto degree = MakeArray<vtkUnsignedCharArray>("FitDegree", count);
  auto onSurface = MakeArray<vtkUnsignedCharArray>("OnPreliminarySurface", count);
  auto isOutlier = MakeArray<vtkUnsignedCharArray>("Outlier", count);
  auto normals = MakeArray<vtkFloatArray>("Normals", count, 3);
  for (vtkIdType o = 0; o < count; ++o)
  {
    const std::int64_t u = keptUnique[o];
    radius->SetValue(o, mls.SpreadRadius[u] * cloud.Scale);
    size->SetValue(o, mls.SpreadSize[u]);
    degree->SetValue(o, mls.FitDegree[u]);
    onSurface->SetValue(o, mls.OnSurface[u]);
    isOutlier->SetValue(o, mls.Kept[u] ? 0 : 1);
    normals->SetTuple(o, mls.Normals[u].data());
  }
  vtkPointData* pd = smoothed->GetPointData();
  pd->AddArray(radius);
  pd->AddArray(size);
  pd->AddArray(degree);
  pd->AddArray(onSurface);
  if (!dropOutliers)
  {
    pd->AddArray(isOutlier);
  }
  pd->SetNormals(normals);
  pd->SetActiveScalars("SpreadRadius");
  // What the spread cap followed: one value each, for the Information panel.
  vtkFieldData* fd = smoothed->GetFieldData();
  auto width = MakeArray<vtkDoubleArray>("EstimatedNoise", 1);
  width->SetValue(0, mls.Noise * cloud.Scale);
  auto localWidth = MakeArray<vtkDoubleArray>("EstimatedLocalNoise", 1);
  localWidth->SetValue(0, mls.LocalNoise * cloud.Scale);
  auto noise = MakeArray<vtkDoubleArray>("NoiseToSpacing", 1);
  noise->SetValue(0, mls.NoiseToSpacing);
  auto cap = MakeArray<vtkIntArray>("SpreadSizeCap", 1);
  cap->SetValue(0, static_cast<int>(mls.SpreadCap));
  auto floor = MakeArray<vtkIntArray>("SpreadSizeFloor", 1);
  floor->SetValue(0, static_cast<int>(mls.SpreadFloor));
  fd->RemoveArray("EstimatedNoise");
  fd->RemoveArray("EstimatedLocalNoise");
  fd->RemoveArray("NoiseToSpacing");
  fd->RemoveArray("SpreadSizeCap");
  fd->RemoveArray("SpreadSizeFloor");
  fd->AddArray(width);
  fd->AddArray(localWidth);
  fd->AddArray(noise);
  fd->AddArray(cap);
  fd->AddArray(floor);
  if (outliers)
  {
    BuildPointOutput(input, outlierIds, outlierPositions, outliers);
  }
}

void PassThrough(vtkPointSet* input,
  const dmls::PreparedCloud& cloud,
  vtkPolyData* output,
  vtkPolyData* outliers)
{
  std::vector<vtkIdType> kept, removed;
  std::vector<dmls::Vec3> keptPositions, removedPositions;
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    dmls::Vec3 p;
    input->GetPoint(i, p.data());
    const bool usable = cloud.InputToUnique[i] >= 0;
    (usable ? kept : removed).push_back(i);
    (usable ? keptPositions : removedPositions).push_back(p);
  }
  BuildPointOutput(input, kept, keptPositions, output);
  if (outliers)
  {
    BuildPointOutput(input, removed, removedPositions, outliers);
  }
}
} // namespace vtkDelaunayMLSConversion
