// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/** Invariants of a point cloud returned by one of the readers of delaunaymls. */
#ifndef dmlsfuzz_FuzzCloud_h
#define dmlsfuzz_FuzzCloud_h

#include <cstddef>

class vtkPolyData;

namespace dmlsfuzz
{
/**
 * A cloud read from `fileSize` bytes: it has points, no more of them than the
 * file has bytes, and every point-data array has one tuple per point.
 */
void CheckReadCloud(vtkPolyData* cloud, std::size_t fileSize);

/** Same number of points, same coordinate type and bitwise the same coordinates (NaN = NaN). */
void CheckSamePoints(vtkPolyData* a, vtkPolyData* b, const char* what);
} // namespace dmlsfuzz

#endif
