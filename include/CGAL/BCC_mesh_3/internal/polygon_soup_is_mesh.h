// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_POLYGON_SOUP_IS_MESH_H
#define CGAL_BCC_MESH_3_INTERNAL_POLYGON_SOUP_IS_MESH_H

// Before the pipeline: whether a repaired polygon soup is a polygon mesh, the answer of
// Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh() computed on sorted arrays. CGAL's function keeps the
// directed edges in a std::set and walks each vertex's fan through std::set and std::map: 0.25 s for bunny00's
// 75k triangles, more than the oracle stage. Here the same conditions take one sort of the directed edges and a
// union-find over the polygon corners (doc/BCC_mesh_3/decisions.md, "Checking the input soup").

#include <CGAL/BCC_mesh_3/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// whether some vertex is twice in `polygon`
template <class Polygon>
bool has_repeated_vertex(const Polygon& polygon)
{
  const std::size_t n = polygon.size();
  if(n <= 16)
  {
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = i + 1; j < n; ++j)
        if(polygon[i] == polygon[j])
          return true;
    return false;
  }
  std::vector<std::size_t> sorted(polygon.begin(), polygon.end());
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

// Whether `polygons` (vertex indices) form an oriented polygon mesh, as is_polygon_soup_a_polygon_mesh() decides:
// every polygon has at least three vertices, none twice; no directed edge is in two polygons, so an edge has at
// most two polygons, of opposite orientations; and the polygons around each vertex form a single fan (open or
// closed), in which consecutive polygons share an edge at the vertex.
template <class PolygonRange>
bool is_polygon_soup_a_polygon_mesh(const PolygonRange& polygons)
{
  // the directed edges (from, to, corner of `from`, corner of `to`), corners numbered polygon after polygon
  std::vector<std::array<std::size_t, 4> > edges;
  std::size_t corners = 0;
  for(const auto& polygon : polygons)
  {
    const std::size_t n = polygon.size();
    if(n < 3 || has_repeated_vertex(polygon))
      return false;
    for(std::size_t j = 0; j < n; ++j)
    {
      const std::size_t k = (j + 1) % n;
      edges.push_back({std::size_t(polygon[j]), std::size_t(polygon[k]), corners + j, corners + k});
    }
    corners += n;
  }
  parallel_sort(edges);
  const auto same_edge = [](const std::array<std::size_t, 4>& a, const std::array<std::size_t, 4>& b) {
    return a[0] == b[0] && a[1] == b[1];
  };
  if(std::adjacent_find(edges.begin(), edges.end(), same_edge) != edges.end())
    return false;

  // The corners of v in the polygons of the edges v -> w and w -> v share the edge vw: joined, the corners of a
  // regular vertex are connected. Each corner of v starts one edge, so a vertex's corners are its run of `edges`.
  std::vector<std::size_t> parent(corners);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const auto root = [&parent](std::size_t c) {
    while(parent[c] != c)
      c = parent[c] = parent[parent[c]];
    return c;
  };
  for(std::size_t first = 0, last = 0; first < edges.size(); first = last)
  {
    const std::size_t v = edges[first][0];
    std::size_t joins = 0; // of two different fans of v into one
    for(last = first; last < edges.size() && edges[last][0] == v; ++last)
    {
      const std::array<std::size_t, 4> reverse = {edges[last][1], v, 0, 0};
      const auto r = std::lower_bound(edges.begin(), edges.end(), reverse);
      if(r == edges.end() || (*r)[0] != reverse[0] || (*r)[1] != v)
        continue;
      const std::size_t a = root(edges[last][2]), b = root((*r)[3]);
      if(a != b)
      {
        parent[a] = b;
        ++joins;
      }
    }
    const std::size_t fans = (last - first) - joins;
    if(fans != 1)
      return false;
  }
  return true;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_POLYGON_SOUP_IS_MESH_H
