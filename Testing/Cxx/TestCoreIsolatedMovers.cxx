// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// The isolated-move test (MlsParameters::IsolatedMoveNoiseWidths). A noisy
// unit sphere, its noise a fifth of the spacing, and scattered points 6-10
// noise widths off it, 1.2-2 spacings. The move test's limit is raised to 12
// widths: it stands for a noise estimate that curvature inflates (dragon, 20K
// points at 0.25 %: 2.3 times), under which such points pass and their fits
// land them on the sphere. Each is sparser than every point of its spread, so
// the isolated-move test drops them; the samples in the tails of the band
// are not sparse and stay. Measured: 27 / 98 of the 100 scattered points kept
// with / without the test, none of the 20,000 samples lost. The assertions
// are those levels with a margin.
#include "CoreTestChecks.h"
#include "dmlsPipeline.h"

#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

namespace
{
constexpr std::size_t SphereSamples = 20000;
constexpr std::size_t Scattered = 100;
constexpr double LowHeight = 6.0, HighHeight = 10.0, MoveLimit = 12.0;
constexpr double Sigma = 0.005;

using coretest::Check;

dmls::Vec3 RandomDirection(std::mt19937_64& random)
{
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (;;)
  {
    const dmls::Vec3 d{ gauss(random), gauss(random), gauss(random) };
    const double length = dmls::Norm(d);
    if (length > 1e-9)
    {
      return { d[0] / length, d[1] / length, d[2] / length };
    }
  }
}

struct Counts
{
  std::size_t ScatteredKept = 0;
  std::size_t SamplesLost = 0;
};

Counts Run(const std::vector<dmls::Vec3>& points, bool isolatedMoveTest)
{
  dmls::PipelineParameters parameters;
  if (!isolatedMoveTest)
  {
    parameters.Mls.IsolatedMoveNoiseWidths = 0.0;
  }
  parameters.Mls.MaximumMoveNoiseWidths = MoveLimit;
  const dmls::SmoothingResult result =
    dmls::SmoothPointCloud(points.front().data(), points.size(), parameters);
  Counts counts;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const std::int64_t u = result.Cloud.InputToUnique[i];
    const bool kept = u >= 0 && result.Smoothed.Kept[static_cast<std::size_t>(u)] != 0;
    if (i < SphereSamples)
    {
      counts.SamplesLost += kept ? 0 : 1;
    }
    else
    {
      counts.ScatteredKept += kept ? 1 : 0;
    }
  }
  return counts;
}
} // namespace

int main()
{
  std::mt19937_64 random(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> height(LowHeight, HighHeight);
  std::vector<dmls::Vec3> points;
  for (std::size_t i = 0; i < SphereSamples; ++i)
  {
    const dmls::Vec3 d = RandomDirection(random);
    points.push_back(
      { d[0] + Sigma * gauss(random), d[1] + Sigma * gauss(random), d[2] + Sigma * gauss(random) });
  }
  // Outside and inside the sphere, alternately.
  for (std::size_t i = 0; i < Scattered; ++i)
  {
    const dmls::Vec3 d = RandomDirection(random);
    const double r = 1.0 + (i % 2 == 0 ? 1.0 : -1.0) * height(random) * Sigma;
    points.push_back({ r * d[0], r * d[1], r * d[2] });
  }

  const Counts with = Run(points, true);
  const Counts without = Run(points, false);
  std::printf("scattered points kept with / without the test: %zu / %zu of %zu; samples lost "
              "%zu / %zu of %zu\n",
    with.ScatteredKept,
    without.ScatteredKept,
    Scattered,
    with.SamplesLost,
    without.SamplesLost,
    SphereSamples);
  Check(without.ScatteredKept >= Scattered / 2,
    "without the test, most scattered points are kept",
    double(without.ScatteredKept),
    double(Scattered / 2));
  Check(with.ScatteredKept <= 0.4 * without.ScatteredKept,
    "with it, at most 0.4 times as many stay",
    double(with.ScatteredKept),
    0.4 * without.ScatteredKept);
  Check(with.SamplesLost <= without.SamplesLost + SphereSamples / 2000,
    "it costs at most 0.05 % of the samples",
    double(with.SamplesLost),
    double(without.SamplesLost + SphereSamples / 2000));
  return coretest::Failures() == 0 ? 0 : 1;
}
