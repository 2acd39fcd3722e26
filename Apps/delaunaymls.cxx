// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "PointCloudIO.h"
#include "vtkDelaunayMLSSmoothing.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include <iostream>
int main(int argc, char* argv[])
{
  if (argc < 4) { std::cerr << "usage: delaunaymls INPUT -o OUTPUT\n"; return 2; }
  std::string error;
  auto input = PointCloudIO::Read(argv[1], error);
  if (!input) { std::cerr << "delaunaymls: " << error << "\n"; return 1; }
  vtkNew<vtkDelaunayMLSSmoothing> filter;
  filter->SetInputData(input);
  filter->Update();
  std::cout << "points in " << input->GetNumberOfPoints() << ", out " << filter->GetOutput()->GetNumberOfPoints() << ", outliers " << filter->GetNumberOfOutliers() << "\n";
  std::cout << "times " << filter->GetClassificationTime() << " " << filter->GetSurfaceTime() << " " << filter->GetSmoothingTime() << "\n";
  return PointCloudIO::Write(filter->GetOutput(), argv[3], error) ? 0 : 1;
}
