// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_VALIDATION_H
#define CGAL_BCC_MESH_3_INTERNAL_VALIDATION_H

// Whole-mesh checks shared by the tests, the CLI and debug builds. Each returns true or false and,
// when `why` is not null, writes the first problem found into `*why` (left untouched on success).

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/build_c3t3.h>
#include <CGAL/BCC_mesh_3/internal/soup_boundary_faces.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/assertions.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

inline bool validation_failure(std::string* why, const std::string& reason)
{
  if(why != nullptr)
    *why = reason;
  return false;
}

// The boundary of the union of the tetrahedra labelled `index` (its triangles taken with the outward
// orientation of their tetrahedron) must be closed: every edge has an even number of boundary
// triangles, and every directed edge is matched by as many reversed ones.
inline bool is_label_boundary_closed(const std::vector<std::array<Soup_index, 4> >& tets,
                                     const std::vector<int>& labels, const std::vector<Face_id>& opposite,
                                     const int index, std::string* why)
{
  struct Half_edge
  {
    std::size_t lo, hi;
    bool forward; // lo -> hi
    bool operator<(const Half_edge& o) const { return lo < o.lo || (lo == o.lo && hi < o.hi); }
  };
  std::vector<Half_edge> edges;
  for(Face_id f = 0; f < opposite.size(); ++f)
  {
    const std::size_t t = f / 4;
    const Face_id g = opposite[f];
    if(labels[t] != index || (g != no_face && labels[g / 4] == index))
      continue;
    const int* o = outward_face_vertices[f % 4];
    for(int i = 0; i < 3; ++i)
    {
      const std::size_t a = tets[t][o[i]], b = tets[t][o[(i + 1) % 3]];
      edges.push_back(a < b ? Half_edge{a, b, true} : Half_edge{b, a, false});
    }
  }
  std::sort(edges.begin(), edges.end());
  for(std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i;
    long balance = 0;
    while(j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi)
      balance += edges[j++].forward ? 1 : -1;
    const std::string edge = "(" + std::to_string(edges[i].lo) + ", " + std::to_string(edges[i].hi) + ")";
    if((j - i) % 2 != 0)
      return validation_failure(why, "the boundary of subdomain " + std::to_string(index) + " is not closed: edge " +
                                       edge + " has " + std::to_string(j - i) + " boundary triangles");
    if(balance != 0)
      return validation_failure(why, "the boundary of subdomain " + std::to_string(index) +
                                       " is not consistently oriented at edge " + edge);
    i = j;
  }
  return true;
}

inline std::string face_matching_message(const Face_matching_error e, const std::size_t t)
{
  const std::string tet = "tetrahedron " + std::to_string(t);
  switch(e)
  {
  case Face_matching_error::TOO_LARGE: return "too many points or tetrahedra (at most 2^31 - 1 points and 2^30 - 1 tetrahedra)";
  case Face_matching_error::INDEX_OUT_OF_RANGE: return tet + " has a vertex index out of range";
  case Face_matching_error::DEGENERATE_TETRAHEDRON: return tet + " repeats a vertex index";
  case Face_matching_error::DUPLICATE_TETRAHEDRON: return tet + " has the same vertices as another tetrahedron";
  case Face_matching_error::NON_MANIFOLD_FACE: return "a triangle of " + tet + " is shared by three or more tetrahedra";
  case Face_matching_error::SAME_SIDE_FACE:
    return tet + " lies on the same side of a triangle as another tetrahedron (overlap)";
  default: return "";
  }
}

/// Checks that `soup` is a valid fill of its bounding box:
/// - one label per tetrahedron, each in {0, 1, 2}; at least one tetrahedron;
/// - vertex indices in range and pairwise different in each tetrahedron;
/// - every tetrahedron positively oriented, decided exactly by the kernel of `Point_3`
///   (`Kernel_traits<Point_3>::Kernel::Orientation_3`);
/// - no two tetrahedra on the same vertex set; every triangle in at most two tetrahedra, which lie on
///   opposite sides of it;
/// - the triangles in one tetrahedron only (the hull of the fill) each have their three vertices on one
///   face of the bounding box of the points used (exact coordinate comparisons), and the tetrahedron
///   volumes add up to the box volume within 1e-9 relative (in double);
/// - the boundary of the union of the tetrahedra labelled 1, and of those labelled 2, is closed and
///   consistently oriented (see `is_label_boundary_closed()`).
/// Points that no tetrahedron uses are allowed.
template <class Point_3>
bool is_valid_tetrahedron_soup(const Tetrahedron_soup<Point_3>& soup, std::string* why = nullptr)
{
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel K;
  const std::vector<std::array<Soup_index, 4> >& tets = soup.tetrahedra;
  const std::vector<int>& labels = soup.subdomain_indices;
  const std::size_t n = soup.points.size();

  if(tets.empty())
    return validation_failure(why, "no tetrahedra");
  if(labels.size() != tets.size())
    return validation_failure(why, std::to_string(labels.size()) + " subdomain indices for " +
                                     std::to_string(tets.size()) + " tetrahedra");
  for(std::size_t t = 0; t < tets.size(); ++t)
  {
    if(labels[t] < 0 || labels[t] > 2)
      return validation_failure(why, "tetrahedron " + std::to_string(t) + " has subdomain index " +
                                       std::to_string(labels[t]) + ", not in {0, 1, 2}");
    for(int j = 0; j < 4; ++j)
    {
      if(tets[t][j] >= n)
        return validation_failure(why, "tetrahedron " + std::to_string(t) + " has vertex index " +
                                         std::to_string(tets[t][j]) + " >= " + std::to_string(n) + " points");
      for(int i = 0; i < j; ++i)
        if(tets[t][i] == tets[t][j])
          return validation_failure(why, "tetrahedron " + std::to_string(t) + " repeats vertex " +
                                           std::to_string(tets[t][j]));
    }
  }

  const typename K::Orientation_3 orientation = K().orientation_3_object();
  for(std::size_t t = 0; t < tets.size(); ++t)
  {
    const std::array<Soup_index, 4>& T = tets[t];
    const CGAL::Orientation o = orientation(soup.points[T[0]], soup.points[T[1]], soup.points[T[2]], soup.points[T[3]]);
    if(o != CGAL::POSITIVE)
      return validation_failure(why, "tetrahedron " + std::to_string(t) +
                                       (o == CGAL::ZERO ? " is flat" : " is negatively oriented"));
  }

  Face_matching matching;
  std::size_t bad_tet;
  const Face_matching_error e = matching.run(n, tets, bad_tet);
  if(e != Face_matching_error::NONE)
    return validation_failure(why, face_matching_message(e, bad_tet));

  // bounding box of the used points (exact), volumes (double)
  typedef typename K::FT FT;
  const std::array<std::array<FT, 3>, 2> box_corners = fill_box(soup);
  const std::array<FT, 3>& lo = box_corners[0];
  const std::array<FT, 3>& hi = box_corners[1];
  double sum = 0;
  for(const std::array<Soup_index, 4>& T : tets)
  {
    double m[3][3];
    for(int r = 0; r < 3; ++r)
      for(int i = 0; i < 3; ++i)
        m[r][i] = CGAL::to_double(soup.points[T[r + 1]][i]) - CGAL::to_double(soup.points[T[0]][i]);
    sum += (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) / 6.;
  }
  const double box = CGAL::to_double(hi[0] - lo[0]) * CGAL::to_double(hi[1] - lo[1]) * CGAL::to_double(hi[2] - lo[2]);
  if(!(std::abs(sum - box) <= 1e-9 * box))
    return validation_failure(why, "the tetrahedra have total volume " + std::to_string(sum) +
                                     " but their bounding box has volume " + std::to_string(box));

  for(Face_id f = 0; f < matching.opposite.size(); ++f)
  {
    if(matching.opposite[f] != no_face)
      continue;
    const std::array<Soup_index, 4>& T = tets[f / 4];
    const int* o = outward_face_vertices[f % 4];
    bool on_box_face = false;
    for(int i = 0; i < 3 && !on_box_face; ++i)
      for(const std::array<FT, 3>* bound : {&lo, &hi})
      {
        bool all = true;
        for(int j = 0; j < 3; ++j)
          all = all && (soup.points[T[o[j]]][i] == (*bound)[i]);
        on_box_face = on_box_face || all;
      }
    if(!on_box_face)
      return validation_failure(why, "face " + std::to_string(f % 4) + " of tetrahedron " + std::to_string(f / 4) +
                                       " belongs to no other tetrahedron and is not on the bounding box: a hole");
  }

  for(int index = 1; index <= 2; ++index)
    if(!is_label_boundary_closed(tets, labels, matching.opposite, index, why))
      return false;
  return true;
}

/// Checks a complex built by `build_c3t3()` (or any complex meant to describe a fill):
/// - `tr.tds().is_valid()` (an assertion failure inside counts as invalid), dimension 3;
/// - every finite cell positively oriented, decided by `tr.geom_traits().orientation_3_object()`;
/// - no infinite cell in the complex;
/// - the facets in the complex are exactly the facets whose two cells have different subdomain indices
///   (an infinite cell counting as `Subdomain_index()`), marked on both sides, and the complex's facet
///   and cell counters agree.
template <class C3T3>
bool is_valid_c3t3(const C3T3& c3t3, std::string* why = nullptr)
{
  typedef typename C3T3::Triangulation Tr;
  typedef typename Tr::Cell_handle Cell_handle;
  typedef typename C3T3::Subdomain_index Subdomain_index;
  const Tr& tr = c3t3.triangulation();

  if(tr.dimension() != 3)
    return validation_failure(why, "the triangulation has dimension " + std::to_string(tr.dimension()));
  if(!tds_is_valid(tr.tds()))
    return validation_failure(why, "tds().is_valid() failed");

  const typename Tr::Geom_traits::Orientation_3 orientation = tr.geom_traits().orientation_3_object();
  const typename Tr::Geom_traits::Construct_point_3 cp = tr.geom_traits().construct_point_3_object();
  std::size_t cell_count = 0, facet_count = 0, finite_cells = 0;
  for(Cell_handle c : tr.all_cell_handles())
  {
    const bool infinite = tr.is_infinite(c);
    if(infinite)
    {
      if(c3t3.is_in_complex(c))
        return validation_failure(why, "an infinite cell is in the complex");
    }
    else
    {
      if(orientation(cp(tr.point(c, 0)), cp(tr.point(c, 1)), cp(tr.point(c, 2)), cp(tr.point(c, 3))) != CGAL::POSITIVE)
        return validation_failure(why, "finite cell " + std::to_string(finite_cells) + " is not positively oriented");
      ++finite_cells;
      if(c3t3.is_in_complex(c))
        ++cell_count;
    }
    const Subdomain_index a = infinite ? Subdomain_index() : c->subdomain_index();
    for(int i = 0; i < 4; ++i)
    {
      const Cell_handle d = c->neighbor(i);
      const int j = d->index(c);
      if(infinite && d->has_vertex(tr.infinite_vertex()))
        continue; // an infinite facet
      const Subdomain_index b = tr.is_infinite(d) ? Subdomain_index() : d->subdomain_index();
      const bool expected = !(a == b);
      if(c3t3.is_in_complex(c, i) != expected)
        return validation_failure(why, expected ? "a facet between two subdomains is not in the complex"
                                                : "a facet inside one subdomain is in the complex");
      if(c3t3.is_in_complex(d, j) != expected)
        return validation_failure(why, "a facet of the complex is marked on one side only");
      if(expected && (infinite || (!tr.is_infinite(d) && d < c)))
        ++facet_count; // each facet once: from its finite side, or from the smaller handle
    }
  }
  if(cell_count != c3t3.number_of_cells_in_complex())
    return validation_failure(why, "number_of_cells_in_complex() is " + std::to_string(c3t3.number_of_cells_in_complex()) +
                                     ", but " + std::to_string(cell_count) + " cells are in the complex");
  if(facet_count != c3t3.number_of_facets_in_complex())
    return validation_failure(why, "number_of_facets_in_complex() is " + std::to_string(c3t3.number_of_facets_in_complex()) +
                                     ", but " + std::to_string(facet_count) + " facets are in the complex");
  return true;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_VALIDATION_H
