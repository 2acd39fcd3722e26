// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// delaunaymls: clean and smooth a noisy point cloud from the command line.
#include "CommandLine.h"
#include "FileBytes.h"
#include "PointCloudIO.h"
#include "VTKMessages.h"

#include "vtkDelaunayMLSSmoothing.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkVersion.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <gnu/libc-version.h>
#include <unistd.h>
#endif

#ifndef DELAUNAYMLS_VERSION
#define DELAUNAYMLS_VERSION "unknown"
#endif

namespace
{
namespace fs = std::filesystem;
using dmlscli::Error;
using dmlscli::Quote;

struct Output
{
  const char* Option;
  const char* Label;
  std::string Path;
  int Port;
  bool Surface; // triangles: needs a format that holds cells
};

class Stopwatch
{
public:
  double Seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  }

private:
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};

std::string Seconds(double seconds)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f s", seconds);
  return text;
}

// Resolves what can be resolved of a path that may not exist yet.
fs::path Normalized(const std::string& path)
{
  std::error_code code;
  fs::path absolute = fs::absolute(path, code);
  if (code)
  {
    return fs::path(path).lexically_normal();
  }
  fs::path resolved = fs::weakly_canonical(absolute, code);
  return code ? absolute.lexically_normal() : resolved;
}

// Refuses outputs that cannot be written before any work is done.
void CheckOutputs(const std::vector<Output>& outputs, const dmlscli::Settings& settings)
{
  std::vector<std::pair<fs::path, const char*>> seen;
  for (const Output& output : outputs)
  {
    const std::string where = std::string(output.Option) + " " + Quote(output.Path, 1000);
    const dmlscli::FileFormat format = dmlscli::FormatOfPath(output.Path);
    if (format == dmlscli::FileFormat::Unknown)
    {
      throw Error(where + ": cannot tell the format from the extension (use " +
        dmlscli::KnownExtensions() + ")");
    }
    if (output.Surface && !dmlscli::FormatHoldsCells(format))
    {
      throw Error(where + ": a text point file cannot hold a surface (use .ply, .vtp or .vtk)");
    }
    std::error_code code;
    const fs::file_status status = fs::status(output.Path, code);
    if (fs::is_directory(status))
    {
      throw Error(where + " is a directory");
    }
    fs::path folder = fs::path(output.Path).parent_path();
    if (folder.empty())
    {
      folder = ".";
    }
    if (!fs::is_directory(folder, code))
    {
      throw Error(where + ": the folder " + Quote(folder.string(), 1000) + " does not exist");
    }
    if (!settings.Force && fs::exists(status) && fs::equivalent(settings.Input, output.Path, code))
    {
      throw Error(where + " is the input file; refusing to overwrite it (use --force)");
    }
    const fs::path normalized = Normalized(output.Path);
    for (const auto& other : seen)
    {
      if (other.first == normalized)
      {
        throw Error(where + " is also the file of " + other.second);
      }
    }
    seen.emplace_back(normalized, output.Option);
  }
}

vtkIdType CountNonFinite(vtkPointSet* data)
{
  vtkIdType count = 0;
  double p[3];
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    data->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      ++count;
    }
  }
  return count;
}

void PrintField(const char* label, const std::string& value)
{
  std::string head = std::string(label) + ":";
  head.resize(std::max<std::size_t>(head.size() + 1, 22), ' ');
  std::cout << head << value << "\n";
}

int Run(vtkDelaunayMLSSmoothing* filter, const dmlscli::Settings& settings)
{
  std::vector<Output> outputs = {
    { "-o", "output", settings.Output, 0, false },
    { "--outliers", "outliers", settings.Outliers, 2, false },
    { "--surface", "smoothed surface", settings.Surface, 1, true },
    { "--preliminary-surface", "preliminary surface", settings.PreliminarySurface, 3, true },
    { "--final-surface", "final surface", settings.FinalSurface, 5, true },
    { "--balls", "balls", settings.Balls, 4, false },
  };
  outputs.erase(
    std::remove_if(
      outputs.begin(), outputs.end(), [](const Output& output) { return output.Path.empty(); }),
    outputs.end());
  dmlscli::CheckReadableFile(settings.Input);
  if (dmlscli::FormatOfPath(settings.Input) == dmlscli::FileFormat::Unknown)
  {
    throw Error("cannot tell the format of the input " + Quote(settings.Input, 1000) +
      " from its extension (use " + dmlscli::KnownExtensions() + ")");
  }
  CheckOutputs(outputs, settings);

  Stopwatch reading;
  vtkSmartPointer<vtkPointSet> input = dmlscli::ReadPointCloud(settings.Input);
  const double readSeconds = reading.Seconds();
  const vtkIdType inputCount = input->GetNumberOfPoints();
  if (inputCount == 0)
  {
    throw Error(Quote(settings.Input, 1000) + " holds no points");
  }
  const vtkIdType nonFinite = CountNonFinite(input);

  {
    dmlscli::MessageCapture capture;
    capture.Observe(filter);
    filter->SetInputData(input);
    filter->Update();
    if (capture.HasErrors())
    {
      throw Error(dmlscli::WithOptionName(capture.GetErrors().front()));
    }
  }

  Stopwatch writing;
  std::vector<std::string> notes;
  dmlscli::OutputFiles files;
  for (const Output& output : outputs)
  {
    files.Stage(filter->GetOutput(output.Port), output.Path, notes);
  }
  files.Commit();
  const double writeSeconds = writing.Seconds();

  if (settings.Quiet)
  {
    return 0;
  }
  for (const std::string& note : notes)
  {
    std::cout << "note: " << note << "\n";
  }
  const vtkIdType outliers = filter->GetNumberOfOutliers() - nonFinite;
  PrintField("points read", std::to_string(inputCount));
  if (nonFinite > 0)
  {
    PrintField("non-finite dropped", std::to_string(nonFinite));
  }
  PrintField(filter->GetDropOutliers() ? "outliers removed" : "outliers kept",
    std::to_string(outliers) + (filter->GetDropOutliers() ? "" : " (marked in the Outlier array)"));
  PrintField("points written", std::to_string(filter->GetOutput(0)->GetNumberOfPoints()));
  PrintField("reading", Seconds(readSeconds));
  PrintField("classification", Seconds(filter->GetClassificationTime()));
  PrintField("surface", Seconds(filter->GetSurfaceTime()));
  PrintField("smoothing", Seconds(filter->GetSmoothingTime()));
  PrintField("writing", Seconds(writeSeconds));
  for (const Output& output : outputs)
  {
    vtkPolyData* data = filter->GetOutput(output.Port);
    const std::string what = output.Surface
      ? std::to_string(data->GetNumberOfPolys()) + " triangles"
      : std::to_string(data->GetNumberOfPoints()) + " points";
    PrintField(output.Label, output.Path + " (" + what + ")");
  }
  std::cout.flush();
  return 0;
}
/**
 * The method allocates and frees arrays of hundreds of megabytes (the
 * triangulation, per-cell and per-point tables); with glibc's default malloc
 * each one is faulted in 4 KiB page by page. Transparent huge pages, which
 * glibc (2.35 and later) uses only when told at start-up, make a million-point
 * run about 12 % faster at the same peak memory. So the program starts itself
 * once more with that setting, unless the environment already chooses
 * (GLIBC_TUNABLES set, even empty, is left alone).
 */
void UseHugePagesForLargeArrays(char* argv[])
{
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv("GLIBC_TUNABLES") != nullptr)
  {
    return;
  }
  int major = 0, minor = 0;
  if (std::sscanf(gnu_get_libc_version(), "%d.%d", &major, &minor) != 2 ||
    major * 100 + minor < 235)
  {
    return;
  }
  if (setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) == 0)
  {
    execv("/proc/self/exe", argv);
    unsetenv("GLIBC_TUNABLES"); // exec failed: carry on as we are
  }
#else
  (void)argv;
#endif
}
std::string AllocatorSettings()
{
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables == nullptr || *tunables == '\0')
  {
    return "the C library's defaults";
  }
  const std::string text = tunables;
  return (text.find("glibc.malloc.hugetlb=1") != std::string::npos ? "transparent huge pages, "
                                                                   : "") +
    std::string("GLIBC_TUNABLES=") + text;
}
} // namespace

int main(int argc, char* argv[])
{
  UseHugePagesForLargeArrays(argv);
  dmlscli::InstallOutputWindow("delaunaymls");
  try
  {
    vtkNew<vtkDelaunayMLSSmoothing> filter;
    dmlscli::Settings settings;
    try
    {
      dmlscli::ParseCommandLine(argc, argv, filter, settings);
    }
    catch (const dmlscli::UsageError& error)
    {
      std::cerr << "delaunaymls: error: " << error.what() << " (see delaunaymls --help)"
                << std::endl;
      return 2;
    }
    if (settings.Help)
    {
      std::cout << dmlscli::Usage();
      return 0;
    }
    if (settings.Version)
    {
      std::cout << "delaunaymls " << DELAUNAYMLS_VERSION << " (VTK " << vtkVersion::GetVTKVersion()
                << ")\n";
      std::cout << "malloc: " << AllocatorSettings() << "\n";
      return 0;
    }
    return Run(filter, settings);
  }
  catch (const Error& error)
  {
    std::cerr << "delaunaymls: error: " << error.what() << std::endl;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "delaunaymls: error: out of memory" << std::endl;
  }
  catch (const std::exception& error)
  {
    std::cerr << "delaunaymls: error: " << error.what() << std::endl;
  }
  return 1;
}
