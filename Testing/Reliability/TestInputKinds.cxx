// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// vtkDelaunayMLSSmoothing on what Testing/Cxx/TestDegenerateInputs does not
// cover: other data set types (polydata with cells, unstructured and
// structured grids; image data is refused), a 100x denser patch, disjoint
// objects, a torus (genus 1), tiny and huge scales, point data (colours,
// intensities, normals, ids) on every port, and noise larger than the feature
// size, NaN/Inf and coordinates beyond 1e300. The bounds were measured (see
// the comments) and given margin.
//
// TestInputKinds SECTION... runs some parts only (see main).
#include "ReliabilityClouds.h"

#include "vtkDelaunayBigBallClassifier.h"
#include "vtkDelaunayMLSSmoothing.h"
#include "vtkDelaunayPreliminarySurface.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <set>

using namespace dmlsreliability;

namespace
{
struct Messages
{
  std::vector<std::string> Warnings;
  std::vector<std::string> Errors;
};

void Collect(vtkObject*, unsigned long event, void* client, void* call)
{
  auto* messages = static_cast<Messages*>(client);
  const std::string text = call ? static_cast<const char*>(call) : "";
  (event == vtkCommand::ErrorEvent ? messages->Errors : messages->Warnings).push_back(text);
}

struct Result
{
  vtkSmartPointer<vtkDelaunayMLSSmoothing> Filter;
  Messages Log;
  vtkPolyData* Port(int port) const { return this->Filter->GetOutput(port); }
  vtkPolyData* Kept() const { return this->Port(0); }
  vtkPolyData* Outliers() const { return this->Port(2); }
};

std::unique_ptr<Result> Smooth(vtkDataObject* input,
  const std::function<void(vtkDelaunayMLSSmoothing*)>& configure = {})
{
  auto result = std::make_unique<Result>();
  result->Filter = vtkSmartPointer<vtkDelaunayMLSSmoothing>::New();
  vtkNew<vtkCallbackCommand> collect;
  collect->SetCallback(Collect);
  collect->SetClientData(&result->Log);
  result->Filter->AddObserver(vtkCommand::WarningEvent, collect);
  result->Filter->AddObserver(vtkCommand::ErrorEvent, collect);
  result->Filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collect);
  result->Filter->SetInputData(input);
  if (configure)
  {
    configure(result->Filter);
  }
  result->Filter->Update();
  return result;
}

vtkIdTypeArray* Ids(vtkPolyData* data)
{
  return vtkIdTypeArray::SafeDownCast(data->GetPointData()->GetArray("vtkOriginalPointIds"));
}

Point GetPoint(vtkPointSet* data, vtkIdType i)
{
  Point p;
  data->GetPoint(i, p.data());
  return p;
}

// Same points, ids and coordinates, bit for bit, on the point ports.
bool SamePointPorts(const Result& a, const Result& b)
{
  for (int port : { 0, 2 })
  {
    vtkPolyData* x = a.Port(port);
    vtkPolyData* y = b.Port(port);
    if (x->GetNumberOfPoints() != y->GetNumberOfPoints())
    {
      return false;
    }
    for (vtkIdType i = 0; i < x->GetNumberOfPoints(); ++i)
    {
      if (GetPoint(x, i) != GetPoint(y, i) || Ids(x)->GetValue(i) != Ids(y)->GetValue(i))
      {
        return false;
      }
    }
  }
  return true;
}

// RMS distance to the truth of the kept points whose input id satisfies `select`.
template<typename Truth>
double KeptRms(const Result& r, Truth truth, const std::function<bool(vtkIdType)>& select)
{
  vtkPolyData* kept = r.Kept();
  double sum = 0.0;
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < kept->GetNumberOfPoints(); ++i)
  {
    if (select(Ids(kept)->GetValue(i)))
    {
      const double d = truth(GetPoint(kept, i));
      sum += d * d;
      ++count;
    }
  }
  return count ? std::sqrt(sum / count) : std::numeric_limits<double>::infinity();
}

template<typename Truth>
double InputRms(const std::vector<Point>& xyz,
  Truth truth,
  const std::function<bool(vtkIdType)>& select)
{
  double sum = 0.0;
  vtkIdType count = 0;
  for (std::size_t i = 0; i < xyz.size(); ++i)
  {
    if (select(static_cast<vtkIdType>(i)))
    {
      const double d = truth(xyz[i]);
      sum += d * d;
      ++count;
    }
  }
  return count ? std::sqrt(sum / count) : 0.0;
}

// Input ids in [first, last) that ended on the outlier port.
vtkIdType Lost(const Result& r, vtkIdType first, vtkIdType last)
{
  vtkIdType lost = 0;
  vtkIdTypeArray* ids = Ids(r.Outliers());
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfValues(); ++i)
  {
    lost += ids->GetValue(i) >= first && ids->GetValue(i) < last;
  }
  return lost;
}

bool AllFinite(vtkPolyData* data)
{
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    const Point p = GetPoint(data, i);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return false;
    }
  }
  return true;
}

// Every input id exactly once on port 0 or port 2.
bool AccountsForEveryPoint(const Result& r, vtkIdType inputCount)
{
  std::vector<int> seen(static_cast<std::size_t>(inputCount), 0);
  for (int port : { 0, 2 })
  {
    vtkIdTypeArray* ids = Ids(r.Port(port));
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfValues(); ++i)
    {
      if (ids->GetValue(i) < 0 || ids->GetValue(i) >= inputCount)
      {
        return false;
      }
      seen[ids->GetValue(i)] += 1;
    }
  }
  return std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; });
}

std::string Format(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", value);
  return text;
}

const Point Origin{ 0, 0, 0 };

// The cloud most checks start from: a noisy unit sphere and scattered outliers.
std::vector<Point> BaseCloud(int count, int outliers, double sigma, unsigned seed)
{
  std::mt19937 random(seed);
  return Concatenate(Sphere(random, count, Origin, 1.0, sigma),
    Outliers(random,
      outliers,
      -1.5,
      1.5,
      0.1,
      [](const Point& p) { return SphereDistance(p, Origin, 1.0); }));
}

void DataSetTypes()
{
  std::printf("-- data set types\n");
  const std::vector<Point> xyz = BaseCloud(3000, 60, 0.01, 11);
  const vtkIdType n = static_cast<vtkIdType>(xyz.size());
  auto bare = MakeCloud(xyz);
  auto reference = Smooth(bare);
  Check(reference->Kept()->GetNumberOfPoints() > 2900 && reference->Log.Errors.empty(),
    "reference: a bare vtkPolyData cloud is smoothed");

  // The same points with vertex, line and triangle cells: cells are ignored.
  auto withCells = MakeCloud(xyz);
  vtkNew<vtkCellArray> verts, lines, polys;
  for (vtkIdType i = 0; i < n; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  for (vtkIdType i = 0; i + 2 < n; i += 3)
  {
    const vtkIdType line[2] = { i, i + 1 };
    lines->InsertNextCell(2, line);
    const vtkIdType triangle[3] = { i, i + 1, i + 2 };
    polys->InsertNextCell(3, triangle);
  }
  withCells->SetVerts(verts);
  withCells->SetLines(lines);
  withCells->SetPolys(polys);
  auto cells = Smooth(withCells);
  Check(SamePointPorts(*reference, *cells),
    "vtkPolyData with vertex, line and triangle cells: the same result as bare points");

  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(MakePoints(xyz));
  grid->Allocate(n + n / 4);
  for (vtkIdType i = 0; i < n; ++i)
  {
    grid->InsertNextCell(VTK_VERTEX, 1, &i);
  }
  for (vtkIdType i = 0; i + 3 < n; i += 4)
  {
    const vtkIdType tetra[4] = { i, i + 1, i + 2, i + 3 };
    grid->InsertNextCell(VTK_TETRA, 4, tetra);
  }
  auto unstructured = Smooth(grid);
  Check(SamePointPorts(*reference, *unstructured),
    "vtkUnstructuredGrid with vertex and tetra cells: the same result as bare points");

  // A latitude-longitude grid on a noisy sphere: every pole is repeated once per
  // column, so the structured grid has exact duplicates in its points.
  const int columns = 64, rows = 40;
  std::mt19937 random(12);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Point> gridPoints;
  for (int r = 0; r < rows; ++r)
  {
    const double theta = Pi * r / (rows - 1);
    for (int c = 0; c < columns; ++c)
    {
      const double phi = 2.0 * Pi * c / columns;
      const bool pole = r == 0 || r == rows - 1;
      const double radius = pole ? 1.0 : 1.0 + 0.01 * gauss(random);
      gridPoints.push_back({ radius * std::sin(theta) * std::cos(phi),
        radius * std::sin(theta) * std::sin(phi),
        radius * std::cos(theta) });
      if (pole)
      {
        gridPoints.back() = { 0.0, 0.0, std::cos(theta) };
      }
    }
  }
  vtkNew<vtkStructuredGrid> structured;
  structured->SetDimensions(columns, rows, 1);
  structured->SetPoints(MakePoints(gridPoints));
  auto fromGrid = Smooth(structured);
  auto fromCloud = Smooth(MakeCloud(gridPoints));
  const vtkIdType gridCount = static_cast<vtkIdType>(gridPoints.size());
  Check(SamePointPorts(*fromGrid, *fromCloud) && AccountsForEveryPoint(*fromGrid, gridCount),
    "vtkStructuredGrid: the same result as its points as vtkPolyData, every point once");
  // The copies of a pole share its fate: kept at one position, or all removed.
  bool polesAgree = true;
  std::map<vtkIdType, Point> kept;
  std::set<vtkIdType> removed;
  for (vtkIdType i = 0; i < fromGrid->Kept()->GetNumberOfPoints(); ++i)
  {
    kept[Ids(fromGrid->Kept())->GetValue(i)] = GetPoint(fromGrid->Kept(), i);
  }
  for (vtkIdType i = 0; i < fromGrid->Outliers()->GetNumberOfPoints(); ++i)
  {
    removed.insert(Ids(fromGrid->Outliers())->GetValue(i));
  }
  for (int pole : { 0, rows - 1 })
  {
    const vtkIdType first = pole * columns;
    std::printf("pole %d: %s\n", pole, kept.count(first) ? "kept" : "removed as an outlier");
    for (vtkIdType c = 1; c < columns; ++c)
    {
      polesAgree = polesAgree &&
        (kept.count(first) ? kept.count(first + c) && kept[first] == kept[first + c]
                           : removed.count(first) && removed.count(first + c));
    }
  }
  const double gridRms = KeptRms(
    *fromGrid,
    [](const Point& p) { return SphereDistance(p, Origin, 1.0); },
    [](vtkIdType) { return true; });
  std::printf("structured grid: %lld points, %lld kept, RMS %.5f (noise 0.01)\n",
    static_cast<long long>(gridCount),
    static_cast<long long>(fromGrid->Kept()->GetNumberOfPoints()),
    gridRms);
  Check(polesAgree, "vtkStructuredGrid: the copies of a pole share its position or its removal");
  Check(gridRms < 0.7 * 0.01, "vtkStructuredGrid: smoothed closer to the sphere than 0.7 sigma");

  // Image data is not a point set: the pipeline refuses it with an error.
  vtkNew<vtkImageData> image;
  image->SetDimensions(10, 10, 10);
  auto refused = Smooth(image);
  std::printf("image data: %zu errors, %zu warnings\n",
    refused->Log.Errors.size(),
    refused->Log.Warnings.size());
  Check(!refused->Log.Errors.empty() && refused->Kept()->GetNumberOfPoints() == 0,
    "vtkImageData is refused with an error, outputs empty");
}

// 3000 points over the unit sphere and 3000 more on a cap of 1 % of its area:
// the cap is 100 times denser.
std::vector<Point> DensePatchCloud()
{
  std::mt19937 random(21);
  const double sigma = 0.002;
  return Concatenate(Sphere(random, 3000, Origin, 1.0, sigma), Cap(random, 3000, 0.01, sigma));
}

struct PartResult
{
  double Before[2], After[2];
  vtkIdType Lost[2];
};

PartResult SmoothDensePatch(const std::function<void(vtkDelaunayMLSSmoothing*)>& configure)
{
  const std::vector<Point> xyz = DensePatchCloud();
  auto truth = [](const Point& p) { return SphereDistance(p, Origin, 1.0); };
  auto r = Smooth(MakeCloud(xyz), configure);
  const std::function<bool(vtkIdType)> parts[2] = { [](vtkIdType id) { return id < 3000; },
    [](vtkIdType id) { return id >= 3000; } };
  PartResult result;
  for (int k = 0; k < 2; ++k)
  {
    result.Before[k] = InputRms(xyz, truth, parts[k]);
    result.After[k] = KeptRms(*r, truth, parts[k]);
    result.Lost[k] = Lost(*r, 3000 * k, 3000 * (k + 1));
  }
  std::printf("sparse part: RMS %.5f -> %.5f, %lld of 3000 lost; "
              "dense patch: RMS %.5f -> %.5f, %lld of 3000 lost\n",
    result.Before[0],
    result.After[0],
    static_cast<long long>(result.Lost[0]),
    result.Before[1],
    result.After[1],
    static_cast<long long>(result.Lost[1]));
  return result;
}

// README, "Bad input": NaN/Inf points, and coordinates beyond 1e300 (the local
// frame would overflow), are left out and listed on the Outliers port, also
// when the rest is degenerate and passed through.
void NonFinite()
{
  std::printf("-- NaN, Inf and beyond 1e300\n");
  std::vector<Point> plane;
  for (int i = 0; i < 10; ++i)
  {
    for (int j = 0; j < 10; ++j)
    {
      plane.push_back({ 0.1 * i, 0.1 * j, 0.0 });
    }
  }
  plane.push_back({ std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0 });
  plane.push_back({ 0.0, -std::numeric_limits<double>::infinity(), 0.0 });
  auto flat = Smooth(MakeCloud(plane));
  std::printf("coplanar + NaN + Inf: port 0 %lld points, port 2 %lld\n",
    static_cast<long long>(flat->Kept()->GetNumberOfPoints()),
    static_cast<long long>(flat->Outliers()->GetNumberOfPoints()));
  Check(flat->Kept()->GetNumberOfPoints() == 100 && flat->Outliers()->GetNumberOfPoints() == 2 &&
      AllFinite(flat->Kept()) && AccountsForEveryPoint(*flat, 102),
    "degenerate input passed through: its NaN/Inf points on the Outliers port, not on port 0");

  std::vector<Point> xyz = BaseCloud(2000, 0, 0.01, 81);
  xyz.push_back({ 2e300, 0.0, 0.0 });
  xyz.push_back({ 0.0, 0.0, -1e308 });
  auto far = Smooth(MakeCloud(xyz));
  vtkIdTypeArray* removed = Ids(far->Outliers());
  std::set<vtkIdType> removedIds;
  for (vtkIdType i = 0; removed && i < removed->GetNumberOfValues(); ++i)
  {
    removedIds.insert(removed->GetValue(i));
  }
  const double rms = KeptRms(
    *far,
    [](const Point& p) { return SphereDistance(p, Origin, 1.0); },
    [](vtkIdType) { return true; });
  std::printf("sphere + points at 2e300 and -1e308: kept %lld, RMS %.5f\n",
    static_cast<long long>(far->Kept()->GetNumberOfPoints()),
    rms);
  Check(removedIds.count(2000) && removedIds.count(2001) &&
      far->Kept()->GetNumberOfPoints() >= 1980 && rms < 0.8 * 0.01,
    "coordinates beyond 1e300 are outliers; the rest is smoothed as usual");
}

void DensityVariation()
{
  std::printf("-- a 100x denser patch\n");
  // Measured with the defaults: 25 of the 3000 sparse points lost (those whose
  // nearest sample neighbours lie in the patch; 19 before the move test asked
  // the tangent planes of the nearest surface vertices, 33 when it asked only
  // the nearest one), none of the patch; RMS 0.0020
  // -> 0.0008 and 0.0007. With the sample's global median as the sparse-sample
  // reference (SparseSampleNeighbors 0 in the core) 2959 of 3000 were lost.
  const PartResult defaults = SmoothDensePatch({});
  Check(defaults.Lost[0] <= 30 && defaults.Lost[1] <= 30,
    "density x100, defaults: at most 1 % of either part removed");
  Check(
    defaults.After[0] < 0.6 * defaults.Before[0] && defaults.After[1] < 0.6 * defaults.Before[1],
    "density x100, defaults: both parts smoothed below 0.6 of the input's RMS");
  // Without sparse-sample pruning: measured 0 and 0 lost, RMS 0.0020 -> 0.0008
  // and 0.0007.
  const PartResult unpruned =
    SmoothDensePatch([](vtkDelaunayMLSSmoothing* f) { f->SetSparseSampleFactor(0.0); });
  Check(unpruned.Lost[0] <= 30 && unpruned.Lost[1] <= 30,
    "density x100, SparseSampleFactor 0: at most 1 % of either part removed");
  Check(
    unpruned.After[0] < 0.8 * unpruned.Before[0] && unpruned.After[1] < 0.8 * unpruned.Before[1],
    "density x100, SparseSampleFactor 0: both parts smoothed");
}

void DisjointObjects()
{
  std::printf("-- three disjoint spheres\n");
  std::mt19937 random(31);
  struct Body
  {
    Point Center;
    double Radius;
    int Count;
  };
  const std::vector<Body> bodies = {
    { { 0, 0, 0 }, 1.0, 2500 }, { { 3, 0, 0 }, 0.5, 1200 }, { { 0, 3, 1 }, 0.25, 600 }
  };
  std::vector<Point> xyz;
  std::vector<vtkIdType> first;
  for (const Body& b : bodies)
  {
    first.push_back(static_cast<vtkIdType>(xyz.size()));
    xyz = Concatenate(xyz, Sphere(random, b.Count, b.Center, b.Radius, 0.01 * b.Radius));
  }
  first.push_back(static_cast<vtkIdType>(xyz.size()));
  auto r = Smooth(MakeCloud(xyz));
  // Surface vertices near each body.
  std::vector<vtkIdType> onSurface(bodies.size(), 0);
  vtkPolyData* surface = r->Port(3);
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    const vtkIdType id = Ids(surface)->GetValue(i);
    for (std::size_t b = 0; b < bodies.size(); ++b)
    {
      onSurface[b] += id >= first[b] && id < first[b + 1];
    }
  }
  for (std::size_t b = 0; b < bodies.size(); ++b)
  {
    const Body body = bodies[b];
    auto truth = [body](const Point& p) { return SphereDistance(p, body.Center, body.Radius); };
    auto mine = [&](vtkIdType id) { return id >= first[b] && id < first[b + 1]; };
    const double before = InputRms(xyz, truth, mine), after = KeptRms(*r, truth, mine);
    const vtkIdType lost = Lost(*r, first[b], first[b + 1]);
    std::printf("sphere r=%.2f: RMS %.5f -> %.5f, %lld of %d lost, %lld surface vertices\n",
      body.Radius,
      before,
      after,
      static_cast<long long>(lost),
      body.Count,
      static_cast<long long>(onSurface[b]));
    const std::string name = "disjoint sphere of radius " + Format(body.Radius);
    Check(lost <= body.Count / 100, name + ": at most 1 % removed");
    Check(after < 0.7 * before, name + ": smoothed (RMS below 0.7 of the noise)");
    Check(onSurface[b] >= body.Count / 2, name + ": has its own preliminary surface");
  }
}

void TorusGenusOne()
{
  std::printf("-- torus (genus 1)\n");
  std::mt19937 random(41);
  const double major = 1.0, minor = 0.3, sigma = 0.003;
  const std::vector<Point> xyz = dmlsreliability::Torus(random, 6000, major, minor, sigma);
  auto truth = [=](const Point& p) { return TorusDistance(p, major, minor); };
  auto r = Smooth(MakeCloud(xyz));
  auto all = [](vtkIdType) { return true; };
  const double before = InputRms(xyz, truth, all), after = KeptRms(*r, truth, all);
  const vtkIdType lost = Lost(*r, 0, 6000);
  // A triangle that closes the hole or crosses the tube has its centroid far from the torus.
  vtkPolyData* surface = r->Port(3);
  vtkIdType bridging = 0, triangles = 0;
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  vtkIdType size;
  const vtkIdType* cell;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, cell); ++triangles)
  {
    Point c{ 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      const Point p = GetPoint(surface, cell[k]);
      for (int a = 0; a < 3; ++a)
      {
        c[a] += p[a] / 3.0;
      }
      edges.insert({ std::min(cell[k], cell[(k + 1) % 3]), std::max(cell[k], cell[(k + 1) % 3]) });
    }
    bridging += truth(c) > 0.05;
  }
  const long long euler = static_cast<long long>(surface->GetNumberOfPoints()) -
    static_cast<long long>(edges.size()) + static_cast<long long>(triangles);
  std::printf("torus: RMS %.5f -> %.5f, %lld lost, %lld triangles, %lld far from the torus, "
              "Euler characteristic %lld\n",
    before,
    after,
    static_cast<long long>(lost),
    static_cast<long long>(triangles),
    static_cast<long long>(bridging),
    euler);
  Check(lost <= 60, "torus: at most 1 % removed");
  // Measured: RMS 0.0030 -> 0.0021 (0.68), 0 lost, no bridging triangle.
  Check(after < 0.8 * before, "torus: smoothed (RMS below 0.8 of the noise)");
  Check(triangles > 10000 && bridging == 0,
    "torus: no preliminary-surface triangle fills the hole or crosses the tube");
}

void Scales()
{
  std::printf("-- scales\n");
  const std::vector<Point> xyz = BaseCloud(2000, 40, 0.01, 51);
  auto scaled = [&](double s)
  {
    std::vector<Point> out = xyz;
    for (Point& p : out)
    {
      for (double& c : p)
      {
        c *= s;
      }
    }
    return out;
  };
  auto reference = Smooth(MakeCloud(xyz));
  auto all = [](vtkIdType id) { return id < 2000; };
  const double rms1 = KeptRms(
    *reference, [](const Point& p) { return SphereDistance(p, Origin, 1.0); }, all);
  // Powers of two scale every intermediate exactly: the result is the scaled result.
  for (int exponent : { -20, 30 })
  {
    const double s = std::ldexp(1.0, exponent);
    auto r = Smooth(MakeCloud(scaled(s)));
    bool exact = r->Kept()->GetNumberOfPoints() == reference->Kept()->GetNumberOfPoints() &&
      r->Outliers()->GetNumberOfPoints() == reference->Outliers()->GetNumberOfPoints();
    for (vtkIdType i = 0; exact && i < r->Kept()->GetNumberOfPoints(); ++i)
    {
      const Point p = GetPoint(reference->Kept(), i), q = GetPoint(r->Kept(), i);
      exact = Ids(r->Kept())->GetValue(i) == Ids(reference->Kept())->GetValue(i) &&
        q[0] == s * p[0] && q[1] == s * p[1] && q[2] == s * p[2];
    }
    Check(exact, "scale 2^" + std::to_string(exponent) + ": exactly the scaled result");
  }
  // Other scales round differently: Delaunay decisions may flip on the last bits.
  // Measured: the same kept count and RMS within 1.5 % at 1e-6, 1e-3, 1e6, 1e-200
  // and 1e200 (squared distances of the last two would over- or underflow
  // without the local frame).
  for (double s : { 1e-6, 1e-3, 1e6, 1e-200, 1e200 })
  {
    auto r = Smooth(MakeCloud(scaled(s)));
    // Distances in units of the scale: their squares would over- or underflow.
    auto truth = [s](const Point& p) {
      return SphereDistance({ p[0] / s, p[1] / s, p[2] / s }, Origin, 1.0);
    };
    const double rms = KeptRms(*r, truth, all);
    const vtkIdType kept = r->Kept()->GetNumberOfPoints();
    const vtkIdType keptRef = reference->Kept()->GetNumberOfPoints();
    std::printf("scale %g: kept %lld (scale 1: %lld), RMS/scale %.6f (scale 1: %.6f)\n",
      s,
      static_cast<long long>(kept),
      static_cast<long long>(keptRef),
      rms,
      rms1);
    Check(std::abs(kept - keptRef) <= 10 && std::abs(rms - rms1) < 0.05 * rms1,
      "scale " + Format(s) + ": kept count within 10 and RMS within 5 % of scale 1");
  }
}

void PointData()
{
  std::printf("-- point data on every port\n");
  const std::vector<Point> xyz = BaseCloud(2500, 80, 0.01, 61);
  const vtkIdType n = static_cast<vtkIdType>(xyz.size());
  auto cloud = MakeCloud(xyz);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> intensity;
  intensity->SetName("Intensity");
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkIdTypeArray> scanIds;
  scanIds->SetName("ScanIds");
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  for (vtkIdType i = 0; i < n; ++i)
  {
    const unsigned char rgb[3] = { static_cast<unsigned char>(i % 251),
      static_cast<unsigned char>((i / 251) % 256),
      static_cast<unsigned char>(i < 2500 ? 0 : 255) };
    colors->InsertNextTypedTuple(rgb);
    intensity->InsertNextValue(0.25f * static_cast<float>(i));
    // A made-up normal that no computation would produce.
    const float normal[3] = { 0.0f, static_cast<float>(i), -1.0f };
    normals->InsertNextTypedTuple(normal);
    scanIds->InsertNextValue(1000000000000LL + 7 * i);
    label->InsertNextValue(static_cast<int>(i % 5) - 2);
  }
  cloud->GetPointData()->SetScalars(colors);
  cloud->GetPointData()->AddArray(intensity);
  cloud->GetPointData()->SetNormals(normals);
  cloud->GetPointData()->AddArray(scanIds);
  cloud->GetPointData()->AddArray(label);

  // True when every point of `data` carries its input point's values of the
  // named arrays.
  auto carries = [&](vtkPolyData* data, const std::vector<std::string>& names)
  {
    vtkIdTypeArray* ids = Ids(data);
    if (!ids)
    {
      return false;
    }
    for (const std::string& name : names)
    {
      vtkDataArray* in = cloud->GetPointData()->GetArray(name.c_str());
      vtkDataArray* out = data->GetPointData()->GetArray(name.c_str());
      if (!out || out->GetDataType() != in->GetDataType() ||
        out->GetNumberOfComponents() != in->GetNumberOfComponents() ||
        out->GetNumberOfTuples() != data->GetNumberOfPoints())
      {
        std::printf("  %s: array missing or of another type\n", name.c_str());
        return false;
      }
      for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
      {
        for (int c = 0; c < in->GetNumberOfComponents(); ++c)
        {
          if (out->GetComponent(i, c) != in->GetComponent(ids->GetValue(i), c))
          {
            std::printf("  %s: point %lld differs\n", name.c_str(), static_cast<long long>(i));
            return false;
          }
        }
      }
    }
    return true;
  };
  const std::vector<std::string> attributes = { "Colors", "Intensity", "ScanIds", "Label" };
  auto r = Smooth(cloud);
  std::printf("kept %lld, outliers %lld\n",
    static_cast<long long>(r->Kept()->GetNumberOfPoints()),
    static_cast<long long>(r->Outliers()->GetNumberOfPoints()));
  Check(r->Outliers()->GetNumberOfPoints() > 40, "some outliers are removed (to check their port)");
  Check(
    carries(r->Kept(), attributes), "kept points carry their colours, intensities, ids and labels");
  Check(carries(r->Outliers(), attributes) && carries(r->Outliers(), { "Normals" }),
    "outliers carry their colours, intensities, ids, labels and input normals");
  Check(carries(r->Port(1), attributes) && carries(r->Port(3), attributes),
    "surface vertices carry their point's colours, intensities, ids and labels");
  vtkDataArray* computed = r->Kept()->GetPointData()->GetNormals();
  bool unit = computed && computed->GetNumberOfComponents() == 3;
  for (vtkIdType i = 0; unit && i < computed->GetNumberOfTuples(); ++i)
  {
    double v[3];
    computed->GetTuple(i, v);
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    unit = length == 0.0 || std::abs(length - 1.0) < 1e-5;
  }
  Check(unit, "port 0 Normals are the fitted unit normals (the input's are replaced)");
  Check(
    r->Kept()->GetPointData()->GetScalars() == r->Kept()->GetPointData()->GetArray("SpreadRadius"),
    "port 0 active scalars are SpreadRadius");

  // With DropOutliers off every point is on port 0 with its data, the removed
  // ones flagged, and still listed on port 2.
  auto flagged = Smooth(cloud, [](vtkDelaunayMLSSmoothing* f) { f->DropOutliersOff(); });
  vtkDataArray* flag = flagged->Kept()->GetPointData()->GetArray("Outlier");
  std::set<vtkIdType> removed, marked;
  for (vtkIdType i = 0; i < r->Outliers()->GetNumberOfPoints(); ++i)
  {
    removed.insert(Ids(r->Outliers())->GetValue(i));
  }
  for (vtkIdType i = 0; flag && i < flagged->Kept()->GetNumberOfPoints(); ++i)
  {
    if (flag->GetComponent(i, 0) != 0.0)
    {
      marked.insert(Ids(flagged->Kept())->GetValue(i));
    }
  }
  Check(flagged->Kept()->GetNumberOfPoints() == n && flag && marked == removed &&
      carries(flagged->Kept(), attributes),
    "DropOutliers off: every point on port 0 with its data, the outliers flagged");
}

std::vector<Point> NoisyPlate()
{
  // Both faces of a plate 0.02 thick, noise 0.05.
  std::mt19937 random(71);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Point> plate;
  for (int i = 0; i < 4000; ++i)
  {
    const double z = (i % 2 ? 0.01 : -0.01) + 0.05 * gauss(random);
    plate.push_back({ uniform(random), uniform(random), z });
  }
  return plate;
}

// A cylinder of radius `radius` along z from -1 to 1, noise sigma in 3D.
std::vector<Point> NoisyCylinder(std::mt19937& random, int count, double radius, double sigma)
{
  std::uniform_real_distribution<double> angle(0.0, 2.0 * 3.14159265358979323846);
  std::uniform_real_distribution<double> height(-1.0, 1.0);
  std::normal_distribution<double> gauss(0.0, sigma);
  std::vector<Point> cylinder;
  for (int i = 0; i < count; ++i)
  {
    const double t = angle(random);
    cylinder.push_back({ radius * std::cos(t) + gauss(random),
      radius * std::sin(t) + gauss(random),
      height(random) + gauss(random) });
  }
  return cylinder;
}

// Noise several times the thickness of a thin plate, the radius of a small ball
// or of a needle: the method cannot resolve them; what it does must stay sane,
// and where the result shows it (an opposite side of the smoothed surface
// within two noise widths of most points) the user is told. The plate's two
// faces, 0.4 noise widths apart, are a single noisy plane as far as the data
// can tell (measured: 2.5 % of its points see an opposite side, like a clean
// closed model); it gets no warning, and its points come to the mid-plane.
void NoiseAboveFeatureSize()
{
  std::printf("-- noise larger than the feature size\n");
  std::mt19937 random(72);
  struct Case
  {
    std::string Name;
    std::vector<Point> Points;
    bool Warned;
  };
  std::vector<Case> cases;
  cases.push_back({ "plate 0.02 thick, noise 0.05", NoisyPlate(), false });
  // Measured shares: ball 47 %, needle 76 %, resolved cylinder 0 % (the
  // warning starts at 35 %; six closed models at noise up to 1 % of the
  // diagonal stay at or below 17 %).
  cases.push_back(
    { "ball of radius 0.05, noise 0.1", Sphere(random, 3000, Origin, 0.05, 0.1), true });
  cases.push_back(
    { "needle of radius 0.02, noise 0.05", NoisyCylinder(random, 4000, 0.02, 0.05), true });
  cases.push_back(
    { "cylinder of radius 0.3, noise 0.01", NoisyCylinder(random, 4000, 0.3, 0.01), false });
  for (const Case& c : cases)
  {
    auto r = Smooth(MakeCloud(c.Points));
    double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
    for (const Point& p : c.Points)
    {
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    }
    // How far smoothed points leave the input's bounding box, in diagonals.
    const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
      (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
    double outside = 0.0;
    for (vtkIdType i = 0; i < r->Kept()->GetNumberOfPoints(); ++i)
    {
      const Point p = GetPoint(r->Kept(), i);
      for (int a = 0; a < 3; ++a)
      {
        outside = std::max({ outside, (lo[a] - p[a]) / diagonal, (p[a] - hi[a]) / diagonal });
      }
    }
    std::printf("  farthest outside the input's box: %.4f diagonals\n", outside);
    const bool inside = outside < 0.01;
    std::printf("%s: kept %lld, outliers %lld, %lld surface triangles, %zu warnings, %zu errors\n",
      c.Name.c_str(),
      static_cast<long long>(r->Kept()->GetNumberOfPoints()),
      static_cast<long long>(r->Outliers()->GetNumberOfPoints()),
      static_cast<long long>(r->Port(3)->GetNumberOfPolys()),
      r->Log.Warnings.size(),
      r->Log.Errors.size());
    for (const std::string& w : r->Log.Warnings)
    {
      std::printf("  warning: %s\n", w.c_str());
    }
    Check(r->Log.Errors.empty() && AllFinite(r->Kept()) &&
        AccountsForEveryPoint(*r, static_cast<vtkIdType>(c.Points.size())),
      c.Name + ": no error, finite output, every point once");
    Check(inside, c.Name + ": smoothed points stay within 1 % of a diagonal of the input's box");
    const bool warned = std::any_of(r->Log.Warnings.begin(),
      r->Log.Warnings.end(),
      [](const std::string& w) { return w.find("larger than the features") != std::string::npos; });
    Check(warned == c.Warned,
      c.Name +
        (c.Warned ? ": warned that the noise is larger than the features"
                  : ": no warning about the noise"));
    if (c.Name.compare(0, 5, "plate") == 0)
    {
      // Not resolved, but smoothed: the points come closer to the mid-plane.
      double before = 0.0, after = 0.0;
      for (const Point& p : c.Points)
      {
        before += p[2] * p[2];
      }
      for (vtkIdType i = 0; i < r->Kept()->GetNumberOfPoints(); ++i)
      {
        const double z = GetPoint(r->Kept(), i)[2];
        after += z * z;
      }
      before = std::sqrt(before / c.Points.size());
      after = std::sqrt(after / std::max<vtkIdType>(1, r->Kept()->GetNumberOfPoints()));
      std::printf("  RMS distance to the mid-plane %.4f -> %.4f\n", before, after);
      Check(after < 0.8 * before, c.Name + ": the points come closer to the mid-plane");
    }
  }
}

// The preliminary and smoothed surfaces face the way the oriented normals do
// (before: the canonical vertex order left half of them facing inwards), which
// shading and normals filters rely on.
void SurfaceOrientation()
{
  std::printf("-- surface orientation\n");
  auto check = [](vtkPolyData* surface, const std::string& what)
  {
    vtkIdType outward = 0, triangles = 0;
    vtkIdType size;
    const vtkIdType* cell;
    vtkCellArray* polys = surface->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(size, cell); ++triangles)
    {
      const Point a = GetPoint(surface, cell[0]), b = GetPoint(surface, cell[1]),
                  c = GetPoint(surface, cell[2]);
      const Point u{ b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const Point v{ c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      const Point n{
        u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]
      };
      outward +=
        n[0] * (a[0] + b[0] + c[0]) + n[1] * (a[1] + b[1] + c[1]) + n[2] * (a[2] + b[2] + c[2]) >
        0.0;
    }
    std::printf("%s: %lld of %lld triangles face outwards\n",
      what.c_str(),
      static_cast<long long>(outward),
      static_cast<long long>(triangles));
    Check(triangles > 0 && outward >= 0.97 * triangles,
      what + ": the surface's triangles are oriented outwards");
  };
  std::mt19937 random(91);
  vtkSmartPointer<vtkPolyData> sphere = MakeCloud(Sphere(random, 3000, Origin, 1.0, 0.002));
  auto r = Smooth(sphere);
  check(r->Port(1), "smoothed surface (port 1)");
  check(r->Port(3), "preliminary surface (port 3)");
  vtkNew<vtkDelaunayMLSSmoothing> withFinal;
  withFinal->SetInputData(sphere);
  withFinal->SetGenerateFinalSurface(true);
  withFinal->Update();
  check(withFinal->GetOutput(5), "final surface (port 5)");
  // The staged filters: the classifier's inside directions orient the surface.
  vtkNew<vtkDelaunayBigBallClassifier> classifier;
  classifier->SetInputData(sphere);
  vtkNew<vtkDelaunayPreliminarySurface> preliminary;
  preliminary->SetInputConnection(classifier->GetOutputPort());
  preliminary->Update();
  check(preliminary->GetOutput(), "vtkDelaunayPreliminarySurface");
  // Fed with the points alone, it classifies them itself.
  vtkNew<vtkDelaunayPreliminarySurface> alone;
  alone->SetInputData(sphere);
  alone->Update();
  check(alone->GetOutput(), "vtkDelaunayPreliminarySurface on bare points");
}

} // namespace

int main(int argc, char** argv)
{
  // TestInputKinds [SECTION...]: SECTION names one of the parts below.
  const std::vector<std::pair<std::string, void (*)()>> sections = { { "types", DataSetTypes },
    { "density", DensityVariation },
    { "disjoint", DisjointObjects },
    { "torus", TorusGenusOne },
    { "scales", Scales },
    { "non-finite", NonFinite },
    { "point-data", PointData },
    { "noise", NoiseAboveFeatureSize },
    { "orientation", SurfaceOrientation } };
  std::vector<std::string> chosen(argv + 1, argv + argc);
  if (chosen.empty())
  {
    for (const auto& section : sections)
    {
      chosen.push_back(section.first);
    }
  }
  for (const std::string& name : chosen)
  {
    const auto found = std::find_if(
      sections.begin(), sections.end(), [&](const auto& section) { return section.first == name; });
    if (found == sections.end())
    {
      std::printf("unknown section %s\n", name.c_str());
      return 2;
    }
    found->second();
  }
  return Finish();
}
