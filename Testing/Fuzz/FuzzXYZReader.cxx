// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the text (XYZ/CSV) reader of delaunaymls on arbitrary bytes. A
// file is either refused with dmlscli::Error or read into a consistent cloud,
// which the text writer writes (space and comma separated) and the reader
// reads back with bitwise the same points.
#include "FileBytes.h"
#include "FuzzCloud.h"
#include "FuzzSupport.h"
#include "XYZFile.h"

#include "vtkObject.h"
#include "vtkPolyData.h"

#include <string>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkObject::GlobalWarningDisplayOff();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static dmlsfuzz::MemoryFile input("dmls-fuzz-xyz-in");
  static dmlsfuzz::MemoryFile output("dmls-fuzz-xyz-out");
  input.Assign(data, size);
  vtkSmartPointer<vtkPolyData> cloud;
  try
  {
    cloud = dmlscli::ReadXYZ(input.Path());
  }
  catch (const dmlscli::Error&)
  {
    return 0; // refused with a message: what a hostile file should get
  }
  dmlsfuzz::CheckReadCloud(cloud, size);

  for (const char separator : { ' ', ',' })
  {
    vtkSmartPointer<vtkPolyData> again;
    try
    {
      dmlscli::WriteXYZ(cloud, output.Path(), separator);
      again = dmlscli::ReadXYZ(output.Path());
    }
    catch (const dmlscli::Error& error)
    {
      dmlsfuzz::Fail(
        std::string("a cloud the reader accepted does not round-trip: ") + error.what());
    }
    dmlsfuzz::CheckSamePoints(cloud, again, "text write and read back");
  }
  return 0;
}
