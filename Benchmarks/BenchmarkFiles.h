// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The two little binary files the benchmark's processes exchange, so that
 * every method runs in a process of its own (its peak memory is its own) and
 * peers built against other libraries (PCL) need nothing from the project.
 *
 *   cloud:  "DMLSCLD1", uint64 n, n x 3 float64 (x y z), n x uint8 kind
 *           (0 inlier, 1 uniform outlier, 2 clustered outlier, 255 unknown)
 *   result: "DMLSRES1", uint64 m, m x 3 float64 (x y z), m x uint32 index of
 *           the input point each output point came from
 *
 * Numbers are little-endian (the only byte order the benchmark runs on).
 * Header-only and free of project code on purpose.
 */
#ifndef BenchmarkFiles_h
#define BenchmarkFiles_h

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dmlsbench
{
namespace files
{
struct Cloud
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::uint8_t> Kind;
};

struct Result
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::uint32_t> Source;
};

namespace detail
{
inline void WriteAll(const std::string& path,
  const char* magic,
  const std::vector<std::array<double, 3>>& points,
  const void* extra,
  std::size_t extraBytes)
{
  // Written next to the target and renamed, so a crashed run leaves no half file.
  const std::string temporary = path + ".part";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    const std::uint64_t n = points.size();
    out.write(magic, 8);
    out.write(reinterpret_cast<const char*>(&n), sizeof(n));
    out.write(reinterpret_cast<const char*>(points.data()),
      static_cast<std::streamsize>(points.size() * sizeof(points[0])));
    out.write(static_cast<const char*>(extra), static_cast<std::streamsize>(extraBytes));
    if (!out)
    {
      throw std::runtime_error("cannot write " + temporary);
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    throw std::runtime_error("cannot rename " + temporary + " to " + path);
  }
}

/** Reads what WriteAll wrote: the points and one `Extra` value per point. */
template<typename Extra>
void ReadAll(const std::string& path,
  const char* magic,
  std::vector<std::array<double, 3>>& points,
  std::vector<Extra>& extra)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw std::runtime_error("cannot open " + path);
  }
  char found[8] = {};
  std::uint64_t n = 0;
  in.read(found, 8);
  in.read(reinterpret_cast<char*>(&n), sizeof(n));
  if (!in || std::memcmp(found, magic, 8) != 0)
  {
    throw std::runtime_error(path + " is not a " + std::string(magic, 8) + " file");
  }
  if (n > (std::uint64_t(1) << 34))
  {
    throw std::runtime_error(path + " claims too many points");
  }
  points.resize(n);
  extra.resize(n);
  in.read(
    reinterpret_cast<char*>(points.data()), static_cast<std::streamsize>(n * sizeof(points[0])));
  in.read(reinterpret_cast<char*>(extra.data()), static_cast<std::streamsize>(n * sizeof(Extra)));
  if (!in)
  {
    throw std::runtime_error(path + " is truncated");
  }
}
} // namespace detail

inline void WriteCloud(const std::string& path, const Cloud& cloud)
{
  if (cloud.Kind.size() != cloud.Points.size())
  {
    throw std::runtime_error("cloud kinds and points differ in number");
  }
  detail::WriteAll(path, "DMLSCLD1", cloud.Points, cloud.Kind.data(), cloud.Kind.size());
}

inline void WriteResult(const std::string& path, const Result& result)
{
  if (result.Source.size() != result.Points.size())
  {
    throw std::runtime_error("result sources and points differ in number");
  }
  detail::WriteAll(path,
    "DMLSRES1",
    result.Points,
    result.Source.data(),
    result.Source.size() * sizeof(std::uint32_t));
}

inline Cloud ReadCloud(const std::string& path)
{
  Cloud cloud;
  detail::ReadAll(path, "DMLSCLD1", cloud.Points, cloud.Kind);
  return cloud;
}

inline Result ReadResult(const std::string& path)
{
  Result result;
  detail::ReadAll(path, "DMLSRES1", result.Points, result.Source);
  return result;
}
} // namespace files
} // namespace dmlsbench

#endif
