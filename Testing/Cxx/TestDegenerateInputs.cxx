// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// Degenerate input through every filter: empty, 1-4 points, collinear,
// coplanar, many duplicates, NaN/Inf coordinates, float coordinates, and a
// cloud far from the origin. Nothing may crash; outputs are as documented.
#include "vtkDelaunayBigBallClassifier.h"
#include "vtkDelaunayKernelMLS.h"
#include "vtkDelaunayMLSSmoothing.h"
#include "vtkDelaunayPreliminarySurface.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
int failures = 0;
void Check(bool ok, const std::string& what)
{
  std::printf("%-70s %s\n", what.c_str(), ok ? "ok" : "FAILED");
  failures += ok ? 0 : 1;
}

vtkNew<vtkPolyData> Cloud(const std::vector<std::array<double, 3>>& xyz, int type = VTK_DOUBLE)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(type);
  for (const auto& p : xyz)
    points->InsertNextPoint(p.data());
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  return cloud;
}

std::vector<std::array<double, 3>> Sphere(int count,
  double sigma,
  double offset,
  double scale,
  unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<std::array<double, 3>> xyz;
  for (int i = 0; i < count; ++i)
  {
    std::array<double, 3> p{ gauss(random), gauss(random), gauss(random) };
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& c : p)
      c = offset + scale * (c / n + sigma * gauss(random));
    xyz.push_back(p);
  }
  return xyz;
}

struct Counts
{
  vtkIdType Kept = -1, Outliers = -1;
};

// Runs every filter; returns the all-in-one filter's point counts.
Counts RunAll(vtkPolyData* cloud, const std::string& name)
{
  vtkNew<vtkCallbackCommand> quiet; // warnings are expected here
  quiet->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  vtkNew<vtkDelaunayMLSSmoothing> smoothing;
  smoothing->SetInputData(cloud);
  smoothing->AddObserver(vtkCommand::WarningEvent, quiet);
  smoothing->Update();
  vtkNew<vtkDelaunayBigBallClassifier> classifier;
  classifier->SetInputData(cloud);
  classifier->AddObserver(vtkCommand::WarningEvent, quiet);
  vtkNew<vtkDelaunayPreliminarySurface> surface;
  surface->SetInputConnection(classifier->GetOutputPort());
  surface->AddObserver(vtkCommand::WarningEvent, quiet);
  vtkNew<vtkDelaunayKernelMLS> mls;
  mls->SetInputConnection(classifier->GetOutputPort());
  mls->SetSurfaceConnection(surface->GetOutputPort());
  mls->AddObserver(vtkCommand::WarningEvent, quiet);
  mls->Update();
  std::printf("%s: in %lld, kept %lld, outliers %lld\n",
    name.c_str(),
    static_cast<long long>(cloud->GetNumberOfPoints()),
    static_cast<long long>(smoothing->GetOutput(0)->GetNumberOfPoints()),
    static_cast<long long>(smoothing->GetOutput(2)->GetNumberOfPoints()));
  return { smoothing->GetOutput(0)->GetNumberOfPoints(),
    smoothing->GetOutput(2)->GetNumberOfPoints() };
}
} // namespace

int main()
{
  {
    vtkNew<vtkPolyData> empty;
    const Counts c = RunAll(empty, "empty");
    Check(c.Kept == 0 && c.Outliers == 0, "empty input gives empty outputs");
  }
  for (int n = 1; n <= 4; ++n)
  {
    std::vector<std::array<double, 3>> xyz = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    xyz.resize(n);
    auto cloud = Cloud(xyz);
    const Counts c = RunAll(cloud, std::to_string(n) + " points");
    Check(c.Kept == n, std::to_string(n) + " points are passed through");
  }
  {
    std::vector<std::array<double, 3>> line;
    for (int i = 0; i < 100; ++i)
      line.push_back({ 0.1 * i, 0.2 * i, -0.05 * i });
    auto cloud = Cloud(line);
    Check(RunAll(cloud, "collinear").Kept == 100, "collinear points are passed through");
  }
  {
    std::vector<std::array<double, 3>> plane;
    for (int i = 0; i < 30; ++i)
      for (int j = 0; j < 30; ++j)
        plane.push_back({ 0.1 * i, 0.1 * j, 2.0 });
    auto cloud = Cloud(plane);
    Check(RunAll(cloud, "coplanar").Kept == 900, "coplanar points are passed through");
  }
  {
    std::vector<std::array<double, 3>> copies(500, { 1.0, 2.0, 3.0 });
    auto cloud = Cloud(copies);
    Check(RunAll(cloud, "500 copies of one point").Kept == 500,
      "copies of one point are passed through");
  }
  {
    // Many duplicates on a sphere: each copy gets its representative's result.
    auto xyz = Sphere(3000, 0.005, 0.0, 1.0, 5);
    const std::size_t base = xyz.size();
    for (std::size_t i = 0; i < base; i += 3)
      xyz.push_back(xyz[i]);
    auto cloud = Cloud(xyz);
    vtkNew<vtkDelaunayMLSSmoothing> smoothing;
    smoothing->SetInputData(cloud);
    smoothing->Update();
    vtkPolyData* out = smoothing->GetOutput();
    auto* ids = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("vtkOriginalPointIds"));
    std::vector<vtkIdType> where(xyz.size(), -1);
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfValues(); ++i)
      where[ids->GetValue(i)] = i;
    bool same = ids != nullptr;
    for (std::size_t i = base, k = 0; same && i < xyz.size(); ++i, k += 3)
    {
      if (where[i] < 0 || where[k] < 0)
        continue;
      double a[3], b[3];
      out->GetPoint(where[i], a);
      out->GetPoint(where[k], b);
      same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    }
    Check(same, "duplicates receive their representative's smoothed position");
  }
  {
    auto xyz = Sphere(3000, 0.005, 0.0, 1.0, 6);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    xyz.push_back({ nan, 0, 0 });
    xyz.push_back({ 0, inf, 0 });
    xyz.push_back({ 0, 0, -inf });
    auto cloud = Cloud(xyz);
    const Counts c = RunAll(cloud, "NaN/Inf");
    Check(c.Kept + c.Outliers == 3003 && c.Outliers >= 3,
      "NaN/Inf points are reported on the outlier port");
  }
  {
    // Float coordinates and a LiDAR-like offset: same result as at the origin.
    auto atOrigin = Sphere(3000, 0.005, 0.0, 1.0, 8);
    auto far = atOrigin;
    for (auto& p : far)
      for (double& c : p)
        c += 5.0e6;
    auto cloudA = Cloud(atOrigin);
    auto cloudB = Cloud(far);
    vtkNew<vtkDelaunayMLSSmoothing> a, b;
    a->SetInputData(cloudA);
    b->SetInputData(cloudB);
    a->Update();
    b->Update();
    // Discrete structures (Delaunay, Cocone) may flip on the last bits of a translated
    // input, so individual points may differ; the result as a whole must not.
    const vtkIdType na = a->GetOutput()->GetNumberOfPoints(),
                    nb = b->GetOutput()->GetNumberOfPoints();
    std::vector<double> differences;
    for (vtkIdType i = 0; na == nb && i < na; ++i)
    {
      double p[3], q[3];
      a->GetOutput()->GetPoint(i, p);
      b->GetOutput()->GetPoint(i, q);
      differences.push_back(std::sqrt(std::pow(q[0] - 5.0e6 - p[0], 2) +
        std::pow(q[1] - 5.0e6 - p[1], 2) + std::pow(q[2] - 5.0e6 - p[2], 2)));
    }
    std::sort(differences.begin(), differences.end());
    const double median = differences.empty() ? 1.0 : differences[differences.size() / 2];
    const double p95 = differences.empty() ? 1.0 : differences[differences.size() * 95 / 100];
    std::printf("offset 5e6: kept %lld vs %lld, median difference %.3g, 95th percentile %.3g\n",
      static_cast<long long>(na),
      static_cast<long long>(nb),
      median,
      p95);
    // Measured: median 2e-4 (5 % of sigma), 95th percentile 2e-3 (45 % of sigma).
    Check(std::abs(na - nb) <= na / 200 && median < 0.1 * 0.005 && p95 < 0.005,
      "a cloud 5e6 from the origin smooths like the same cloud at the origin");
    auto cloudF = Cloud(atOrigin, VTK_FLOAT);
    vtkNew<vtkDelaunayMLSSmoothing> f;
    f->SetInputData(cloudF);
    f->Update();
    Check(f->GetOutput()->GetPoints()->GetDataType() == VTK_FLOAT &&
        f->GetOutput()->GetNumberOfPoints() > 2900,
      "float input gives float output");
  }
  std::printf("%d failed\n", failures);
  return failures == 0 ? 0 : 1;
}
