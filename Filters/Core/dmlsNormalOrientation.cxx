// SPDX-FileCopyrightText: 2026 DelaunayMLS contributors
// SPDX-License-Identifier: GPL-3.0-or-later
#include "dmlsNormalOrientation.h"

#include "dmlsParallel.h"
#include "dmlsSelection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>

namespace dmls
{
namespace
{
/** An edge of the k-nearest graph, weighted by |cos| between its ends' normals. */
struct Edge
{
  double Weight;
  std::uint32_t A, B;
};

/** Heavier first, ties by their ends: a total order, whatever the thread count. */
bool Heavier(const Edge& x, const Edge& y)
{
  if (x.Weight != y.Weight)
  {
    return x.Weight > y.Weight;
  }
  return x.A != y.A ? x.A < y.A : x.B < y.B;
}

/**
 * Heaviest first: a radix sort on the leading 32 bits of the weights (in
 * [0, 1], where larger doubles have larger bit patterns), then each run of
 * equal leading bits by the full order. The same sequence as std::sort with
 * Heavier, without its comparisons of random weights, whose branches
 * mispredict.
 */
void SortHeaviestFirst(std::vector<Edge>& edges)
{
  auto key = [](const Edge& edge)
  {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &edge.Weight, sizeof bits);
    return ~static_cast<std::uint32_t>(bits >> 32); // descending
  };
  std::vector<Edge> buffer(edges.size());
  for (int shift = 0; shift < 32; shift += 8)
  {
    std::array<std::size_t, 257> start{};
    for (const Edge& edge : edges)
    {
      ++start[((key(edge) >> shift) & 0xff) + 1];
    }
    if (std::find(start.begin() + 1, start.end(), edges.size()) != start.end())
    {
      continue; // one byte value for all: the pass would not move anything
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    for (const Edge& edge : edges)
    {
      buffer[start[(key(edge) >> shift) & 0xff]++] = edge;
    }
    edges.swap(buffer);
  }
  for (std::size_t first = 0; first < edges.size();)
  {
    std::size_t last = first + 1;
    while (last < edges.size() && key(edges[last]) == key(edges[first]))
    {
      ++last;
    }
    if (last - first > 1)
    {
      std::sort(edges.begin() + static_cast<std::ptrdiff_t>(first),
        edges.begin() + static_cast<std::ptrdiff_t>(last),
        Heavier);
    }
    first = last;
  }
}

std::uint32_t FindRoot(std::vector<std::uint32_t>& parent, std::uint32_t x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/** Each node's k nearest other nodes (itself where fewer exist), k per node. */
std::vector<std::uint32_t> NearestNodes(const std::vector<Vec3>& nodePositions,
  const KdTree& tree,
  std::size_t k,
  int threads)
{
  const std::size_t m = nodePositions.size();
  std::vector<std::uint32_t> nearest(m * k);
  ParallelFor(m,
    threads,
    [&](std::size_t begin, std::size_t end)
    {
      std::vector<std::pair<double, KdTree::Index>> found;
      double reach = 0.0;
      for (std::size_t a = begin; a < end; ++a)
      {
        tree.KNearestNear(nodePositions[a], k, found, static_cast<std::int64_t>(a), reach);
        for (std::size_t t = 0; t < k; ++t)
        {
          nearest[a * k + t] = t < found.size() ? found[t].second : static_cast<std::uint32_t>(a);
        }
      }
    },
    {});
  return nearest;
}

/**
 * The graph's edges, in sorted runs: each thread gathers and sorts the edges
 * of its own nodes, and the spanning forest merges the runs as it goes.
 */
std::vector<std::vector<Edge>> SortedEdgeRuns(const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& normals,
  const std::vector<std::uint32_t>& nearest,
  std::size_t k,
  int threads)
{
  const std::size_t m = nodes.size();
  auto isNeighbor = [&](std::size_t of, std::size_t other)
  {
    const auto begin = nearest.begin() + static_cast<std::ptrdiff_t>(of * k);
    return std::find(begin, begin + static_cast<std::ptrdiff_t>(k), other) !=
      begin + static_cast<std::ptrdiff_t>(k);
  };
  const std::size_t runs = std::max<std::size_t>(
    1, std::min<std::size_t>(static_cast<std::size_t>(ResolveThreadCount(threads)), m / 65536));
  std::vector<std::vector<Edge>> runEdges(runs);
  ParallelRuns(runs,
    [&](std::size_t r)
    {
      std::vector<Edge>& own = runEdges[r];
      own.reserve((m * (r + 1) / runs - m * r / runs) * k);
      for (std::size_t a = m * r / runs; a < m * (r + 1) / runs; ++a)
      {
        const Vec3& na = normals[nodes[a]];
        for (std::size_t t = 0; t < k; ++t)
        {
          const std::uint32_t b = nearest[a * k + t];
          // A pair that are each other's neighbours enters once, from its lower end.
          if (b != a && (b > a || !isNeighbor(b, a)))
          {
            own.push_back({ std::abs(Dot(na, normals[nodes[b]])),
              static_cast<std::uint32_t>(std::min<std::size_t>(a, b)),
              static_cast<std::uint32_t>(std::max<std::size_t>(a, b)) });
          }
        }
      }
      SortHeaviestFirst(own);
    });
  return runEdges;
}

/** A spanning forest as adjacency lists, and the pieces it is cut into. */
struct SpanningForest
{
  std::vector<std::size_t> Offset;
  std::vector<std::uint32_t> Adjacent;
  /** Per node: its piece, numbered from 0 in the order of the nodes' first appearance. */
  std::vector<std::uint32_t> Piece;
  std::uint32_t Pieces = 0;
};

/**
 * Kruskal over the merged runs (heaviest first). The tree is cut into pieces
 * where it has to cross a bend (sharp edges, thin parts, unreliable normals):
 * each piece is voted on separately, so a wrong sign cannot travel far.
 * Measured: lower cuts flip more normals (Documentation/measurements.md).
 */
SpanningForest MaximumSpanningForest(std::vector<std::vector<Edge>>& runEdges, std::size_t m)
{
  const std::size_t runs = runEdges.size();
  std::vector<std::size_t> runNext(runs, 0);
  // The heaviest edge not yet taken from any run, or null when all are taken.
  auto nextEdge = [&]() -> const Edge*
  {
    std::size_t best = runs;
    for (std::size_t r = 0; r < runs; ++r)
    {
      if (runNext[r] < runEdges[r].size() &&
        (best == runs || Heavier(runEdges[r][runNext[r]], runEdges[best][runNext[best]])))
      {
        best = r;
      }
    }
    return best == runs ? nullptr : &runEdges[best][runNext[best]++];
  };
  std::vector<std::uint32_t> forest(m), pieceOf(m);
  std::iota(forest.begin(), forest.end(), 0u);
  std::iota(pieceOf.begin(), pieceOf.end(), 0u);
  constexpr double cut = 0.95;
  SpanningForest result;
  std::vector<std::size_t>& treeOffset = result.Offset;
  treeOffset.assign(m + 1, 0);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> treeEdges;
  treeEdges.reserve(m);
  for (const Edge* edge = nextEdge(); edge; edge = nextEdge())
  {
    const std::uint32_t ra = FindRoot(forest, edge->A), rb = FindRoot(forest, edge->B);
    if (ra == rb)
    {
      continue;
    }
    forest[std::max(ra, rb)] = std::min(ra, rb);
    treeEdges.emplace_back(edge->A, edge->B);
    const bool spanning = treeEdges.size() + 1 == m; // the lighter edges add nothing
    ++treeOffset[edge->A + 1];
    ++treeOffset[edge->B + 1];
    if (edge->Weight >= cut)
    {
      const std::uint32_t pa = FindRoot(pieceOf, edge->A), pb = FindRoot(pieceOf, edge->B);
      pieceOf[std::max(pa, pb)] = std::min(pa, pb);
    }
    if (spanning)
    {
      break;
    }
  }
  std::vector<std::vector<Edge>>().swap(runEdges);
  for (std::size_t a = 0; a < m; ++a)
  {
    treeOffset[a + 1] += treeOffset[a];
  }
  std::vector<std::uint32_t>& treeAdjacent = result.Adjacent;
  treeAdjacent.assign(treeOffset[m], 0);
  {
    std::vector<std::size_t> fill(treeOffset.begin(), treeOffset.end() - 1);
    for (const auto& te : treeEdges)
    {
      treeAdjacent[fill[te.first]++] = te.second;
      treeAdjacent[fill[te.second]++] = te.first;
    }
  }
  std::vector<std::uint32_t> pieceNumber(m, std::numeric_limits<std::uint32_t>::max());
  result.Piece.assign(m, 0);
  for (std::uint32_t a = 0; a < m; ++a)
  {
    std::uint32_t& number = pieceNumber[FindRoot(pieceOf, a)];
    if (number == std::numeric_limits<std::uint32_t>::max())
    {
      number = result.Pieces++;
    }
    result.Piece[a] = number;
  }
  return result;
}

/** Signs along the forest from the lowest index of each tree: +1 keeps a normal, -1 flips it. */
std::vector<std::int8_t> PropagateSigns(const SpanningForest& forest,
  const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& normals)
{
  const std::size_t m = nodes.size();
  const std::vector<std::size_t>& treeOffset = forest.Offset;
  const std::vector<std::uint32_t>& treeAdjacent = forest.Adjacent;
  std::vector<std::int8_t> sign(m, 0);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t root = 0; root < m; ++root)
  {
    if (sign[root] != 0)
    {
      continue;
    }
    sign[root] = 1;
    stack.push_back(root);
    while (!stack.empty())
    {
      const std::uint32_t from = stack.back();
      stack.pop_back();
      for (std::size_t e = treeOffset[from]; e < treeOffset[from + 1]; ++e)
      {
        const std::uint32_t to = treeAdjacent[e];
        if (sign[to] == 0)
        {
          const bool agree = Dot(normals[nodes[from]], normals[nodes[to]]) >= 0.0;
          sign[to] = static_cast<std::int8_t>(agree ? sign[from] : -sign[from]);
          stack.push_back(to);
        }
      }
    }
  }
  return sign;
}
} // namespace

std::vector<std::uint8_t> OrientAlongSpanningTree(const std::vector<std::uint32_t>& nodes,
  const std::vector<Vec3>& nodePositions,
  const KdTree& tree,
  std::vector<Vec3>& normals,
  const std::vector<Vec3>& inside,
  int threads)
{
  const std::size_t m = nodes.size();
  std::vector<std::uint8_t> flipped(m, 0);
  if (m < 2)
  {
    return flipped;
  }
  constexpr std::size_t neighborCount = 8;
  const std::size_t k = std::min(neighborCount, m - 1);
  const std::vector<std::uint32_t> nearest = NearestNodes(nodePositions, tree, k, threads);
  // Maximum spanning forest of the k-nearest graph weighted by |cos| between
  // normals (Kruskal). Edges are ordered by weight, ties by their ends, so the
  // forest does not depend on the thread count.
  std::vector<std::vector<Edge>> runEdges = SortedEdgeRuns(nodes, normals, nearest, k, threads);
  const SpanningForest forest = MaximumSpanningForest(runEdges, m);
  const std::vector<std::int8_t> sign = PropagateSigns(forest, nodes, normals);
  std::vector<double> vote(forest.Pieces, 0.0);
  for (std::size_t a = 0; a < m; ++a)
  {
    vote[forest.Piece[a]] += sign[a] * Dot(normals[nodes[a]], inside[nodes[a]]);
  }
  for (std::size_t a = 0; a < m; ++a)
  {
    // Normals must point away from the inside: a piece voting "inward" flips.
    if ((sign[a] < 0) != (vote[forest.Piece[a]] > 0.0))
    {
      normals[nodes[a]] = -1.0 * normals[nodes[a]];
      flipped[a] = 1;
    }
  }
  return flipped;
}
} // namespace dmls
