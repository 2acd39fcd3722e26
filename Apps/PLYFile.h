// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @file PLYFile.h
 * @brief PLY point clouds for delaunaymls: a reader that distrusts its input, a binary writer
 *
 * The reader takes the `vertex` element of ASCII, binary little-endian and
 * binary big-endian files: x y z (any numeric type) become the points, nx ny nz
 * the `Normals`, uchar red green blue [alpha] the `Colors` and every other
 * scalar property a point-data array of the same type. List properties and
 * other elements (`face`, `range_grid`, ...) are skipped. Counts declared in
 * the header are checked against the size of the file before anything is
 * allocated, so a file cannot claim more memory than it could hold.
 */
#ifndef dmlscli_PLYFile_h
#define dmlscli_PLYFile_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace dmlscli
{
/** Reads the points of a PLY file. Throws dmlscli::Error with a one-line reason. */
vtkSmartPointer<vtkPolyData> ReadPLY(const std::string& path);

/**
 * Writes the points, their one-component arrays, normals, colours and polygons
 * of `data` as binary little-endian PLY. Arrays PLY cannot hold are left out
 * and named in `notes`. Throws dmlscli::Error.
 */
void WritePLY(vtkPolyData* data, const std::string& path, std::vector<std::string>& notes);
} // namespace dmlscli

#endif
