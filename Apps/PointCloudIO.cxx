// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "PointCloudIO.h"

#include "FileBytes.h"
#include "PLYFile.h"
#include "VTKMessages.h"
#include "XYZFile.h"

#include "vtkDataSet.h"
#include "vtkDataSetReader.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkPolyDataWriter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <random>

namespace dmlscli
{
namespace
{
std::string Extension(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(),
    extension.end(),
    extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::string FirstError(const MessageCapture& capture, const char* fallback)
{
  return capture.HasErrors() ? capture.GetErrors().front() : std::string(fallback);
}

vtkSmartPointer<vtkPointSet> ReadXMLPolyData(const std::string& path)
{
  MessageCapture capture;
  vtkNew<vtkXMLPolyDataReader> reader;
  capture.Observe(reader);
  if (!reader->CanReadFile(path.c_str()))
  {
    throw Error("not a VTK XML PolyData (.vtp) file");
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  if (capture.HasErrors() || reader->GetErrorCode() != 0)
  {
    throw Error(FirstError(capture, "the VTK XML reader failed"));
  }
  return reader->GetOutput();
}

vtkSmartPointer<vtkPointSet> ReadLegacy(const std::string& path)
{
  MessageCapture capture;
  vtkNew<vtkDataSetReader> reader;
  capture.Observe(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (capture.HasErrors())
  {
    throw Error(FirstError(capture, "the legacy VTK reader failed"));
  }
  vtkDataSet* data = reader->GetOutput();
  if (!data)
  {
    throw Error("not a legacy VTK data set file");
  }
  vtkPointSet* points = vtkPointSet::SafeDownCast(data);
  if (!points)
  {
    throw Error(std::string("holds a ") + data->GetClassName() + ", which is not a point set");
  }
  return points;
}

void WriteXMLPolyData(vtkPolyData* data, const std::string& path)
{
  MessageCapture capture;
  vtkNew<vtkXMLPolyDataWriter> writer;
  capture.Observe(writer);
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  // Binary inline data: ParaView 5.11 fails on appended data written by this VTK.
  writer->SetDataModeToBinary();
  if (writer->Write() != 1 || capture.HasErrors())
  {
    throw Error(
      "cannot write " + Quote(path, 1000) + ": " + FirstError(capture, "VTK XML writer failed"));
  }
}

void WriteLegacy(vtkPolyData* data, const std::string& path)
{
  MessageCapture capture;
  vtkNew<vtkPolyDataWriter> writer;
  capture.Observe(writer);
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetFileTypeToBinary();
  if (writer->Write() != 1 || capture.HasErrors())
  {
    throw Error(
      "cannot write " + Quote(path, 1000) + ": " + FirstError(capture, "legacy VTK writer failed"));
  }
}

std::string TemporaryPathFor(const std::string& path)
{
  namespace fs = std::filesystem;
  const fs::path destination(path);
  std::random_device device;
  std::mt19937_64 random(device() ^
    static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()));
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    // Hidden, and with the real extension last would mislead: ".name.tmpXXXX".
    const fs::path candidate = destination.parent_path() /
      ("." + destination.filename().string() + ".tmp" + std::to_string(random() % 1000000000));
    std::error_code code;
    if (!fs::exists(fs::symlink_status(candidate, code)))
    {
      return candidate.string();
    }
  }
  throw Error("cannot find a free temporary name next to " + Quote(path, 1000));
}
} // namespace

FileFormat FormatOfPath(const std::string& path)
{
  const std::string extension = Extension(path);
  if (extension == ".ply")
  {
    return FileFormat::PLY;
  }
  if (extension == ".xyz" || extension == ".txt")
  {
    return FileFormat::XYZ;
  }
  if (extension == ".csv")
  {
    return FileFormat::CSV;
  }
  if (extension == ".vtp")
  {
    return FileFormat::VTP;
  }
  if (extension == ".vtk")
  {
    return FileFormat::Legacy;
  }
  return FileFormat::Unknown;
}

bool FormatHoldsCells(FileFormat format)
{
  return format == FileFormat::PLY || format == FileFormat::VTP || format == FileFormat::Legacy;
}

const char* KnownExtensions()
{
  return ".ply, .xyz, .txt, .csv, .vtp or .vtk";
}

vtkSmartPointer<vtkPointSet> ReadPointCloud(const std::string& path)
{
  // Missing files, folders and unreadable files get the same message in every format.
  CheckReadableFile(path);
  const FileFormat format = FormatOfPath(path);
  if (format == FileFormat::Unknown)
  {
    throw Error("cannot tell the format of " + Quote(path, 1000) + " from its extension (use " +
      KnownExtensions() + ")");
  }
  try
  {
    switch (format)
    {
      case FileFormat::PLY:
        return ReadPLY(path);
      case FileFormat::XYZ:
      case FileFormat::CSV:
        return ReadXYZ(path);
      case FileFormat::VTP:
        return ReadXMLPolyData(path);
      case FileFormat::Legacy:
        return ReadLegacy(path);
      case FileFormat::Unknown:
        break;
    }
  }
  catch (const Error& error)
  {
    throw Error(Quote(path, 1000) + ": " + error.what());
  }
  return nullptr;
}

void WritePolyData(vtkPolyData* data,
  const std::string& path,
  FileFormat format,
  std::vector<std::string>& notes)
{
  switch (format)
  {
    case FileFormat::PLY:
      WritePLY(data, path, notes);
      return;
    case FileFormat::XYZ:
      WriteXYZ(data, path, ' ');
      return;
    case FileFormat::CSV:
      WriteXYZ(data, path, ',');
      return;
    case FileFormat::VTP:
      WriteXMLPolyData(data, path);
      return;
    case FileFormat::Legacy:
      WriteLegacy(data, path);
      return;
    case FileFormat::Unknown:
      break;
  }
  throw Error("cannot tell the format of " + Quote(path, 1000) + " from its extension (use " +
    KnownExtensions() + ")");
}

OutputFiles::~OutputFiles()
{
  for (const auto& staged : this->Staged)
  {
    std::error_code code;
    std::filesystem::remove(staged.first, code);
  }
}

void OutputFiles::Stage(vtkPolyData* data, const std::string& path, std::vector<std::string>& notes)
{
  const std::string temporary = TemporaryPathFor(path);
  // Registered first: a writer that fails halfway leaves a file to remove.
  this->Staged.emplace_back(temporary, path);
  try
  {
    WritePolyData(data, temporary, FormatOfPath(path), notes);
  }
  catch (const Error& error)
  {
    // Name the destination, not the temporary file.
    std::string message = error.what();
    const std::string quoted = Quote(temporary, 1000);
    const std::size_t at = message.find(quoted);
    if (at != std::string::npos)
    {
      message.replace(at, quoted.size(), Quote(path, 1000));
    }
    throw Error(message);
  }
}

void OutputFiles::Commit()
{
  while (!this->Staged.empty())
  {
    const auto staged = this->Staged.front();
    std::error_code code;
    std::filesystem::rename(staged.first, staged.second, code);
    if (code)
    {
      throw Error(
        "cannot move the output into " + Quote(staged.second, 1000) + ": " + code.message());
    }
    this->Staged.erase(this->Staged.begin());
  }
}
} // namespace dmlscli
