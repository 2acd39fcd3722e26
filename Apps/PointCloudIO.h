// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef PointCloudIO_h
#define PointCloudIO_h
#include "vtkSmartPointer.h"
#include <string>
class vtkPointSet;
class vtkPolyData;
namespace PointCloudIO
{
vtkSmartPointer<vtkPointSet> Read(const std::string& path, std::string& error);
bool Write(vtkPolyData* data, const std::string& path, std::string& error);
}
#endif
