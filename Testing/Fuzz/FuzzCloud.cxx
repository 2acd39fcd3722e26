// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "FuzzCloud.h"

#include "FuzzSupport.h"

#include "vtkAbstractArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <string>

namespace dmlsfuzz
{
void CheckReadCloud(vtkPolyData* cloud, std::size_t fileSize)
{
  Expect(cloud != nullptr, "the reader returned no data set");
  Expect(cloud->GetPoints() != nullptr, "the cloud has no vtkPoints");
  const vtkIdType count = cloud->GetNumberOfPoints();
  Expect(count >= 0 && static_cast<std::size_t>(count) <= fileSize,
    "more points than the file has bytes");
  Expect(
    cloud->GetPoints()->GetData()->GetNumberOfComponents() == 3, "points without 3 components");
  vtkPointData* pointData = cloud->GetPointData();
  for (int a = 0; a < pointData->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = pointData->GetAbstractArray(a);
    if (array->GetNumberOfTuples() != count)
    {
      Fail(std::string("array '") + (array->GetName() ? array->GetName() : "") + "' has " +
        std::to_string(array->GetNumberOfTuples()) + " tuples for " + std::to_string(count) +
        " points");
    }
  }
}

void CheckSamePoints(vtkPolyData* a, vtkPolyData* b, const char* what)
{
  const std::string context = what;
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    Fail(context + ": " + std::to_string(a->GetNumberOfPoints()) + " points became " +
      std::to_string(b->GetNumberOfPoints()));
  }
  if (a->GetNumberOfPoints() == 0)
  {
    return;
  }
  if (a->GetPoints()->GetDataType() != b->GetPoints()->GetDataType())
  {
    Fail(context + ": the coordinate type changed");
  }
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    for (int c = 0; c < 3; ++c)
    {
      const bool same = (std::isnan(p[c]) && std::isnan(q[c])) ||
        (p[c] == q[c] && std::signbit(p[c]) == std::signbit(q[c]));
      if (!same)
      {
        Fail(context + ": point " + std::to_string(i) + " changed");
      }
    }
  }
}
} // namespace dmlsfuzz
