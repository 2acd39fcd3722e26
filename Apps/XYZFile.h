// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file XYZFile.h
 * @brief plain-text point clouds for delaunaymls: one point a line
 *
 * Values are separated by whitespace or commas, `#` starts a comment. Every
 * line holds the same number of values, at least three: x y z, then extra
 * columns that become double arrays. An optional first line of names
 * (`x y z nx ny nz intensity`) names those arrays; nx ny nz form `Normals`.
 * Without it the extra columns are called Column4, Column5, ...
 */
#ifndef dmlscli_XYZFile_h
#define dmlscli_XYZFile_h

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace dmlscli
{
/** Reads a text point cloud. Throws dmlscli::Error with a one-line reason. */
vtkSmartPointer<vtkPolyData> ReadXYZ(const std::string& path);

/**
 * Writes "x y z" or, with normals, "x y z nx ny nz" per point, each value in
 * the shortest form that reads back exactly. Throws dmlscli::Error.
 */
void WriteXYZ(vtkPolyData* data, const std::string& path, char separator = ' ');
} // namespace dmlscli

#endif
