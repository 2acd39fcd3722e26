// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// The VTK filters on a noisy sphere with outliers: accuracy against the true
// sphere, bookkeeping of every input point, point-data pass-through, the
// three-stage pipeline matching the all-in-one filter, invalid parameters,
// progress and abort.
#include "vtkDelaunayBigBallClassifier.h"
#include "vtkDelaunayKernelMLS.h"
#include "vtkDelaunayMLSSmoothing.h"
#include "vtkDelaunayPreliminarySurface.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <string>

namespace
{
int failures = 0;
void Check(bool ok, const std::string& what)
{
  std::printf("%-70s %s\n", what.c_str(), ok ? "ok" : "FAILED");
  failures += ok ? 0 : 1;
}

// Unit sphere, Gaussian noise sigma, then `outliers` uniform points in [-1.5, 1.5]^3.
// Point data: an RGB colour (red for outliers) to check pass-through.
vtkNew<vtkPolyData> NoisySphere(int count, double sigma, int outliers, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> box(-1.5, 1.5);
  vtkNew<vtkPoints> points;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  for (int i = 0; i < count + outliers; ++i)
  {
    double p[3];
    if (i < count)
    {
      double n = 0.0;
      for (double& c : p)
      {
        c = gauss(random);
        n += c * c;
      }
      n = std::sqrt(n);
      for (double& c : p)
        c = c / n + sigma * gauss(random);
      const unsigned char rgb[3] = { 0, 128, 255 };
      colors->InsertNextTypedTuple(rgb);
    }
    else
    {
      do
      {
        for (double& c : p)
          c = box(random);
      } while (std::abs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0) < 0.1);
      const unsigned char rgb[3] = { 255, 0, 0 };
      colors->InsertNextTypedTuple(rgb);
    }
    points->InsertNextPoint(p);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(colors);
  return cloud;
}

double SphereRms(vtkPolyData* data)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    data->GetPoint(i, p);
    const double d = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0;
    sum += d * d;
  }
  return std::sqrt(sum / std::max<vtkIdType>(1, data->GetNumberOfPoints()));
}

/** How many triangles share each edge of a triangle surface. */
struct EdgeCounts
{
  std::size_t Edges = 0, Boundary = 0, Interior = 0, Overfull = 0;
};

EdgeCounts CountEdges(vtkPolyData* surface)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  vtkNew<vtkIdList> cell;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(cell);)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = cell->GetId(k), b = cell->GetId((k + 1) % 3);
      ++edges[{ std::min(a, b), std::max(a, b) }];
    }
  }
  EdgeCounts counts;
  counts.Edges = edges.size();
  for (const auto& e : edges)
  {
    counts.Boundary += e.second == 1;
    counts.Interior += e.second == 2;
    counts.Overfull += e.second > 2;
  }
  return counts;
}

/** The point ids of a surface's cells, in order. */
std::vector<vtkIdType> Connectivity(vtkPolyData* surface)
{
  std::vector<vtkIdType> ids;
  vtkNew<vtkIdList> cell;
  vtkCellArray* polys = surface->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(cell);)
  {
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      ids.push_back(cell->GetId(k));
    }
  }
  return ids;
}
} // namespace

int main()
{
  const double sigma = 0.01;
  vtkNew<vtkPolyData> cloud = NoisySphere(8000, sigma, 160, 7);
  const vtkIdType inputCount = cloud->GetNumberOfPoints();

  vtkNew<vtkDelaunayMLSSmoothing> smoothing;
  smoothing->SetInputData(cloud);
  int progressEvents = 0;
  double lastProgress = 0.0;
  bool monotonic = true;
  vtkNew<vtkCallbackCommand> progress;
  struct ProgressState
  {
    int* Events;
    double* Last;
    bool* Monotonic;
  } state{ &progressEvents, &lastProgress, &monotonic };
  progress->SetClientData(&state);
  progress->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* call)
    {
      auto* s = static_cast<ProgressState*>(client);
      const double value = *static_cast<double*>(call);
      *s->Monotonic = *s->Monotonic && value >= *s->Last;
      *s->Last = value;
      ++*s->Events;
    });
  smoothing->AddObserver(vtkCommand::ProgressEvent, progress);
  smoothing->Update();
  vtkPolyData* smoothed = smoothing->GetOutput(0);
  vtkPolyData* outliers = smoothing->GetOutput(2);

  // Accuracy: measured RMS 0.0038 for noise sigma 0.01 (ratio 0.38).
  const double rms = SphereRms(smoothed);
  std::printf("sphere RMS %.5f (noise %.5f), kept %lld, outliers %lld\n",
    rms,
    sigma,
    static_cast<long long>(smoothed->GetNumberOfPoints()),
    static_cast<long long>(outliers->GetNumberOfPoints()));
  Check(rms < 0.6 * sigma, "smoothed points are closer to the sphere than 0.6 sigma");
  Check(
    progressEvents > 10 && monotonic && lastProgress == 1.0, "progress rises monotonically to 1");

  // Every input point is either kept or an outlier, exactly once.
  auto* keptIds =
    vtkIdTypeArray::SafeDownCast(smoothed->GetPointData()->GetArray("vtkOriginalPointIds"));
  auto* outlierIds =
    vtkIdTypeArray::SafeDownCast(outliers->GetPointData()->GetArray("vtkOriginalPointIds"));
  Check(keptIds && outlierIds, "both point ports carry vtkOriginalPointIds");
  if (!keptIds || !outlierIds)
    return 1;
  std::set<vtkIdType> seen;
  for (vtkIdType i = 0; i < keptIds->GetNumberOfValues(); ++i)
    seen.insert(keptIds->GetValue(i));
  for (vtkIdType i = 0; i < outlierIds->GetNumberOfValues(); ++i)
    seen.insert(outlierIds->GetValue(i));
  Check(static_cast<vtkIdType>(seen.size()) == inputCount &&
      keptIds->GetNumberOfValues() + outlierIds->GetNumberOfValues() == inputCount,
    "kept + outliers account for every input point once");
  vtkIdType outliersKept = 0;
  for (vtkIdType i = 0; i < keptIds->GetNumberOfValues(); ++i)
    outliersKept += keptIds->GetValue(i) >= 8000;
  Check(outliersKept <= 16,
    "at most 10 % of the far outliers survive (" + std::to_string(outliersKept) + ")");
  vtkIdType inliersLost = 0;
  for (vtkIdType i = 0; i < outlierIds->GetNumberOfValues(); ++i)
    inliersLost += outlierIds->GetValue(i) < 8000;
  Check(inliersLost <= 40,
    "at most 0.5 % of the true points are removed (" + std::to_string(inliersLost) + ")");

  // Point data of kept points is the input's.
  auto* colors = vtkUnsignedCharArray::SafeDownCast(smoothed->GetPointData()->GetArray("Colors"));
  bool colorsMatch = colors != nullptr;
  for (vtkIdType i = 0; colorsMatch && i < smoothed->GetNumberOfPoints(); ++i)
  {
    const vtkIdType id = keptIds->GetValue(i);
    auto* input = vtkUnsignedCharArray::SafeDownCast(cloud->GetPointData()->GetArray("Colors"));
    for (int c = 0; c < 3; ++c)
      colorsMatch =
        colorsMatch && colors->GetTypedComponent(i, c) == input->GetTypedComponent(id, c);
  }
  Check(colorsMatch, "input colours are passed through for kept points");
  for (const char* name :
    { "SpreadRadius", "SpreadSize", "FitDegree", "OnPreliminarySurface", "Normals" })
    Check(smoothed->GetPointData()->GetArray(name) != nullptr, std::string("array ") + name);
  Check(smoothed->GetNumberOfVerts() == smoothed->GetNumberOfPoints(),
    "one vertex cell per output point");
  // The spread cap and the noise estimate it follows: 0.01 of noise on a
  // unit sphere of 8000 points is a quarter of the spacing (0.040).
  vtkDataArray* noiseToSpacing = smoothed->GetFieldData()->GetArray("NoiseToSpacing");
  vtkDataArray* spreadCap = smoothed->GetFieldData()->GetArray("SpreadSizeCap");
  const double estimate = noiseToSpacing ? noiseToSpacing->GetTuple1(0) : -1.0;
  const double cap = spreadCap ? spreadCap->GetTuple1(0) : -1.0;
  std::printf("estimated noise / spacing %.3f, spread cap %.0f\n", estimate, cap);
  Check(estimate > 0.18 && estimate < 0.33, "field data NoiseToSpacing near 0.25");
  vtkDataArray* estimatedNoise = smoothed->GetFieldData()->GetArray("EstimatedNoise");
  const double width = estimatedNoise ? estimatedNoise->GetTuple1(0) : -1.0;
  std::printf("estimated noise %.5f (true %.5f)\n", width, sigma);
  Check(width > 0.7 * sigma && width < 1.3 * sigma, "field data EstimatedNoise near sigma");
  vtkDataArray* localNoise = smoothed->GetFieldData()->GetArray("EstimatedLocalNoise");
  const double localWidth = localNoise ? localNoise->GetTuple1(0) : -1.0;
  std::printf("estimated local noise %.5f\n", localWidth);
  Check(localWidth > 0.7 * sigma && localWidth < 1.3 * sigma,
    "field data EstimatedLocalNoise near sigma");
  Check(cap == smoothing->GetMinimumSpreadSize() &&
      smoothed->GetPointData()->GetArray("SpreadSize")->GetRange()[1] <= cap,
    "field data SpreadSizeCap is the floor at this noise and bounds SpreadSize");
  // A quarter of a spacing of noise does not raise the floor (34 x 0.25 < 20).
  vtkDataArray* spreadFloor = smoothed->GetFieldData()->GetArray("SpreadSizeFloor");
  Check(spreadFloor && spreadFloor->GetTuple1(0) == smoothing->GetMinimumSpreadSize(),
    "field data SpreadSizeFloor is MinimumSpreadSize at this noise");

  // Normals point outward on a clean sphere, where inside and outside are known.
  // (With scattered outliers the inner/outer labels, hence the sides, are not reliable yet.)
  {
    vtkNew<vtkPolyData> clean = NoisySphere(8000, sigma, 0, 11);
    vtkNew<vtkDelaunayMLSSmoothing> cleanSmoothing;
    cleanSmoothing->SetInputData(clean);
    cleanSmoothing->Update();
    vtkPolyData* out = cleanSmoothing->GetOutput();
    vtkDataArray* normals = out->GetPointData()->GetNormals();
    vtkIdType outward = 0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double p[3], n[3];
      out->GetPoint(i, p);
      normals->GetTuple(i, n);
      outward += p[0] * n[0] + p[1] * n[1] + p[2] * n[2] > 0.0;
    }
    std::printf("outward normals: %lld of %lld\n",
      static_cast<long long>(outward),
      static_cast<long long>(out->GetNumberOfPoints()));
    Check(outward >= 0.97 * out->GetNumberOfPoints(), "at least 97 % of the normals point outward");
  }

  // Input arrays named like the filter's own, and the input's active normals,
  // are kept (as Input<Name>) with their values; the active normals are ours.
  {
    vtkNew<vtkPolyData> withNormals = NoisySphere(4000, sigma, 0, 12);
    vtkNew<vtkFloatArray> scanNormals, scanRadius;
    scanNormals->SetName("Normals");
    scanNormals->SetNumberOfComponents(3);
    scanRadius->SetName("SpreadRadius");
    for (vtkIdType i = 0; i < withNormals->GetNumberOfPoints(); ++i)
    {
      scanNormals->InsertNextTuple3(0.0, 0.0, static_cast<double>(i));
      scanRadius->InsertNextValue(static_cast<float>(-i));
    }
    withNormals->GetPointData()->SetNormals(scanNormals);
    withNormals->GetPointData()->AddArray(scanRadius);
    vtkNew<vtkDelaunayMLSSmoothing> keeping;
    keeping->SetInputData(withNormals);
    keeping->Update();
    vtkPolyData* out = keeping->GetOutput();
    vtkPointData* pd = out->GetPointData();
    auto* ids = vtkIdTypeArray::SafeDownCast(pd->GetArray("vtkOriginalPointIds"));
    vtkDataArray* inputNormals = pd->GetArray("InputNormals");
    vtkDataArray* inputRadius = pd->GetArray("InputSpreadRadius");
    bool kept = ids && inputNormals && inputRadius && out->GetNumberOfPoints() > 0;
    for (vtkIdType o = 0; kept && o < out->GetNumberOfPoints(); ++o)
    {
      const double id = static_cast<double>(ids->GetValue(o));
      kept = inputNormals->GetComponent(o, 2) == id && inputRadius->GetComponent(o, 0) == -id;
    }
    Check(kept, "input Normals and SpreadRadius are kept as InputNormals and InputSpreadRadius");
    Check(pd->GetNormals() && std::string(pd->GetNormals()->GetName()) == "Normals" &&
        pd->GetNormals() != inputNormals && pd->GetArray("SpreadRadius") != inputRadius,
      "the active normals and SpreadRadius are the filter's own");
  }

  // The preliminary and smoothed surfaces share their connectivity.
  vtkPolyData* preliminary = smoothing->GetOutput(3);
  vtkPolyData* smoothedSurface = smoothing->GetOutput(1);
  Check(preliminary->GetNumberOfPolys() > 8000 &&
      preliminary->GetNumberOfPolys() == smoothedSurface->GetNumberOfPolys(),
    "smoothed surface keeps the preliminary surface's triangles");
  Check(SphereRms(smoothedSurface) < SphereRms(preliminary),
    "smoothing moves the surface towards the sphere");

  // The final surface (Cocone of the smoothed points) is edge-manifold and close
  // to the sphere, its small holes closed. Measured: 97.5 % of its edges are
  // interior (92 % with MaximumHoleEdges 0: closing removes 68 % of the
  // boundary edges), RMS 0.6 sigma.
  {
    vtkNew<vtkDelaunayMLSSmoothing> withFinal;
    withFinal->SetInputData(cloud);
    withFinal->GenerateFinalSurfaceOn();
    withFinal->Update();
    vtkPolyData* finalSurface = withFinal->GetOutput(5);
    const EdgeCounts closed = CountEdges(finalSurface);
    vtkNew<vtkDelaunayMLSSmoothing> withHoles;
    withHoles->SetInputData(cloud);
    withHoles->GenerateFinalSurfaceOn();
    withHoles->SetMaximumHoleEdges(0);
    withHoles->Update();
    const EdgeCounts open = CountEdges(withHoles->GetOutput(5));
    std::printf("final surface: %lld triangles, %zu edges, %zu interior, %zu with > 2 triangles; "
                "%zu of %zu interior without closing holes\n",
      static_cast<long long>(finalSurface->GetNumberOfPolys()),
      closed.Edges,
      closed.Interior,
      closed.Overfull,
      open.Interior,
      open.Edges);
    Check(closed.Edges > 0 && closed.Overfull == 0 && open.Overfull == 0,
      "the final surface is edge-manifold, with and without closing holes");
    Check(closed.Interior >= 0.95 * closed.Edges,
      "at least 95 % of the final surface's edges are interior");
    Check(closed.Edges - closed.Interior <= 0.5 * (open.Edges - open.Interior),
      "closing small holes removes at least half of the boundary edges");
    Check(SphereRms(finalSurface) < 0.7 * sigma,
      "the final surface lies within 0.7 sigma of the sphere");
  }

  // With WatertightFinalSurface the final surface is closed: no edge borders a
  // hole, its triangles face out (their signed volume is the sphere's), and
  // the triangles themselves, not only their vertices, lie close to the
  // sphere. The preliminary-surface filter fed with the smoothed points and
  // their MLS normals makes the same kind of surface.
  {
    struct Closure
    {
      EdgeCounts Edges;
      std::size_t Inward = 0, Triangles = 0;
      double Volume = 0.0, AreaRms = 0.0;
    };
    auto measure = [](vtkPolyData* surface)
    {
      Closure c;
      c.Edges = CountEdges(surface);
      vtkNew<vtkIdList> cell;
      double area = 0.0, weighted = 0.0;
      vtkCellArray* polys = surface->GetPolys();
      for (polys->InitTraversal(); polys->GetNextCell(cell);)
      {
        double p[3][3];
        for (int k = 0; k < 3; ++k)
        {
          surface->GetPoint(cell->GetId(k), p[k]);
        }
        const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
        const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
        const double n[3] = {
          u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]
        };
        const double centroid[3] = { (p[0][0] + p[1][0] + p[2][0]) / 3.0,
          (p[0][1] + p[1][1] + p[2][1]) / 3.0,
          (p[0][2] + p[1][2] + p[2][2]) / 3.0 };
        c.Volume += (p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
                      p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
                      p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0])) /
          6.0;
        c.Inward += n[0] * centroid[0] + n[1] * centroid[1] + n[2] * centroid[2] < 0.0;
        const double a = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const double d = std::sqrt(centroid[0] * centroid[0] + centroid[1] * centroid[1] +
                           centroid[2] * centroid[2]) -
          1.0;
        area += a;
        weighted += a * d * d;
        ++c.Triangles;
      }
      c.AreaRms = area > 0.0 ? std::sqrt(weighted / area) : 0.0;
      return c;
    };
    vtkNew<vtkDelaunayMLSSmoothing> closedRun;
    closedRun->SetInputData(cloud);
    closedRun->GenerateFinalSurfaceOn();
    closedRun->WatertightFinalSurfaceOn();
    closedRun->Update();
    vtkNew<vtkDelaunayPreliminarySurface> refit;
    refit->SetInputConnection(closedRun->GetOutputPort(0));
    refit->SetSampleSelection(vtkDelaunayPreliminarySurface::ALL_POINTS);
    refit->WatertightOn();
    refit->Update();
    vtkNew<vtkDelaunayMLSSmoothing> oneThread;
    oneThread->SetInputData(cloud);
    oneThread->GenerateFinalSurfaceOn();
    oneThread->WatertightFinalSurfaceOn();
    oneThread->SetNumberOfThreads(1);
    oneThread->Update();
    Check(Connectivity(oneThread->GetOutput(5)) == Connectivity(closedRun->GetOutput(5)),
      "the watertight final surface is the same on 1 and 2 threads");
    const double sphereVolume = 4.0 / 3.0 * 3.14159265358979323846;
    for (const auto& run : { std::make_pair("final surface", closedRun->GetOutput(5)),
           std::make_pair("preliminary surface of the smoothed points", refit->GetOutput()) })
    {
      const Closure c = measure(run.second);
      std::printf("watertight %s: %zu triangles, %zu edges, %zu on a hole, %zu with > 2 "
                  "triangles, %zu facing in, volume %.4f of the sphere's, area-weighted RMS "
                  "%.3f sigma\n",
        run.first,
        c.Triangles,
        c.Edges.Edges,
        c.Edges.Boundary,
        c.Edges.Overfull,
        c.Inward,
        c.Volume / sphereVolume,
        c.AreaRms / sigma);
      const std::string name = std::string("watertight ") + run.first;
      Check(c.Triangles > 10000 && c.Edges.Boundary == 0, name + ": closed, no edge on a hole");
      Check(c.Edges.Overfull <= c.Edges.Edges / 1000,
        name + ": at most 0.1 % of the edges non-manifold");
      Check(c.Inward <= c.Triangles / 1000, name + ": at most 0.1 % of the triangles face in");
      Check(std::abs(c.Volume / sphereVolume - 1.0) < 0.03,
        name + ": encloses the sphere's volume within 3 %");
      Check(c.AreaRms < 0.7 * sigma, name + ": its triangles lie within 0.7 sigma of the sphere");
    }
  }

  // The final surface does not depend on the thread count or the run: the
  // Delaunay's cell order varies from run to run (CGAL's spatial sort shuffles
  // with a process-wide random state), which the hole closing must not see.
  {
    vtkNew<vtkPolyData> large = NoisySphere(24000, sigma, 0, 13);
    auto finalSurface = [&](int threads)
    {
      vtkNew<vtkDelaunayMLSSmoothing> run;
      run->SetInputData(large);
      run->GenerateFinalSurfaceOn();
      run->SetNumberOfThreads(threads);
      run->Update();
      return Connectivity(run->GetOutput(5));
    };
    const std::vector<vtkIdType> one = finalSurface(1), two = finalSurface(2);
    Check(!one.empty() && one == two && two == finalSurface(2),
      "the final surface of 24,000 points is the same on 1 and 2 threads and in every run");
  }

  // The three stages wired by hand give the all-in-one result.
  vtkNew<vtkDelaunayBigBallClassifier> classifier;
  classifier->SetInputData(cloud);
  vtkNew<vtkDelaunayPreliminarySurface> surface;
  surface->SetInputConnection(classifier->GetOutputPort(0));
  vtkNew<vtkDelaunayKernelMLS> mls;
  mls->SetInputConnection(0, classifier->GetOutputPort(0));
  mls->SetSurfaceConnection(surface->GetOutputPort());
  mls->Update();
  vtkPolyData* staged = mls->GetOutput(0);
  bool same = staged->GetNumberOfPoints() == smoothed->GetNumberOfPoints();
  for (vtkIdType i = 0; same && i < staged->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    staged->GetPoint(i, a);
    smoothed->GetPoint(i, b);
    same = std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) < 1e-9;
  }
  Check(same, "classifier -> preliminary surface -> kernel MLS equals the all-in-one filter");
  Check(classifier->GetOutput(1)->GetPointData()->GetArray("BallLabel") != nullptr &&
      classifier->GetNumberOfInnerBalls() > 0,
    "the classifier outputs labelled balls, some inner");
  // The outliers three times sparser than the median are left out of the
  // triangulation; triangulated, they cut the space around the sphere into
  // cells the walk cannot cross, and fewer balls are outer.
  vtkNew<vtkDelaunayBigBallClassifier> triangulateAll;
  triangulateAll->SetInputData(cloud);
  triangulateAll->LeaveOutSparsePointsOff();
  triangulateAll->Update();
  std::printf("points left out: %lld of 160 outliers; outer balls %lld (%lld with every point)\n",
    static_cast<long long>(classifier->GetNumberOfPointsLeftOut()),
    static_cast<long long>(classifier->GetNumberOfOuterBalls()),
    static_cast<long long>(triangulateAll->GetNumberOfOuterBalls()));
  Check(classifier->GetNumberOfPointsLeftOut() >= 100 &&
      classifier->GetNumberOfPointsLeftOut() <= 160 &&
      triangulateAll->GetNumberOfPointsLeftOut() == 0 &&
      classifier->GetNumberOfOuterBalls() > 2 * triangulateAll->GetNumberOfOuterBalls(),
    "the classifier leaves most outliers out of the triangulation, and finds more outer balls");

  // Invalid parameters are errors, not clamps.
  vtkNew<vtkDelaunayMLSSmoothing> invalid;
  invalid->SetInputData(cloud);
  invalid->SetRho(0.0);
  vtkNew<vtkCallbackCommand> swallow; // keep the expected error off the console
  swallow->SetCallback(
    [](vtkObject*, unsigned long, void* client, void*) { ++*static_cast<int*>(client); });
  int errors = 0;
  swallow->SetClientData(&errors);
  invalid->AddObserver(vtkCommand::ErrorEvent, swallow);
  invalid->Update();
  Check(errors == 1 && invalid->GetOutput()->GetNumberOfPoints() == 0,
    "Rho = 0 is reported as an error");

  // Abort from a progress observer stops the run and leaves empty outputs.
  vtkNew<vtkDelaunayMLSSmoothing> aborted;
  aborted->SetInputData(cloud);
  vtkNew<vtkCallbackCommand> abortAtHalf;
  abortAtHalf->SetCallback(
    [](vtkObject* caller, unsigned long, void*, void* call)
    {
      if (*static_cast<double*>(call) > 0.3)
        static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    });
  aborted->AddObserver(vtkCommand::ProgressEvent, abortAtHalf);
  aborted->AddObserver(vtkCommand::WarningEvent, swallow);
  aborted->Update();
  Check(aborted->GetOutput()->GetNumberOfPoints() == 0, "abort leaves an empty output");

  std::printf("%d failed\n", failures);
  return failures == 0 ? 0 : 1;
}
