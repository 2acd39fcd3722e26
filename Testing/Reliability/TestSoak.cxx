// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// Soak: vtkDelaunayMLSSmoothing run 200 times in one process on varied input
// (sizes, outliers, a torus, an open scan, degenerate and NaN input, float
// coordinates, duplicates), by fresh filters with 1 or 2 threads and by one
// long-lived filter whose input changes. Each case must give bitwise the same
// outputs every time on all six ports (point counts and order, coordinates,
// point data, triangles and their vertex order), and the memory in use must
// not grow after a warm-up.
#include "ReliabilityClouds.h"

#include "vtkDelaunayMLSSmoothing.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkObject.h"
#include "vtkPointData.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

#if defined(__SANITIZE_ADDRESS__)
#define DMLS_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DMLS_UNDER_ASAN 1
#endif
#endif

// glibc counts the bytes its heap has handed out and not had back; that is the
// leak measure, while the resident size also moves with arena fragmentation.
#if !defined(DMLS_UNDER_ASAN) && defined(__GLIBC__) &&                                             \
  (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
#include <malloc.h>
#define DMLS_HEAP_IN_USE 1
#endif

using namespace dmlsreliability;

namespace
{
// Resident set size in KiB, from /proc/self/status.
long ResidentKiB()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key)
  {
    if (key == "VmRSS:")
    {
      long value = 0;
      status >> value;
      return value;
    }
    std::getline(status, key);
  }
  return -1;
}

#ifdef DMLS_HEAP_IN_USE
// Heap bytes handed out and not freed, in KiB: small blocks in every arena plus
// the blocks served by mmap.
long HeapInUseKiB()
{
  const struct mallinfo2 info = mallinfo2();
  return static_cast<long>((info.uordblks + info.hblkhd) / 1024);
}
#endif

// FNV-1a over bytes.
class Digest
{
public:
  void Add(const void* data, std::size_t size)
  {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i)
    {
      this->Value = (this->Value ^ bytes[i]) * 1099511628211ull;
    }
  }
  void Add(std::int64_t value) { this->Add(&value, sizeof(value)); }
  void Add(vtkDataArray* array)
  {
    if (!array)
    {
      this->Add(std::int64_t{ -1 });
      return;
    }
    this->Add(static_cast<std::int64_t>(array->GetDataType()));
    this->Add(static_cast<std::int64_t>(array->GetNumberOfValues()));
    if (array->GetName())
    {
      this->Add(array->GetName(), std::strlen(array->GetName()));
    }
    this->Add(array->GetVoidPointer(0),
      static_cast<std::size_t>(array->GetNumberOfValues()) * array->GetDataTypeSize());
  }
  std::uint64_t Get() const { return this->Value; }

private:
  std::uint64_t Value = 1469598103934665603ull;
};

// Every output port bit for bit: point coordinates and their order, every
// point-data array, and the polygons (order and vertex order of each).
std::uint64_t OutputDigest(vtkDelaunayMLSSmoothing* filter)
{
  Digest digest;
  for (int port = 0; port < filter->GetNumberOfOutputPorts(); ++port)
  {
    vtkPolyData* output = filter->GetOutput(port);
    digest.Add(static_cast<std::int64_t>(output->GetNumberOfPoints()));
    digest.Add(output->GetPoints() ? output->GetPoints()->GetData() : nullptr);
    vtkPointData* pd = output->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
      digest.Add(pd->GetArray(a));
    }
    vtkCellArray* polys = output->GetPolys();
    digest.Add(static_cast<std::int64_t>(polys ? polys->GetNumberOfCells() : 0));
    if (polys && polys->GetNumberOfCells() > 0)
    {
      digest.Add(polys->GetOffsetsArray());
      digest.Add(polys->GetConnectivityArray());
    }
  }
  return digest.Get();
}

struct SoakCase
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Cloud;
  std::uint64_t Digest = 0;
  vtkIdType Kept = -1;
  bool Seen = false;
};

std::vector<SoakCase> MakeCases()
{
  std::mt19937 random(20260101);
  std::vector<SoakCase> cases;
  auto add = [&](const std::string& name, const std::vector<Point>& xyz, int type = VTK_DOUBLE) {
    cases.push_back({ name, MakeCloud(xyz, type) });
  };
  const Point origin{ 0, 0, 0 };
  auto sphereDistance = [&](const Point& p) { return SphereDistance(p, origin, 1.0); };

  add("sphere 400", Sphere(random, 400, origin, 1.0, 0.01));
  add("sphere 2500 + 75 outliers",
    Concatenate(Sphere(random, 2500, origin, 1.0, 0.01),
      Outliers(random, 75, -1.5, 1.5, 0.1, sphereDistance)));
  add("torus 1500", Torus(random, 1500, 1.0, 0.35, 0.005));
  add("two spheres 700 + 500",
    Concatenate(
      Sphere(random, 700, origin, 1.0, 0.01), Sphere(random, 500, { 3, 0, 0 }, 0.6, 0.006)));
  {
    // An open scan: the upper half of a sphere, no inside.
    std::vector<Point> half;
    for (const Point& p : Sphere(random, 1600, origin, 1.0, 0.005))
    {
      if (p[2] > 0.0)
      {
        half.push_back(p);
      }
    }
    add("open hemisphere", half);
  }
  {
    std::vector<Point> plane;
    for (int i = 0; i < 20; ++i)
    {
      for (int j = 0; j < 20; ++j)
      {
        plane.push_back({ 0.05 * i, 0.05 * j, 1.0 });
      }
    }
    add("coplanar 400 (passed through)", plane);
  }
  add("3 points", { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } });
  {
    auto xyz = Sphere(random, 600, origin, 1.0, 0.01);
    for (int i = 0; i < 300; ++i)
    {
      xyz.push_back(xyz[(i * 7) % 600]);
    }
    add("sphere 600 + 300 copies", xyz);
  }
  {
    auto xyz = Sphere(random, 800, origin, 1.0, 0.01);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    xyz[10] = { nan, 0, 0 };
    xyz[400] = { 0, -inf, 0 };
    xyz.push_back({ inf, inf, nan });
    add("sphere 800 with NaN/Inf", xyz);
  }
  add("float sphere 1200", Sphere(random, 1200, { 7e3, -2e3, 1e3 }, 50.0, 0.5), VTK_FLOAT);
  return cases;
}

long Median(std::vector<long> values)
{
  std::sort(values.begin(), values.end());
  return values.empty() ? 0 : values[values.size() / 2];
}
} // namespace

int main()
{
  vtkObject::GlobalWarningDisplayOff(); // degenerate cases warn by design
  std::vector<SoakCase> cases = MakeCases();
#ifdef DMLS_UNDER_ASAN
  // Five times slower under the sanitizers: the repeatability checks keep every
  // case and way of running, the memory check does not apply (below).
  const int runs = 60;
#else
  const int runs = 200;
#endif
  const int warmUp = 2 * static_cast<int>(cases.size());
  const auto start = std::chrono::steady_clock::now();

  vtkNew<vtkDelaunayMLSSmoothing> longLived;
  std::vector<long> resident;
  std::vector<long> heapInUse;
  int mismatches = 0;
  for (int run = 0; run < runs; ++run)
  {
    SoakCase& c = cases[run % cases.size()];
    const int way = (run / static_cast<int>(cases.size())) % 3;
    std::uint64_t digest = 0;
    vtkIdType kept = 0;
    if (way == 2)
    {
      longLived->SetInputData(c.Cloud);
      longLived->Update();
      digest = OutputDigest(longLived);
      kept = longLived->GetOutput(0)->GetNumberOfPoints();
    }
    else
    {
      vtkNew<vtkDelaunayMLSSmoothing> filter;
      filter->SetInputData(c.Cloud);
      filter->SetNumberOfThreads(way == 0 ? 1 : 2);
      filter->Update();
      digest = OutputDigest(filter);
      kept = filter->GetOutput(0)->GetNumberOfPoints();
    }
    if (!c.Seen)
    {
      c.Seen = true;
      c.Digest = digest;
      c.Kept = kept;
      std::printf("%-32s %6lld points, %6lld kept, digest %016llx\n",
        c.Name.c_str(),
        static_cast<long long>(c.Cloud->GetNumberOfPoints()),
        static_cast<long long>(kept),
        static_cast<unsigned long long>(digest));
    }
    else if (digest != c.Digest)
    {
      ++mismatches;
      std::printf("run %d (%s, %s): digest %016llx differs, %lld kept instead of %lld\n",
        run,
        c.Name.c_str(),
        way == 2 ? "long-lived filter" : (way == 0 ? "1 thread" : "2 threads"),
        static_cast<unsigned long long>(digest),
        static_cast<long long>(kept),
        static_cast<long long>(c.Kept));
    }
    resident.push_back(ResidentKiB());
#ifdef DMLS_HEAP_IN_USE
    heapInUse.push_back(HeapInUseKiB());
#endif
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%d runs in %.1f s\n", runs, seconds);
  Check(mismatches == 0,
    "identical input gives bitwise identical outputs in all " + std::to_string(runs) + " runs");

  // Memory: the median of the ten runs after the warm-up against the median of
  // the last ten and the peak after the warm-up.
  struct Growth
  {
    long Base, End, Peak;
  };
  const auto growthOf = [warmUp](const std::vector<long>& series)
  {
    const std::vector<long> after(series.begin() + warmUp, series.begin() + warmUp + 10);
    const std::vector<long> last(series.end() - 10, series.end());
    return Growth{
      Median(after), Median(last), *std::max_element(series.begin() + warmUp, series.end())
    };
  };
  const Growth rss = growthOf(resident);
  std::printf("resident memory: %ld KiB after the first run, %ld KiB after the warm-up, "
              "%ld KiB at the end, peak %ld KiB\n",
    resident.front(),
    rss.Base,
    rss.End,
    rss.Peak);
#if defined(DMLS_UNDER_ASAN)
  std::printf("AddressSanitizer: its quarantine holds freed memory, the resident size says "
              "nothing; LeakSanitizer checks for leaks at exit\n");
#elif defined(DMLS_HEAP_IN_USE)
  // The heap in use also holds the long-lived filter's last outputs, so it is
  // compared run by run between two cycles of the same cases, ways and
  // long-lived state: the first cycle after the warm-up and the last one.
  const int cycle = 3 * static_cast<int>(cases.size());
  const int lastCycle = warmUp + ((runs - warmUp) / cycle - 1) * cycle;
  std::vector<long> heapGrowth;
  for (int run = 0; run < cycle; ++run)
  {
    heapGrowth.push_back(heapInUse[lastCycle + run] - heapInUse[warmUp + run]);
  }
  const long medianHeapGrowth = Median(heapGrowth);
  const long largestHeapGrowth = *std::max_element(heapGrowth.begin(), heapGrowth.end());
  std::printf("heap in use: %ld KiB after the first run, growth from runs %d-%d to runs %d-%d: "
              "median %ld KiB, largest %ld KiB\n",
    heapInUse.front(),
    warmUp,
    warmUp + cycle - 1,
    lastCycle,
    lastCycle + cycle - 1,
    medianHeapGrowth,
    largestHeapGrowth);
  // Measured on the ParaView host: the heap in use grows by 10 KiB (median) and
  // 23 KiB (largest) over 150 runs, the resident size by -1000 to +2400 KiB
  // (arena fragmentation, more under load), so the leak checks read the heap.
  // Leaking one copy of the input per run adds 3770 KiB.
  const long bound = 256;
  Check(medianHeapGrowth < bound,
    "no heap growth after the warm-up (median " + std::to_string(medianHeapGrowth) + " KiB)");
  Check(largestHeapGrowth < 2 * bound,
    "no heap growth in any run after the warm-up (largest " + std::to_string(largestHeapGrowth) +
      " KiB)");
  // The resident size only has to stay bounded: leaking every run's outputs
  // adds tens of MiB.
  Check(rss.Peak - rss.Base < 8192,
    "resident size bounded after the warm-up (" + std::to_string(rss.Peak - rss.Base) + " KiB)");
#else
  // Without the heap counters: -1000 to +2400 KiB over 180 runs (allocator
  // noise); leaking one copy of the input per run adds 3400 KiB.
  const long bound = 4096;
  Check(rss.End - rss.Base < bound,
    "no memory growth after the warm-up (" + std::to_string(rss.End - rss.Base) + " KiB)");
  Check(rss.Peak - rss.Base < 2 * bound,
    "no peak growth after the warm-up (" + std::to_string(rss.Peak - rss.Base) + " KiB)");
#endif
  return Finish();
}
