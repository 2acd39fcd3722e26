// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// The spread cap follows the cloud's noise over its spacing, estimated from the
// cloud alone. On a noisy unit sphere both are known: the spacing is
// sqrt(4 pi / n) and the noise is the sigma of the Gaussian offsets. The
// estimate must track the truth from a quarter to twice the spacing, and the
// cap must be the documented clamp of SpreadSizeNoiseFactor x the estimate
// squared, the floor that of SpreadFloorNoiseFactor x the local estimate. On
// a smooth sphere, where no spread is too large, the smaller cap may cost only
// a little accuracy (its gain is on thin parts and curvature: core.accuracy and
// the benchmark). On a wavy plane whose waves a quadratic over 128 points
// cannot follow, the local estimate must still read the noise.
#include "CoreTestChecks.h"
#include "dmlsKernelMLS.h"
#include "dmlsPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{
using coretest::Check;

std::vector<double> NoisySphere(std::size_t count, double sigma, unsigned seed)
{
  std::mt19937_64 random(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> xyz;
  for (std::size_t i = 0; i < count; ++i)
  {
    double p[3] = { gauss(random), gauss(random), gauss(random) };
    const double length = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& x : p)
    {
      xyz.push_back(x / length + sigma * gauss(random));
    }
  }
  return xyz;
}

/** RMS distance of the kept smoothed points to the unit sphere. */
double SphereRms(const dmls::SmoothingResult& r)
{
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t u = 0; u < r.Smoothed.Positions.size(); ++u)
  {
    if (r.Smoothed.Kept[u])
    {
      const dmls::Vec3 p = r.Cloud.ToInputFrame(r.Smoothed.Positions[u]);
      const double d = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.0;
      sum += d * d;
      ++count;
    }
  }
  return std::sqrt(sum / std::max<std::size_t>(1, count));
}
} // namespace

int main()
{
  constexpr std::size_t count = 20000;
  const double spacing = std::sqrt(4.0 * 3.14159265358979323846 / count);
  const dmls::PipelineParameters defaults;
  for (const double ratio : { 0.25, 0.5, 1.0, 2.0 })
  {
    const std::vector<double> xyz = NoisySphere(count, ratio * spacing, 3);
    const dmls::SmoothingResult r = dmls::SmoothPointCloud(xyz.data(), count, defaults);
    const std::string tag = "sphere, noise " + std::to_string(ratio).substr(0, 4) + " spacing: ";
    // Measured: 0.25, 0.50, 0.96, 1.62. Thick noise fills the 128-point
    // neighbourhood's disc less evenly, so the estimate falls behind at 2.
    const double estimate = r.Smoothed.NoiseToSpacing;
    const double low = 0.75 * ratio, high = 1.2 * ratio;
    Check(
      estimate >= low && estimate <= high, tag + "estimated noise / spacing", estimate, low, high);
    // The public entry point (what the sparse-layer test uses) reads the same
    // noise on the raw points, in their units.
    std::vector<dmls::Vec3> raw(count);
    for (std::size_t i = 0; i < count; ++i)
    {
      raw[i] = { xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2] };
    }
    const dmls::NoiseEstimate directEstimate = dmls::EstimateNoise(raw);
    const double direct = directEstimate.Noise / spacing;
    Check(direct >= low && direct <= high, tag + "EstimateNoise / spacing", direct, low, high);
    // Measured: 0.25, 0.48, 0.96, 1.74.
    const double local = directEstimate.LocalNoise / spacing;
    Check(local >= 0.7 * ratio && local <= high,
      tag + "local noise / spacing",
      local,
      0.7 * ratio,
      high);
    // The floor follows the local noise, by at most 60 %: 20 / 20 / 32 / 32.
    const double minimum = defaults.Mls.MinimumSpreadSize;
    const double localToSpacing = r.Smoothed.LocalNoise * estimate / r.Smoothed.Noise;
    const double expectedFloor = std::max(minimum,
      std::min(std::floor(dmls::MlsParameters::SpreadFloorRaiseLimit * minimum),
        std::round(defaults.Mls.SpreadFloorNoiseFactor * localToSpacing)));
    const double spreadFloor = static_cast<double>(r.Smoothed.SpreadFloor);
    Check(spreadFloor == expectedFloor, tag + "spread floor", spreadFloor, expectedFloor);
    const double wanted = std::round(defaults.Mls.SpreadSizeNoiseFactor * estimate * estimate);
    const double expected =
      std::max<double>(expectedFloor, std::min<double>(defaults.Mls.MaximumSpreadSize, wanted));
    const double cap = static_cast<double>(r.Smoothed.SpreadCap);
    Check(cap == expected, tag + "spread cap", cap, expected, expected);
    if (ratio == 0.5)
    {
      dmls::PipelineParameters fixedCap = defaults;
      fixedCap.Mls.SpreadSizeNoiseFactor = 0.0;
      const dmls::SmoothingResult fixed = dmls::SmoothPointCloud(xyz.data(), count, fixedCap);
      const double adaptive = SphereRms(r), plain = SphereRms(fixed);
      std::printf("%sRMS adaptive cap %.5f, fixed cap %.5f\n", tag.c_str(), adaptive, plain);
      Check(fixed.Smoothed.SpreadCap == static_cast<std::size_t>(defaults.Mls.MaximumSpreadSize),
        tag + "fixed cap when the factor is 0",
        static_cast<double>(fixed.Smoothed.SpreadCap),
        defaults.Mls.MaximumSpreadSize,
        defaults.Mls.MaximumSpreadSize);
      // Measured: 1.063 (1.028 without the sparse-layer test, which leaves the
      // adaptive run unchanged and helps the fixed cap's 96-point spreads).
      Check(adaptive <= 1.09 * plain, tag + "RMS adaptive / fixed", adaptive / plain, 0.0, 1.09);
    }
  }
  {
    // Waves 0.1 long and 0.01 high on the unit square, noise a quarter of the
    // spacing: 128 points span half a wave.
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const double planeSpacing = 1.0 / std::sqrt(static_cast<double>(count));
    const double sigma = 0.25 * planeSpacing, pi = 3.14159265358979323846;
    std::vector<dmls::Vec3> wavy(count);
    for (dmls::Vec3& p : wavy)
    {
      const double x = unit(random), y = unit(random);
      p = {
        x, y, 0.01 * std::sin(20.0 * pi * x) * std::sin(20.0 * pi * y) + sigma * gauss(random)
      };
    }
    const dmls::NoiseEstimate estimate = dmls::EstimateNoise(wavy);
    // Measured: 2.17 and 0.96.
    Check(estimate.Noise / sigma >= 1.6,
      "wavy plane: 128-point noise / sigma (curvature in it)",
      estimate.Noise / sigma,
      1.6,
      HUGE_VAL);
    Check(estimate.LocalNoise / sigma >= 0.7 && estimate.LocalNoise / sigma <= 1.15,
      "wavy plane: local noise / sigma",
      estimate.LocalNoise / sigma,
      0.7,
      1.15);
  }
  return coretest::Finish();
}
