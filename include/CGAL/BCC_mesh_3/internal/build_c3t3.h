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
// Faces are matched per vertex rather than through one hash map of all faces: every face is filed under its
// smallest vertex, in one pass over the tetrahedra in order, with what its pairing needs, and the few faces
// filed under one vertex are then paired through a small hash table. Sorting the faces of each vertex, gathered
// from the tetrahedra around it (read in vertex order, a cache miss at almost every one), took 0.69 s of 1.34 s on
// bunny00's 2.26M tetrahedra at depth 7, one thread; filing and pairing take 0.25 s.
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
#include <numeric>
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
  TOO_LARGE,              // more than 2^30 - 1 tetrahedra or 2^31 - 1 points
  INDEX_OUT_OF_RANGE,     // a vertex index >= points.size()
  DEGENERATE_TETRAHEDRON, // a repeated vertex index in one tetrahedron
  DUPLICATE_TETRAHEDRON,  // two tetrahedra on the same four vertices
  NON_MANIFOLD_FACE,      // a triangle shared by three or more tetrahedra
  SAME_SIDE_FACE          // two tetrahedra on the same side of their common triangle (overlap or bad orientation)
};

// For every face 4t+k, `opposite[4t+k]` is the id of the same triangle in the other tetrahedron that
// has it, or `no_face` if only one tetrahedron has it. `first_tetrahedron[v]` is the first tetrahedron with vertex v,
// `no_tetrahedron` if none has it. On error, `bad_tet` gets a tetrahedron involved in the problem.
class Face_matching
{
public:
  static constexpr std::uint32_t no_tetrahedron = (std::numeric_limits<std::uint32_t>::max)();
  std::vector<Face_id> opposite;
  std::vector<std::uint32_t> first_tetrahedron;

  bool is_used(std::size_t v) const { return first_tetrahedron[v] != no_tetrahedron; }

  Face_matching_error run(const std::size_t number_of_points,
                          const std::vector<std::array<Soup_index, 4> >& tets,
                          std::size_t& bad_tet)
  {
    bad_tet = 0;
    const std::size_t m = tets.size();
    if(m >= (std::size_t(1) << 30) || number_of_points >= (std::size_t(1) << 31))
      return Face_matching_error::TOO_LARGE;
    const Face_matching_error e = check_tetrahedra_and_count_faces(number_of_points, tets, bad_tet);
    if(e != Face_matching_error::NONE)
      return e;
    file_faces(tets);

    // The vertices go in chunks, in parallel; a chunk stops at its first error, and the first chunk's is reported, as
    // a loop in vertex order would.
    reserve_in_huge_pages(opposite, 4 * m);
    opposite.assign(4 * m, no_face);
    const std::size_t chunks = (number_of_points + parallel_grain - 1) / parallel_grain;
    std::vector<std::pair<Face_matching_error, std::size_t> > errors(chunks, {Face_matching_error::NONE, 0});
    parallel_for_blocks(chunks, [&](std::size_t first, std::size_t last) {
      std::vector<std::uint32_t> slots;
      for(std::size_t c = first; c < last; ++c)
        for(std::size_t v = c * parallel_grain;
            v < (std::min)(number_of_points, (c + 1) * parallel_grain) && errors[c].first == Face_matching_error::NONE; ++v)
          errors[c].first = pair_faces_filed_under(v, slots, errors[c].second);
    }, 1);
    m_filed = std::vector<Entry>();
    m_filed_offsets = std::vector<std::uint32_t>();
    for(const auto& err : errors)
      if(err.first != Face_matching_error::NONE)
      {
        bad_tet = err.second;
        return err.first;
      }
    return Face_matching_error::NONE;
  }

private:
  // A face filed under its smallest vertex v: what pairing it takes, so that no tetrahedron is read again (in the
  // order of the vertices, those reads missed the cache at almost every tetrahedron).
  struct Entry
  {
    std::uint32_t a, b;         // the two other vertices, a < b
    Face_id f;
    std::uint32_t opposite_and_parity; // the vertex opposite the face, and face_parity(f, v) in the top bit
    bool operator<(const Entry& o) const { return a < o.a || (a == o.a && (b < o.b || (b == o.b && f < o.f))); }
    std::uint32_t opposite_vertex() const { return opposite_and_parity & 0x7fffffffu; }
    bool parity() const { return (opposite_and_parity >> 31) != 0; }
  };
  std::vector<std::uint32_t> m_filed_offsets; // CSR: the faces filed under v are
  std::vector<Entry> m_filed;                 // m_filed[m_filed_offsets[v] .. m_filed_offsets[v+1])

  static std::size_t smallest_vertex_of_face(const std::array<Soup_index, 4>& T, const int k)
  {
    const int* o = outward_face_vertices[k];
    return (std::min)({std::size_t(T[o[0]]), std::size_t(T[o[1]]), std::size_t(T[o[2]])});
  }

  // Checks the index tuples, notes each vertex's first tetrahedron and counts the faces filed under each vertex.
  Face_matching_error check_tetrahedra_and_count_faces(const std::size_t number_of_points,
                                                       const std::vector<std::array<Soup_index, 4> >& tets,
                                                       std::size_t& bad_tet)
  {
    first_tetrahedron.assign(number_of_points, no_tetrahedron);
    reserve_in_huge_pages(m_filed_offsets, number_of_points + 1);
    m_filed_offsets.assign(number_of_points + 1, 0);
    for(std::size_t t = 0; t < tets.size(); ++t)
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
        if(first_tetrahedron[T[j]] == no_tetrahedron)
          first_tetrahedron[T[j]] = std::uint32_t(t);
      }
      for(int k = 0; k < 4; ++k)
        ++m_filed_offsets[smallest_vertex_of_face(T, k) + 1];
    }
    std::partial_sum(m_filed_offsets.begin(), m_filed_offsets.end(), m_filed_offsets.begin());
    return Face_matching_error::NONE;
  }

  // Files every face under its smallest vertex, reading the tetrahedra once, in order (in one thread: counting the
  // places atomically for parallel blocks cost one thread 0.07 s of 0.19 on bunny00's 2.26M tetrahedra at depth 7).
  void file_faces(const std::vector<std::array<Soup_index, 4> >& tets)
  {
    reserve_in_huge_pages(m_filed, 4 * tets.size());
    m_filed.resize(4 * tets.size());
    std::vector<std::uint32_t> next(m_filed_offsets.begin(), m_filed_offsets.end() - 1);
    for(std::size_t t = 0; t < tets.size(); ++t)
      for(int k = 0; k < 4; ++k)
      {
        const Face_id f = Face_id(4 * t + k);
        const std::size_t v = smallest_vertex_of_face(tets[t], k);
        std::size_t o[2];
        int n = 0;
        for(int j = 0; j < 4; ++j)
          if(j != k && tets[t][j] != v)
            o[n++] = tets[t][j];
        if(o[1] < o[0])
          std::swap(o[0], o[1]);
        m_filed[next[v]++] = Entry{std::uint32_t(o[0]), std::uint32_t(o[1]), f,
                                   std::uint32_t(opposite_vertex(tets, f)) |
                                     (std::uint32_t(face_parity(tets, f, v)) << 31)};
      }
  }

  // Pairs the faces filed under v through a small hash table of their other two vertices (`slots`: scratch space),
  // in a few nanoseconds a face where sorting them took a microsecond a vertex. A face that finds its triangle
  // already paired, or that fails a check, hands the vertex over to the sorted pairing, which reports the problem
  // as it always did.
  Face_matching_error pair_faces_filed_under(const std::size_t v, std::vector<std::uint32_t>& slots,
                                             std::size_t& bad_tet)
  {
    const Entry* const begin = m_filed.data() + m_filed_offsets[v];
    const std::size_t size = m_filed_offsets[v + 1] - m_filed_offsets[v];
    std::size_t mask = 15;
    while(mask < 2 * size)
      mask = 2 * mask + 1;
    slots.assign(mask + 1, 0); // 0: empty, else the face's index in the bucket plus 1
    for(std::size_t i = 0; i < size; ++i)
    {
      const Entry& e = begin[i];
      std::size_t h = (std::size_t(e.a) * 0x9E3779B1u ^ std::size_t(e.b) * 0x85EBCA77u) & mask;
      while(slots[h] != 0 && (begin[slots[h] - 1].a != e.a || begin[slots[h] - 1].b != e.b))
        h = (h + 1) & mask;
      if(slots[h] == 0)
      {
        slots[h] = std::uint32_t(i + 1);
        continue;
      }
      const Entry& d = begin[slots[h] - 1];
      if(opposite[d.f] != no_face || d.opposite_vertex() == e.opposite_vertex() || d.parity() == e.parity())
        return pair_sorted_faces_filed_under(v, bad_tet);
      opposite[d.f] = e.f;
      opposite[e.f] = d.f;
    }
    return Face_matching_error::NONE;
  }

  // Pairs the faces filed under v by sorting them; the problems it reports, in the order of the sorted faces, are
  // the ones pair_faces_filed_under() reports.
  Face_matching_error pair_sorted_faces_filed_under(const std::size_t v, std::size_t& bad_tet)
  {
    Entry* const begin = m_filed.data() + m_filed_offsets[v];
    const std::size_t size = m_filed_offsets[v + 1] - m_filed_offsets[v];
    std::sort(begin, begin + size);
    for(std::size_t i = 0; i < size;)
    {
      std::size_t j = i + 1;
      while(j < size && begin[j].a == begin[i].a && begin[j].b == begin[i].b)
        ++j;
      // same vertex set <=> a common face and the same opposite vertex
      for(std::size_t x = i; x < j; ++x)
        for(std::size_t y = x + 1; y < j; ++y)
          if(begin[x].opposite_vertex() == begin[y].opposite_vertex())
          {
            bad_tet = begin[y].f / 4;
            return Face_matching_error::DUPLICATE_TETRAHEDRON;
          }
      if(j - i > 2)
      {
        bad_tet = begin[i].f / 4;
        return Face_matching_error::NON_MANIFOLD_FACE;
      }
      if(j - i == 2 && begin[i].parity() == begin[i + 1].parity())
      {
        bad_tet = begin[i + 1].f / 4;
        return Face_matching_error::SAME_SIDE_FACE;
      }
      i = j;
    }
    // unreachable for a vertex the hash table handed over: some face of it fails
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
        vh[v]->set_cell(cells[matching.first_tetrahedron[v]]);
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

  // The complex: the cells, through add_to_complex(), which counts them (the complex's rescan, which counts them
  // and the facets over the whole triangulation, took 0.2 s of 0.95 on bunny00's 2.26M tetrahedra at depth 7, one
  // thread); the vertices' defaults (dimension 3, the label of their first tetrahedron) in parallel blocks; then the
  // facets between different labels, gathered in parallel and added in id order, with their vertices (dimension 2
  // and the patch of the last such facet).
  const std::vector<int>& label = soup.subdomain_indices;
  const auto other_label = [&](Face_id f) { return opposite[f] == no_face ? 0 : label[opposite[f] / 4]; };
  for(std::size_t t = 0; t < m; ++t)
    if(label[t] != 0)
      c3t3.add_to_complex(cells[t], Subdomain_index(label[t]));
  parallel_for_blocks(n, [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
      if(matching.is_used(v))
      {
        c3t3.set_dimension(vh[v], 3);
        c3t3.set_index(vh[v], Index(Subdomain_index(label[matching.first_tetrahedron[v]])));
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
    c3t3.add_to_complex(c, k, patch);
    for(int j = 0; j < 4; ++j)
      if(j != k)
      {
        c3t3.set_dimension(c->vertex(j), 2);
        c3t3.set_index(c->vertex(j), Index(patch));
      }
  }
  return true;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_BUILD_C3T3_H
