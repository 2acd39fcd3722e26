// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * PCL's smoothing as a user would run it, for the benchmark: reads a cloud
 * file, writes a result file (formats in ../BenchmarkFiles.h).
 *
 *   dmls_pcl_peer --method mls|sor+mls --radius R --cloud in.cloud --out out.result
 *                 [--threads 2] [--sor-k 50] [--sor-std 1.0]
 *
 * mls:      pcl::MovingLeastSquares, polynomial order 2, search radius R,
 *           results cached (PCL 1.13 crashes multi-threaded otherwise).
 * sor+mls:  pcl::StatisticalOutlierRemoval (the PCL tutorial's 50 neighbours,
 *           one standard deviation) first, then the same MLS.
 * PCL works in float: the cloud is centred on its bounding box first.
 */
#include "BenchmarkFiles.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

namespace
{
std::map<std::string, std::string> ParseArguments(int argc, char* argv[])
{
  std::map<std::string, std::string> values;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a.rfind("--", 0) != 0 || i + 1 >= argc)
    {
      throw std::runtime_error("bad argument " + a);
    }
    values[a.substr(2)] = argv[++i];
  }
  for (const auto& kv : values)
  {
    static const char* known[] = {
      "method", "radius", "cloud", "out", "threads", "sor-k", "sor-std"
    };
    if (std::none_of(
          std::begin(known), std::end(known), [&](const char* k) { return kv.first == k; }))
    {
      throw std::runtime_error("unknown option --" + kv.first);
    }
  }
  return values;
}

std::string Require(const std::map<std::string, std::string>& values, const std::string& key)
{
  const auto it = values.find(key);
  if (it == values.end() || it->second.empty())
  {
    throw std::runtime_error("--" + key + " is required");
  }
  return it->second;
}

std::string Get(const std::map<std::string, std::string>& values,
  const std::string& key,
  const std::string& fallback)
{
  const auto it = values.find(key);
  return it == values.end() ? fallback : it->second;
}
} // namespace

int main(int argc, char* argv[])
{
  try
  {
    const auto args = ParseArguments(argc, argv);
    const std::string method = Require(args, "method");
    const double radius = std::stod(Require(args, "radius"));
    const int threads = std::stoi(Get(args, "threads", "2"));
    if (method != "mls" && method != "sor+mls")
    {
      throw std::runtime_error("unknown method " + method);
    }
    if (!(radius > 0.0) || threads < 1)
    {
      throw std::runtime_error("radius and threads must be positive");
    }
    const auto cloud = dmlsbench::files::ReadCloud(Require(args, "cloud"));

    std::array<double, 3> low{ 0, 0, 0 }, high{ 0, 0, 0 }, center{ 0, 0, 0 };
    if (!cloud.Points.empty())
    {
      low = high = cloud.Points.front();
    }
    for (const auto& p : cloud.Points)
    {
      for (int a = 0; a < 3; ++a)
      {
        low[a] = std::min(low[a], p[a]);
        high[a] = std::max(high[a], p[a]);
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      center[a] = 0.5 * (low[a] + high[a]);
    }
    pcl::PointCloud<pcl::PointXYZ>::Ptr input(new pcl::PointCloud<pcl::PointXYZ>);
    input->reserve(cloud.Points.size());
    for (const auto& p : cloud.Points)
    {
      input->push_back(pcl::PointXYZ(static_cast<float>(p[0] - center[0]),
        static_cast<float>(p[1] - center[1]),
        static_cast<float>(p[2] - center[2])));
    }

    const auto start = std::chrono::steady_clock::now();
    // Input points the MLS sees, as indices into the file's points.
    pcl::IndicesPtr kept(new pcl::Indices);
    if (method == "sor+mls")
    {
      pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
      sor.setInputCloud(input);
      sor.setMeanK(std::stoi(Get(args, "sor-k", "50")));
      sor.setStddevMulThresh(std::stod(Get(args, "sor-std", "1.0")));
      sor.filter(*kept);
    }
    else
    {
      kept->resize(input->size());
      for (std::size_t i = 0; i < input->size(); ++i)
      {
        (*kept)[i] = static_cast<pcl::index_t>(i);
      }
    }
    const std::size_t afterFilter = kept->size();
    pcl::PointCloud<pcl::PointNormal> output;
    pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
    mls.setInputCloud(input);
    mls.setIndices(kept);
    mls.setSearchMethod(
      pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
    mls.setSearchRadius(radius);
    mls.setPolynomialOrder(2);
    mls.setComputeNormals(false);
    mls.setNumberOfThreads(static_cast<unsigned int>(threads));
    mls.setCacheMLSResults(true);
    mls.process(output);
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    const auto corresponding = mls.getCorrespondingIndices();
    if (!corresponding || corresponding->indices.size() != output.size())
    {
      throw std::runtime_error("PCL returned no correspondence to the input");
    }
    dmlsbench::files::Result result;
    result.Points.reserve(output.size());
    for (std::size_t i = 0; i < output.size(); ++i)
    {
      const auto& p = output[i];
      result.Points.push_back({ p.x + center[0], p.y + center[1], p.z + center[2] });
      result.Source.push_back(static_cast<std::uint32_t>(corresponding->indices[i]));
    }
    dmlsbench::files::WriteResult(Require(args, "out"), result);
    std::printf("seconds=%.6f\tkept=%zu\tnote=after_filter=%zu radius=%.6g threads=%d\n",
      seconds,
      result.Points.size(),
      afterFilter,
      radius,
      threads);
  }
  catch (const std::exception& e)
  {
    std::cerr << "dmls_pcl_peer: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
