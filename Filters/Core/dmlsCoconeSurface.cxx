// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsCoconeSurface.h"

#include "dmlsBigBallClassifier.h"
#include "dmlsDelaunay.h"
#include "dmlsKdTree.h"
#include "dmlsKernelMLS.h"
#include "dmlsParallel.h"
#include "dmlsPreparedCloud.h"
#include "dmlsSelection.h"

#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>

namespace dmls
{
namespace
{
constexpr double DegreesToRadians = 3.14159265358979323846 / 180.0;
/** A sparse layer must be sparse against the points within this many noise
 * widths of it too: the tails of a noisy band are not (Documentation/measurements.md). */
constexpr double SparseLayerNearNoiseWidths = 4.0;
/** A layer is a small part of a sample (measured: 7-16 % on the benchmark's
 * clouds and scans); more means there is no sheet to be sparser than. */
constexpr double MaximumSparseLayerShare = 0.3;
/**
 * The watertight surface's costs (measured in Documentation/measurements.md on bunny00, elephant
 * and fandisk at 20,000 points): a facet's weight against a cell's lean (1 / 2
 * / 4 / 8: larger cuts thin parts off, smaller leaves sheets across concave
 * gaps), a candidate's share of it, the lean from which a cell's side is sure
 * (3 moves the elephant's surface off), and the pinched-edge repair.
 */
constexpr double WatertightFacetWeight = 4.0;
constexpr double WatertightCandidateShare = 0.2;
constexpr double WatertightSureLean = 3.5;
constexpr double WatertightRepairSpacings = 3.0;
constexpr int WatertightRepairRounds = 4;

Vec3 Normalized(const Vec3& v)
{
  const double length = Norm(v);
  return length > 0.0 ? (1.0 / length) * v : Vec3{ 0.0, 0.0, 0.0 };
}

/** One key per undirected edge. */
std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b)
{
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

/** Whether a -> b follows the stored winding of triangle x. */
bool Winds(const std::array<std::uint32_t, 3>& x, std::uint32_t a, std::uint32_t b)
{
  return (x[0] == a && x[1] == b) || (x[1] == a && x[2] == b) || (x[2] == a && x[0] == b);
}

/**
 * Per triangle, whether it must be flipped to wind consistently with its
 * neighbours across shared edges (`sharing`: the one or two triangles of each
 * edge), walking from the lowest triangle of each patch.
 */
std::vector<std::int8_t> ConsistentWindings(
  const std::vector<std::array<std::uint32_t, 3>>& triangles,
  std::unordered_map<std::uint64_t, std::array<std::size_t, 2>>& sharing)
{
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  const std::size_t count = triangles.size();
  std::vector<std::int8_t> flipped(count, -1);
  // Whether triangle t, as oriented, runs a -> b.
  auto follows = [&](std::size_t t, std::uint32_t a, std::uint32_t b)
  { return Winds(triangles[t], a, b) != (flipped[t] == 1); };
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < count; ++seed)
  {
    if (flipped[seed] >= 0)
    {
      continue;
    }
    flipped[seed] = 0;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const std::size_t t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
        const auto& pair = sharing[EdgeKey(a, b)];
        const std::size_t other = pair[0] == t ? pair[1] : pair[0];
        if (other == none || flipped[other] >= 0)
        {
          continue;
        }
        // A neighbour runs the shared edge the other way.
        flipped[other] = Winds(triangles[other], a, b) == follows(t, a, b) ? 1 : 0;
        stack.push_back(other);
      }
    }
  }
  return flipped;
}

/**
 * Triangles closing the hole bounded by `loop` (its vertices in order), by
 * cutting off the ear with the shortest diagonal until three vertices are
 * left; a diagonal may not be an edge of the surface (`edgeUse`) nor one cut
 * before. False, and `fill` incomplete, when no ear can be cut. `loop` is
 * consumed.
 */
bool FillHoleByEars(std::vector<std::uint32_t>& loop,
  const std::unordered_map<std::uint64_t, std::uint8_t>& edgeUse,
  const std::vector<Vec3>& points,
  std::vector<std::array<std::uint32_t, 3>>& fill)
{
  fill.clear();
  std::vector<std::uint64_t> diagonals;
  bool closed = true;
  while (loop.size() > 3)
  {
    std::size_t best = loop.size();
    double shortest = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const std::uint32_t a = loop[(i + loop.size() - 1) % loop.size()];
      const std::uint32_t b = loop[(i + 1) % loop.size()];
      const std::uint64_t diagonal = EdgeKey(a, b);
      const auto used = edgeUse.find(diagonal);
      if ((used != edgeUse.end() && used->second > 0) ||
        std::find(diagonals.begin(), diagonals.end(), diagonal) != diagonals.end())
      {
        continue;
      }
      const double length = Distance(points[a], points[b]);
      if (length < shortest)
      {
        shortest = length;
        best = i;
      }
    }
    if (best == loop.size())
    {
      closed = false;
      break;
    }
    const std::uint32_t a = loop[(best + loop.size() - 1) % loop.size()];
    const std::uint32_t b = loop[(best + 1) % loop.size()];
    fill.push_back({ a, loop[best], b });
    diagonals.push_back(EdgeKey(a, b));
    loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (!closed)
  {
    return false;
  }
  fill.push_back({ loop[0], loop[1], loop[2] });
  return true;
}

/**
 * Close the holes of an edge-manifold triangle set whose boundary loop has at
 * most `maximumEdges` edges and no vertex twice. The loop's edges must come
 * from all but at most one different triangles: the boundary of an isolated
 * strip of k triangles (k + 2 edges) or of a lone triangle is no hole. Ears
 * with the shortest new diagonal go first; a hole whose triangulation would
 * need an edge the surface already has stays open. `edgeUse` counts triangles
 * per edge. Returns whether a hole was closed.
 */
bool CloseSmallHoles(std::vector<std::array<std::uint32_t, 3>>& triangles,
  std::unordered_map<std::uint64_t, std::uint8_t>& edgeUse,
  const std::vector<Vec3>& points,
  std::size_t maximumEdges)
{
  // Orient the triangles consistently where the surface allows (a walk over
  // shared edges): each boundary edge then has a direction, and where two
  // holes touch at a vertex, a hole entered along one fan of triangles around
  // the vertex is left along the other fan.
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  const std::size_t count = triangles.size();
  std::unordered_map<std::uint64_t, std::array<std::size_t, 2>> sharing;
  sharing.reserve(3 * count);
  for (std::size_t t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      auto& pair = sharing
                     .try_emplace(EdgeKey(triangles[t][k], triangles[t][(k + 1) % 3]),
                       std::array<std::size_t, 2>{ none, none })
                     .first->second;
      (pair[0] == none ? pair[0] : pair[1]) = t;
    }
  }
  const std::vector<std::int8_t> flipped = ConsistentWindings(triangles, sharing);
  // Whether triangle t, as oriented, runs a -> b.
  auto follows = [&](std::size_t t, std::uint32_t a, std::uint32_t b)
  { return Winds(triangles[t], a, b) != (flipped[t] == 1); };
  // Whether triangles `from` and `to` share a fan around vertex v.
  std::vector<std::size_t> fan;
  auto sameFan = [&](std::uint32_t v, std::size_t from, std::size_t to)
  {
    fan.assign(1, from);
    for (std::size_t f = 0; f < fan.size(); ++f)
    {
      for (std::uint32_t x : triangles[fan[f]])
      {
        if (x == v)
        {
          continue;
        }
        for (std::size_t other : sharing[EdgeKey(v, x)])
        {
          if (other != none && std::find(fan.begin(), fan.end(), other) == fan.end())
          {
            fan.push_back(other);
          }
        }
      }
    }
    return std::find(fan.begin(), fan.end(), to) != fan.end();
  };
  // Boundary edges, in the triangles' order (deterministic); at each end,
  // whether the oriented triangle runs it away from that end.
  struct End
  {
    std::uint32_t Other;
    std::size_t Triangle;
    bool Away;
  };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> starts;
  std::unordered_map<std::uint32_t, std::vector<End>> boundary;
  for (std::size_t t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      if (sharing[EdgeKey(a, b)][1] == none)
      {
        const bool along = follows(t, a, b);
        boundary[a].push_back({ b, t, along });
        boundary[b].push_back({ a, t, !along });
        starts.emplace_back(a, b);
      }
    }
  }
  bool anyClosed = false;
  std::unordered_map<std::uint64_t, std::uint8_t> walked;
  std::vector<std::uint32_t> loop, repeated;
  std::vector<std::size_t> sides;
  std::vector<std::array<std::uint32_t, 3>> fill;
  for (const auto& start : starts)
  {
    if (walked.count(EdgeKey(start.first, start.second)))
    {
      continue;
    }
    loop.clear();
    sides.clear();
    // Arrive at `at` along the edge from `from` (triangle `triangle`, run
    // towards `at` when `forward`), and leave along the hole's next edge.
    std::uint32_t from = start.first, at = start.second;
    const End* first = nullptr;
    for (const End& e : boundary[from])
    {
      first = e.Other == at ? &e : first;
    }
    std::size_t triangle = first->Triangle;
    bool forward = first->Away;
    bool closedLoop = false;
    while (loop.size() <= maximumEdges)
    {
      walked[EdgeKey(from, at)] = 1;
      loop.push_back(from);
      sides.push_back(triangle);
      const std::vector<End>& ends = boundary[at];
      const End* next = nullptr;
      if (ends.size() == 2)
      {
        next = ends[0].Other == from && ends[0].Triangle == triangle ? &ends[1] : &ends[0];
      }
      else if (ends.size() == 4)
      {
        // Two holes touch at `at`: leave along the other fan, in the
        // direction of travel.
        for (const End& e : ends)
        {
          if ((e.Other != from || e.Triangle != triangle) && e.Away == forward &&
            !sameFan(at, triangle, e.Triangle))
          {
            next = next ? nullptr : &e;
            if (!next)
            {
              break;
            }
          }
        }
      }
      if (!next)
      {
        break;
      }
      if (at == start.first && next->Other == start.second)
      {
        closedLoop = true;
        break;
      }
      from = at;
      at = next->Other;
      triangle = next->Triangle;
      forward = next->Away;
    }
    repeated = loop;
    std::sort(repeated.begin(), repeated.end());
    std::sort(sides.begin(), sides.end());
    const auto distinct =
      static_cast<std::size_t>(std::unique(sides.begin(), sides.end()) - sides.begin());
    if (!closedLoop || loop.size() < 3 || loop.size() > maximumEdges ||
      std::adjacent_find(repeated.begin(), repeated.end()) != repeated.end() ||
      distinct + 1 < loop.size())
    {
      continue;
    }
    if (!FillHoleByEars(loop, edgeUse, points, fill))
    {
      continue;
    }
    anyClosed = true;
    for (const auto& t : fill)
    {
      for (int k = 0; k < 3; ++k)
      {
        ++edgeUse[EdgeKey(t[k], t[(k + 1) % 3])];
      }
      triangles.push_back(t);
    }
  }
  return anyClosed;
}

/**
 * Per sample point, 1 when it belongs to a sparse layer
 * (CoconeParameters::SparseLayerFactor). `spacing` is each sample point's
 * mean distance to its 5 nearest among all points: the sample holds a larger
 * share of a layer's points than of the sheet's (at 100K points 41-47 %
 * against 10-30 %), which within the sample evens their spacings out.
 */
std::vector<std::uint8_t> FindSparseLayer(const std::vector<Vec3>& samplePoints,
  const KdTree& tree,
  const std::vector<double>& spacing,
  double factor,
  double noiseReach,
  double nearReach,
  int threads,
  const ProgressCallback& progress)
{
  constexpr std::size_t smoothing = 8, minimumReference = 8;
  constexpr double reachSpacings = 6.0;
  const std::size_t m = samplePoints.size();
  // A 5-NN spacing is noisy point by point; its median over the 8 nearest is not.
  std::vector<double> smooth(m, 0.0);
  ParallelFor(
    m,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> nearest;
      std::vector<double> values;
      double reach = 0.0;
      for (std::size_t i = begin; i < end; ++i)
      {
        tree.KNearestNear(samplePoints[i], smoothing, nearest, -1, reach);
        values.clear();
        for (const auto& hit : nearest)
        {
          values.push_back(spacing[hit.second]);
        }
        smooth[i] = Median(values);
      }
    },
    SubRange(progress, 0.0, 0.3));
  std::vector<std::uint8_t> layer(m, 0);
  ParallelFor(
    m,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<KdTree::Index> hits;
      std::vector<double> values;
      // Whether smooth[i] exceeds `factor` times the 10th percentile within `radius`.
      auto sparseWithin = [&](std::size_t i, double radius)
      {
        tree.WithinRadiusUnordered(samplePoints[i], radius, hits);
        if (hits.size() < minimumReference)
        {
          return false;
        }
        values.clear();
        for (KdTree::Index h : hits)
        {
          values.push_back(smooth[h]);
        }
        return smooth[i] > factor * NthSmallest(values, values.size() / 10);
      };
      for (std::size_t i = begin; i < end; ++i)
      {
        // Sparse against the sheet within reach, but not against its own
        // neighbourhood: the tails of a thick noisy band are sparse too, yet
        // lie within a few noise widths of its denser middle.
        layer[i] = sparseWithin(i, std::min(reachSpacings * smooth[i], noiseReach)) &&
            !sparseWithin(i, std::min(reachSpacings * smooth[i], nearReach))
          ? 1
          : 0;
      }
    },
    SubRange(progress, 0.3, 1.0));
  return layer;
}
} // namespace

void CoconeParameters::Validate() const
{
  if (!(this->CoconeAngle > 0.0 && this->CoconeAngle < 90.0))
  {
    throw InvalidParameterError("CoconeAngle must lie in (0, 90) degrees");
  }
  if (!(this->MaximumEdgeFactor >= 0.0) || !std::isfinite(this->MaximumEdgeFactor))
  {
    throw InvalidParameterError("MaximumEdgeFactor must be a finite number >= 0");
  }
  if (!(this->EdgeSpacingFactor >= 0.0) || !std::isfinite(this->EdgeSpacingFactor))
  {
    throw InvalidParameterError("EdgeSpacingFactor must be a finite number >= 0");
  }
  if (!(this->SparseSampleFactor >= 0.0) || !std::isfinite(this->SparseSampleFactor) ||
    (this->SparseSampleFactor > 0.0 && this->SparseSampleFactor < 1.0))
  {
    throw InvalidParameterError("SparseSampleFactor must be 0 (off) or a finite number >= 1");
  }
  if (!(this->SparseLayerFactor >= 0.0) || !std::isfinite(this->SparseLayerFactor) ||
    (this->SparseLayerFactor > 0.0 && this->SparseLayerFactor < 1.0))
  {
    throw InvalidParameterError("SparseLayerFactor must be 0 (off) or a finite number >= 1");
  }
  if (!(this->NoiseWidth >= 0.0) || !std::isfinite(this->NoiseWidth))
  {
    throw InvalidParameterError("NoiseWidth must be a finite number >= 0");
  }
  if (!(this->SparseLayerReachNoiseWidths > 0.0) ||
    !std::isfinite(this->SparseLayerReachNoiseWidths))
  {
    throw InvalidParameterError("SparseLayerReachNoiseWidths must be a finite number > 0");
  }
  if (this->MaximumHoleEdges < 0)
  {
    throw InvalidParameterError("MaximumHoleEdges must be 0 (off) or more");
  }
  if (this->SparseSampleNeighbors < 0)
  {
    throw InvalidParameterError("SparseSampleNeighbors must be 0 (the global median) or more");
  }
  if (!(this->MinimumComponentFraction >= 0.0 && this->MinimumComponentFraction <= 1.0))
  {
    throw InvalidParameterError("MinimumComponentFraction must lie in [0, 1]");
  }
  if (!(this->SparseComponentEdgeFactor >= 0.0) || !std::isfinite(this->SparseComponentEdgeFactor))
  {
    throw InvalidParameterError("SparseComponentEdgeFactor must be a finite number >= 0");
  }
}

namespace
{
/** One arc of a flow network: its index in the list it was built from. */
struct FlowArc
{
  std::uint32_t Pair = 0;
};

/**
 * The vertices on the source side of a minimum s-t cut (Boykov-Kolmogorov
 * maximum flow). `arcs` come in pairs, each followed by its reverse, with
 * their capacities in `capacities`.
 */
std::vector<std::uint8_t> SourceSideOfMinimumCut(std::size_t vertexCount,
  std::size_t source,
  std::size_t sink,
  std::vector<std::pair<std::uint32_t, std::uint32_t>>& arcs,
  std::vector<double>& capacities)
{
  using Graph = boost::compressed_sparse_row_graph<boost::directedS,
    boost::no_property,
    FlowArc,
    boost::no_property,
    std::uint32_t,
    std::uint32_t>;
  using Edge = boost::graph_traits<Graph>::edge_descriptor;
  std::vector<FlowArc> pairs(arcs.size());
  for (std::size_t i = 0; i < arcs.size(); ++i)
  {
    pairs[i].Pair = static_cast<std::uint32_t>(i);
  }
  const Graph graph(
    boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(), pairs.begin(), vertexCount);
  std::vector<std::pair<std::uint32_t, std::uint32_t>>().swap(arcs);
  std::vector<FlowArc>().swap(pairs);
  const auto edgeIndex = boost::get(boost::edge_index, graph);
  const std::size_t arcCount = boost::num_edges(graph);
  std::vector<Edge> byPair(arcCount);
  for (const Edge e : boost::make_iterator_range(boost::edges(graph)))
  {
    byPair[graph[e].Pair] = e;
  }
  std::vector<double> capacity(arcCount), residual(arcCount);
  std::vector<Edge> reverse(arcCount);
  for (const Edge e : boost::make_iterator_range(boost::edges(graph)))
  {
    const std::uint32_t pair = graph[e].Pair;
    capacity[boost::get(boost::edge_index, graph, e)] = capacities[pair];
    reverse[boost::get(boost::edge_index, graph, e)] = byPair[pair ^ 1U];
  }
  std::vector<Edge>().swap(byPair);
  std::vector<double>().swap(capacities);
  std::vector<boost::default_color_type> color(vertexCount);
  std::vector<Edge> predecessor(vertexCount);
  std::vector<std::uint32_t> distance(vertexCount);
  const auto vertexIndex = boost::get(boost::vertex_index, graph);
  boost::boykov_kolmogorov_max_flow(graph,
    boost::make_iterator_property_map(capacity.begin(), edgeIndex),
    boost::make_iterator_property_map(residual.begin(), edgeIndex),
    boost::make_iterator_property_map(reverse.begin(), edgeIndex),
    boost::make_iterator_property_map(predecessor.begin(), vertexIndex),
    boost::make_iterator_property_map(color.begin(), vertexIndex),
    boost::make_iterator_property_map(distance.begin(), vertexIndex),
    vertexIndex,
    static_cast<std::uint32_t>(source),
    static_cast<std::uint32_t>(sink));
  std::vector<std::uint8_t> sourceSide(vertexCount, 0);
  for (std::size_t v = 0; v < vertexCount; ++v)
  {
    sourceSide[v] = color[v] == boost::black_color ? 1 : 0;
  }
  return sourceSide;
}

/**
 * How far each cell of the sample's Delaunay leans outside: the cosines, summed
 * over its four vertices, between the vertex's outward direction and the way
 * to the cell's Voronoi vertex (its centroid where that is unusable). Between
 * -4 (all see it behind their tangent planes) and 4.
 */
template<typename CellHandle>
std::vector<double> MeasureLean(const std::vector<Vec3>& samplePoints,
  const std::vector<Vec3>& outward,
  const std::vector<CellHandle>& cells,
  const std::vector<Vec3>& centers,
  const std::vector<std::uint8_t>& usable,
  int threads)
{
  std::vector<double> lean(cells.size(), 0.0);
  ParallelFor(cells.size(),
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t c = begin; c < end; ++c)
      {
        Vec3 at = centers[c];
        if (!usable[c])
        {
          at = Vec3{ 0.0, 0.0, 0.0 };
          for (int k = 0; k < 4; ++k)
          {
            at = at + 0.25 * samplePoints[cells[c]->vertex(k)->info()];
          }
        }
        double sum = 0.0;
        for (int k = 0; k < 4; ++k)
        {
          const std::uint32_t v = cells[c]->vertex(k)->info();
          sum += Dot(Normalized(at - samplePoints[v]), outward[v]);
        }
        lean[c] = sum;
      }
    },
    {});
  return lean;
}

/**
 * Inside or outside for every cell: the labelling that costs least (a minimum
 * s-t cut, the unbounded side the source). A cell labelled against its lean
 * pays the lean; a facet between an inside and an outside cell pays
 * WatertightFacetWeight times its area over the squared spacing, a fraction
 * WatertightCandidateShare of that for a Cocone candidate. Cells leaning by at
 * least WatertightSureLean keep their side and tie the others to it.
 */
template<typename Triangulation>
std::vector<std::uint8_t> LabelInsideCells(const std::vector<Vec3>& samplePoints,
  const Triangulation& triangulation,
  const std::vector<typename Triangulation::Cell_handle>& cells,
  const std::vector<double>& lean,
  const std::vector<std::uint8_t>& wall,
  double spacing2)
{
  const std::size_t count = cells.size();
  std::vector<std::int64_t> node(count, -1);
  std::size_t nodes = 0;
  for (std::size_t c = 0; c < count; ++c)
  {
    if (std::abs(lean[c]) < WatertightSureLean)
    {
      node[c] = static_cast<std::int64_t>(nodes++);
    }
  }
  const std::size_t source = nodes, sink = nodes + 1;
  std::vector<double> toSource(nodes, 0.0), toSink(nodes, 0.0);
  for (std::size_t c = 0; c < count; ++c)
  {
    if (node[c] >= 0)
    {
      toSource[node[c]] += std::max(0.0, lean[c]);
      toSink[node[c]] += std::max(0.0, -lean[c]);
    }
  }
  // Arcs in pairs, each followed by its reverse.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
  std::vector<double> capacities;
  auto link = [&](std::size_t a, std::size_t b, double forward, double backward)
  {
    arcs.emplace_back(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
    arcs.emplace_back(static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(a));
    capacities.push_back(forward);
    capacities.push_back(backward);
  };
  for (std::size_t c = 0; c < count; ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      const auto other = cells[c]->neighbor(k);
      const std::int64_t d = triangulation.is_infinite(other) ? -1 : other->info();
      if (d >= 0 && static_cast<std::size_t>(d) < c)
      {
        continue; // each finite facet once
      }
      const bool cFree = node[c] >= 0, dFree = d >= 0 && node[d] >= 0;
      if (!cFree && !dFree)
      {
        continue;
      }
      const Vec3 a = cgal::ToVec(cells[c]->vertex((k + 1) % 4)->point());
      const Vec3 b = cgal::ToVec(cells[c]->vertex((k + 2) % 4)->point());
      const Vec3 e = cgal::ToVec(cells[c]->vertex((k + 3) % 4)->point());
      const double w = WatertightFacetWeight * 0.5 * Norm(Cross(b - a, e - a)) / spacing2 *
        (wall[4 * c + k] ? WatertightCandidateShare : 1.0);
      if (cFree && dFree)
      {
        link(node[c], node[d], w, w);
        continue;
      }
      // One side is sure (or unbounded, hence outside): the facet ties the other to it.
      const std::size_t unsure = cFree ? node[c] : node[d];
      const bool sureInside = cFree ? (d >= 0 && lean[d] < 0.0) : lean[c] < 0.0;
      (sureInside ? toSink : toSource)[unsure] += w;
    }
  }
  for (std::size_t v = 0; v < nodes; ++v)
  {
    link(source, v, toSource[v], 0.0);
    link(v, sink, toSink[v], 0.0);
  }
  const std::vector<std::uint8_t> outside =
    SourceSideOfMinimumCut(nodes + 2, source, sink, arcs, capacities);
  std::vector<std::uint8_t> inside(count, 1);
  for (std::size_t c = 0; c < count; ++c)
  {
    inside[c] = node[c] >= 0 ? (outside[node[c]] ? 0 : 1) : (lean[c] < 0.0 ? 1 : 0);
  }
  return inside;
}

/**
 * Where the inside cells around an edge form two or more runs, four or more
 * triangles meet there: the cells of the cheaper side around it (each costs 1
 * plus its lean against the change) change sides, so that the edge becomes
 * interior, but only cells no longer than WatertightRepairSpacings spacings,
 * as a large one would bridge a gap. A few rounds: a change can pinch a
 * neighbouring edge.
 */
template<typename Triangulation>
void RepairPinchedEdges(const Triangulation& triangulation,
  const std::vector<typename Triangulation::Cell_handle>& cells,
  const std::vector<double>& lean,
  double spacing2,
  std::vector<std::uint8_t>& inside)
{
  const std::size_t count = cells.size();
  const double reach2 = WatertightRepairSpacings * WatertightRepairSpacings * spacing2;
  auto insideNeighbor = [&](std::size_t c, int k)
  {
    const auto other = cells[c]->neighbor(k);
    return !triangulation.is_infinite(other) && inside[other->info()];
  };
  for (int round = 0; round < WatertightRepairRounds; ++round)
  {
    // Each pinched edge once, in vertex-id order, with a cell and its two ends there.
    std::map<std::uint64_t, std::pair<std::size_t, std::array<int, 2>>> pinched;
    std::unordered_map<std::uint64_t, int> uses;
    for (std::size_t c = 0; c < count; ++c)
    {
      if (!inside[c])
      {
        continue;
      }
      for (int k = 0; k < 4; ++k)
      {
        if (insideNeighbor(c, k))
        {
          continue;
        }
        for (int x = 0; x < 4; ++x)
        {
          for (int y = x + 1; y < 4; ++y)
          {
            if (x == k || y == k)
            {
              continue;
            }
            const std::uint64_t key =
              EdgeKey(cells[c]->vertex(x)->info(), cells[c]->vertex(y)->info());
            if (++uses[key] == 3)
            {
              pinched.emplace(key, std::make_pair(c, std::array<int, 2>{ x, y }));
            }
          }
        }
      }
    }
    if (pinched.empty())
    {
      return;
    }
    for (const auto& entry : pinched)
    {
      const auto ring = triangulation.incident_cells(
        cells[entry.second.first], entry.second.second[0], entry.second.second[1]);
      // The ring in cell-number order, so that the sums below do not depend on
      // where CGAL's circulator starts.
      std::vector<std::int64_t> around;
      bool canFill = true, canEmpty = true;
      auto cell = ring;
      do
      {
        if (triangulation.is_infinite(cell))
        {
          canFill = false;
        }
        else
        {
          around.push_back(cell->info());
        }
      } while (++cell != ring);
      std::sort(around.begin(), around.end());
      double toOutside = 0.0, toInside = 0.0;
      for (const std::int64_t c : around)
      {
        double longest2 = 0.0;
        for (int x = 0; x < 4; ++x)
        {
          for (int y = x + 1; y < 4; ++y)
          {
            longest2 = std::max(longest2,
              SquaredDistance(cgal::ToVec(cells[c]->vertex(x)->point()),
                cgal::ToVec(cells[c]->vertex(y)->point())));
          }
        }
        const bool small = longest2 <= reach2;
        if (inside[c])
        {
          toOutside += 1.0 + std::max(0.0, -lean[c]);
          canEmpty = canEmpty && small;
        }
        else
        {
          toInside += 1.0 + std::max(0.0, lean[c]);
          canFill = canFill && small;
        }
      }
      if (!canFill && !canEmpty)
      {
        continue;
      }
      const bool fill = canFill && (!canEmpty || toInside < toOutside);
      for (const std::int64_t c : around)
      {
        inside[c] = fill ? 1 : 0;
      }
    }
  }
}

/**
 * A closed surface from the sample's Delaunay cells: the triangles between
 * the inside and the outside cells (LabelInsideCells, RepairPinchedEdges),
 * each wound to face out of its inside cell. They bound a set of cells, so
 * every edge has an even number of them.
 */
template<typename Triangulation>
std::vector<std::array<std::uint32_t, 3>> BoundInsideCells(const std::vector<Vec3>& samplePoints,
  const std::vector<Vec3>& outward,
  const Triangulation& triangulation,
  const std::vector<typename Triangulation::Cell_handle>& cells,
  const std::vector<Vec3>& centers,
  const std::vector<std::uint8_t>& usable,
  const std::vector<std::uint8_t>& wall,
  int threads)
{
  const std::size_t count = cells.size();
  const std::vector<double> lean =
    MeasureLean(samplePoints, outward, cells, centers, usable, threads);
  // The squared spacing: the median squared length of one edge of every
  // seventh cell.
  std::vector<double> lengths;
  lengths.reserve(count / 7 + 1);
  for (std::size_t c = 0; c < count; c += 7)
  {
    lengths.push_back(SquaredDistance(
      samplePoints[cells[c]->vertex(0)->info()], samplePoints[cells[c]->vertex(1)->info()]));
  }
  double spacing2 = lengths.empty() ? 0.0 : Median(lengths);
  spacing2 = spacing2 > 0.0 ? spacing2 : 1.0;
  std::vector<std::uint8_t> inside =
    LabelInsideCells(samplePoints, triangulation, cells, lean, wall, spacing2);
  RepairPinchedEdges(triangulation, cells, lean, spacing2, inside);
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (std::size_t c = 0; c < count; ++c)
  {
    if (!inside[c])
    {
      continue;
    }
    for (int k = 0; k < 4; ++k)
    {
      const auto other = cells[c]->neighbor(k);
      if (!triangulation.is_infinite(other) && inside[other->info()])
      {
        continue;
      }
      std::array<std::uint32_t, 3> t{ cells[c]->vertex((k + 1) % 4)->info(),
        cells[c]->vertex((k + 2) % 4)->info(),
        cells[c]->vertex((k + 3) % 4)->info() };
      const Vec3 away = cgal::FacetNormalAwayFrom(cells[c], k);
      const Vec3 normal =
        Cross(samplePoints[t[1]] - samplePoints[t[0]], samplePoints[t[2]] - samplePoints[t[0]]);
      if (Dot(normal, away) < 0.0)
      {
        std::swap(t[1], t[2]);
      }
      triangles.push_back(t);
    }
  }
  return triangles;
}

/**
 * Cocone candidate triangles of the sample: Delaunay, the unit pole vectors,
 * and the facets whose dual Voronoi edge meets the cocone of each vertex, for either
 * triangulation type (cgal::WithTriangulation). With `outward` (per sample
 * point) the candidates give way to the closed surface of BoundInsideCells,
 * in which they are cheaper to cut. False when the Delaunay is not
 * 3-dimensional.
 */
template<typename Triangulation>
bool FindCoconeCandidates(const std::vector<Vec3>& samplePoints,
  const CoconeParameters& parameters,
  const ProgressCallback& progress,
  Triangulation& triangulation,
  std::vector<Vec3>& pole,
  std::vector<std::array<std::uint32_t, 3>>& candidates,
  const std::vector<Vec3>* outward = nullptr)
{
  cgal::Triangulate(samplePoints, triangulation, parameters.Threads, SubRange(progress, 0.08, 0.4));
  if (triangulation.dimension() < 3)
  {
    return false;
  }
  Report(progress, 0.4);
  const std::vector<typename Triangulation::Cell_handle> cells =
    cgal::NumberFiniteCells(triangulation, parameters.Threads);
  std::vector<Vec3> centers(cells.size());
  std::vector<std::uint8_t> usable(cells.size(), 0);
  ParallelFor(
    cells.size(),
    parameters.Threads,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t c = begin; c < end; ++c)
      {
        double radius;
        usable[c] = cgal::RobustCircumcenter(cells[c], centers[c], radius) ? 1 : 0;
      }
    },
    SubRange(progress, 0.4, 0.5));
  Report(progress, 0.5);

  // Pole vectors: towards the farthest Voronoi vertex, or along the mean outward
  // normal of the incident hull facets when the Voronoi cell is unbounded.
  pole.assign(samplePoints.size(), Vec3{ 0.0, 0.0, 0.0 });
  // One sequential pass over the cells: CGAL's incident_cells marks cells while
  // it walks, so it must not run on several threads at once.
  std::vector<double> farthest(samplePoints.size(), -1.0);
  std::vector<std::uint8_t> onHull(samplePoints.size(), 0);
  std::vector<std::vector<std::pair<std::array<std::uint32_t, 3>, Vec3>>> hullNormals(
    samplePoints.size());
  for (auto cell = triangulation.all_cells_begin(); cell != triangulation.all_cells_end(); ++cell)
  {
    if (triangulation.is_infinite(cell))
    {
      const int infiniteIndex = cell->index(triangulation.infinite_vertex());
      const auto finite = cell->neighbor(infiniteIndex);
      const int facet = finite->index(cell);
      const auto f = cgal::SortedFacet(finite, facet);
      const Vec3 normal = cgal::FacetNormalAwayFrom(finite, facet);
      for (const auto& v : f)
      {
        onHull[v->info()] = 1;
        hullNormals[v->info()].push_back({ { f[0]->info(), f[1]->info(), f[2]->info() }, normal });
      }
    }
  }
  // Finite cells in their canonical order: a tie goes to the smaller cell number.
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    if (!usable[c])
    {
      continue;
    }
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t v = cells[c]->vertex(k)->info();
      const double d2 = SquaredDistance(centers[c], samplePoints[v]);
      if (d2 > farthest[v])
      {
        farthest[v] = d2;
        pole[v] = centers[c] - samplePoints[v];
      }
    }
  }
  for (std::size_t v = 0; v < samplePoints.size(); ++v)
  {
    if (onHull[v])
    {
      // Summed in vertex-id order so the pole does not depend on CGAL's order.
      auto& normals = hullNormals[v];
      std::sort(normals.begin(),
        normals.end(),
        [](const auto& x, const auto& y) { return x.first < y.first; });
      Vec3 sum{ 0.0, 0.0, 0.0 };
      for (const auto& normal : normals)
      {
        sum = sum + normal.second;
      }
      pole[v] = sum;
    }
    pole[v] = Normalized(pole[v]);
  }
  Report(progress, 0.7);

  // Candidate triangles: the dual Voronoi edge meets the cocone of every vertex.
  const double sinTheta = std::sin(parameters.CoconeAngle * DegreesToRadians);
  auto meetsCocone =
    [&](std::uint32_t s, const Vec3& a, bool aIsDirection, const Vec3& b, bool bIsDirection)
  {
    const Vec3& v = pole[s];
    if (Norm(v) == 0.0)
    {
      return false;
    }
    const Vec3 da = aIsDirection ? a : a - samplePoints[s];
    const Vec3 db = bIsDirection ? b : b - samplePoints[s];
    const double la = Norm(da), lb = Norm(db);
    const double ca = la > 0.0 ? Dot(da, v) / la : 0.0;
    const double cb = lb > 0.0 ? Dot(db, v) / lb : 0.0;
    return std::min(ca, cb) <= sinTheta && std::max(ca, cb) >= -sinTheta;
  };
  // With outward directions, the candidates are walls of the cells' labelling.
  std::vector<std::uint8_t> wall(outward ? 4 * cells.size() : 0, 0);
  const double facetCount =
    static_cast<double>(std::max<std::size_t>(1, triangulation.number_of_finite_facets()));
  std::size_t facetsSeen = 0;
  for (auto facet = triangulation.finite_facets_begin(); facet != triangulation.finite_facets_end();
       ++facet)
  {
    if ((++facetsSeen & 0x7fff) == 0)
    {
      Report(progress, 0.7 + 0.2 * facetsSeen / facetCount);
    }
    auto cell = facet->first;
    int index = facet->second;
    auto other = cell->neighbor(index);
    if (triangulation.is_infinite(cell))
    {
      std::swap(cell, other);
      index = cell->index(other);
    }
    const std::int64_t a = cell->info();
    if (a < 0 || !usable[a])
    {
      continue;
    }
    const bool ray = triangulation.is_infinite(other);
    if (!ray && !usable[other->info()])
    {
      continue;
    }
    const Vec3 end = ray ? cgal::FacetNormalAwayFrom(cell, index) : centers[other->info()];
    std::array<std::uint32_t, 3> triangle;
    bool keep = true;
    for (int k = 0; k < 3 && keep; ++k)
    {
      const std::uint32_t s = cell->vertex((index + 1 + k) % 4)->info();
      triangle[k] = s;
      keep = meetsCocone(s, centers[a], false, end, ray);
    }
    if (keep)
    {
      candidates.push_back(triangle);
      if (outward)
      {
        wall[4 * a + index] = 1;
        if (!ray)
        {
          wall[4 * other->info() + other->index(cell)] = 1;
        }
      }
    }
  }
  if (outward)
  {
    candidates = BoundInsideCells(
      samplePoints, *outward, triangulation, cells, centers, usable, wall, parameters.Threads);
  }
  Report(progress, 0.9);
  return true;
}
/**
 * The surface sample without its sparse points (SparseSampleFactor) and the
 * sparse layers over a denser sheet (SparseLayerFactor): `samplePoints` and
 * `denseSample` (indices into `points`) hold the points that stay, and
 * `surface` counts those that go.
 */
void ThinOutSample(const std::vector<Vec3>& points,
  const std::vector<std::uint32_t>& sample,
  const CoconeParameters& parameters,
  const ProgressCallback& progress,
  const std::vector<double>& cloudSpacing,
  std::vector<Vec3>& samplePoints,
  std::vector<std::uint32_t>& denseSample,
  TriangleSurface& surface)
{
  const bool layerTest = parameters.SparseLayerFactor > 0.0;
  const KdTree tree(samplePoints, parameters.Threads);
  const std::vector<double> spacing =
    MeanNeighborDistances(tree, samplePoints, 5, parameters.Threads, SubRange(progress, 0.0, 0.03));
  // Infinite: no point is sparse when only the layer test runs.
  std::vector<double> limit(spacing.size(), std::numeric_limits<double>::infinity());
  if (parameters.SparseSampleFactor > 0.0 && parameters.SparseSampleNeighbors <= 0)
  {
    std::vector<double> values = spacing;
    std::fill(limit.begin(), limit.end(), parameters.SparseSampleFactor * Median(values));
  }
  else if (parameters.SparseSampleFactor > 0.0)
  {
    const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(parameters.SparseSampleNeighbors), samplePoints.size() - 1);
    ParallelFor(
      samplePoints.size(),
      parameters.Threads,
      [&](std::size_t begin, std::size_t end)
      {
        std::vector<std::pair<double, KdTree::Index>> neighbors;
        std::vector<double> around;
        double reach = 0.0;
        for (std::size_t i = begin; i < end; ++i)
        {
          tree.KNearestNear(samplePoints[i], k, neighbors, static_cast<std::int64_t>(i), reach);
          around.clear();
          for (const auto& n : neighbors)
          {
            around.push_back(spacing[n.second]);
          }
          limit[i] = parameters.SparseSampleFactor * NthSmallest(around, around.size() / 10);
        }
      },
      SubRange(progress, 0.03, 0.05));
  }
  std::vector<std::uint8_t> layer;
  if (layerTest)
  {
    // The estimate the MLS stage makes too (a sample of 4096 fits).
    const double noise = parameters.NoiseWidth > 0.0
      ? parameters.NoiseWidth
      : EstimateNoise(points, parameters.Threads).Noise;
    if (noise > 0.0)
    {
      std::vector<double> measured;
      const std::vector<double>& allSpacing =
        CloudSpacing(points, cloudSpacing, parameters.Threads, measured);
      std::vector<double> sampleSpacing(sample.size());
      for (std::size_t i = 0; i < sample.size(); ++i)
      {
        sampleSpacing[i] = allSpacing[sample[i]];
      }
      layer = FindSparseLayer(samplePoints,
        tree,
        sampleSpacing,
        parameters.SparseLayerFactor,
        parameters.SparseLayerReachNoiseWidths * noise,
        SparseLayerNearNoiseWidths * noise,
        parameters.Threads,
        SubRange(progress, 0.05, 0.08));
      const auto layered = static_cast<std::size_t>(std::count(layer.begin(), layer.end(), 1));
      if (static_cast<double>(layered) >
        MaximumSparseLayerShare * static_cast<double>(layer.size()))
      {
        surface.Warnings.push_back("the sparse-layer test found " +
          std::to_string(
            std::lround(100.0 * static_cast<double>(layered) / static_cast<double>(layer.size()))) +
          " % of the surface sample sparser than the points around it: the cloud has no denser "
          "sheet to compare with (noise as thick as the shape?), so the test was skipped");
        layer.clear();
      }
    }
  }
  std::vector<Vec3> densePoints;
  for (std::size_t i = 0; i < sample.size(); ++i)
  {
    if (spacing[i] > limit[i])
    {
      ++surface.SparseCount;
    }
    else if (!layer.empty() && layer[i])
    {
      ++surface.SparseLayerCount;
    }
    else
    {
      denseSample.push_back(sample[i]);
      densePoints.push_back(samplePoints[i]);
    }
  }
  samplePoints.swap(densePoints);
}

/** Drops the candidates whose longest edge exceeds MaximumEdgeFactor times the median one. */
void DropLongTriangles(std::vector<std::array<std::uint32_t, 3>>& candidates,
  const std::vector<Vec3>& samplePoints,
  const CoconeParameters& parameters)
{
  std::vector<double> longest(candidates.size());
  for (std::size_t t = 0; t < candidates.size(); ++t)
  {
    const auto& tri = candidates[t];
    longest[t] = std::max({ Distance(samplePoints[tri[0]], samplePoints[tri[1]]),
      Distance(samplePoints[tri[1]], samplePoints[tri[2]]),
      Distance(samplePoints[tri[2]], samplePoints[tri[0]]) });
  }
  std::vector<double> values = longest;
  const double limit = parameters.MaximumEdgeFactor * Median(values);
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (std::size_t t = 0; t < candidates.size(); ++t)
  {
    if (longest[t] <= limit)
    {
      kept.push_back(candidates[t]);
    }
  }
  candidates.swap(kept);
}

/** Drops the candidates with an edge longer than EdgeSpacingFactor times its ends' spacing. */
void DropLongEdges(std::vector<std::array<std::uint32_t, 3>>& candidates,
  const std::vector<Vec3>& samplePoints,
  const CoconeParameters& parameters,
  const ProgressCallback& progress)
{
  const std::vector<double> spacing =
    MeanNeighborDistances(samplePoints, 5, parameters.Threads, SubRange(progress, 0.9, 0.95));
  auto tooLong = [&](std::uint32_t a, std::uint32_t b)
  {
    return Distance(samplePoints[a], samplePoints[b]) >
      parameters.EdgeSpacingFactor * std::min(spacing[a], spacing[b]);
  };
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (const auto& t : candidates)
  {
    if (!tooLong(t[0], t[1]) && !tooLong(t[1], t[2]) && !tooLong(t[2], t[0]))
    {
      kept.push_back(t);
    }
  }
  candidates.swap(kept);
}

/**
 * Keeps a manifold subset of the candidates: greedily, each edge taking at
 * most two triangles, then closes the small holes (MaximumHoleEdges).
 */
void ExtractManifold(std::vector<std::array<std::uint32_t, 3>>& candidates,
  const std::vector<Vec3>& samplePoints,
  const std::vector<Vec3>& pole,
  const CoconeParameters& parameters)
{
  // In canonical order first: the candidates come in the triangulation's
  // storage order, and each with its cell's vertex order, which follow the
  // insertion history (a real scan's thread count changed them), while the
  // greedy choice below breaks ties of its keys by position.
  for (auto& tri : candidates)
  {
    std::sort(tri.begin(), tri.end());
  }
  std::sort(candidates.begin(), candidates.end());
  // Greedy selection: best-aligned triangles first (the worst vertex decides),
  // each edge taking at most two triangles.
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(candidates.size());
  for (std::size_t t = 0; t < candidates.size(); ++t)
  {
    const auto& tri = candidates[t];
    const Vec3 normal = Normalized(Cross(
      samplePoints[tri[1]] - samplePoints[tri[0]], samplePoints[tri[2]] - samplePoints[tri[0]]));
    double worst = 1.0;
    for (std::uint32_t v : tri)
    {
      worst = std::min(worst, std::abs(Dot(normal, pole[v])));
    }
    // Alignment in coarse steps, then the shorter perimeter: among equally
    // plausible triangles the smaller ones tile the surface without folds.
    const double perimeter = Distance(samplePoints[tri[0]], samplePoints[tri[1]]) +
      Distance(samplePoints[tri[1]], samplePoints[tri[2]]) +
      Distance(samplePoints[tri[2]], samplePoints[tri[0]]);
    order.emplace_back(-std::floor(worst * 10.0) * 1e6 + perimeter, t);
  }
  std::sort(order.begin(), order.end());
  std::unordered_map<std::uint64_t, std::uint8_t> edgeUse;
  edgeUse.reserve(3 * candidates.size());
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (const auto& entry : order)
  {
    const auto& tri = candidates[entry.second];
    const std::uint64_t e[3] = {
      EdgeKey(tri[0], tri[1]), EdgeKey(tri[1], tri[2]), EdgeKey(tri[2], tri[0])
    };
    if (edgeUse[e[0]] < 2 && edgeUse[e[1]] < 2 && edgeUse[e[2]] < 2)
    {
      for (std::uint64_t k : e)
      {
        ++edgeUse[k];
      }
      kept.push_back(tri);
    }
  }
  if (parameters.MaximumHoleEdges >= 3)
  {
    // In canonical order: the candidates come in the Delaunay's cell order,
    // which depends on the insertion order, and the closing depends on the
    // triangles' order.
    for (auto& tri : kept)
    {
      std::sort(tri.begin(), tri.end());
    }
    std::sort(kept.begin(), kept.end());
    // Closing a hole can leave its neighbour's loop simple: a few rounds.
    for (int round = 0; round < 4; ++round)
    {
      if (!CloseSmallHoles(
            kept, edgeUse, samplePoints, static_cast<std::size_t>(parameters.MaximumHoleEdges)))
      {
        break;
      }
    }
  }
  candidates.swap(kept);
}

/**
 * Drops the closed pieces with fewer than 1 % of the largest piece's
 * triangles and fewer than 64: single cells or small clusters that the
 * labelling left inside in the noise (a separate object of a scene has more).
 * A dropped piece is closed, so what stays is closed too.
 */
void DropBubbles(std::vector<std::array<std::uint32_t, 3>>& triangles)
{
  const std::size_t count = triangles.size();
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> byEdge;
  byEdge.reserve(3 * count);
  for (std::size_t t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      byEdge[EdgeKey(triangles[t][k], triangles[t][(k + 1) % 3])].push_back(t);
    }
  }
  std::vector<std::int64_t> piece(count, -1);
  std::vector<std::size_t> sizes, stack;
  for (std::size_t seed = 0; seed < count; ++seed)
  {
    if (piece[seed] >= 0)
    {
      continue;
    }
    const auto id = static_cast<std::int64_t>(sizes.size());
    sizes.push_back(0);
    piece[seed] = id;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const std::size_t t = stack.back();
      stack.pop_back();
      ++sizes.back();
      for (int k = 0; k < 3; ++k)
      {
        for (std::size_t u : byEdge[EdgeKey(triangles[t][k], triangles[t][(k + 1) % 3])])
        {
          if (piece[u] < 0)
          {
            piece[u] = id;
            stack.push_back(u);
          }
        }
      }
    }
  }
  if (sizes.empty())
  {
    return;
  }
  const std::size_t largest = *std::max_element(sizes.begin(), sizes.end());
  std::vector<std::array<std::uint32_t, 3>> kept;
  kept.reserve(count);
  for (std::size_t t = 0; t < count; ++t)
  {
    if (100 * sizes[piece[t]] >= largest || sizes[piece[t]] >= 64)
    {
      kept.push_back(triangles[t]);
    }
  }
  triangles.swap(kept);
}

/**
 * Drops the pieces smaller than MinimumComponentFraction of the largest whose
 * median edge is SparseComponentEdgeFactor times the largest piece's.
 */
void DropSparsePieces(std::vector<std::array<std::uint32_t, 3>>& candidates,
  const std::vector<Vec3>& samplePoints,
  const CoconeParameters& parameters)
{
  // Union-find over the vertices of the remaining triangles.
  std::vector<std::uint32_t> parent(samplePoints.size());
  for (std::uint32_t i = 0; i < parent.size(); ++i)
  {
    parent[i] = i;
  }
  auto find = [&](std::uint32_t x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  for (const auto& t : candidates)
  {
    for (int k = 1; k < 3; ++k)
    {
      const std::uint32_t a = find(t[0]), b = find(t[k]);
      if (a != b)
      {
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::vector<std::uint8_t> used(samplePoints.size(), 0);
  for (const auto& t : candidates)
  {
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  std::vector<std::size_t> size(samplePoints.size(), 0);
  std::size_t largest = 0;
  for (std::uint32_t v = 0; v < samplePoints.size(); ++v)
  {
    if (used[v])
    {
      largest = std::max(largest, ++size[find(v)]);
    }
  }
  const double minimum = parameters.MinimumComponentFraction * static_cast<double>(largest);
  // A small piece is dropped only when its edges are long against the largest
  // piece's: outliers that reached the sample are far apart, while a tree
  // beside a building or a small object in a room is sampled like the rest.
  std::vector<std::uint8_t> drop(samplePoints.size(), 0);
  std::vector<std::vector<double>> edges(samplePoints.size());
  std::uint32_t largestRoot = 0;
  for (std::uint32_t v = 0; v < samplePoints.size(); ++v)
  {
    if (used[v] && find(v) == v && size[v] == largest)
    {
      largestRoot = v;
      break;
    }
  }
  for (const auto& t : candidates)
  {
    const std::uint32_t root = find(t[0]);
    if (root == largestRoot || static_cast<double>(size[root]) < minimum)
    {
      for (int k = 0; k < 3; ++k)
      {
        edges[root].push_back(Distance(samplePoints[t[k]], samplePoints[t[(k + 1) % 3]]));
      }
    }
  }
  const double reference = Median(edges[largestRoot]);
  for (std::uint32_t v = 0; v < samplePoints.size(); ++v)
  {
    if (v != largestRoot && !edges[v].empty())
    {
      drop[v] = parameters.SparseComponentEdgeFactor <= 0.0 ||
          Median(edges[v]) > parameters.SparseComponentEdgeFactor * reference
        ? 1
        : 0;
    }
  }
  std::vector<std::array<std::uint32_t, 3>> kept;
  for (const auto& t : candidates)
  {
    if (!drop[find(t[0])])
    {
      kept.push_back(t);
    }
  }
  candidates.swap(kept);
}
} // namespace

TriangleSurface ReconstructCoconeSurface(const std::vector<Vec3>& points,
  const std::vector<std::uint32_t>& sample,
  const CoconeParameters& parameters,
  const ProgressCallback& progress,
  const std::vector<double>& cloudSpacing,
  const std::vector<Vec3>& outward)
{
  parameters.Validate();
  TriangleSurface surface;
  std::vector<Vec3> samplePoints;
  samplePoints.reserve(sample.size());
  for (std::uint32_t index : sample)
  {
    samplePoints.push_back(points[index]);
  }
  std::vector<std::uint32_t> denseSample;
  const std::vector<std::uint32_t>* used = &sample;
  if ((parameters.SparseSampleFactor > 0.0 || parameters.SparseLayerFactor > 0.0) &&
    samplePoints.size() > 5)
  {
    ThinOutSample(
      points, sample, parameters, progress, cloudSpacing, samplePoints, denseSample, surface);
    used = &denseSample;
  }
  if (samplePoints.size() < 5 || AffineDimension(samplePoints) < 3)
  {
    surface.Warnings.push_back("the surface sample does not span 3D: no preliminary surface");
    return surface;
  }
  std::vector<Vec3> pole;
  std::vector<std::array<std::uint32_t, 3>> candidates;
  bool spans3D = false;
  const bool watertight = parameters.Watertight && outward.size() == points.size();
  if (parameters.Watertight && !watertight)
  {
    surface.Warnings.push_back(
      "a watertight surface needs oriented normals: the Cocone candidates are returned instead");
  }
  std::vector<Vec3> sampleOutward;
  if (watertight)
  {
    sampleOutward.reserve(used->size());
    for (std::uint32_t index : *used)
    {
      sampleOutward.push_back(Normalized(outward[index]));
    }
  }
  // The triangulation type of the classification of the whole cloud, not the
  // one the sample's size alone would pick: glibc and TBB's allocator do not
  // share freed memory, and at 1M a sequential triangulation of the 80K
  // sample after the parallel one of the million points left 90 MB more
  // resident (1.25 against 1.16 GB at the peak).
  cgal::WithTriangulation(points.size(),
    parameters.Threads,
    [&](auto& triangulation)
    {
      spans3D = FindCoconeCandidates(samplePoints,
        parameters,
        progress,
        triangulation,
        pole,
        candidates,
        watertight ? &sampleOutward : nullptr);
    });
  if (!spans3D)
  {
    surface.Warnings.push_back("the surface sample does not span 3D: no preliminary surface");
    return surface;
  }
  if (watertight)
  {
    // Closed by construction: pruning would open it.
    DropBubbles(candidates);
  }
  else if (!candidates.empty())
  {
    if (parameters.MaximumEdgeFactor > 0.0)
    {
      DropLongTriangles(candidates, samplePoints, parameters);
    }
    if (parameters.EdgeSpacingFactor > 0.0 && !candidates.empty())
    {
      DropLongEdges(candidates, samplePoints, parameters, progress);
    }
    if (parameters.Manifold && !candidates.empty())
    {
      ExtractManifold(candidates, samplePoints, pole, parameters);
    }
    if (parameters.MinimumComponentFraction > 0.0 && !candidates.empty())
    {
      DropSparsePieces(candidates, samplePoints, parameters);
    }
  }
  surface.Triangles.reserve(candidates.size());
  for (auto tri : candidates)
  {
    for (auto& v : tri)
    {
      v = (*used)[v];
    }
    // Vertex ids in increasing order: CGAL's vertex order within a cell (hence
    // a triangle's orientation) depends on the insertion order, this does not.
    // Cocone gives no consistent orientation anyway; the closed surface does,
    // so there the smallest id goes first and the winding stays.
    if (watertight)
    {
      std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    }
    else
    {
      std::sort(tri.begin(), tri.end());
    }
    surface.Triangles.push_back(tri);
  }
  std::sort(surface.Triangles.begin(), surface.Triangles.end());
  if (surface.Triangles.empty())
  {
    surface.Warnings.push_back("Cocone found no candidate triangle");
  }
  Report(progress, 1.0);
  return surface;
}

void OrientTriangles(std::vector<std::array<std::uint32_t, 3>>& triangles,
  const std::vector<Vec3>& points,
  const std::vector<Vec3>& outward)
{
  if (outward.size() != points.size())
  {
    return;
  }
  for (auto& t : triangles)
  {
    const Vec3 direction = outward[t[0]] + outward[t[1]] + outward[t[2]];
    const Vec3 normal = Cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    if (Dot(normal, direction) < 0.0)
    {
      std::swap(t[1], t[2]);
    }
  }
}
} // namespace dmls
