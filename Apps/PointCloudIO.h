// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file PointCloudIO.h
 * @brief the file formats of delaunaymls, chosen by extension, and all-or-nothing output
 */
#ifndef dmlscli_PointCloudIO_h
#define dmlscli_PointCloudIO_h

#include "vtkSmartPointer.h"

#include <string>
#include <utility>
#include <vector>

class vtkPointSet;
class vtkPolyData;

namespace dmlscli
{
enum class FileFormat
{
  Unknown,
  PLY,    // .ply
  XYZ,    // .xyz .txt (whitespace separated)
  CSV,    // .csv (comma separated)
  VTP,    // .vtp (VTK XML PolyData)
  Legacy, // .vtk (legacy VTK)
};

/** The format the extension of `path` names (case-insensitive). */
FileFormat FormatOfPath(const std::string& path);

/** Whether the format stores cells (surfaces) and not only points. */
bool FormatHoldsCells(FileFormat format);

/** The extensions the program reads and writes, for messages. */
const char* KnownExtensions();

/** Reads any supported point cloud. Throws dmlscli::Error naming the file. */
vtkSmartPointer<vtkPointSet> ReadPointCloud(const std::string& path);

/**
 * Writes `data` to `path` in `format`. Arrays the format cannot hold are
 * named in `notes`. Throws dmlscli::Error.
 */
void WritePolyData(vtkPolyData* data,
  const std::string& path,
  FileFormat format,
  std::vector<std::string>& notes);

/**
 * Writes every output to a temporary file next to its destination and moves
 * them into place only when all were written, so a failure leaves no partial
 * or half-updated result. Temporary files left uncommitted are removed.
 */
class OutputFiles
{
public:
  OutputFiles() = default;
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  /** Writes `data` to a temporary file for `path`. Throws dmlscli::Error. */
  void Stage(vtkPolyData* data, const std::string& path, std::vector<std::string>& notes);
  /** Renames every staged file to its destination. Throws dmlscli::Error. */
  void Commit();

private:
  std::vector<std::pair<std::string, std::string>> Staged; // temporary, final
};
} // namespace dmlscli

#endif
