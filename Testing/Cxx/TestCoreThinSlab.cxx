// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// A closed slab three spacings thick: a Euclidean spread ball reaches the other
// face, and a kernel that fits both faces at once pulls the points towards the
// mid-plane. Measured against the true slab surface, the default kernel (the
// near sheet of a two-sheet spread, the same side from the second pass on)
// against the paper's (SheetGapRatio 0, SameSideTolerance 0).
// The assertions are the measured levels with a margin; the slab is also where
// the thin-part target is not met yet (see the numbers printed).
#include "CoreTestChecks.h"
#include "dmlsPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
constexpr double Thickness = 0.03;

using coretest::Check;

/** Distance to the surface of the box [0,1] x [0,1] x [0,Thickness]. */
double DistanceToSlab(const dmls::Vec3& p)
{
  const dmls::Vec3 high{ 1.0, 1.0, Thickness };
  double outside = 0.0, inside = std::numeric_limits<double>::max();
  bool isInside = true;
  for (int a = 0; a < 3; ++a)
  {
    const double below = -p[a], above = p[a] - high[a];
    const double d = std::max(below, above);
    if (d > 0.0)
    {
      outside += d * d;
      isInside = false;
    }
    inside = std::min(inside, -d);
  }
  return isInside ? inside : std::sqrt(outside);
}

struct Cloud
{
  std::vector<double> Xyz;
  std::vector<bool> Central; // on a big face, away from the rim
};

Cloud SampleSlab(std::size_t count, double sigma, unsigned seed)
{
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, sigma);
  const double faces[3] = { 1.0, Thickness, Thickness }; // areas of the xy, xz, yz pairs
  const double total = faces[0] + faces[1] + faces[2];
  Cloud cloud;
  for (std::size_t i = 0; i < count; ++i)
  {
    const double pick = unit(random) * total;
    const int pair = pick < faces[0] ? 0 : (pick < faces[0] + faces[1] ? 1 : 2);
    const bool upper = unit(random) < 0.5;
    dmls::Vec3 p{ unit(random), unit(random), Thickness * unit(random) };
    if (pair == 0)
    {
      p[2] = upper ? Thickness : 0.0;
    }
    else if (pair == 1)
    {
      p[1] = upper ? 1.0 : 0.0;
    }
    else
    {
      p[0] = upper ? 1.0 : 0.0;
    }
    cloud.Central.push_back(pair == 0 && p[0] > 0.1 && p[0] < 0.9 && p[1] > 0.1 && p[1] < 0.9);
    for (int a = 0; a < 3; ++a)
    {
      cloud.Xyz.push_back(p[a] + gauss(random));
    }
  }
  return cloud;
}

/** RMS distance to the slab of the central face points after smoothing. */
double SmoothedRms(const Cloud& cloud, const dmls::PipelineParameters& parameters, double& inputRms)
{
  const dmls::SmoothingResult r =
    dmls::SmoothPointCloud(cloud.Xyz.data(), cloud.Xyz.size() / 3, parameters);
  double sum = 0.0, inputSum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < cloud.Central.size(); ++i)
  {
    const std::int64_t u = r.Cloud.InputToUnique[i];
    if (!cloud.Central[i] || u < 0 || !r.Smoothed.Kept[u])
    {
      continue;
    }
    const double d = DistanceToSlab(r.Cloud.ToInputFrame(r.Smoothed.Positions[u]));
    const dmls::Vec3 input{ cloud.Xyz[3 * i], cloud.Xyz[3 * i + 1], cloud.Xyz[3 * i + 2] };
    const double e = DistanceToSlab(input);
    sum += d * d;
    inputSum += e * e;
    ++count;
  }
  inputRms = std::sqrt(inputSum / std::max<std::size_t>(1, count));
  return std::sqrt(sum / std::max<std::size_t>(1, count));
}
} // namespace

int main()
{
  // 20,000 points on a unit slab: spacing about 0.01, so the slab is three
  // spacings thick; noise a quarter and a half of the spacing.
  for (const double sigma : { 0.0025, 0.005 })
  {
    const Cloud cloud = SampleSlab(20000, sigma, 7);
    double inputRms = 0.0;
    const double defaults = SmoothedRms(cloud, dmls::PipelineParameters(), inputRms);
    dmls::PipelineParameters literal;
    literal.Mls.SheetGapRatio = 0.0;
    literal.Mls.SameSideTolerance = 0.0;
    const double paper = SmoothedRms(cloud, literal, inputRms);
    dmls::PipelineParameters ratioOnly;
    ratioOnly.Mls.SheetGapNoiseWidths = 0.0;
    const double ratioSplit = SmoothedRms(cloud, ratioOnly, inputRms);
    const std::string tag = "slab sigma " + std::to_string(sigma).substr(0, 6) + ": ";
    std::printf("%sinput RMS %.5f, paper's kernel %.5f, ratio-only split %.5f, defaults %.5f\n",
      tag.c_str(),
      inputRms,
      paper,
      ratioSplit,
      defaults);
    // Measured: 0.39 and 0.85 of the paper's kernel's RMS, 0.60 and 1.64 of
    // the input's. Half a spacing of noise blurs the gap between the faces
    // (six noise widths apart), and the result stays above the input's there.
    const bool quiet = sigma < 0.004;
    Check(defaults <= (quiet ? 0.5 : 0.92) * paper,
      tag + "defaults RMS / paper's kernel RMS",
      defaults / paper,
      quiet ? 0.5 : 0.92);
    if (quiet)
    {
      Check(
        defaults <= 0.75 * inputRms, tag + "defaults RMS / input RMS", defaults / inputRms, 0.75);
    }
  }
  return coretest::Finish();
}
