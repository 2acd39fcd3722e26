// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// delaunaymls_cli_check: assertions on the files delaunaymls reads and writes.
// Each command exits 0 when the assertion holds and 1 with a reason otherwise.
#include "FileBytes.h"
#include "PointCloudIO.h"
#include "VTKMessages.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace
{
using dmlscli::Error;

[[noreturn]] void Fail(const std::string& reason)
{
  throw Error(reason);
}

long long Number(const char* text)
{
  char* end = nullptr;
  const long long value = std::strtoll(text, &end, 10);
  if (!end || *end)
  {
    Fail(std::string("not an integer: ") + text);
  }
  return value;
}

vtkSmartPointer<vtkPointSet> Read(const std::string& path)
{
  return dmlscli::ReadPointCloud(path);
}

vtkDataArray* Ids(vtkPointSet* data, const std::string& path)
{
  vtkDataArray* ids = data->GetPointData()->GetArray("vtkOriginalPointIds");
  if (!ids || ids->GetNumberOfComponents() != 1)
  {
    Fail(path + " has no vtkOriginalPointIds array");
  }
  return ids;
}

// Same value, NaN equal to NaN.
bool Same(double a, double b)
{
  return a == b || (std::isnan(a) && std::isnan(b));
}

// Compares points and the arrays of `a` that `b` has too; with `strict`,
// every array of `a` must be in `b`. Returns how many arrays were compared.
int Compare(vtkPointSet* a,
  vtkPointSet* b,
  const std::string& nameA,
  const std::string& nameB,
  bool strict)
{
  const vtkIdType n = a->GetNumberOfPoints();
  if (b->GetNumberOfPoints() != n)
  {
    Fail(nameA + " has " + std::to_string(n) + " points, " + nameB + " " +
      std::to_string(b->GetNumberOfPoints()));
  }
  // Text holds the shortest decimal of a float, which reads back as a
  // different double: compare in single precision when either side has it.
  const bool single = n > 0 &&
    (a->GetPoints()->GetDataType() == VTK_FLOAT || b->GetPoints()->GetDataType() == VTK_FLOAT);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    for (int c = 0; c < 3; ++c)
    {
      if (single ? !Same(static_cast<float>(p[c]), static_cast<float>(q[c])) : !Same(p[c], q[c]))
      {
        Fail("point " + std::to_string(i) + " differs: " + std::to_string(p[c]) + " vs " +
          std::to_string(q[c]));
      }
    }
  }
  int compared = 0;
  vtkPointData* pa = a->GetPointData();
  vtkPointData* pb = b->GetPointData();
  for (int k = 0; k < pa->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = pa->GetArray(k);
    if (!x || !x->GetName())
    {
      continue;
    }
    vtkDataArray* y = pb->GetArray(x->GetName());
    if (!y)
    {
      if (strict)
      {
        Fail(nameB + " lacks the array " + x->GetName() + " of " + nameA);
      }
      continue;
    }
    if (x->GetNumberOfComponents() != y->GetNumberOfComponents())
    {
      Fail(std::string("array ") + x->GetName() + " has different numbers of components");
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int c = 0; c < x->GetNumberOfComponents(); ++c)
      {
        if (!Same(x->GetComponent(i, c), y->GetComponent(i, c)))
        {
          Fail(std::string("array ") + x->GetName() + " differs at point " + std::to_string(i));
        }
      }
    }
    ++compared;
  }
  return compared;
}

// Every id of the input appears exactly once in the files.
void Covers(const std::string& inputPath, const std::vector<std::string>& paths)
{
  vtkSmartPointer<vtkPointSet> input = Read(inputPath);
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  vtkIdType total = 0;
  for (const std::string& path : paths)
  {
    vtkSmartPointer<vtkPointSet> data = Read(path);
    vtkDataArray* ids = Ids(data, path);
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      const double id = ids->GetComponent(i, 0);
      if (!(id >= 0 && id < static_cast<double>(n)) || std::floor(id) != id)
      {
        Fail(path + ": id " + std::to_string(id) + " is not an input id");
      }
      if (seen[static_cast<std::size_t>(id)]++)
      {
        Fail(path + ": input point " + std::to_string(id) + " appears twice");
      }
      ++total;
    }
  }
  if (total != n)
  {
    Fail(std::to_string(total) + " ids for " + std::to_string(n) + " input points");
  }
}

// Outliers sit at their input positions.
void AtInput(const std::string& inputPath, const std::string& path)
{
  vtkSmartPointer<vtkPointSet> input = Read(inputPath);
  vtkSmartPointer<vtkPointSet> data = Read(path);
  vtkDataArray* ids = Ids(data, path);
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    data->GetPoint(i, p);
    input->GetPoint(static_cast<vtkIdType>(ids->GetComponent(i, 0)), q);
    for (int c = 0; c < 3; ++c)
    {
      if (!Same(p[c], q[c]))
      {
        Fail(path + ": point " + std::to_string(i) + " is not at its input position");
      }
    }
  }
}

// Writes `path` through the program's writer and reads it back.
void RoundTrip(const std::string& path, const std::string& extension)
{
  vtkSmartPointer<vtkPointSet> data = Read(path);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(data->GetPoints());
  poly->GetPointData()->ShallowCopy(data->GetPointData());
  const std::string copy = (std::filesystem::temp_directory_path() /
    ("delaunaymls_roundtrip_" + std::to_string(std::rand()) + extension))
                             .string();
  std::vector<std::string> notes;
  dmlscli::WritePolyData(poly, copy, dmlscli::FormatOfPath(copy), notes);
  vtkSmartPointer<vtkPointSet> back;
  try
  {
    back = Read(copy);
  }
  catch (...)
  {
    std::filesystem::remove(copy);
    throw;
  }
  std::filesystem::remove(copy);
  if (extension == ".ply")
  {
    if (back->GetPoints()->GetDataType() != data->GetPoints()->GetDataType())
    {
      Fail("the point type changed");
    }
    const int compared = Compare(data, back, path, "its copy", true);
    std::cout << "round trip of " << data->GetNumberOfPoints() << " points and " << compared
              << " arrays\n";
  }
  else
  {
    vtkNew<vtkPolyData> points;
    points->SetPoints(data->GetPoints());
    Compare(points, back, path, "its copy", true);
    std::cout << "round trip of " << data->GetNumberOfPoints() << " points\n";
  }
}

vtkSmartPointer<vtkPolyData> ReadWithVTK(const std::string& path)
{
  dmlscli::MessageCapture capture;
  vtkSmartPointer<vtkPolyData> output;
  if (dmlscli::FormatOfPath(path) == dmlscli::FileFormat::PLY)
  {
    vtkNew<vtkPLYReader> reader;
    capture.Observe(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    output = reader->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    capture.Observe(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    output = reader->GetOutput();
  }
  if (capture.HasErrors())
  {
    Fail("VTK cannot read " + path + ": " + capture.GetErrors().front());
  }
  return output;
}

int Check(const std::vector<std::string>& a)
{
  const std::string& command = a[0];
  const std::size_t n = a.size();
  if (command == "points" && n == 3)
  {
    const vtkIdType count = Read(a[1])->GetNumberOfPoints();
    if (count != Number(a[2].c_str()))
    {
      Fail(a[1] + " has " + std::to_string(count) + " points, not " + a[2]);
    }
  }
  else if (command == "points-between" && n == 4)
  {
    const vtkIdType count = Read(a[1])->GetNumberOfPoints();
    if (count < Number(a[2].c_str()) || count > Number(a[3].c_str()))
    {
      Fail(a[1] + " has " + std::to_string(count) + " points, not in [" + a[2] + ", " + a[3] + "]");
    }
  }
  else if (command == "array" && n >= 3)
  {
    // NAME or NAME:COMPONENTS, as many as given.
    vtkSmartPointer<vtkPointSet> data = Read(a[1]);
    for (std::size_t k = 2; k < n; ++k)
    {
      const std::size_t colon = a[k].find(':');
      const std::string name = a[k].substr(0, colon);
      vtkDataArray* array = data->GetPointData()->GetArray(name.c_str());
      if (!array)
      {
        Fail(a[1] + " has no array " + name);
      }
      if (colon != std::string::npos &&
        array->GetNumberOfComponents() != Number(a[k].substr(colon + 1).c_str()))
      {
        Fail(name + " has " + std::to_string(array->GetNumberOfComponents()) + " components");
      }
    }
  }
  else if (command == "no-array" && n == 3)
  {
    if (Read(a[1])->GetPointData()->GetArray(a[2].c_str()))
    {
      Fail(a[1] + " has an array " + a[2]);
    }
  }
  else if (command == "xml-binary" && n == 2)
  {
    // Inline binary, not appended data: ParaView 5.11 fails on the latter.
    std::ifstream file(a[1], std::ios::binary);
    const std::string text(
      (std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (text.find("format=\"binary\"") == std::string::npos)
    {
      Fail(a[1] + " has no inline binary data array");
    }
    if (text.find("<AppendedData") != std::string::npos ||
      text.find("format=\"appended\"") != std::string::npos)
    {
      Fail(a[1] + " uses appended data");
    }
  }
  else if (command == "same" && n == 3)
  {
    vtkSmartPointer<vtkPointSet> x = Read(a[1]);
    vtkSmartPointer<vtkPointSet> y = Read(a[2]);
    std::cout << Compare(x, y, a[1], a[2], true) << " arrays compared\n";
  }
  else if (command == "same-points" && n == 3)
  {
    vtkSmartPointer<vtkPointSet> x = Read(a[1]);
    vtkNew<vtkPolyData> points;
    points->SetPoints(x->GetPoints());
    Compare(points, Read(a[2]), a[1], a[2], false);
  }
  else if (command == "covers" && n >= 3)
  {
    Covers(a[1], std::vector<std::string>(a.begin() + 2, a.end()));
  }
  else if (command == "at-input" && n == 3)
  {
    AtInput(a[1], a[2]);
  }
  else if (command == "roundtrip" && n == 3)
  {
    RoundTrip(a[1], a[2]);
  }
  else if (command == "vtkply" && n == 2)
  {
    // An independent reader must see the same points.
    vtkSmartPointer<vtkPointSet> ours = Read(a[1]);
    vtkNew<vtkPolyData> points;
    points->SetPoints(ours->GetPoints());
    Compare(points, ReadWithVTK(a[1]), "our reader", "vtkPLYReader", false);
  }
  else if (command == "same-cells" && n == 3)
  {
    // The same polygons over the same points, in the same order.
    vtkSmartPointer<vtkPolyData> x = ReadWithVTK(a[1]);
    vtkSmartPointer<vtkPolyData> y = ReadWithVTK(a[2]);
    vtkNew<vtkPolyData> xPoints, yPoints;
    xPoints->SetPoints(x->GetPoints());
    yPoints->SetPoints(y->GetPoints());
    Compare(xPoints, yPoints, a[1], a[2], false);
    if (x->GetNumberOfPolys() != y->GetNumberOfPolys())
    {
      Fail(a[1] + " has " + std::to_string(x->GetNumberOfPolys()) + " polygons, " + a[2] + " " +
        std::to_string(y->GetNumberOfPolys()));
    }
    vtkNew<vtkIdList> xIds, yIds;
    vtkCellArray* xCells = x->GetPolys();
    vtkCellArray* yCells = y->GetPolys();
    xCells->InitTraversal();
    yCells->InitTraversal();
    for (vtkIdType c = 0; xCells->GetNextCell(xIds) && yCells->GetNextCell(yIds); ++c)
    {
      bool same = xIds->GetNumberOfIds() == yIds->GetNumberOfIds();
      for (vtkIdType k = 0; same && k < xIds->GetNumberOfIds(); ++k)
      {
        same = xIds->GetId(k) == yIds->GetId(k);
      }
      if (!same)
      {
        Fail("polygon " + std::to_string(c) + " differs between " + a[1] + " and " + a[2]);
      }
    }
    std::cout << x->GetNumberOfPolys() << " polygons compared\n";
  }
  else if (command == "cells" && n == 3)
  {
    vtkSmartPointer<vtkPolyData> data = ReadWithVTK(a[1]);
    const vtkIdType polys = data->GetNumberOfPolys();
    if (polys < Number(a[2].c_str()))
    {
      Fail(a[1] + " has " + std::to_string(polys) + " polygons, fewer than " + a[2]);
    }
    vtkNew<vtkIdList> ids;
    vtkCellArray* cells = data->GetPolys();
    cells->InitTraversal();
    while (cells->GetNextCell(ids))
    {
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        if (ids->GetId(k) < 0 || ids->GetId(k) >= data->GetNumberOfPoints())
        {
          Fail(a[1] + ": a polygon refers to a missing point");
        }
      }
    }
  }
  else
  {
    std::cerr
      << "usage: delaunaymls_cli_check points FILE N | points-between FILE MIN MAX |\n"
         "  array FILE NAME[:COMPONENTS]... | no-array FILE NAME | xml-binary FILE | same A B |\n"
         "  same-points A B | covers INPUT FILE... | at-input INPUT FILE |\n"
         "  roundtrip FILE .ply|.xyz | vtkply FILE | cells FILE MIN\n";
    return 2;
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  dmlscli::InstallOutputWindow("delaunaymls_cli_check");
  if (argc < 2)
  {
    return Check({ "" });
  }
  try
  {
    return Check(std::vector<std::string>(argv + 1, argv + argc));
  }
  catch (const std::exception& error)
  {
    std::cerr << "delaunaymls_cli_check: " << error.what() << std::endl;
    return 1;
  }
}
