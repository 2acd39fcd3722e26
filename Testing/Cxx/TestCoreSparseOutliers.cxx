// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// Scattered outliers and the big balls (ClassifierParameters::LeaveOutSparsePoints).
// A noisy unit sphere, alone and with 2 % uniform outliers in the enlarged box:
// triangulated with the outliers, the space on both sides of the sphere falls
// into small cells, the walk reaches few outer balls and the inside holds only
// small inner ones; with the sparse points left out, the balls are those of the
// clean sphere. The assertions are the measured levels with a margin.
#include "CoreTestChecks.h"
#include "dmlsBigBallClassifier.h"
#include "dmlsSelection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{
constexpr std::size_t SphereSamples = 20000;
constexpr double Sigma = 0.005;

using coretest::Check;

std::vector<dmls::Vec3> NoisySphere(std::mt19937_64& random)
{
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<dmls::Vec3> points;
  while (points.size() < SphereSamples)
  {
    const dmls::Vec3 d{ gauss(random), gauss(random), gauss(random) };
    const double length = dmls::Norm(d);
    if (length > 1e-9)
    {
      points.push_back({ d[0] / length + Sigma * gauss(random),
        d[1] / length + Sigma * gauss(random),
        d[2] / length + Sigma * gauss(random) });
    }
  }
  return points;
}

struct Balls
{
  std::size_t Outer = 0;
  std::size_t InnerInside = 0; // inner balls centred inside the sphere
  double LargestInnerInside = 0.0;
  std::size_t LeftOut = 0;
};

Balls Classify(const std::vector<dmls::Vec3>& points, bool leaveOut, dmls::Classification* keep)
{
  dmls::ClassifierParameters parameters;
  parameters.LeaveOutSparsePoints = leaveOut;
  dmls::Classification result = dmls::ClassifyBigBalls(points, parameters);
  Balls balls;
  balls.LeftOut = result.LeftOutCount;
  for (const dmls::DelaunayBall& ball : result.Balls)
  {
    const bool inside = dmls::Norm(ball.Center) < 1.0;
    balls.Outer += ball.Label == dmls::BallLabel::Outer ? 1 : 0;
    if (ball.Label == dmls::BallLabel::Inner && inside)
    {
      ++balls.InnerInside;
      balls.LargestInnerInside = std::max(balls.LargestInnerInside, ball.Radius);
    }
  }
  std::printf("%s, sparse points %s: outer balls %zu, inner balls inside %zu (largest radius "
              "%.3f), %zu points left out\n",
    points.size() > SphereSamples ? "with outliers" : "clean",
    leaveOut ? "left out" : "triangulated",
    balls.Outer,
    balls.InnerInside,
    balls.LargestInnerInside,
    balls.LeftOut);
  if (keep)
  {
    *keep = std::move(result);
  }
  return balls;
}
} // namespace

int main()
{
  std::mt19937_64 random(7);
  const std::vector<dmls::Vec3> sphere = NoisySphere(random);
  std::vector<dmls::Vec3> withOutliers = sphere;
  std::uniform_real_distribution<double> box(-1.1, 1.1);
  const std::size_t outliers = SphereSamples / 50;
  for (std::size_t i = 0; i < outliers; ++i)
  {
    withOutliers.push_back({ box(random), box(random), box(random) });
  }

  const Balls clean = Classify(sphere, true, nullptr);
  dmls::Classification classification;
  const Balls left = Classify(withOutliers, true, &classification);
  const Balls triangulated = Classify(withOutliers, false, nullptr);

  // Measured: outer balls 17,440 clean, 17,417 with the outliers left out,
  // 3,798 with them triangulated; inner balls inside 35,910 / 34,697 /
  // 22,734, the largest 0.98 / 0.94 / 0.34 (the sphere's radius is 1); 340
  // of the 400 outliers left out, all of those farther than 0.1 from it.
  Check(clean.LeftOut == 0, "clean sphere: no point is sparse", double(clean.LeftOut), 0.0);
  Check(left.Outer >= 0.8 * clean.Outer,
    "outliers left out: outer balls / the clean sphere's",
    double(left.Outer) / double(clean.Outer),
    0.8);
  Check(left.InnerInside >= 0.9 * clean.InnerInside,
    "outliers left out: inner balls inside / the clean sphere's",
    double(left.InnerInside) / double(clean.InnerInside),
    0.9);
  Check(left.LargestInnerInside >= 0.8,
    "outliers left out: the largest inner ball inside",
    left.LargestInnerInside,
    0.8);
  std::printf(
    "(triangulated: outer balls %.3f and inner balls inside %.3f of the clean sphere's)\n",
    double(triangulated.Outer) / double(clean.Outer),
    double(triangulated.InnerInside) / double(clean.InnerInside));

  // Only outliers are left out, and most of those away from the sphere; they
  // lie on no ball.
  std::size_t sphereLeftOut = 0, farOutliers = 0, farLeftOut = 0, onABall = 0;
  std::vector<std::uint8_t> touched(withOutliers.size(), 0);
  for (const dmls::DelaunayBall& ball : classification.Balls)
  {
    for (std::uint32_t v : ball.Vertices)
    {
      touched[v] = 1;
    }
  }
  std::vector<double> spacings = classification.MeanNeighborDistance;
  const double sparseSpacing =
    dmls::ClassifierParameters().OutlierSpacingFactor * dmls::Median(spacings);
  std::size_t sparseCount = 0;
  for (std::size_t i = 0; i < withOutliers.size(); ++i)
  {
    const bool sparse = classification.MeanNeighborDistance[i] > sparseSpacing;
    sparseCount += sparse ? 1 : 0;
    sphereLeftOut += i < SphereSamples && sparse ? 1 : 0;
    onABall += sparse && touched[i] ? 1 : 0;
    if (i >= SphereSamples && std::abs(dmls::Norm(withOutliers[i]) - 1.0) > 0.1)
    {
      ++farOutliers;
      farLeftOut += sparse ? 1 : 0;
    }
  }
  Check(left.LeftOut == sparseCount,
    "the points left out are the sparse ones (their count)",
    double(left.LeftOut),
    double(sparseCount));
  Check(sphereLeftOut == 0, "no sphere sample is left out", double(sphereLeftOut), 0.0);
  Check(farLeftOut >= 0.9 * farOutliers,
    "outliers farther than 0.1 from the sphere left out",
    double(farLeftOut) / double(farOutliers),
    0.9);
  Check(onABall == 0, "a point left out lies on no ball", double(onABall), 0.0);

  // The spacing measured beforehand (what the pipeline does to run the noise
  // estimate beside the insertion) gives the same balls; one of the wrong
  // size is refused.
  const dmls::ClassifierParameters defaults;
  const dmls::Classification given = dmls::ClassifyBigBalls(withOutliers,
    dmls::MeanNeighborDistances(withOutliers, defaults.KNeighbors, defaults.Threads),
    defaults);
  const auto sameBalls = [](const dmls::Classification& a, const dmls::Classification& b)
  {
    if (a.Balls.size() != b.Balls.size() || a.LeftOutCount != b.LeftOutCount ||
      a.MeanNeighborDistance != b.MeanNeighborDistance)
    {
      return false;
    }
    for (std::size_t i = 0; i < a.Balls.size(); ++i)
    {
      if (a.Balls[i].Label != b.Balls[i].Label || a.Balls[i].Vertices != b.Balls[i].Vertices)
      {
        return false;
      }
    }
    return true;
  };
  coretest::Expect(sameBalls(given, classification),
    "the spacing given beforehand: the same spacing, points left out and labelled balls");
  bool refused = false;
  try
  {
    dmls::ClassifyBigBalls(withOutliers, std::vector<double>(SphereSamples, 0.01), defaults);
  }
  catch (const dmls::InvalidParameterError& error)
  {
    refused = std::string(error.what()).find("20000 values for 20400 points") != std::string::npos;
  }
  coretest::Expect(refused, "a given spacing with fewer values than points is refused");

  // A plane and one point far above it: without that point the rest is flat,
  // which the warning says, and nothing is classified.
  std::vector<dmls::Vec3> plane;
  for (int i = 0; i < 10; ++i)
  {
    for (int j = 0; j < 10; ++j)
    {
      plane.push_back({ 0.1 * i, 0.1 * j, 0.0 });
    }
  }
  plane.push_back({ 0.5, 0.5, 3.0 });
  const dmls::Classification flat = dmls::ClassifyBigBalls(plane, dmls::ClassifierParameters());
  const bool warned = std::any_of(flat.Warnings.begin(),
    flat.Warnings.end(),
    [](const std::string& w)
    { return w.find("once the sparse points (1) are left out") != w.npos; });
  std::printf("plane + one point above: %s\n",
    flat.Warnings.empty() ? "no warning" : flat.Warnings[0].c_str());
  coretest::Expect(!flat.Valid && flat.LeftOutCount == 1 && warned,
    "plane + one point above: left out, flat rest reported, nothing classified");
  return coretest::Finish();
}
