// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "XYZFile.h"

#include "FileBytes.h"
#include "NumberText.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <vector>

namespace dmlscli
{
namespace
{
// Bounds the memory a file without line breaks can claim.
constexpr std::size_t MaximumLineBytes = 1 << 20;

std::string AtLine(const FileBytes& file)
{
  return "line " + std::to_string(file.GetLineNumber()) + ": ";
}

// Splits a line at whitespace and commas, without its comment. Two commas
// in a row mean a missing value, which is an error rather than a shift of
// the columns that follow.
void Split(std::string line, std::vector<std::string>& fields, const FileBytes& file)
{
  const std::size_t hash = line.find('#');
  if (hash != std::string::npos)
  {
    line.resize(hash);
  }
  fields.clear();
  bool open = false;
  bool afterComma = false;
  for (const char c : line)
  {
    if (IsSpace(c) || c == ',')
    {
      if (open)
      {
        open = false;
      }
      else if (c == ',' && (afterComma || fields.empty()))
      {
        throw Error(AtLine(file) + "a missing value (empty field between commas)");
      }
      afterComma = afterComma || c == ',';
      continue;
    }
    if (!open)
    {
      fields.emplace_back();
      open = true;
      afterComma = false;
    }
    fields.back() += c;
  }
  if (afterComma && !open)
  {
    throw Error(AtLine(file) + "a missing value after the last comma");
  }
}

std::string Lower(std::string text)
{
  std::transform(text.begin(),
    text.end(),
    text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool IsBinary(const std::string& text)
{
  return std::any_of(text.begin(),
    text.end(),
    [](char c)
    {
      const unsigned char u = static_cast<unsigned char>(c);
      return (u < 0x20 && !IsSpace(c)) || u == 0x7f;
    });
}
} // namespace

vtkSmartPointer<vtkPolyData> ReadXYZ(const std::string& path)
{
  FileBytes file(path);
  if (file.GetSize() == 0)
  {
    throw Error("the file is empty");
  }
  std::string line;
  std::vector<std::string> fields;
  std::vector<std::string> names;
  std::size_t columns = 0;
  std::uint64_t firstDataLine = 0;
  std::vector<double> row;

  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetName("Points");
  coordinates->SetNumberOfComponents(3);
  vtkSmartPointer<vtkDoubleArray> normals;
  int normalColumn[3] = { -1, -1, -1 };
  // Column c >= 3 goes to extra[c - 3], unless it is a normal component.
  std::vector<vtkSmartPointer<vtkDoubleArray>> extra;

  auto setUpColumns = [&]()
  {
    for (std::size_t c = 3; c < columns; ++c)
    {
      const std::string name = names.empty() ? "Column" + std::to_string(c + 1) : names[c];
      const std::string lower = Lower(name);
      for (int k = 0; k < 3; ++k)
      {
        if (lower == std::string("n") + "xyz"[k] && normalColumn[k] < 0)
        {
          normalColumn[k] = static_cast<int>(c);
        }
      }
      auto array = vtkSmartPointer<vtkDoubleArray>::New();
      array->SetName(name.c_str());
      extra.push_back(array);
    }
    if (normalColumn[0] >= 0 && normalColumn[1] >= 0 && normalColumn[2] >= 0)
    {
      normals = vtkSmartPointer<vtkDoubleArray>::New();
      normals->SetName("Normals");
      normals->SetNumberOfComponents(3);
      for (int k = 0; k < 3; ++k)
      {
        extra[normalColumn[k] - 3] = nullptr;
      }
    }
    else
    {
      normalColumn[0] = normalColumn[1] = normalColumn[2] = -1;
    }
  };

  while (file.ReadLine(line, MaximumLineBytes))
  {
    // Spreadsheet programs start UTF-8 text with a byte order mark.
    if (file.GetLineNumber() == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
    {
      line.erase(0, 3);
    }
    if (IsBinary(line))
    {
      throw Error(AtLine(file) + "binary bytes: not a text point cloud");
    }
    Split(line, fields, file);
    if (fields.empty())
    {
      continue;
    }
    if (columns == 0)
    {
      double value;
      const bool anyNumber = std::any_of(fields.begin(),
        fields.end(),
        [&](const std::string& field) { return ParseReal(field, value); });
      if (!anyNumber && names.empty())
      {
        // A line of column names.
        names = fields;
        std::set<std::string> unique(names.begin(), names.end());
        if (unique.size() != names.size())
        {
          throw Error(AtLine(file) + "a column name appears twice");
        }
        if (names.size() < 3)
        {
          throw Error(AtLine(file) + "fewer than 3 column names (x y z)");
        }
        continue;
      }
      columns = names.empty() ? fields.size() : names.size();
      firstDataLine = file.GetLineNumber();
      if (columns < 3)
      {
        throw Error(AtLine(file) + "expected at least 3 values (x y z), found " +
          std::to_string(fields.size()));
      }
      setUpColumns();
      row.resize(columns);
    }
    if (fields.size() != columns)
    {
      throw Error(AtLine(file) + "expected " + std::to_string(columns) + " values" +
        (names.empty() ? " like line " + std::to_string(firstDataLine)
                       : std::string(" (one per column name)")) +
        ", found " + std::to_string(fields.size()));
    }
    for (std::size_t c = 0; c < columns; ++c)
    {
      if (!ParseReal(fields[c], row[c]))
      {
        throw Error(AtLine(file) + Quote(fields[c]) + " is not a number");
      }
    }
    coordinates->InsertNextTuple(row.data());
    if (normals)
    {
      const double n[3] = { row[normalColumn[0]], row[normalColumn[1]], row[normalColumn[2]] };
      normals->InsertNextTuple(n);
    }
    for (std::size_t c = 3; c < columns; ++c)
    {
      if (extra[c - 3])
      {
        extra[c - 3]->InsertNextValue(row[c]);
      }
    }
  }
  if (coordinates->GetNumberOfTuples() == 0)
  {
    throw Error("no points in the file");
  }

  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  for (const auto& array : extra)
  {
    if (array)
    {
      output->GetPointData()->AddArray(array);
    }
  }
  if (normals)
  {
    output->GetPointData()->SetNormals(normals);
  }
  return output;
}

void WriteXYZ(vtkPolyData* data, const std::string& path, char separator)
{
  vtkPoints* points = data->GetPoints();
  const vtkIdType count = data->GetNumberOfPoints();
  vtkDataArray* normals = data->GetPointData()->GetNormals();
  if (!normals)
  {
    normals = data->GetPointData()->GetArray("Normals");
  }
  if (normals && normals->GetNumberOfComponents() != 3)
  {
    normals = nullptr;
  }
  auto format = [](double value, bool single)
  { return single ? FormatReal(static_cast<float>(value)) : FormatReal(value); };
  const bool singlePoints = points && points->GetDataType() == VTK_FLOAT;
  const bool singleNormals = normals && normals->GetDataType() == VTK_FLOAT;

  FileOutput file(path);
  std::string line;
  for (vtkIdType i = 0; i < count; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    line = format(p[0], singlePoints) + separator + format(p[1], singlePoints) + separator +
      format(p[2], singlePoints);
    if (normals)
    {
      double n[3];
      normals->GetTuple(i, n);
      line += separator + format(n[0], singleNormals) + separator + format(n[1], singleNormals) +
        separator + format(n[2], singleNormals);
    }
    line += '\n';
    file.Put(line);
  }
  file.Close();
}
} // namespace dmlscli
