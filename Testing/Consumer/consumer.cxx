// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// Smooths a noisy sphere with the installed filter; fails unless it gets closer to the sphere.
#include <vtkDelaunayMLSSmoothing.h>

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <cstdio>
#include <random>

static double SphereRms(vtkPolyData* data)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    const double d = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0;
    sum += d * d;
  }
  return std::sqrt(sum / data->GetNumberOfPoints());
}

int main()
{
  std::mt19937 random(1);
  std::normal_distribution<double> gauss(0.0, 1.0);
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 4000; ++i)
  {
    double p[3] = { gauss(random), gauss(random), gauss(random) };
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& c : p)
      c = c / n + 0.01 * gauss(random);
    points->InsertNextPoint(p);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkDelaunayMLSSmoothing> smoothing;
  smoothing->SetInputData(cloud);
  smoothing->Update();
  const double before = SphereRms(cloud), after = SphereRms(smoothing->GetOutput());
  std::printf("RMS to the sphere: %.5f before, %.5f after\n", before, after);
  return after < 0.7 * before ? 0 : 1;
}
