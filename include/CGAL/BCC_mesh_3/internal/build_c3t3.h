// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_BUILD_C3T3_H
#define CGAL_BCC_MESH_3_INTERNAL_BUILD_C3T3_H

// Stage 7: tetrahedron soup -> Mesh_complex_3_in_triangulation_3.
//
// The triangulation data structure is written directly from the soup. CGAL's
// `build_triangulation<Tr,false>()` (<CGAL/Mesh_3/tet_soup_to_c3t3.h>) does the same job through a
// boost::unordered_map from facets to std::vector: on a 998,250-tet Kuhn box (one thread, -O2, shared
// 2-core machine) it took 3.0-6.1 s plus 0.5 s for tds().is_valid(), against 1.6 s here in total
// (0.75 s when the process reuses memory it has freed). Of those 1.6 s, ~0.75 s is the first touch of
// the ~300 MB of cells (296 bytes each; that machine pays ~2.6 s per GB of fresh pages) and ~0.55 s is
// tds().is_valid(); matching the faces takes ~0.2 s.
// Faces are matched per vertex rather than through a global hash: every face is filed under its
// smallest vertex, and the few faces filed under one vertex are sorted and paired, which keeps the
// work local (the tetrahedra around a vertex are close in memory in lattice order).
// Compact_container::reserve() is not used: in 5.5.1 it leaves the time stamps of the reserved slots
// uninitialised, and the time-stamp assertions inside is_valid() then fail.

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/huge_pages.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>

#include <CGAL/assertions.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// ---------------------------------------------------------------------------------------------
// Face matching (shared with validation.h)
// ---------------------------------------------------------------------------------------------

// Face k of a tetrahedron (t0,t1,t2,t3) is the one opposite t_k. For a positively oriented
// tetrahedron, these vertex triples are oriented with their normal pointing out of it.
constexpr int outward_face_vertices[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// Face ids are 4 * tetrahedron + k, stored on 32 bits.
using Face_id = std::uint32_t;
constexpr Face_id no_face = (std::numeric_limits<Face_id>::max)();

enum class Face_matching_error
{
  NONE,
  TOO_LARGE,              // more than 2^30 - 1 tetrahedra or 2^32 - 1 points
  INDEX_OUT_OF_RANGE,     // a vertex index >= points.size()
  DEGENERATE_TETRAHEDRON, // a repeated vertex index in one tetrahedron
  DUPLICATE_TETRAHEDRON,  // two tetrahedra on the same four vertices
  NON_MANIFOLD_FACE,      // a triangle shared by three or more tetrahedra
  SAME_SIDE_FACE          // two tetrahedra on the same side of their common triangle (overlap or bad orientation)
};

// For every face 4t+k, `opposite[4t+k]` is the id of the same triangle in the other tetrahedron that
// has it, or `no_face` if only one tetrahedron has it. `used[v]` tells whether point v is a vertex of
// some tetrahedron. On error, `bad_tet` gets a tetrahedron involved in the problem.
class Face_matching
{
public:
  std::vector<Face_id> opposite;
  std::vector<std::uint32_t> incident_offsets; // CSR: tetrahedra incident to v are
  std::vector<std::uint32_t> incident_tets;    // incident_tets[incident_offsets[v] .. incident_offsets[v+1])

  bool is_used(std::size_t v) const { return incident_offsets[v + 1] > incident_offsets[v]; }

  Face_matching_error run(const std::size_t number_of_points,
                          const std::vector<std::array<Soup_index, 4> >& tets,
                          std::size_t& bad_tet)
  {
    bad_tet = 0;
    const std::size_t m = tets.size();
    if(m >= (std::size_t(1) << 30) || number_of_points >= std::size_t(no_face))
      return Face_matching_error::TOO_LARGE;

    // vertex -> incident tetrahedra, checking the index tuples on the way
    reserve_in_huge_pages(incident_offsets, number_of_points + 1);
    incident_offsets.assign(number_of_points + 1, 0);
    for(std::size_t t = 0; t < m; ++t)
    {
      const std::array<Soup_index, 4>& T = tets[t];
      for(int j = 0; j < 4; ++j)
      {
        if(T[j] >= number_of_points)
        {
          bad_tet = t;
          return Face_matching_error::INDEX_OUT_OF_RANGE;
        }
        for(int i = 0; i < j; ++i)
          if(T[i] == T[j])
          {
            bad_tet = t;
            return Face_matching_error::DEGENERATE_TETRAHEDRON;
          }
        ++incident_offsets[T[j] + 1];
      }
    }
    for(std::size_t v = 0; v < number_of_points; ++v)
      incident_offsets[v + 1] += incident_offsets[v];
    reserve_in_huge_pages(incident_tets, incident_offsets[number_of_points]);
    incident_tets.resize(incident_offsets[number_of_points]);
    {
      std::vector<std::uint32_t> fill(incident_offsets.begin(), incident_offsets.end() - 1);
      for(std::size_t t = 0; t < m; ++t)
        for(int j = 0; j < 4; ++j)
          incident_tets[fill[tets[t][j]]++] = std::uint32_t(t);
    }

    // Each face is filed under its smallest vertex. The vertices go in chunks, in parallel; a chunk
    // stops at its first error, and the first chunk's is reported, as a loop in vertex order would.
    reserve_in_huge_pages(opposite, 4 * m);
    opposite.assign(4 * m, no_face);
    const std::size_t chunks = (number_of_points + parallel_grain - 1) / parallel_grain;
    std::vector<std::pair<Face_matching_error, std::size_t> > errors(chunks, {Face_matching_error::NONE, 0});
    parallel_for_blocks(chunks, [&](std::size_t first, std::size_t last) {
      std::vector<Entry> local;
      for(std::size_t c = first; c < last; ++c)
        for(std::size_t v = c * parallel_grain;
            v < (std::min)(number_of_points, (c + 1) * parallel_grain) && errors[c].first == Face_matching_error::NONE; ++v)
          errors[c].first = pair_faces_filed_under(v, tets, local, errors[c].second);
    }, 1);
    for(const auto& e : errors)
      if(e.first != Face_matching_error::NONE)
      {
        bad_tet = e.second;
        return e.first;
      }
    return Face_matching_error::NONE;
  }

private:
  struct Entry
  {
    std::uint32_t a, b; // the two other vertices, a < b
    Face_id f;
    bool operator<(const Entry& o) const { return a < o.a || (a == o.a && (b < o.b || (b == o.b && f < o.f))); }
  };

  // Pairs the faces filed under v by sorting them (`local`: scratch space).
  Face_matching_error pair_faces_filed_under(const std::size_t v, const std::vector<std::array<Soup_index, 4> >& tets,
                                             std::vector<Entry>& local, std::size_t& bad_tet)
  {
    local.clear();
    for(std::uint32_t q = incident_offsets[v]; q < incident_offsets[v + 1]; ++q)
    {
      const std::uint32_t t = incident_tets[q];
      const std::array<Soup_index, 4>& T = tets[t];
      for(int k = 0; k < 4; ++k)
      {
        if(T[k] == v)
          continue;
        std::size_t o[2];
        int n = 0;
        for(int j = 0; j < 4; ++j)
          if(j != k && T[j] != v)
            o[n++] = T[j];
        if(o[0] < v || o[1] < v)
          continue;
        if(o[1] < o[0])
          std::swap(o[0], o[1]);
        local.push_back(Entry{std::uint32_t(o[0]), std::uint32_t(o[1]), Face_id(4 * t + k)});
      }
    }
    std::sort(local.begin(), local.end());
    for(std::size_t i = 0; i < local.size();)
    {
      std::size_t j = i + 1;
      while(j < local.size() && local[j].a == local[i].a && local[j].b == local[i].b)
        ++j;
      // same vertex set <=> a common face and the same opposite vertex
      for(std::size_t x = i; x < j; ++x)
        for(std::size_t y = x + 1; y < j; ++y)
          if(opposite_vertex(tets, local[x].f) == opposite_vertex(tets, local[y].f))
          {
            bad_tet = local[y].f / 4;
            return Face_matching_error::DUPLICATE_TETRAHEDRON;
          }
      if(j - i > 2)
      {
        bad_tet = local[i].f / 4;
        return Face_matching_error::NON_MANIFOLD_FACE;
      }
      if(j - i == 2)
      {
        const Face_id f = local[i].f, g = local[i + 1].f;
        if(face_parity(tets, f, v) == face_parity(tets, g, v))
        {
          bad_tet = g / 4;
          return Face_matching_error::SAME_SIDE_FACE;
        }
        opposite[f] = g;
        opposite[g] = f;
      }
      i = j;
    }
    return Face_matching_error::NONE;
  }

public:
  static std::size_t opposite_vertex(const std::vector<std::array<Soup_index, 4> >& tets, Face_id f)
  {
    return tets[f / 4][f % 4];
  }

  // Orientation of the outward triple of face f, seen as (v, p, q) with v one of its vertices:
  // true iff p > q. Two tetrahedra on opposite sides of a triangle see it with opposite parities.
  static bool face_parity(const std::vector<std::array<Soup_index, 4> >& tets, Face_id f, std::size_t v)
  {
    const std::array<Soup_index, 4>& T = tets[f / 4];
    const int* o = outward_face_vertices[f % 4];
    const std::size_t x = T[o[0]], y = T[o[1]], z = T[o[2]];
    if(x == v) return y > z;
    if(y == v) return z > x;
    return x > y;
  }
};

// ---------------------------------------------------------------------------------------------
// Surface patch indices
// ---------------------------------------------------------------------------------------------

template <class T>
struct Is_std_pair : std::false_type {};
template <class A, class B>
struct Is_std_pair<std::pair<A, B> > : std::true_type {};

// Surface patch index of a facet between subdomains a != b (an infinite cell counts as 0).
// - std::pair<I,I>: (min(a,b), max(a,b)).
// - an integral type: 1 for a facet with index 1 on one side (the input surface, seen from inside or
//   from the outside region), 2 for a facet between index 2 and index 0 (the outer face of the
//   outside region); defined only for labels in {0, 1, 2}: other labels make this return false.
template <class Surface_patch_index>
bool make_surface_patch_index(const int a, const int b, Surface_patch_index& out)
{
  const int lo = (std::min)(a, b), hi = (std::max)(a, b);
  if constexpr(Is_std_pair<Surface_patch_index>::value)
  {
    out = Surface_patch_index(typename Surface_patch_index::first_type(lo),
                              typename Surface_patch_index::second_type(hi));
    return true;
  }
  else
  {
    static_assert(std::is_integral<Surface_patch_index>::value,
                  "build_c3t3: Surface_patch_index must be std::pair<I,I> or an integral type");
    if(lo < 0 || hi > 2 || lo == hi)
      return false;
    out = Surface_patch_index((lo == 1 || hi == 1) ? 1 : 2);
    return true;
  }
}

template <class Bare_point, class Point_3>
Bare_point to_bare_point(const Point_3& p)
{
  if constexpr(std::is_convertible<Point_3, Bare_point>::value)
    return Bare_point(p);
  else
    return Bare_point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// ---------------------------------------------------------------------------------------------
// build_c3t3
// ---------------------------------------------------------------------------------------------

// `tds.is_valid()`; with assertions on, CGAL asserts inside is_valid() instead of returning false, so an
// assertion failure is taken as "invalid" as well.
template <class Tds>
bool tds_is_valid(const Tds& tds)
{
  try
  {
    return tds.is_valid();
  }
  catch(const CGAL::Failure_exception&)
  {
    return false;
  }
}

// Fills `c3t3` with the soup: its triangulation has exactly the soup's tetrahedra as finite cells
// (also those with index 0, so that the data structure closes with the infinite vertex, which needs
// the tetrahedra to fill a convex region: the lattice box), plus one infinite cell per hull triangle.
// - cell subdomain index = the soup label; cells with label != 0 are in the complex;
// - every facet whose two cells have different labels (infinite cells count as 0) is in the complex,
//   with the surface patch index of `make_surface_patch_index()`;
// - vertices on a complex facet get dimension 2 and that facet's patch index (the last one seen, if
//   there are several); the others dimension 3 and the label of an incident cell; points that no
//   tetrahedron uses are not inserted, so `number_of_vertices()` may be smaller than `points.size()`.
// Returns false, leaving `c3t3` empty, if the soup is not a closed fill of positively oriented
// tetrahedra (bad indices, a face shared by three tetrahedra or twice from one side, a hull that is not
// a closed 2-manifold, `tds().is_valid()` failing, or a finite cell that is not positively oriented
// according to the triangulation's traits) or if a label has no integral patch encoding.
// The geometry of the fill (that the tetrahedra do not overlap, that the hull is convex) is not
// checked here beyond the orientation: `is_valid_tetrahedron_soup()` in validation.h does that.
// `check_tds` false skips `tds().is_valid()` (a third of the time on a million tetrahedra): only for soups
// that subdivide a ball by construction, such as the mesher's, where the face and hull checks leave
// nothing for it to find (the tests still run it on every complex they build).
template <class C3T3, class Point_3>
bool build_c3t3(const Tetrahedron_soup<Point_3>& soup, C3T3& c3t3, bool check_tds = true)
{
  typedef typename C3T3::Triangulation             Tr;
  typedef typename Tr::Triangulation_data_structure Tds;
  typedef typename Tr::Vertex_handle               Vertex_handle;
  typedef typename Tr::Cell_handle                 Cell_handle;
  typedef typename Tr::Point                       Weighted_point;
  typedef typename Tr::Bare_point                  Bare_point;
  typedef typename C3T3::Subdomain_index           Subdomain_index;
  typedef typename C3T3::Surface_patch_index       Surface_patch_index;
  typedef typename C3T3::Index                     Index;

  c3t3.clear();
  const std::vector<std::array<Soup_index, 4> >& tets = soup.tetrahedra;
  const std::size_t m = tets.size();
  const std::size_t n = soup.points.size();
  if(m == 0 || soup.subdomain_indices.size() != m)
    return false;

  Face_matching matching;
  std::size_t bad_tet;
  if(matching.run(n, tets, bad_tet) != Face_matching_error::NONE)
    return false;
  const std::vector<Face_id>& opposite = matching.opposite;

  auto fail = [&c3t3]() { c3t3.clear(); return false; };

  Tr& tr = c3t3.triangulation();
  Tds& tds = tr.tds();
  tds.clear(); // not tr.clear(), which would create a new infinite vertex
  tds.set_dimension(3); // set_adjacency() checks the face index against the dimension

  // vertices
  tr.set_infinite_vertex(tds.create_vertex());
  std::vector<Vertex_handle> vh(n);
  for(std::size_t v = 0; v < n; ++v)
  {
    if(!matching.is_used(v))
      continue;
    vh[v] = tds.create_vertex();
    vh[v]->set_point(Weighted_point(to_bare_point<Bare_point>(soup.points[v])));
  }

  // geometric validity first (cheap): positively oriented tetrahedra, decided by the triangulation's traits
  {
    typename Tr::Geom_traits::Orientation_3 orientation = tr.geom_traits().orientation_3_object();
    typename Tr::Geom_traits::Construct_point_3 cp = tr.geom_traits().construct_point_3_object();
    const bool all_positive = all_of_parallel(m, [&](std::size_t t) {
      const std::array<Soup_index, 4>& T = tets[t];
      return orientation(cp(vh[T[0]]->point()), cp(vh[T[1]]->point()), cp(vh[T[2]]->point()),
                         cp(vh[T[3]]->point())) == CGAL::POSITIVE;
    });
    if(!all_positive)
      return fail();
  }

  // finite cells and their adjacencies
  std::size_t hull_faces = 0;
  for(Face_id f = 0; f < 4 * m; ++f)
    hull_faces += (opposite[f] == no_face);
  std::vector<Cell_handle> cells(m);
  for(std::size_t t = 0; t < m; ++t)
  {
    const std::array<Soup_index, 4>& T = tets[t];
    cells[t] = tds.create_cell(vh[T[0]], vh[T[1]], vh[T[2]], vh[T[3]]);
  }
  parallel_for_blocks(n, [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
      if(matching.is_used(v))
        vh[v]->set_cell(cells[matching.incident_tets[matching.incident_offsets[v]]]);
  });
  // every face slot is written once, by the face with the smaller id
  parallel_for_blocks(4 * m, [&](std::size_t first, std::size_t last) {
    for(Face_id f = Face_id(first); f < last; ++f)
      if(opposite[f] != no_face && f < opposite[f])
        tds.set_adjacency(cells[f / 4], int(f % 4), cells[opposite[f] / 4], int(opposite[f] % 4));
  });

  // infinite cells: (inf, y, x, z) for the outward triple (x, y, z) of a hull face
  struct Hull_edge
  {
    std::uint32_t lo, hi, cell;
    int i;
    bool operator<(const Hull_edge& o) const { return lo < o.lo || (lo == o.lo && hi < o.hi); }
  };
  std::vector<Cell_handle> infinite_cells;
  infinite_cells.reserve(hull_faces);
  std::vector<Hull_edge> hull_edges;
  hull_edges.reserve(3 * hull_faces);
  auto add_hull_edge = [&hull_edges](std::size_t a, std::size_t b, std::size_t cell, int i) {
    if(b < a)
      std::swap(a, b);
    hull_edges.push_back(Hull_edge{std::uint32_t(a), std::uint32_t(b), std::uint32_t(cell), i});
  };
  const Vertex_handle inf = tr.infinite_vertex();
  for(Face_id f = 0; f < 4 * m; ++f)
  {
    const std::size_t t = f / 4;
    const int k = int(f % 4);
    if(opposite[f] != no_face)
      continue;
    const int* o = outward_face_vertices[k];
    const std::size_t x = tets[t][o[0]], y = tets[t][o[1]], z = tets[t][o[2]];
    Cell_handle c = tds.create_cell(inf, vh[y], vh[x], vh[z]);
    tds.set_adjacency(c, 0, cells[t], k);
    add_hull_edge(x, z, infinite_cells.size(), 1);
    add_hull_edge(y, z, infinite_cells.size(), 2);
    add_hull_edge(y, x, infinite_cells.size(), 3);
    infinite_cells.push_back(c);
  }
  if(infinite_cells.empty())
    return fail();
  inf->set_cell(infinite_cells.front());
  std::sort(hull_edges.begin(), hull_edges.end());
  auto same_edge = [&hull_edges](std::size_t i, std::size_t j) {
    return j < hull_edges.size() && hull_edges[i].lo == hull_edges[j].lo && hull_edges[i].hi == hull_edges[j].hi;
  };
  for(std::size_t i = 0; i < hull_edges.size(); i += 2)
  {
    // every hull edge must be shared by exactly two hull triangles
    if(!same_edge(i, i + 1) || same_edge(i, i + 2))
      return fail();
    const Hull_edge& e0 = hull_edges[i];
    const Hull_edge& e1 = hull_edges[i + 1];
    tds.set_adjacency(infinite_cells[e0.cell], e0.i, infinite_cells[e1.cell], e1.i);
  }

  if(check_tds && !tds_is_valid(tds))
    return fail();

  // The complex, through the element setters (the counts come from the rescan): the cells and the vertices'
  // defaults (dimension 3, the label of their first tetrahedron) in parallel blocks, then the facets between
  // different labels, gathered in parallel and set in id order, on both sides, with their vertices (dimension 2
  // and the patch of the last such facet).
  const std::vector<int>& label = soup.subdomain_indices;
  const auto other_label = [&](Face_id f) { return opposite[f] == no_face ? 0 : label[opposite[f] / 4]; };
  parallel_for_blocks(m, [&](std::size_t first, std::size_t last) {
    for(std::size_t t = first; t < last; ++t)
      if(label[t] != 0)
        c3t3.set_subdomain_index(cells[t], Subdomain_index(label[t]));
  });
  parallel_for_blocks(n, [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
      if(matching.is_used(v))
      {
        c3t3.set_dimension(vh[v], 3);
        c3t3.set_index(vh[v], Index(Subdomain_index(label[matching.incident_tets[matching.incident_offsets[v]]])));
      }
  });
  const std::vector<Face_id> complex_facets =
    parallel_gather<Face_id>(4 * m, [&](std::size_t first, std::size_t last, std::vector<Face_id>& out) {
      for(Face_id f = Face_id(first); f < last; ++f)
        if(label[f / 4] != other_label(f) && (opposite[f] == no_face || f < opposite[f]))
          out.push_back(f);
    });
  for(const Face_id f : complex_facets)
  {
    Surface_patch_index patch;
    if(!make_surface_patch_index(label[f / 4], other_label(f), patch))
      return fail();
    const Cell_handle c = cells[f / 4];
    const int k = int(f % 4);
    const typename Tr::Facet mirror = tr.mirror_facet(typename Tr::Facet(c, k));
    c3t3.set_surface_patch_index(c, k, patch);
    c3t3.set_surface_patch_index(mirror.first, mirror.second, patch);
    for(int j = 0; j < 4; ++j)
      if(j != k)
      {
        c3t3.set_dimension(c->vertex(j), 2);
        c3t3.set_index(c->vertex(j), Index(patch));
      }
  }
  c3t3.rescan_after_load_of_triangulation();
  return true;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_BUILD_C3T3_H
