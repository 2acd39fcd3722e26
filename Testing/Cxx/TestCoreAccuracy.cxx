// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
// Accuracy of the whole method on real closed models (distance to the true
// mesh), against a k-NN MLS with the same fitting code, and determinism
// across thread counts. Tolerances are the measured levels plus a margin.
#include "BenchmarkCases.h"
#include "CoreTestChecks.h"

#include "dmlsBigBallClassifier.h"
#include "dmlsPipeline.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace
{
using coretest::Check;

/** That `with` is at most `factor` times `without` (a change's gain, relative to its absence). */
void CheckRelative(double with, double without, double factor, const std::string& what)
{
  Check(with <= factor * without, what, with / std::max(1e-9, without), factor);
}

struct Measure
{
  double Ratio = 0, UniformSurviving = 0, ClusteredSurviving = 0, TrueLost = 0;
  /** Share of the fitted normals pointing into the true solid (more than 90 degrees off). */
  double Inward = 0;
};

Measure Evaluate(const dmlsbench::GroundTruth& truth,
  const dmlsbench::NoisyCase& c,
  const std::vector<dmls::Vec3>& output,
  const std::vector<std::uint8_t>& kind)
{
  std::vector<dmls::Vec3> inliers;
  std::size_t injectedUniform = 0, injectedClustered = 0;
  for (std::size_t i = 0; i < c.Points.size(); ++i)
  {
    if (c.Kind[i] == 0)
      inliers.push_back(c.Points[i]);
    injectedUniform += c.Kind[i] == 1;
    injectedClustered += c.Kind[i] == 2;
  }
  std::size_t leftUniform = 0, leftClustered = 0, keptInliers = 0;
  for (auto k : kind)
  {
    leftUniform += k == 1;
    leftClustered += k == 2;
    keptInliers += k == 0;
  }
  Measure m;
  m.Ratio = dmlsbench::Summarize(truth.Distances(output)).Rms /
    dmlsbench::Summarize(truth.Distances(inliers)).Rms;
  m.UniformSurviving = injectedUniform ? double(leftUniform) / injectedUniform : 0.0;
  m.ClusteredSurviving = injectedClustered ? double(leftClustered) / injectedClustered : 0.0;
  m.TrueLost = 1.0 - double(keptInliers) / inliers.size();
  return m;
}

/** A case of `samples` points with noise `noise` (share of the diagonal), no outliers. */
dmlsbench::CaseSpec Spec(std::size_t samples, double noise, std::uint64_t seed)
{
  dmlsbench::CaseSpec spec;
  spec.Samples = samples;
  spec.NoiseFraction = noise;
  spec.Seed = seed;
  return spec;
}

/** The benchmark's outliers added: 2 % uniform in the enlarged box, 1 % clustered off one region.
 */
dmlsbench::CaseSpec WithOutliers(dmlsbench::CaseSpec spec)
{
  spec.UniformOutliers = 0.02;
  spec.ClusteredOutliers = 0.01;
  return spec;
}

/** The defaults on `threads` threads, with the two options the tests switch. */
dmls::PipelineParameters Parameters(int threads,
  bool removeFloating = false,
  bool keepMargin = true)
{
  dmls::PipelineParameters parameters;
  parameters.Classifier.Threads = parameters.Cocone.Threads = parameters.Mls.Threads = threads;
  parameters.Mls.RemoveFloatingPoints = removeFloating;
  if (!keepMargin)
    parameters.Mls.KeepNoiseWidths = 0.0;
  return parameters;
}

/** The defaults (threads from the machine) with one MLS setting changed. */
dmls::PipelineParameters WithMls(double dmls::MlsParameters::*setting, double value)
{
  dmls::PipelineParameters parameters = Parameters(0);
  parameters.Mls.*setting = value;
  return parameters;
}

/** The defaults (threads from the machine) with one preliminary-surface setting changed. */
dmls::PipelineParameters WithCocone(double dmls::CoconeParameters::*setting, double value)
{
  dmls::PipelineParameters parameters = Parameters(0);
  parameters.Cocone.*setting = value;
  return parameters;
}

/** One line comparing a run with an option against one without it. */
void PrintComparison(const std::string& what, const Measure& with, const Measure& without)
{
  std::printf("%s, with / without: uniform surviving %.3f / %.3f, clustered surviving %.3f / "
              "%.3f, true points lost %.4f / %.4f, ratio %.3f / %.3f\n",
    what.c_str(),
    with.UniformSurviving,
    without.UniformSurviving,
    with.ClusteredSurviving,
    without.ClusteredSurviving,
    with.TrueLost,
    without.TrueLost,
    with.Ratio,
    without.Ratio);
}

Measure RunDelaunayMLS(const dmlsbench::GroundTruth& truth,
  const dmlsbench::NoisyCase& c,
  const dmls::PipelineParameters& parameters,
  std::vector<dmls::Vec3>* positions = nullptr)
{
  std::vector<double> xyz;
  for (const auto& p : c.Points)
    xyz.insert(xyz.end(), p.begin(), p.end());
  const dmls::SmoothingResult r = dmls::SmoothPointCloud(xyz.data(), c.Points.size(), parameters);
  std::vector<dmls::Vec3> output, normals;
  std::vector<std::uint8_t> kind;
  for (std::size_t i = 0; i < c.Points.size(); ++i)
  {
    const auto u = r.Cloud.InputToUnique[i];
    if (u >= 0 && r.Smoothed.Kept[u])
    {
      output.push_back(r.Cloud.ToInputFrame(r.Smoothed.Positions[u]));
      normals.push_back(r.Smoothed.Normals[u]);
      kind.push_back(c.Kind[i]);
    }
  }
  if (positions)
    *positions = output;
  Measure m = Evaluate(truth, c, output, kind);
  const std::vector<dmls::Vec3> truthNormals = truth.OutwardNormals(output);
  std::size_t inward = 0, fitted = 0;
  for (std::size_t i = 0; i < output.size(); ++i)
  {
    if (kind[i] == 0 && dmls::Dot(normals[i], normals[i]) > 0.5)
    {
      ++fitted;
      inward += dmls::Dot(normals[i], truthNormals[i]) < 0.0;
    }
  }
  m.Inward = fitted ? double(inward) / fitted : 1.0;
  return m;
}

/** The measures of a 1-thread run, and whether 2 threads give the same output. */
std::pair<Measure, bool> RunOnOneAndTwoThreads(const dmlsbench::GroundTruth& truth,
  const dmlsbench::NoisyCase& c,
  bool removeFloating = false)
{
  std::vector<dmls::Vec3> oneThread, twoThreads;
  const Measure m = RunDelaunayMLS(truth, c, Parameters(1, removeFloating), &oneThread);
  RunDelaunayMLS(truth, c, Parameters(2, removeFloating), &twoThreads);
  return { m, oneThread == twoThreads };
}

double KnnRatio(const dmlsbench::GroundTruth& truth, const dmlsbench::NoisyCase& c, int k)
{
  std::vector<double> xyz;
  for (const auto& p : c.Points)
    xyz.insert(xyz.end(), p.begin(), p.end());
  const dmls::PreparedCloud cloud = dmls::PrepareCloud(xyz.data(), c.Points.size());
  dmls::MlsParameters parameters;
  parameters.Passes = 1;
  const dmls::MlsResult r = dmls::SmoothWithNearestNeighbors(cloud.Points, k, parameters);
  std::vector<dmls::Vec3> output;
  for (std::size_t i = 0; i < c.Points.size(); ++i)
    output.push_back(cloud.ToInputFrame(r.Positions[cloud.InputToUnique[i]]));
  return Evaluate(truth, c, output, c.Kind).Ratio;
}
/** 99th percentile of the distances to the truth of the points whose nearest true point lies
 * where the solid is thinner than `thin`. */
double ThinP99(const dmlsbench::GroundTruth& truth,
  const std::vector<dmls::Vec3>& points,
  double thin)
{
  std::vector<dmls::Vec3> closest;
  const std::vector<double> distances = truth.Distances(points, 0, &closest);
  const std::vector<double> thickness =
    truth.Thickness(closest, truth.OutwardNormals(closest), thin);
  std::vector<double> inThin;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (thickness[i] < thin)
      inThin.push_back(distances[i]);
  if (inThin.empty())
    return 0.0;
  const std::size_t at = (inThin.size() - 1) * 99 / 100;
  std::nth_element(inThin.begin(), inThin.begin() + at, inThin.end());
  return inThin[at];
}

/** Upper limits for one case with outliers, run with the defaults. */
struct ClusteredLimits
{
  double Surviving, Ratio, TrueLost;
};

/** The defaults on `model` with 2 % uniform + 1 % clustered outliers, checked against `limits`. */
void CheckClusteredCase(const std::string& folder,
  const std::string& model,
  const dmlsbench::CaseSpec& spec,
  const ClusteredLimits& limits)
{
  const dmlsbench::GroundTruth truth(folder + "/" + model + ".off");
  const dmlsbench::NoisyCase noisy = truth.Make(WithOutliers(spec));
  const Measure m = RunDelaunayMLS(truth, noisy, Parameters(0));
  char name[96];
  std::snprintf(name,
    sizeof(name),
    "%s %zuK sigma %g %%",
    model.c_str(),
    spec.Samples / 1000,
    100.0 * spec.NoiseFraction);
  std::printf("%s, clustered outliers: surviving %.3f, ratio %.3f, true points lost %.4f\n",
    name,
    m.ClusteredSurviving,
    m.Ratio,
    m.TrueLost);
  const std::string prefix(name);
  Check(m.ClusteredSurviving <= limits.Surviving,
    prefix + ": clustered surviving",
    m.ClusteredSurviving,
    limits.Surviving);
  Check(m.Ratio <= limits.Ratio, prefix + ": RMS ratio", m.Ratio, limits.Ratio);
  Check(m.TrueLost <= limits.TrueLost, prefix + ": true points lost", m.TrueLost, limits.TrueLost);
}

/** The side labelling with outliers in open space (elephant and armadillo, 15K). */
void CheckInwardNormals(const std::string& folder)
{
  // Outliers in open space, each taken for a sample with two sides, once
  // turned the side labelling inside out. Measured (15K, 2 % uniform outliers),
  // share of the normals pointing inward at sigma 0.25 % / 1 %: elephant
  // 0.2 % / 14 % (1.0 % / 82 % before), armadillo 1.0 % / 6.0 % (97 % / 92 %).
  for (const std::string model : { "elephant", "armadillo" })
  {
    const dmlsbench::GroundTruth truth(folder + "/" + model + ".off");
    for (const auto& [noise, limit] : { std::pair(0.0025, 0.03), std::pair(0.01, 0.2) })
    {
      dmlsbench::CaseSpec spec = Spec(15000, noise, 3);
      spec.UniformOutliers = 0.02;
      const Measure o = RunDelaunayMLS(truth, truth.Make(spec), Parameters(0));
      Check(o.Inward <= limit,
        model + (noise < 0.005 ? ", sigma 0.25 %" : ", sigma 1 %") +
          ": uniform outliers, normals inward",
        o.Inward,
        limit);
    }
  }
}

/** The defaults, and what each outlier test brings, on one model (15K). */
void CheckModel(const std::string& folder, const std::string& model)
{
  const dmlsbench::GroundTruth truth(folder + "/" + model + ".off");
  dmlsbench::CaseSpec spec = Spec(15000, 0.005, 3);
  const dmlsbench::NoisyCase clean = truth.Make(spec);
  const auto [m, sameForThreads] = RunOnOneAndTwoThreads(truth, clean);
  // Measured at 15K points: 0.395 / 0.376 (triceratops / bunny00; 0.402 / 0.383 with every
  // point projected onto its fit, 0.395 / 0.406 without the wide fits, which triceratops's
  // raised floor keeps off, 0.440 / 0.418 with the floor fixed at 20 points and no wide fits,
  // 0.49-0.50 before ball spreads had a floor); k-NN MLS at its best k (40): 0.427 / 0.431.
  Check(m.Ratio <= 0.5, model + ": noise only, RMS ratio", m.Ratio, 0.5);
  Check(m.TrueLost <= 0.005, model + ": noise only, true points lost", m.TrueLost, 0.005);
  // Measured: 3.1 % (triceratops), 1.2 % (bunny00) of the normals point inward.
  Check(m.Inward <= 0.045, model + ": noise only, normals pointing inward", m.Inward, 0.045);
  double bestKnn = 1e9;
  for (int k : { 10, 20, 40 })
    bestKnn = std::min(bestKnn, KnnRatio(truth, clean, k));
  // Measured: 0.93x and 0.87x of the best k-NN MLS (1.03x and 0.97x with the floor fixed).
  Check(
    m.Ratio < bestKnn, model + ": ratio below the best k-NN MLS (k=10,20,40)", m.Ratio, bestKnn);
  Check(sameForThreads, model + ": 1 and 2 threads give identical output", sameForThreads, 1);
  // The spread floor raised with the local noise (here about a spacing thick:
  // 30-32 points), against the fixed floor of 20, both without the wide fits
  // (which the fixed floor would call). Measured: 0.90x / 0.97x.
  dmls::PipelineParameters narrowOnly = WithMls(&dmls::MlsParameters::WideFitNoiseWidths, 0.0);
  const Measure raisedFloor = RunDelaunayMLS(truth, clean, narrowOnly);
  narrowOnly.Mls.SpreadFloorNoiseFactor = 0.0;
  const Measure fixedFloor = RunDelaunayMLS(truth, clean, narrowOnly);
  PrintComparison(
    model + ": noise only, spread floor raised with the noise", raisedFloor, fixedFloor);
  CheckRelative(
    raisedFloor.Ratio, fixedFloor.Ratio, 0.99, model + ": noise only, ratio, raised / fixed floor");

  // Detail kept where the offsets of a point's neighbours vary more than noise
  // does (here the noise is about a spacing thick, under the 1.3 spacings that
  // switch it on). Measured: 0.983x / 0.981x.
  const Measure flattened =
    RunDelaunayMLS(truth, clean, WithMls(&dmls::MlsParameters::DetailVarianceRatio, 0.0));
  PrintComparison(model + ": noise only, detail kept / all projected", m, flattened);
  CheckRelative(
    m.Ratio, flattened.Ratio, 0.995, model + ": noise only, ratio, detail kept / all projected");

  // Wide fits where the noise is thin (sigma = 0.25 %, about half a spacing:
  // the floor stays at 20 points, the wide fits take 32). Measured: 0.92x / 0.91x
  // (triceratops 0.422 against 0.457, bunny00 0.396 against 0.437).
  spec.NoiseFraction = 0.0025;
  const dmlsbench::NoisyCase thin = truth.Make(spec);
  const Measure wide = RunDelaunayMLS(truth, thin, Parameters(0));
  const Measure narrow =
    RunDelaunayMLS(truth, thin, WithMls(&dmls::MlsParameters::WideFitNoiseWidths, 0.0));
  PrintComparison(model + ": sigma 0.25 %, wide fits / narrow only", wide, narrow);
  CheckRelative(
    wide.Ratio, narrow.Ratio, 0.97, model + ": sigma 0.25 %, ratio, wide fits / narrow only");
  Check(wide.TrueLost == narrow.TrueLost,
    model + ": sigma 0.25 %, the wide fits remove nothing",
    wide.TrueLost,
    narrow.TrueLost);
  spec.NoiseFraction = 0.005;

  // Orientation where the noisy band is thicker than the spacing (sigma = 1 %).
  // Measured: 8.2 % and 3.5 % inward (per-point inside directions alone: 19 % and 35 %).
  spec.NoiseFraction = 0.01;
  const Measure rough = RunDelaunayMLS(truth, truth.Make(spec), Parameters(0));
  Check(rough.Inward <= 0.12, model + ": sigma 1 %, normals pointing inward", rough.Inward, 0.12);
  // The noise is 1.64 / 1.33 spacings thick here (over 1.3): every point lands on its fit.
  const Measure roughFlattened = RunDelaunayMLS(
    truth, truth.Make(spec), WithMls(&dmls::MlsParameters::DetailVarianceRatio, 0.0));
  Check(rough.Ratio == roughFlattened.Ratio,
    model + ": sigma 1 %, ratio the same without the detail step",
    rough.Ratio,
    roughFlattened.Ratio);
  // The floor is raised to its limit there: no wide fits.
  const Measure roughNarrow =
    RunDelaunayMLS(truth, truth.Make(spec), WithMls(&dmls::MlsParameters::WideFitNoiseWidths, 0.0));
  Check(rough.Ratio == roughNarrow.Ratio,
    model + ": sigma 1 %, ratio the same without the wide fits",
    rough.Ratio,
    roughNarrow.Ratio);
  spec.NoiseFraction = 0.005;

  spec.UniformOutliers = 0.02;
  const dmlsbench::NoisyCase outliers = truth.Make(spec);
  const Measure o = RunDelaunayMLS(truth, outliers, Parameters(0));
  // Measured (15K points): ratio 0.44 / 0.42, 19 % / 17 % of uniform outliers survive
  // (most projected onto the surface; 25 % / 23 % without the move test), no true
  // point lost.
  Check(o.Ratio <= 0.58, model + ": 2 % uniform outliers, RMS ratio", o.Ratio, 0.58);
  Check(o.UniformSurviving <= 0.4,
    model + ": 2 % uniform outliers, surviving",
    o.UniformSurviving,
    0.4);
  Check(o.TrueLost <= 0.005, model + ": 2 % uniform outliers, true points lost", o.TrueLost, 0.005);
  // Measured: 3.7 % / 0.7 % (4.3 % / 1.2 % before the polar pairs skipped outliers).
  Check(o.Inward <= 0.05, model + ": 2 % uniform outliers, normals inward", o.Inward, 0.05);
  // The isolated-move test: a scattered outlier a few noise widths out, under
  // the move test's limit, that is sparser than every point of its spread.
  const Measure notIsolated =
    RunDelaunayMLS(truth, outliers, WithMls(&dmls::MlsParameters::IsolatedMoveNoiseWidths, 0.0));
  PrintComparison(model + ": uniform outliers, isolated-move test", o, notIsolated);
  // Measured: 0.91x / 0.77x (triceratops / bunny00), true points lost 0.03 /
  // 0.02 % more.
  CheckRelative(o.UniformSurviving,
    notIsolated.UniformSurviving,
    0.95,
    model + ": uniform surviving, isolated-move test / without");
  Check(o.TrueLost <= notIsolated.TrueLost + 0.001,
    model + ": uniform outliers, true points lost, isolated-move test - without",
    o.TrueLost - notIsolated.TrueLost,
    0.001);
  // Without the move test as well: the outliers it drops lie past 4 noise
  // widths of the fitted surface, where samples do not.
  dmls::PipelineParameters neither = WithMls(&dmls::MlsParameters::MaximumMoveNoiseWidths, 0.0);
  neither.Mls.IsolatedMoveNoiseWidths = 0.0;
  const Measure u = RunDelaunayMLS(truth, outliers, neither);
  PrintComparison(model + ": uniform outliers, move test (no isolated-move test)", notIsolated, u);
  // Measured: 0.68x / 0.76x (triceratops / bunny00).
  CheckRelative(notIsolated.UniformSurviving,
    u.UniformSurviving,
    0.88,
    model + ": uniform surviving, move test / without");

  // A clustered group pushed 5-10 sigma off one region is a second sheet:
  // without the sparse-layer test it reaches the preliminary surface, and
  // the test leaves it out. The layer probe behind the points catches much of
  // the same group, so the two are compared with the probe off: ratio 0.574 /
  // 0.603 without the test, 0.476 / 0.428 with it (37 % / 38 % and 14 % / 3 %
  // surviving, 0.07 % / 0.04 % of the true points lost); with the probe 0.443
  // / 0.445 and 0.435 / 0.423 (12 % / 6 % and 7 % / 2 %). On its own the
  // residual test at 1.1 drops the group's thickest parts (0.503 / 0.501,
  // 13 % / 13 %).
  // RemoveFloatingPoints drops most of it. Measured (15K): ratio 0.45 / 0.42,
  // clustered surviving 7 % / 2 %, true points lost 1.4 % / 0.7 %
  // (triceratops / bunny00).
  spec.ClusteredOutliers = 0.01;
  const dmlsbench::NoisyCase clustered = truth.Make(spec);
  const Measure kept = RunDelaunayMLS(truth, clustered, Parameters(0));
  const auto [f, floatingSameForThreads] = RunOnOneAndTwoThreads(truth, clustered, true);
  dmls::PipelineParameters noProbe = Parameters(0);
  noProbe.Mls.LayerProbeVotes = 0;
  dmls::PipelineParameters noProbeNoLayer = noProbe;
  noProbeNoLayer.Cocone.SparseLayerFactor = 0.0;
  const Measure layerAlone = RunDelaunayMLS(truth, clustered, noProbe);
  const Measure neitherLayerTest = RunDelaunayMLS(truth, clustered, noProbeNoLayer);
  PrintComparison(model + ": clustered outliers, sparse-layer test (no layer probe)",
    layerAlone,
    neitherLayerTest);
  CheckRelative(layerAlone.ClusteredSurviving,
    neitherLayerTest.ClusteredSurviving,
    0.7,
    model + ": clustered surviving, sparse-layer test / without");
  CheckRelative(layerAlone.Ratio,
    neitherLayerTest.Ratio,
    0.95,
    model + ": clustered, RMS ratio, sparse-layer test / without");
  const Measure noLayer =
    RunDelaunayMLS(truth, clustered, WithCocone(&dmls::CoconeParameters::SparseLayerFactor, 0.0));
  PrintComparison(model + ": clustered outliers, sparse-layer test", kept, noLayer);
  Check(kept.TrueLost <= 0.005,
    model + ": clustered, sparse-layer test, true points lost",
    kept.TrueLost,
    0.005);
  // The move test's second half, the height over the tangent planes of the
  // three nearest surface vertices, drops the group's points that fit a
  // sheet of their own and hardly move.
  const Measure unmoved =
    RunDelaunayMLS(truth, clustered, WithMls(&dmls::MlsParameters::MaximumMoveNoiseWidths, 0.0));
  PrintComparison(model + ": clustered outliers, move test", kept, unmoved);
  // Measured: 0.12x / 0.08x (triceratops / bunny00; at 0 the over-surface
  // test, which shares the limit, is off too); the move of a point's own fit
  // alone left 0.98x / 0.86x.
  CheckRelative(kept.ClusteredSurviving,
    unmoved.ClusteredSurviving,
    0.95,
    model + ": clustered surviving, move test / without");
  dmls::PipelineParameters residualAlone =
    WithMls(&dmls::MlsParameters::MaximumResidualNoiseWidths, 1.1);
  residualAlone.Cocone.SparseLayerFactor = 0.0;
  const Measure r = RunDelaunayMLS(truth, clustered, residualAlone);
  PrintComparison(
    model + ": clustered outliers, residual test at 1.1 (no sparse-layer test)", r, noLayer);
  // Measured: 0.95x / 0.92x (triceratops / bunny00; 0.87x / 0.83x with the
  // spread floor fixed at 20, whose smaller spreads leave the group's fits
  // rougher).
  CheckRelative(r.ClusteredSurviving,
    noLayer.ClusteredSurviving,
    0.97,
    model + ": clustered surviving, residual test / without");
  Check(
    r.TrueLost <= 0.005, model + ": clustered, residual test, true points lost", r.TrueLost, 0.005);
  // The over-surface test drops the group's points that its own surface
  // vertices shelter from the move test: those vertices are few, the true
  // ones under the group many, and these see it outside their planes.
  dmls::PipelineParameters noOverSurface = Parameters(0);
  noOverSurface.Mls.OverSurfaceVotes = 0;
  const Measure under = RunDelaunayMLS(truth, clustered, noOverSurface);
  PrintComparison(model + ": clustered outliers, over-surface test", kept, under);
  // Measured (15K): clustered surviving 8.0 % / 2.7 % against 24 % / 22 %
  // without (0.33x / 0.12x; 45 % / 32 % without, 0.18x / 0.10x, before the
  // layer probe looked along the surface vertices' normals too, which now
  // takes part of what this test takes; 0.26x / 0.29x with the smoothed
  // heights alone, 4 local noise widths and 5 votes), ratio 0.458 / 0.439
  // against 0.521 / 0.525, no true point lost (triceratops / bunny00).
  CheckRelative(kept.ClusteredSurviving,
    under.ClusteredSurviving,
    0.45,
    model + ": clustered surviving, over-surface test / without");
  CheckRelative(
    kept.Ratio, under.Ratio, 0.95, model + ": clustered, RMS ratio, over-surface / without");
  // Measured (15K): ratio 0.417 / 0.417 against the defaults' 0.459 / 0.426.
  Check(f.Ratio <= kept.Ratio,
    model + ": clustered, RemoveFloatingPoints ratio <= the defaults'",
    f.Ratio,
    kept.Ratio);
  Check(f.ClusteredSurviving <= 0.45,
    model + ": clustered, RemoveFloatingPoints clustered surviving",
    f.ClusteredSurviving,
    0.45);
  Check(f.TrueLost <= 0.02,
    model + ": clustered, RemoveFloatingPoints true points lost",
    f.TrueLost,
    0.02);
  Check(floatingSameForThreads,
    model + ": RemoveFloatingPoints, 1 and 2 threads identical",
    floatingSameForThreads,
    1);
}

/** Larger clouds and single cases: threads, thick noise, the layer probe, thin parts. */
void CheckLargerClouds(const std::string& folder)
{
  {
    // A larger cloud, with every parallel stage split into many chunks: the
    // output must still not depend on the thread count. (The parallel
    // Delaunay insertion, used from cgal::ParallelInsertionFrom points on, is
    // compared with the sequential one in core.search.)
    const dmlsbench::GroundTruth truth(folder + "/bunny00.off");
    dmlsbench::CaseSpec spec = Spec(30000, 0.005, 5);
    spec.UniformOutliers = 0.02;
    const dmlsbench::NoisyCase large = truth.Make(spec);
    const auto [m, sameForThreads] = RunOnOneAndTwoThreads(truth, large);
    Check(sameForThreads, "bunny00 30K: 1 and 2 threads give identical output", sameForThreads, 1);
    // The manifold preliminary surface (and the final surface, which is always
    // manifold) is chosen greedily among Cocone's candidates; the choice must
    // not follow the triangulation's storage order.
    auto manifoldSurface = [&large](int threads)
    {
      std::vector<double> xyz;
      for (const auto& p : large.Points)
        xyz.insert(xyz.end(), p.begin(), p.end());
      dmls::PipelineParameters parameters = Parameters(threads);
      parameters.Cocone.Manifold = true;
      return dmls::SmoothPointCloud(xyz.data(), large.Points.size(), parameters).Surface.Triangles;
    };
    const auto manifoldOnOne = manifoldSurface(1);
    const bool sameManifold = !manifoldOnOne.empty() && manifoldOnOne == manifoldSurface(2);
    Check(
      sameManifold, "bunny00 30K: manifold surface identical on 1 and 2 threads", sameManifold, 1);
    // Measured: 0.38 with 2 % uniform outliers.
    Check(m.Ratio <= 0.5, "bunny00 30K with outliers: RMS ratio", m.Ratio, 0.5);
  }
  {
    // Noise thicker than the spacing (elephant, 60,000 points, sigma = 1 %,
    // about two spacings): the noise band's tails reach past the spread radius
    // of their surface vertex. The keep margin of a few estimated noise widths
    // holds them; the spread radius alone (the paper) loses them. Measured:
    // 0.13 % lost with the margin, 0.26 % without; ratio 0.429 / 0.426 (the
    // kept tails are the input's worst points; 0.11 % / 0.24 % and 0.451 /
    // 0.449 with the spread floor fixed at 20).
    const dmlsbench::GroundTruth truth(folder + "/elephant.off");
    dmlsbench::CaseSpec spec = Spec(60000, 0.01, 3);
    const dmlsbench::NoisyCase thick = truth.Make(spec);
    // The over-surface test, the layer probe and the isolated-move test are
    // off in both: they remove tails of their own here.
    dmls::PipelineParameters withMargin = Parameters(0),
                             withoutMargin = Parameters(0, false, false);
    withMargin.Mls.OverSurfaceVotes = withoutMargin.Mls.OverSurfaceVotes = 0;
    withMargin.Mls.LayerProbeVotes = withoutMargin.Mls.LayerProbeVotes = 0;
    withMargin.Mls.IsolatedMoveNoiseWidths = withoutMargin.Mls.IsolatedMoveNoiseWidths = 0.0;
    const Measure margin = RunDelaunayMLS(truth, thick, withMargin);
    const Measure bare = RunDelaunayMLS(truth, thick, withoutMargin);
    const Measure defaults = RunDelaunayMLS(truth, thick, Parameters(0));
    std::printf("elephant 60K, sigma 1 %%, defaults: true points lost %.4f, ratio %.3f\n",
      defaults.TrueLost,
      defaults.Ratio);
    // Measured: 0.24 % (0.26 % with the spread floor fixed at 20, 0.46 %
    // before the sparse-layer test read the whole cloud's spacing).
    Check(defaults.TrueLost <= 0.006,
      "elephant 60K sigma 1 %: true points lost, defaults",
      defaults.TrueLost,
      0.006);
    std::printf("elephant 60K, sigma 1 %%: true points lost %.4f with the keep margin, %.4f "
                "without; ratio %.3f / %.3f\n",
      margin.TrueLost,
      bare.TrueLost,
      margin.Ratio,
      bare.Ratio);
    Check(
      margin.TrueLost <= 0.004, "elephant 60K sigma 1 %: true points lost", margin.TrueLost, 0.004);
    CheckRelative(margin.TrueLost,
      bare.TrueLost,
      0.6,
      "elephant 60K sigma 1 %: lost with the margin / without");
    Check(margin.Ratio <= 0.55, "elephant 60K sigma 1 %: RMS ratio", margin.Ratio, 0.55);
  }
  {
    // A clustered group where the points are dense against the noise
    // (fandisk, 20K points at sigma = 1 %: the noise 1.5 spacings thick, as at
    // 100K and 0.5 %) becomes a sheet of the preliminary surface, and its
    // points have only its own vertices nearest: the over-surface test cannot
    // see it. The layer probe finds the denser sheet under it along their
    // normals.
    const dmlsbench::GroundTruth truth(folder + "/fandisk.off");
    const dmlsbench::NoisyCase dense = truth.Make(WithOutliers(Spec(20000, 0.01, 1)));
    const Measure probed = RunDelaunayMLS(truth, dense, Parameters(0));
    dmls::PipelineParameters noProbe = Parameters(0);
    noProbe.Mls.LayerProbeVotes = 0;
    const Measure unprobed = RunDelaunayMLS(truth, dense, noProbe);
    PrintComparison("fandisk 20K sigma 1 %: clustered outliers, layer probe", probed, unprobed);
    CheckRelative(probed.ClusteredSurviving,
      unprobed.ClusteredSurviving,
      0.75,
      "fandisk 20K sigma 1 %: clustered surviving, layer probe / without");
    CheckRelative(
      probed.Ratio, unprobed.Ratio, 0.9, "fandisk 20K sigma 1 %: RMS ratio, layer probe / without");
    Check(probed.TrueLost <= 0.003,
      "fandisk 20K sigma 1 %: layer probe, true points lost",
      probed.TrueLost,
      0.003);
  }
  {
    // Where the group is thick against its spreads (triceratops, 20K points
    // at sigma = 1 %), its points' fitted normals tilt away from the sheet
    // beneath, and a probe along them misses it; the surface vertices beneath
    // look along their own normals. Measured: clustered surviving 3.0 %,
    // ratio 0.422, true points lost 0.06 % (when written 4.0 %, 0.446 and
    // 0.04 %; with the probe along the points' normals alone 20 % and 0.532).
    CheckClusteredCase(folder, "triceratops", Spec(20000, 0.01, 1), { 0.08, 0.48, 0.003 });
  }
  {
    // The group's fits pull its points toward the surface beneath, out of the
    // over-surface test's reach (bunny00, 100K points at sigma = 0.5 %); the
    // probe behind the points finds the sheet they float over, turned their
    // way. Measured: clustered surviving 30.2 %, ratio 0.415, true points
    // lost 0.12 % (when written 31.7 %, 0.422 and 0.11 %; without the probe
    // behind 40.9 %, 0.482 and 0.10 %).
    CheckClusteredCase(folder, "bunny00", Spec(100000, 0.005, 1), { 0.36, 0.45, 0.003 });
  }
  {
    // At low noise the group's fits tilt it against the sheet beneath
    // (bunny00, 20K at sigma = 0.25 %): the probe behind the points takes
    // normals within 53 degrees of the point's, and where more of them turn
    // less its way it probes again along their mean. Measured: clustered
    // surviving 6.5 % (11.0 % without the second probe, 14.5 % within 37
    // degrees alone), ratio 0.441 (0.455, 0.464), true points lost 0.07 %.
    CheckClusteredCase(folder, "bunny00", Spec(20000, 0.0025, 1), { 0.09, 0.45, 0.003 });
  }
  {
    // Thin parts at low noise (bunny00's ears, sigma = 0.25 %, a third of the
    // spacing): where the solid is thinner than 4 spacings a spread reaches
    // the far face, which sits only 1.5-2x above the near face's highest
    // points. A split at a jump of under 2x that is wider than 0.75 noise
    // widths keeps the far face out. Measured: 99th-percentile error there
    // 0.74 of the noisy input's, 0.81 with the ratio-2 split alone, both
    // without the wide fits (0.83 / 0.96 when the split came in; the
    // benchmark's thin-part column, thin by its reference samples, read
    // 0.98 / 1.03 then); with the wide fits 0.77.
    const dmlsbench::GroundTruth truth(folder + "/bunny00.off");
    dmlsbench::CaseSpec spec = Spec(20000, 0.0025, 1);
    const dmlsbench::NoisyCase quiet = truth.Make(spec);
    const std::vector<double> spacing = dmls::MeanNeighborDistances(quiet.Points, 6, 0);
    double mean = 0.0;
    for (double d : spacing)
      mean += d / spacing.size();
    const double thin = 4.0 * mean;
    const double noisy = ThinP99(truth, quiet.Points, thin);
    // The split is compared without the wide fits, whose 32 nearest reach
    // farther across than the 20-point spreads it splits.
    auto smoothedThinP99 = [&](double sheetGapNoiseWidths, double wideFitNoiseWidths)
    {
      std::vector<dmls::Vec3> output;
      dmls::PipelineParameters parameters =
        WithMls(&dmls::MlsParameters::SheetGapNoiseWidths, sheetGapNoiseWidths);
      parameters.Mls.WideFitNoiseWidths = wideFitNoiseWidths;
      RunDelaunayMLS(truth, quiet, parameters, &output);
      return ThinP99(truth, output, thin);
    };
    const dmls::MlsParameters defaultMls;
    const double defaults =
      smoothedThinP99(defaultMls.SheetGapNoiseWidths, defaultMls.WideFitNoiseWidths);
    const double split = smoothedThinP99(defaultMls.SheetGapNoiseWidths, 0.0);
    const double ratioOnly = smoothedThinP99(0.0, 0.0);
    std::printf(
      "bunny00 20K sigma 0.25 %%: thin-part p99 / noisy p99: %.3f defaults, without the wide "
      "fits %.3f, and with the ratio split alone %.3f\n",
      defaults / noisy,
      split / noisy,
      ratioOnly / noisy);
    Check(
      defaults <= noisy, "bunny00 20K sigma 0.25 %: thin-part p99 / noisy", defaults / noisy, 1.0);
    CheckRelative(split,
      ratioOnly,
      0.93,
      "bunny00 20K sigma 0.25 %: thin-part p99, split / ratio split alone (no wide fits)");
  }
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: TestCoreAccuracy MESHDIR [inward|triceratops|bunny00|larger]\n");
    return 2;
  }
  // One part per ctest (core.accuracy.PART), so that each stays short under the
  // sanitizers and two run at once; no part: all of them.
  const std::string folder = argv[1];
  const std::string part = argc > 2 ? argv[2] : "";
  const bool all = part.empty();
  if (!all && part != "inward" && part != "triceratops" && part != "bunny00" && part != "larger")
  {
    std::fprintf(stderr, "unknown part: %s\n", part.c_str());
    return 2;
  }
  if (all || part == "inward")
  {
    CheckInwardNormals(folder);
  }
  for (const std::string model : { "triceratops", "bunny00" })
  {
    if (all || part == model)
    {
      CheckModel(folder, model);
    }
  }
  if (all || part == "larger")
  {
    CheckLargerClouds(folder);
  }
  return coretest::Finish();
}
