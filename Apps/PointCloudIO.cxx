// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "PointCloudIO.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"
namespace PointCloudIO
{
vtkSmartPointer<vtkPointSet> Read(const std::string& path, std::string& error)
{
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPointSet> out = reader->GetOutput();
  if (out->GetNumberOfPoints() == 0) { error = "no points read"; return nullptr; }
  return out;
}
bool Write(vtkPolyData* data, const std::string& path, std::string&)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetDataModeToBinary();
  writer->SetFileName(path.c_str());
  return writer->Write() == 1;
}
}
