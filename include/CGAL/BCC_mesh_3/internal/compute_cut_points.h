// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_COMPUTE_CUT_POINTS_H
#define CGAL_BCC_MESH_3_INTERNAL_COMPUTE_CUT_POINTS_H

// Stage 4: a cut point on every lattice edge whose ends have signs + and -. An edge the surface
// crosses several times keeps the crossing nearest to its inside end (see doc/BCC_mesh_3/decisions.md).

#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/huge_pages.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>
#include <CGAL/BCC_mesh_3/internal/predicates.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

struct Cut_edge
{
  Node_id inside, outside;
  Crossing_parameter crossing;
  double t; // crossing.t(), kept: it may need exact arithmetic, and every cut tetrahedron around the edge asks
};

// Cut edges sorted by their (smaller id, larger id) key, so lookups are deterministic binary searches.
struct Cut_points
{
  std::vector<std::uint64_t> keys;
  std::vector<Cut_edge> edges;

  static std::uint64_t key(Node_id u, Node_id v)
  {
    if(u > v)
      std::swap(u, v);
    return (std::uint64_t(u) << 32) | v;
  }

  std::size_t find(Node_id u, Node_id v) const
  {
    const auto it = std::lower_bound(keys.begin(), keys.end(), key(u, v));
    CGAL_assertion(it != keys.end() && *it == key(u, v));
    return std::size_t(it - keys.begin());
  }
};

template <class Lattice, class Oracle>
void compute_cut_points(const Lattice& lattice, const std::vector<std::int8_t>& signs,
                        const Oracle& oracle, Cut_points& cuts)
{
  cuts.keys = parallel_gather<std::uint64_t>(
    lattice.tets.size(), [&](std::size_t first, std::size_t last, std::vector<std::uint64_t>& keys) {
      for(std::size_t t = first; t < last; ++t)
        for(const auto& e : tet_edge_ends)
        {
          const Node_id u = lattice.tets[t][e[0]], v = lattice.tets[t][e[1]];
          if(signs[u] * signs[v] < 0)
            keys.push_back(Cut_points::key(u, v));
        }
    });
  parallel_sort(cuts.keys);
  cuts.keys.erase(std::unique(cuts.keys.begin(), cuts.keys.end()), cuts.keys.end());

  reserve_in_huge_pages(cuts.edges, cuts.keys.size());
  cuts.edges.resize(cuts.keys.size());
  parallel_for_blocks(cuts.keys.size(), [&](std::size_t first, std::size_t last) {
    std::vector<std::array<Coord3, 2> > segments;
    std::vector<Crossing_parameter> crossings;
    for(std::size_t i = first; i < last; ++i)
    {
      Node_id u = Node_id(cuts.keys[i] >> 32), v = Node_id(cuts.keys[i] & 0xFFFFFFFFu);
      if(signs[u] < 0)
        std::swap(u, v);
      cuts.edges[i].inside = u;
      cuts.edges[i].outside = v;
      segments.push_back({lattice.nodes[u], lattice.nodes[v]});
    }
    oracle.crossings(segments, crossings);
    for(std::size_t i = first; i < last; ++i)
    {
      cuts.edges[i].crossing = crossings[i - first];
      cuts.edges[i].t = cuts.edges[i].crossing.t();
    }
  }, 256);
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_COMPUTE_CUT_POINTS_H
