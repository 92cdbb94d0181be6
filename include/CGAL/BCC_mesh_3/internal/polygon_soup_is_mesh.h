// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_POLYGON_SOUP_IS_MESH_H
#define CGAL_BCC_MESH_3_INTERNAL_POLYGON_SOUP_IS_MESH_H

// Before the pipeline: the input soup's repair, skipped where it would change nothing, and whether the repaired soup
// is a polygon mesh, the answer of Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh() computed on arrays.
// CGAL's function keeps the directed edges in a std::set and walks each vertex's fan through std::set and std::map:
// 0.25 s for bunny00's 75k triangles, more than the oracle stage. Here the same conditions take the directed edges
// filed under their first vertex and a union-find over the polygon corners (doc/BCC_mesh_3/decisions.md, "Checking
// the input soup").

#include <CGAL/BCC_mesh_3/internal/scan_repeats.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <numeric>
#include <type_traits>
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
  std::size_t corners = 0, vertices = 0;
  for(const auto& polygon : polygons)
  {
    if(polygon.size() < 3 || has_repeated_vertex(polygon))
      return false;
    corners += polygon.size();
    for(const auto v : polygon)
      vertices = (std::max)(vertices, std::size_t(v) + 1);
  }
  // The directed edges filed under their first vertex, each row sorted by the second: an edge's reverse is then
  // found in the short row of its second vertex. A row for every index up to the largest, as the polygons index a
  // range of points. Corners are numbered polygon after polygon.
  struct Edge
  {
    std::size_t to, from_corner, to_corner;
  };
  std::vector<std::size_t> row(vertices + 1, 0);
  for(const auto& polygon : polygons)
    for(const auto v : polygon)
      ++row[std::size_t(v) + 1];
  std::partial_sum(row.begin(), row.end(), row.begin());
  std::vector<std::size_t> next(row.begin(), row.end() - 1);
  std::vector<Edge> edges(corners);
  std::size_t corner = 0;
  for(const auto& polygon : polygons)
  {
    const std::size_t n = polygon.size();
    for(std::size_t j = 0; j < n; ++j)
    {
      const std::size_t k = (j + 1) % n;
      edges[next[std::size_t(polygon[j])]++] = {std::size_t(polygon[k]), corner + j, corner + k};
    }
    corner += n;
  }
  const auto by_to = [](const Edge& a, const Edge& b) { return a.to < b.to; };
  parallel_for_blocks(vertices, [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
      std::sort(edges.begin() + std::ptrdiff_t(row[v]), edges.begin() + std::ptrdiff_t(row[v + 1]), by_to);
  });

  // The corners of v in the polygons of the edges v -> w and w -> v share the edge vw: joined, the corners of a
  // regular vertex are connected. Each corner of v starts one edge, so a vertex's corners are its row, and the
  // union-find of one vertex touches no other's corners.
  std::vector<std::size_t> parent(corners);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const auto root = [&parent](std::size_t c) {
    while(parent[c] != c)
      c = parent[c] = parent[parent[c]];
    return c;
  };
  return all_of_parallel(vertices, [&](const std::size_t v) {
    const auto first = edges.begin() + std::ptrdiff_t(row[v]), last = edges.begin() + std::ptrdiff_t(row[v + 1]);
    if(first == last)
      return true; // a point of no polygon
    if(std::adjacent_find(first, last, [](const Edge& a, const Edge& b) { return a.to == b.to; }) != last)
      return false;
    std::size_t joins = 0; // of two different fans of v into one
    for(auto e = first; e != last; ++e)
    {
      const auto w_first = edges.begin() + std::ptrdiff_t(row[e->to]),
                 w_last = edges.begin() + std::ptrdiff_t(row[e->to + 1]);
      const auto r = std::lower_bound(w_first, w_last, Edge{v, 0, 0}, by_to);
      if(r == w_last || r->to != v)
        continue;
      const std::size_t a = root(e->from_corner), b = root(r->to_corner);
      if(a != b)
      {
        parent[a] = b;
        ++joins;
      }
    }
    return std::size_t(last - first) - joins == 1;
  });
}

// whether two polygons have the same vertices (in any order), by a hash set of the vertex sets
template <class PolygonRange>
bool has_polygons_on_the_same_vertices(const PolygonRange& polygons)
{
  const auto polygon_at = [&polygons](const std::size_t i) -> const auto& { return *std::next(polygons.begin(), i); };
  const auto vertex_set_hash = [&](const std::size_t i) {
    std::uint64_t sum = 0, mixed = 0; // both independent of the order
    for(const auto v : polygon_at(i))
    {
      const std::uint64_t h = (std::uint64_t(v) + 1) * 0x9E3779B97F4A7C15ull;
      sum += h;
      mixed ^= h ^ (h >> 29);
    }
    const std::uint64_t h = (sum ^ (mixed * 0xC2B2AE3D27D4EB4Full)) * 0x165667B19E3779F9ull;
    return std::size_t(h ^ (h >> 32));
  };
  const auto same_vertices = [&](const std::size_t a, const std::size_t b) {
    const auto &p = polygon_at(a), &q = polygon_at(b);
    return p.size() == q.size() && std::is_permutation(p.begin(), p.end(), q.begin());
  };
  return !scan_repeats(std::size_t(std::distance(polygons.begin(), polygons.end())), vertex_set_hash, same_vertices,
                       [](std::size_t) {}, [](std::size_t) { return false; });
}

// Polygon_mesh_processing::repair_polygon_soup(), skipped where it changes nothing: on a soup that is a polygon
// mesh already (which also rules out polygons of fewer than three vertices or with a vertex twice), whose points
// are pairwise distinct (a point repeated would be merged, and its polygons then simplified or split) and all used
// (unused ones would be removed), and which has no two polygons on the same vertices (one would be removed). Beyond
// the polygon-mesh answer, which is wanted anyway, the checks take a few milliseconds where the repair took 0.03 s
// (bunny00). Points of other coordinate types than double are always repaired. Returns whether the soup, repaired,
// is a polygon mesh, and says in `repaired` whether the repair ran.
template <class PointRange, class PolygonRange>
bool repair_polygon_soup_into_polygon_mesh(PointRange& points, PolygonRange& polygons, bool& repaired)
{
  using Point = typename std::iterator_traits<typename PointRange::iterator>::value_type;
  repaired = false;
  if constexpr(std::is_same<typename Kernel_traits<Point>::Kernel::FT, double>::value)
  {
    // the cheap checks first: a soup that fails one goes to the repair without a polygon-mesh check before it
    std::vector<bool> used(points.size(), false);
    bool indices_in_range = true;
    for(const auto& polygon : polygons)
      for(const auto v : polygon)
        if(std::size_t(v) < used.size())
          used[std::size_t(v)] = true;
        else
          indices_in_range = false;
    const auto coordinates = [&points](const std::size_t i) {
      const Point& p = points[i];
      return Coord3{p.x(), p.y(), p.z()};
    };
    if(indices_in_range && std::find(used.begin(), used.end(), false) == used.end() &&
       scan_repeated_coordinates(points.size(), coordinates, [](std::size_t) {}, [](std::size_t) { return false; }) &&
       !has_polygons_on_the_same_vertices(polygons) && is_polygon_soup_a_polygon_mesh(polygons))
      return true;
  }
  Polygon_mesh_processing::repair_polygon_soup(points, polygons);
  repaired = true;
  return is_polygon_soup_a_polygon_mesh(polygons);
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_POLYGON_SOUP_IS_MESH_H
