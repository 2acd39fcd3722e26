// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "FuzzCloudInput.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dmlsfuzz
{
namespace
{
void Raw(ByteReader& input, std::vector<double>& xyz, std::size_t count)
{
  for (std::size_t i = 0; i < 3 * count; ++i)
  {
    xyz.push_back(input.RawDouble());
  }
}

void Lattice(ByteReader& input, std::vector<double>& xyz)
{
  const double unit = std::ldexp(1.0, static_cast<int>(input.Byte() % 128) - 64);
  const double offset = std::ldexp(static_cast<double>(input.Signed()), input.Byte() % 64);
  // A small modulus makes many points coincide or share planes and spheres.
  const int modulus = 2 + input.Byte() % 30;
  const std::size_t count = std::min(MaximumFuzzPoints, input.Remaining() / 3);
  for (std::size_t i = 0; i < 3 * count; ++i)
  {
    xyz.push_back(offset + unit * (input.Signed() % modulus));
  }
}

void Shape(ByteReader& input, std::vector<double>& xyz)
{
  const std::uint8_t kind = input.Byte();
  const std::size_t count = 8 + input.Byte() % (MaximumFuzzPoints - 40);
  const double noise = std::ldexp(1.0, -(input.Byte() % 40)) / 128.0;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < count; ++i)
  {
    const double t = (i + 0.5) / count;
    double p[3];
    switch (kind % 3)
    {
      case 0: // sphere, Fibonacci spiral
      {
        const double z = 1.0 - 2.0 * t;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        p[0] = r * std::cos(golden * i);
        p[1] = r * std::sin(golden * i);
        p[2] = z;
        break;
      }
      case 1: // torus R = 1, r = 0.35
      {
        const double u = 2.0 * 3.14159265358979323846 * t;
        const double v = golden * i;
        p[0] = (1.0 + 0.35 * std::cos(v)) * std::cos(u);
        p[1] = (1.0 + 0.35 * std::cos(v)) * std::sin(u);
        p[2] = 0.35 * std::sin(v);
        break;
      }
      default: // two parallel sheets close together: thin features
      {
        p[0] = std::fmod(golden * i, 1.0);
        p[1] = t;
        p[2] = (i % 2) ? 0.02 : 0.0;
        break;
      }
    }
    for (double c : p)
    {
      xyz.push_back(c + noise * input.Signed());
    }
  }
  // Edits, four bytes each: what, which point, which other point, how much.
  const std::size_t n = count;
  while (input.Remaining() >= 4)
  {
    const std::uint8_t what = input.Byte();
    const std::size_t a = (input.Word() % n) * 3;
    const int amount = input.Signed();
    double* p = &xyz[a];
    switch (what % 8)
    {
      case 0: // a copy of another point, exact
      {
        const std::size_t b = (static_cast<std::size_t>(amount + 128) % n) * 3;
        if (xyz.size() < 3 * MaximumFuzzPoints)
        {
          xyz.insert(xyz.end(), { xyz[b], xyz[b + 1], xyz[b + 2] });
        }
        break;
      }
      case 1:
        p[amount & 1 ? 1 : 0] = std::numeric_limits<double>::quiet_NaN();
        break;
      case 2:
        p[2] = amount < 0 ? -std::numeric_limits<double>::infinity()
                          : std::numeric_limits<double>::infinity();
        break;
      case 3: // a far point
        p[amount & 3 ? 0 : 2] = std::ldexp(1.0, amount % 64);
        break;
      case 4: // the point moved by up to 1/2
        p[0] += amount / 256.0;
        break;
      case 5: // everything flattened onto z = 0 from here on
        for (std::size_t i = a; i < xyz.size(); i += 3)
        {
          xyz[i + 2] = 0.0;
        }
        break;
      case 6: // everything scaled and moved by a power of two
      {
        const double scale = std::ldexp(1.0, amount % 80);
        for (double& c : xyz)
        {
          c = c * scale + scale;
        }
        break;
      }
      default: // a point one unit in the last place from another
        p[1] = std::nextafter(p[1], amount > 0 ? 1e300 : -1e300);
        break;
    }
  }
}

void Few(ByteReader& input, std::vector<double>& xyz)
{
  const std::size_t count = 1 + input.Byte() % 12;
  Raw(input, xyz, std::min(count, input.Remaining() / 24));
  const std::size_t copies = xyz.empty() ? 0 : input.Byte() % 40;
  for (std::size_t i = 0; i < copies; ++i)
  {
    const std::size_t from = (input.Byte() % (xyz.size() / 3)) * 3;
    xyz.insert(xyz.end(), { xyz[from], xyz[from + 1], xyz[from + 2] });
  }
}
} // namespace

std::vector<double> MakeCoordinates(ByteReader& input)
{
  std::vector<double> xyz;
  switch (input.Byte() % 4)
  {
    case 0:
      Raw(input, xyz, std::min(MaximumFuzzPoints, input.Remaining() / 24));
      break;
    case 1:
      Lattice(input, xyz);
      break;
    case 2:
      Shape(input, xyz);
      break;
    default:
      Few(input, xyz);
      break;
  }
  return xyz;
}

dmls::PipelineParameters MakeParameters(ByteReader& input, int& secondThreads)
{
  const std::uint8_t a = input.Byte();
  const std::uint8_t b = input.Byte();
  const std::uint8_t c = input.Byte();
  dmls::PipelineParameters parameters;
  const int threads = (a & 128) ? 2 : 1;
  secondThreads = (c & 128) ? 3 - threads : 0;

  dmls::ClassifierParameters& classifier = parameters.Classifier;
  classifier.Labeling = (a & 1) ? dmls::LabelingMethod::Confidence : dmls::LabelingMethod::Walk;
  classifier.Rule = (b & 64) ? dmls::BigBallRule::AnyVertex : dmls::BigBallRule::AllVertices;
  classifier.TraverseSparseCells = (b & 128) == 0;
  classifier.LeaveOutSparsePoints = (b & 4) == 0;
  static const double rhos[] = { 1.5, 0.75, 3.0, 6.0 };
  static const int neighbours[] = { 5, 1, 2, 12 };
  classifier.Rho = rhos[c & 3];
  classifier.KNeighbors = neighbours[(c >> 2) & 3];
  classifier.Threads = threads;

  parameters.Side = (a & 2) ? dmls::SampleSide::Outer : dmls::SampleSide::Inner;

  dmls::CoconeParameters& cocone = parameters.Cocone;
  cocone.MaximumEdgeFactor = (c & 16) ? 2.0 : 0.0;
  cocone.SparseSampleFactor = (c & 32) ? 0.0 : 3.0;
  cocone.SparseLayerFactor = ((b ^ c) & 32) ? 0.0 : 1.5;
  cocone.EdgeSpacingFactor = (c & 32) ? 0.0 : 3.0;
  cocone.MinimumComponentFraction = (c & 64) ? 0.0 : 0.05;
  cocone.Manifold = ((a ^ c) & 4) != 0;
  cocone.MaximumHoleEdges = (b & 8) ? 0 : 8;
  cocone.Threads = threads;

  dmls::MlsParameters& mls = parameters.Mls;
  mls.Spread = (a & 4) ? dmls::SpreadMode::OneRing : dmls::SpreadMode::Ball;
  mls.Kernel = (a & 8) ? dmls::KernelShape::Gaussian : dmls::KernelShape::Box;
  mls.Keep =
    (a & 16) ? dmls::KeepRule::NearAnySurfaceVertex : dmls::KeepRule::NearNearestSurfaceVertex;
  mls.Center = (a & 32) ? dmls::SpreadCenter::AtSurfaceVertex : dmls::SpreadCenter::AtPoint;
  mls.DropOutliers = (a & 64) == 0;
  mls.PolynomialDegree = std::min(2, b & 3);
  mls.Passes = 1 + ((b >> 2) & 3) % 3;
  mls.ResidualThreshold = (b & 16) ? 3.0 : 0.0;
  mls.SameSideTolerance = (c & 2) ? 0.0 : 3.0;
  mls.SheetGapRatio = (c & 1) ? 0.0 : 2.0;
  mls.SheetGapNoiseWidths = (c & 32) ? 0.0 : 0.75;
  mls.MaximumSpreadSize = (b & 16) ? 8 : 96;
  mls.SpreadSizeNoiseFactor = (c & 8) ? 0.0 : 20.0;
  mls.KeepNoiseWidths = (c & 64) ? 0.0 : 4.0;
  mls.MaximumMoveNoiseWidths = ((a ^ b) & 8) ? 0.0 : 4.0;
  mls.IsolatedMoveNoiseWidths = ((a ^ c) & 8) ? 0.0 : 3.0;
  mls.MaximumResidualNoiseWidths = ((a ^ b) & 16) ? 1.1 : 0.0;
  mls.DetailVarianceRatio = ((a ^ c) & 16) ? 0.0 : 1.5;
  mls.WideFitNoiseWidths = ((a ^ c) & 32) ? 0.0 : 1.0;
  mls.MinimumSpreadSize = (c & 4) ? 0 : std::min(mls.MaximumSpreadSize, 20);
  mls.SpreadFloorNoiseFactor = ((b ^ c) & 4) ? 0.0 : 34.0;
  mls.RadiusClamp = (b & 32) ? 2.0 : 0.0;
  mls.RemoveFloatingPoints = ((a ^ b) & 64) != 0;
  mls.Threads = threads;
  return parameters;
}
} // namespace dmlsfuzz
