// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the PLY reader of delaunaymls on arbitrary bytes. A file is
// either refused with dmlscli::Error or read into a consistent cloud, which
// the PLY writer writes and the reader reads back with the same points.
#include "FileBytes.h"
#include "FuzzCloud.h"
#include "FuzzSupport.h"
#include "PLYFile.h"

#include "vtkObject.h"
#include "vtkPolyData.h"

#include <string>
#include <vector>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkObject::GlobalWarningDisplayOff();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static dmlsfuzz::MemoryFile input("dmls-fuzz-ply-in");
  static dmlsfuzz::MemoryFile output("dmls-fuzz-ply-out");
  input.Assign(data, size);
  vtkSmartPointer<vtkPolyData> cloud;
  try
  {
    cloud = dmlscli::ReadPLY(input.Path());
  }
  catch (const dmlscli::Error&)
  {
    return 0; // refused with a message: what a hostile file should get
  }
  dmlsfuzz::CheckReadCloud(cloud, size);

  std::vector<std::string> notes;
  vtkSmartPointer<vtkPolyData> again;
  try
  {
    dmlscli::WritePLY(cloud, output.Path(), notes);
    again = dmlscli::ReadPLY(output.Path());
  }
  catch (const dmlscli::Error& error)
  {
    dmlsfuzz::Fail(std::string("a cloud the reader accepted does not round-trip: ") + error.what());
  }
  dmlsfuzz::CheckSamePoints(cloud, again, "PLY write and read back");
  return 0;
}
