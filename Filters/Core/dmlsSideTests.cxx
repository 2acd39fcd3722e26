// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsSideTests.h"

#include "dmlsBigBallClassifier.h"
#include "dmlsParallel.h"
#include "dmlsSelection.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace dmls
{
SideTests::SideTests(const SideTestInput& input,
  const MlsParameters& parameters,
  double limit,
  bool overSurfaceTest,
  bool layerProbe)
  : In(input)
  , Parameters(parameters)
  , Limit(limit)
  , OverSurfaceTest(overSurfaceTest)
  , LayerProbe(layerProbe)
{
  const auto& surfaceVertices = this->In.SurfaceVertices;
  const std::size_t n = this->In.Points.size();
  // Each surface vertex's nearest surface vertices, found once: those of a
  // point's nearest surface vertex screen it at a query per vertex, not per point.
  this->AskedVertices = std::min<std::size_t>(
    static_cast<std::size_t>(MlsParameters::OverSurfaceNeighbors), surfaceVertices.size() - 1);
  if (this->OverSurfaceTest)
  {
    const std::size_t asked = this->AskedVertices;
    this->SurfaceIndex.assign(n, 0);
    for (std::size_t a = 0; a < surfaceVertices.size(); ++a)
    {
      this->SurfaceIndex[surfaceVertices[a]] = static_cast<std::uint32_t>(a);
    }
    this->VertexNeighbors.assign(surfaceVertices.size() * asked, 0);
    ParallelFor(surfaceVertices.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<std::pair<double, KdTree::Index>> found;
        double reach = 0.0;
        for (std::size_t a = begin; a < end; ++a)
        {
          this->In.SurfaceTree.KNearestNear(
            this->In.SurfacePoints[a], asked, found, static_cast<std::int64_t>(a), reach);
          for (std::size_t t = 0; t < asked; ++t)
          {
            this->VertexNeighbors[a * asked + t] =
              surfaceVertices[t < found.size() ? found[t].second : a];
          }
        }
      },
      {});
  }
  if (!this->LayerProbe)
  {
    return;
  }
  // The layer probe's spacing: the whole cloud's 5-nearest spacing, as a
  // median over each surface vertex's spread (a point's own is taken the
  // same way, once, when a probe first asks for it).
  this->AllSpacing = &CloudSpacing(
    this->In.Points, this->In.CloudSpacing, parameters.Threads, this->MeasuredSpacing);
  const auto& keptIndices = this->In.KeptIndices;
  this->KeptSpacing.assign(keptIndices.size(), -1.0);
  this->KeptSlot.assign(n, 0);
  for (std::size_t k = 0; k < keptIndices.size(); ++k)
  {
    this->KeptSlot[keptIndices[k]] = static_cast<std::uint32_t>(k);
  }
  this->VertexSpacing.assign(surfaceVertices.size(), 0.0);
  ParallelFor(surfaceVertices.size(),
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<double> values;
      for (std::size_t a = begin; a < end; ++a)
      {
        this->VertexSpacing[a] = this->In.Kept[surfaceVertices[a]]
          ? this->SpreadSpacing(surfaceVertices[a], values)
          : std::numeric_limits<double>::infinity();
      }
    },
    {});
  this->ProbeAlongVertexNormals();
}

bool SideTests::HasNormal(std::uint32_t v) const
{
  return IsFittedNormal(this->In.Normals[v]);
}

// Over the surface: outside the tangent planes of many surface vertices near
// it. Its input position lies between one and OverSurfaceHeightRange times
// the limit out, each vertex seeing it more above than beside it (a plane's
// sag over a curved surface grows sideways, a floating point's height does
// not); its smoothed position still lies half the limit out, since the fit
// pulls a layer toward the sheet beneath. The layer probe asks both sides.
int SideTests::SideOf(std::uint32_t i, std::uint32_t v) const
{
  if (v == i || !this->HasNormal(v))
  {
    return 0;
  }
  const auto& current = this->In.Smoothed;
  const Vec3& normal = this->In.Normals[v];
  const Vec3 offset = this->In.Points[i] - current[v];
  const double signedHeight = Dot(normal, offset);
  const double side = signedHeight < 0.0 ? -1.0 : 1.0;
  const double height = side * signedHeight;
  return height > this->Limit && height < MlsParameters::OverSurfaceHeightRange * this->Limit &&
      Dot(offset, offset) <= 2.0 * height * height &&
      side * Dot(normal, current[i] - current[v]) > 0.5 * this->Limit
    ? static_cast<int>(side)
    : 0;
}

// The neighbours of the point's nearest surface vertex screen first (half the
// votes among them); only the few points that pass search their own.
bool SideTests::FloatsOverSurface(std::uint32_t i, Scratch& scratch) const
{
  if (!this->OverSurfaceTest)
  {
    return false;
  }
  const int wanted = this->Parameters.OverSurfaceVotes;
  const bool onSurface = this->In.OnSurface[i] != 0;
  const std::uint32_t s = onSurface ? i : this->In.NearestSurface[i];
  const std::size_t a = this->SurfaceIndex[s];
  int screen = this->SideOf(i, s) > 0 ? 1 : 0;
  for (std::size_t t = 0; t < this->AskedVertices; ++t)
  {
    screen += this->SideOf(i, this->VertexNeighbors[a * this->AskedVertices + t]) > 0 ? 1 : 0;
  }
  if (2 * screen < wanted)
  {
    return false;
  }
  this->In.SurfaceTree.KNearest(this->In.Smoothed[i],
    static_cast<std::size_t>(MlsParameters::OverSurfaceNeighbors) + (onSurface ? 1 : 0),
    scratch.Nearest);
  int votes = 0;
  for (const auto& hit : scratch.Nearest)
  {
    if (this->SideOf(i, this->In.SurfaceVertices[hit.second]) > 0 && ++votes >= wanted)
    {
      return true;
    }
  }
  return false;
}

double SideTests::SpreadSpacing(std::uint32_t i, std::vector<double>& values) const
{
  double& spacing = this->KeptSpacing[this->KeptSlot[i]];
  if (spacing < 0.0)
  {
    const std::vector<double>& allSpacing = *this->AllSpacing;
    values.clear();
    for (std::uint32_t j : this->In.Spreads[this->KeptSlot[i]])
    {
      values.push_back(allSpacing[j]);
    }
    spacing = values.empty() ? allSpacing[i] : Median(values);
  }
  return spacing;
}

bool SideTests::BesideDenserSheet(std::size_t k, Scratch& scratch) const
{
  const std::uint32_t i = this->In.KeptIndices[k];
  return this->LayerProbe &&
    (this->OverDenserSheet[k] || this->NextToDenserSheet(i, scratch) ||
      this->BacksOntoDenserSheet(i, scratch));
}

// The vertices behind the input position along `axis`, in one range query
// around the middle of the span. The sideways reach follows the spacing too:
// where the noise is thin against the spacing, a few widths hold no vertex.
// Each vertex lies more behind than beside, as SideOf asks: a curved sheet's
// own vertices sag behind its points only far sideways.
void SideTests::GatherBehind(std::uint32_t i,
  const Vec3& axis,
  Scratch& scratch,
  Vec3& tiltedNormals,
  std::size_t& tiltedCount) const
{
  const auto& current = this->In.Smoothed;
  const auto& normals = this->In.Normals;
  const double width = this->Limit / this->Parameters.MaximumMoveNoiseWidths;
  const double nearest = this->Limit;
  const double farthest = MlsParameters::OverSurfaceHeightRange * this->Limit;
  const double lateral = std::max(MlsParameters::LayerProbeRadiusWidths * width,
    MlsParameters::LayerBackRadiusSpacings * (*this->AllSpacing)[i]);
  const double half = 0.5 * (farthest - nearest);
  const Vec3& point = this->In.Points[i];
  const Vec3 back = -1.0 * axis;
  this->In.SurfaceTree.WithinRadiusUnordered(point + (0.5 * (nearest + farthest)) * back,
    std::sqrt(half * half + lateral * lateral),
    scratch.Hits);
  double opposed = std::numeric_limits<double>::infinity();
  scratch.Behind.clear();
  tiltedNormals = Vec3{ 0.0, 0.0, 0.0 };
  tiltedCount = 0;
  for (KdTree::Index h : scratch.Hits)
  {
    const std::uint32_t v = this->In.SurfaceVertices[h];
    if (v == i || !this->HasNormal(v))
    {
      continue;
    }
    const Vec3 d = current[v] - point;
    const double depth = Dot(d, back);
    const double sideways = Dot(d, d) - depth * depth;
    if (depth < nearest || depth > farthest || sideways > lateral * lateral ||
      sideways > depth * depth)
    {
      continue;
    }
    const double cosine = Dot(normals[v], axis);
    if (cosine < -MlsParameters::LayerBackCosine)
    {
      opposed = std::min(opposed, depth);
    }
    else if (cosine > MlsParameters::LayerBackCosine)
    {
      scratch.Behind.emplace_back(depth, h);
    }
    else if (cosine > 0.0)
    {
      tiltedNormals = tiltedNormals + normals[v];
      ++tiltedCount;
    }
  }
  // Only the sheet before the first one turned away: beyond it lies another part.
  const auto beyond = std::remove_if(scratch.Behind.begin(),
    scratch.Behind.end(),
    [opposed](const std::pair<double, KdTree::Index>& hit) { return !(hit.first < opposed); });
  scratch.Behind.erase(beyond, scratch.Behind.end());
}

bool SideTests::BacksOntoDenserSheet(std::uint32_t i, Scratch& scratch) const
{
  if (!this->HasNormal(i))
  {
    return false;
  }
  const auto votes = static_cast<std::size_t>(this->Parameters.LayerProbeVotes);
  Vec3 tilted;
  std::size_t tiltedCount = 0;
  this->GatherBehind(i, this->In.Normals[i], scratch, tilted, tiltedCount);
  if (scratch.Behind.size() < votes && tiltedCount >= votes && Norm(tilted) > 0.0)
  {
    // A layer's own fits tilt it (a slab fitted at a slant); the sheet beneath
    // keeps a normal of its own: probe again along the mean of theirs.
    const Vec3 sheetNormal = (1.0 / Norm(tilted)) * tilted;
    this->GatherBehind(i, sheetNormal, scratch, tilted, tiltedCount);
  }
  if (scratch.Behind.size() < votes)
  {
    return false;
  }
  const double ownSpacing = this->SpreadSpacing(i, scratch.Values);
  scratch.Values.clear();
  for (const auto& hit : scratch.Behind)
  {
    scratch.Values.push_back(this->VertexSpacing[hit.second]);
  }
  if (!(ownSpacing > MlsParameters::LayerBackDensityRatio * Median(scratch.Values)))
  {
    return false;
  }
  // A band's sparse tail lies over its own sheet, points between.
  std::size_t parted = 0;
  for (std::size_t c = 0; c < scratch.Behind.size() && parted < votes; ++c)
  {
    const std::uint32_t v = this->In.SurfaceVertices[scratch.Behind[c].second];
    parted += this->PartedByGap(v, i, scratch.Hits) ? 1 : 0;
  }
  return parted >= votes;
}

// The surface vertices near the point's normal line, a few widths away on
// either side, in one range query per side around the middle of the span.
bool SideTests::NextToDenserSheet(std::uint32_t i, Scratch& scratch) const
{
  if (!this->HasNormal(i))
  {
    return false;
  }
  const auto& current = this->In.Smoothed;
  const double width = this->Limit / this->Parameters.MaximumMoveNoiseWidths;
  const double nearest = MlsParameters::LayerProbeNearWidths * width;
  const double farthest = MlsParameters::OverSurfaceHeightRange * this->Limit;
  const double lateral = MlsParameters::LayerProbeRadiusWidths * width;
  const double half = 0.5 * (farthest - nearest);
  double ownSpacing = -1.0;
  for (double way : { -1.0, 1.0 })
  {
    const Vec3 along = way * this->In.Normals[i];
    this->In.SurfaceTree.WithinRadiusUnordered(current[i] + (0.5 * (nearest + farthest)) * along,
      std::sqrt(half * half + lateral * lateral),
      scratch.Hits);
    int votes = 0;
    for (KdTree::Index h : scratch.Hits)
    {
      const std::uint32_t v = this->In.SurfaceVertices[h];
      const Vec3 d = current[v] - current[i];
      const double depth = Dot(d, along);
      const int side =
        depth < nearest || depth > farthest || Dot(d, d) - depth * depth > lateral * lateral
        ? 0
        : this->SideOf(i, v);
      if (side == 0)
      {
        continue;
      }
      if (ownSpacing < 0.0)
      {
        ownSpacing = this->SpreadSpacing(i, scratch.Values);
      }
      const double ratio = side > 0 ? MlsParameters::LayerProbeDensityRatio
                                    : MlsParameters::LayerProbeFacingAwayDensityRatio;
      if (ownSpacing > ratio * this->VertexSpacing[h] &&
        ++votes >= this->Parameters.LayerProbeVotes)
      {
        return true;
      }
    }
  }
  return false;
}

// The gap: the kept points within one width of the midpoint between vertex
// and point, against those within one width of the vertex.
bool SideTests::PartedByGap(std::uint32_t v,
  std::uint32_t i,
  std::vector<KdTree::Index>& found) const
{
  const double width = this->Limit / this->Parameters.MaximumMoveNoiseWidths;
  const Vec3& vertex = this->In.Smoothed[v];
  this->In.KeptTree.WithinRadiusUnordered(0.5 * (vertex + this->In.Points[i]), width, found);
  const double between = static_cast<double>(found.size());
  this->In.KeptTree.WithinRadiusUnordered(vertex, width, found);
  return between <= MlsParameters::LayerNormalGapShare * static_cast<double>(found.size());
}

// The same probe along the surface vertices' own normals: a layer's points
// fit a thick sheet, so their normals tilt, but those of the sheet beneath do
// not. Each vertex looks out both ways along its normal for the kept points
// whose input position its normal line passes within LayerNormalRadiusWidths,
// one to OverSurfaceHeightRange times the limit away (as SideOf asks). A point
// that enough vertices of one side see so goes when it is sparser than their
// median spacing by the side's ratio, and when a gap parts it from them: a
// layer floats, while a crease or a fold of the surface reaches the point
// through the space between.
void SideTests::ProbeAlongVertexNormals()
{
  const auto& points = this->In.Points;
  const auto& current = this->In.Smoothed;
  const auto& normals = this->In.Normals;
  const auto& surfaceVertices = this->In.SurfaceVertices;
  const auto& keptIndices = this->In.KeptIndices;
  const int threads = this->Parameters.Threads;
  const double width = this->Limit / this->Parameters.MaximumMoveNoiseWidths;
  const double lateral = MlsParameters::LayerNormalRadiusWidths * width;
  const double middle = 0.5 * (1.0 + MlsParameters::OverSurfaceHeightRange) * this->Limit;
  const double halfSpan = 0.5 * (MlsParameters::OverSurfaceHeightRange - 1.0) * this->Limit;
  const double reach = std::sqrt(halfSpan * halfSpan + lateral * lateral);
  // seen[a]: the kept points (slot, side) that surface vertex a sees so.
  std::vector<std::vector<std::pair<std::uint32_t, std::int8_t>>> seen(surfaceVertices.size());
  ParallelFor(surfaceVertices.size(),
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<KdTree::Index> hits;
      for (std::size_t a = begin; a < end; ++a)
      {
        const std::uint32_t v = surfaceVertices[a];
        if (!this->HasNormal(v))
        {
          continue;
        }
        for (const int way : { -1, 1 })
        {
          this->In.KeptTree.WithinRadiusUnordered(
            current[v] + (way * middle) * normals[v], reach, hits);
          for (KdTree::Index k : hits)
          {
            const Vec3 offset = points[keptIndices[k]] - current[v];
            const double height = Dot(offset, normals[v]);
            if (Dot(offset, offset) - height * height <= lateral * lateral &&
              this->SideOf(keptIndices[k], v) == way)
            {
              seen[a].emplace_back(static_cast<std::uint32_t>(k), static_cast<std::int8_t>(way));
            }
          }
        }
      }
    },
    {});
  // Regrouped per point and side (slot 2k + 1 when outside), in vertex order.
  auto slotOf = [](const std::pair<std::uint32_t, std::int8_t>& hit)
  { return 2 * static_cast<std::size_t>(hit.first) + (hit.second > 0 ? 1 : 0); };
  std::vector<std::uint32_t> first(2 * keptIndices.size() + 1, 0);
  for (const auto& list : seen)
  {
    for (const auto& hit : list)
    {
      ++first[slotOf(hit) + 1];
    }
  }
  for (std::size_t c = 1; c < first.size(); ++c)
  {
    first[c] += first[c - 1];
  }
  std::vector<std::uint32_t> seers(first.back());
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t a = 0; a < seen.size(); ++a)
    {
      for (const auto& hit : seen[a])
      {
        seers[fill[slotOf(hit)]++] = static_cast<std::uint32_t>(a);
      }
    }
  }
  seen = {};
  this->OverDenserSheet.assign(keptIndices.size(), 0);
  ParallelFor(keptIndices.size(),
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<double> values, theirs;
      std::vector<KdTree::Index> found;
      const auto votes = static_cast<std::uint32_t>(this->Parameters.LayerProbeVotes);
      for (std::size_t k = begin; k < end; ++k)
      {
        const std::uint32_t i = keptIndices[k];
        double ownSpacing = -1.0;
        for (std::size_t outside = 0; outside < 2 && !this->OverDenserSheet[k]; ++outside)
        {
          const std::uint32_t from = first[2 * k + outside], to = first[2 * k + outside + 1];
          if (to - from < votes)
          {
            continue;
          }
          if (ownSpacing < 0.0)
          {
            ownSpacing = this->SpreadSpacing(i, values);
          }
          theirs.clear();
          for (std::uint32_t c = from; c < to; ++c)
          {
            theirs.push_back(this->VertexSpacing[seers[c]]);
          }
          const double ratio = outside ? MlsParameters::LayerNormalDensityRatio
                                       : MlsParameters::LayerProbeFacingAwayDensityRatio;
          if (!(ownSpacing > ratio * Median(theirs)))
          {
            continue;
          }
          std::uint32_t parted = 0;
          for (std::uint32_t c = from; c < to && parted < votes; ++c)
          {
            parted += this->PartedByGap(surfaceVertices[seers[c]], i, found) ? 1 : 0;
          }
          this->OverDenserSheet[k] = parted >= votes ? 1 : 0;
        }
      }
    },
    {});
}
} // namespace dmls
