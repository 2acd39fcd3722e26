// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * Point arrays and parameters made from fuzz input, shared by the targets of
 * the algorithm layer and of the VTK filter.
 *
 * The first byte picks how the points are made:
 * - raw:     every coordinate is 8 raw bytes (NaN, infinities, subnormals, 1e308)
 * - lattice: small integers times a power of two plus an offset, so duplicates,
 *            coplanar and cospherical sets are common, at any scale and distance
 * - shape:   a sphere, torus or two sheets perturbed by the bytes, then edited
 *            (copies, NaN/Inf, far points, flattened or rescaled parts)
 * - few:     up to 12 raw points and copies of them
 * At most 300 points are made.
 */
#ifndef dmlsfuzz_FuzzCloudInput_h
#define dmlsfuzz_FuzzCloudInput_h

#include "FuzzSupport.h"

#include "dmlsPipeline.h"

#include <vector>

namespace dmlsfuzz
{
constexpr std::size_t MaximumFuzzPoints = 300;

/** Coordinates (x y z per point) made from the bytes `input` holds after its option bytes. */
std::vector<double> MakeCoordinates(ByteReader& input);

/**
 * Valid parameters chosen by three option bytes. `secondThreads` receives the
 * thread count of a second run whose result must be identical (0: no second run).
 */
dmls::PipelineParameters MakeParameters(ByteReader& input, int& secondThreads);
} // namespace dmlsfuzz

#endif
