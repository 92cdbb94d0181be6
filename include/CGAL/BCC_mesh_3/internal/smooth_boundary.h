// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_SMOOTH_BOUNDARY_H
#define CGAL_BCC_MESH_3_INTERNAL_SMOOTH_BOUNDARY_H

// Stage after the stencils: angle-safe smoothing of the domain boundary (paper section 2.3, end).
//
// Snapping moves the surface to lattice nodes up to lambda of an edge away, so the boundary is bumpy, and
// the lattice misses features thinner than a cell. Each iteration
//   1. filters the boundary triangles' normals: the area-weighted mean of the normals of the triangles
//      sharing a vertex, each weighted by (n_f.n_g - T)^2 for n_f.n_g > T and not at all otherwise, so
//      that a crease sharper than acos T is not rounded off (the normal filter of Sun et al. 2007, "Fast
//      and effective feature-preserving mesh denoising", the paper's [37]);
//   2. gives each boundary vertex a target: where it fits the filtered normals, x + mean_f n_f (n_f.(c_f - x))
//      over its triangles f (centroid c_f), projected onto the input (closest point, AABB tree); or, for
//      the corners of the mesh triangle nearest to an input vertex q that lies farther than a quarter edge
//      from the mesh (a missed feature), x + (q - c) with c that nearest point;
//   3. moves the vertex toward its target by the whole step, or 1/2, 1/4, 1/8 of it, and if none is
//      accepted, by the step's projection onto the directions along which the smallest dihedral angle
//      around the vertex does not decrease (star_min_angle_gradient), again halving. A move is accepted only if
//      every tetrahedron around the vertex (all of the soup's, subdomain 0 included: the C3T3 needs them)
//      stays positively oriented (exact predicate), the smallest dihedral angle among them does not
//      decrease and stays at or above the certified bound, and the vertex does not end farther from the
//      input than it was beyond a slack (half the largest vertex distance, or 0.9 of the gap a pull closes).
//      Angles within angle_tie_deg are equal: a star whose smallest angle is clear of the floor (the smallest
//      angle of the tetrahedra around the movable vertices) may lose that much, one at the floor must gain it,
//      so that rounding, which the input's scale and offset change, decides nothing.
// Rule 3 makes the minimum dihedral angle of the soup (box filling included) non-decreasing and never below the
// bound. Vertices move in index order with the positions as updated so far (Gauss-Seidel); the sweep runs level by
// level (sweep_levels), the vertices of a level in parallel, which gives the same result as one at a time: it
// depends on the soup and the input only, not on threads or timing. Only vertices on a face between two different
// subdomain indices and not on the box hull move. doc/BCC_mesh_3/smoothing.md has the measured effect.

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/adjacency.h>
#include <CGAL/BCC_mesh_3/internal/coord3_operations.h>
#include <CGAL/BCC_mesh_3/internal/scan_repeats.h>
#include <CGAL/BCC_mesh_3/internal/dihedral_angles.h>
#include <CGAL/BCC_mesh_3/internal/huge_pages.h>
#include <CGAL/BCC_mesh_3/internal/packed_key_index.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>
#include <CGAL/BCC_mesh_3/internal/soup_boundary_faces.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/enum.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// Normals whose cosine with the filtered triangle's is at most this do not contribute (a crease of more
// than 60 degrees is kept).
constexpr double smoothing_normal_threshold = 0.5;
// An input vertex farther than this times the mean boundary edge length from the mesh surface (a feature
// the lattice missed) pulls the corners of the nearest mesh triangle toward it instead of the normal fit.
constexpr double attraction_distance = 0.25;
// A vertex closer to its target than this times the mean boundary edge length stays (it has converged).
constexpr double negligible_step = 1e-3;
// A move may leave a vertex farther from the input than it was, up to this times the largest distance of
// a boundary vertex from the input at the start of the iteration, no farther: the approach to a missed
// feature may need a detour, and the mesh-to-input distance does not grow.
constexpr double distance_slack = 0.5;
// A vertex pulled toward a missed feature may leave the input by this times the gap it is closing, no more:
// it then lies nearer the input than that feature lay from the mesh.
constexpr double pull_slack = 0.9;

// Relative difference of distances below which two mesh triangles are equally near an input vertex, or two pulls
// equally long (rounding, which the input's scale changes, is about 1e-16; an offset of 1e6 rounds the input at
// 1e-10 of the box, by estimate about 1e-7 of a pull at depth 6, whose pulls are a quarter of a 1/64 cell or more).
constexpr double pull_tie = 1e-5;
// Difference of dihedral angles (degrees) below which they count as equal. The lattice is symmetric, so a move often
// leaves the smallest angle of a star exactly as it was, or a star sits at an exact maximum whose difference
// quotients cancel; rounding then decides. The input's offset changes the rounding by far more than its scale: an
// offset of 1e6 rounds the input at 1e-10 of the box, and after two iterations the angles of elephant's stars differ
// by up to 4e-7 degrees. A tie is 250 times that. doc/BCC_mesh_3/decisions.md, "Ties in the smoothing".
constexpr double angle_tie_deg = 1e-4;
// Half the side, in mean boundary edge lengths, of the box around a boundary vertex whose input triangles answer its
// closest-point questions (Near_input_triangles). A question's ball, through the vertex's last closest point, is
// rarely wider than a quarter of an edge (0.5% of bunny00's go to the tree at this reach), and a row's scan costs
// its length: four times this reach gave rows eight times as long, and the smoothing took about 4/3 as long at
// depth 6 (doc/BCC_mesh_3/smoothing.md, "The rows' size").
constexpr double near_input_reach = 0.25;
// The rows of Near_input_triangles are built from the triangles' side unless their boxes reach more grid columns than
// this many per group and triangle. A column's probe took about 0.1 microsecond, a tree query per group 3 (bunny00,
// depth 6: 0.78M probes for 27k groups and 75k triangles, 7.6 per item; at most 7.0 to 8.8 on the public meshes at
// depths 6 and 7, counted before the probes were clipped to the keys' range).
constexpr std::size_t columns_per_item = 16;
// The pulls' search reaches as far beyond the nearest corners as the largest boundary triangle needs, except the
// triangles with an edge longer than this many mean boundary edge lengths, which every search offers instead. On
// fandisk at depth 5 the triangles' longest edges have a median of 0.027, a 99th percentile of 0.067 and a maximum of
// 0.133: with 3, 46 to 123 of its 9,924 triangles are long, and the three calls' searches took 8.7 ms instead of 16.0
// (with 2, 762 long triangles offered to every search cost as much as they spared).
constexpr double long_triangle_edges = 3;
// A coordinate of the gradient of a star's smallest angle below this many degrees per mean boundary edge length
// counts as 0: about 1% of the rates of a star's angles, which are tens of degrees per edge length.
constexpr double gradient_tie_deg = 0.5;
// A step whose direction is within this cosine of perpendicular to the gradient of the star's smallest angle has no
// downhill part to remove: converging vertices end with steps tangent to that angle's level set, a cosine of 0.
constexpr double level_step_cos = 1e-3;

template <class Kernel>
using Triangle_tree = AABB_tree<AABB_traits<Kernel, AABB_triangle_primitive<Kernel, typename std::vector<typename Kernel::Triangle_3>::const_iterator> > >;

// The squared distance from q to the bounding box of triangle t: no more than to t, and a few operations where a
// projection onto t takes a case analysis.
template <class Point, class Triangle>
double squared_distance_to_box_of(const Point& q, const Triangle& t)
{
  double result = 0;
  for(int i = 0; i < 3; ++i)
  {
    const double x = CGAL::to_double(q[i]);
    const double a = CGAL::to_double(t[0][i]), b = CGAL::to_double(t[1][i]), c = CGAL::to_double(t[2][i]);
    const double gap = (std::max)({(std::min)({a, b, c}) - x, x - (std::max)({a, b, c}), 0.});
    result += gap * gap;
  }
  return result;
}

// The input surface as the smoothing sees it: closest-point queries (CGAL's AABB tree over the input
// triangles) and the input's vertices, each once.
template <class Kernel>
class Input_surface
{
  using Triangle = typename Kernel::Triangle_3;
  std::vector<Triangle> m_triangles;
  Triangle_tree<Kernel> m_tree;
  std::vector<Coord3> m_vertices;

public:
  // The triangles are sorted (corners, then the list by the Morton code of their centroids, then lexicographically):
  // the queries' rounding then does not depend on how the input lists its faces and their corners, and the triangles
  // near each other lie near each other in memory, which the rows of Near_input_triangles read. The tree has no k-d
  // tree of hints: the smoothing's queries come with hints but for the vertices farther than near_input_reach from
  // every input triangle (bunny00: none at depth 5, 1 at depth 6, 53 at depth 7), which start from the tree's first
  // triangle instead. Building it cost 0.02-0.03 s, and built for a single query, at the smoothing's peak, it added
  // 7 MB to bunny00's at depth 6.
  // `triangles` is read as it is, not copied: its copies and the sorted list were fresh pages, which a fault each made
  // most of this set-up's time (doc/BCC_mesh_3/smoothing.md, "The input's order and its tree's hints").
  explicit Input_surface(const std::vector<std::array<Coord3, 3> >& triangles)
  {
    reserve_in_huge_pages(m_triangles, triangles.size());
    for(const std::size_t i : morton_order(triangles))
    {
      const std::array<Coord3, 3> t = with_sorted_corners(triangles[i]);
      const Triangle tr(to_point(t[0]), to_point(t[1]), to_point(t[2]));
      if(!tr.is_degenerate())
        m_triangles.push_back(tr);
    }
    m_vertices = distinct_corners(triangles);
    m_tree.insert(m_triangles.begin(), m_triangles.end());
    m_tree.do_not_accelerate_distance_queries();
  }

  static std::array<Coord3, 3> with_sorted_corners(std::array<Coord3, 3> t)
  {
    std::sort(t.begin(), t.end());
    return t;
  }

  // The order of `triangles`, their corners sorted, by the Morton code of their centroids on a 2^21 grid over their
  // box, equal codes lexicographically: one sort of keys, where a lexicographic sort of the triangles and a stable one
  // by code took four times as long.
  static std::vector<std::size_t> morton_order(const std::vector<std::array<Coord3, 3> >& triangles)
  {
    if(triangles.empty())
      return {};
    Coord3 lo = triangles[0][0], hi = lo;
    for(const auto& t : triangles)
      for(const Coord3& c : t)
        for(int k = 0; k < 3; ++k)
        {
          lo[k] = (std::min)(lo[k], c[k]);
          hi[k] = (std::max)(hi[k], c[k]);
        }
    const auto spread = [](std::uint64_t x) { // the 21 low bits of x, two zero bits after each
      x &= 0x1fffff;
      x = (x | x << 32) & 0x1f00000000ffffull;
      x = (x | x << 16) & 0x1f0000ff0000ffull;
      x = (x | x << 8) & 0x100f00f00f00f00full;
      x = (x | x << 4) & 0x10c30c30c30c30c3ull;
      x = (x | x << 2) & 0x1249249249249249ull;
      return x;
    };
    std::vector<std::pair<std::uint64_t, std::size_t> > keyed(triangles.size());
    for(std::size_t i = 0; i < triangles.size(); ++i)
    {
      const std::array<Coord3, 3> t = with_sorted_corners(triangles[i]);
      std::uint64_t code = 0;
      for(int k = 0; k < 3; ++k)
      {
        const double c = (t[0][k] + t[1][k] + t[2][k]) / 3;
        const double u = hi[k] > lo[k] ? (std::min)(1., (std::max)(0., (c - lo[k]) / (hi[k] - lo[k]))) : 0.;
        code |= spread(std::uint64_t(u * double((1 << 21) - 1))) << k;
      }
      keyed[i] = {code, i};
    }
    // equal triangles are interchangeable: the index only makes the order total
    std::sort(keyed.begin(), keyed.end(), [&triangles](const auto& a, const auto& b) {
      if(a.first != b.first)
        return a.first < b.first;
      const std::array<Coord3, 3> s = with_sorted_corners(triangles[a.second]),
                                  t = with_sorted_corners(triangles[b.second]);
      return s != t ? s < t : a.second < b.second;
    });
    std::vector<std::size_t> order(triangles.size());
    for(std::size_t i = 0; i < keyed.size(); ++i)
      order[i] = keyed[i].second;
    return order;
  }

  // The corners of `triangles`, each once, increasing. A hash set of the corners first, then a sort of the distinct
  // ones: sorting all the corners (three a triangle, most shared by six) took 0.016 s for bunny00's 75k triangles.
  // Equal is as `==` has it, +0 and -0 alike, as the sort and std::unique had it.
  static std::vector<Coord3> distinct_corners(const std::vector<std::array<Coord3, 3> >& triangles)
  {
    const auto corner = [&triangles](const std::size_t c) -> const Coord3& { return triangles[c / 3][c % 3]; };
    std::vector<Coord3> result;
    scan_repeated_coordinates(
      3 * triangles.size(), corner, [&](const std::size_t c) { result.push_back(corner(c)); },
      [](std::size_t) { return true; });
    std::sort(result.begin(), result.end());
    return result;
  }

  static typename Kernel::Point_3 to_point(const Coord3& c) { return typename Kernel::Point_3(c[0], c[1], c[2]); }
  bool empty() const { return m_triangles.empty(); }
  const std::vector<Coord3>& vertices() const { return m_vertices; }
  Coord3 closest_point(const Coord3& p) const { return to_coord3(m_tree.closest_point(to_point(p))); }
  std::size_t number_of_triangles() const { return m_triangles.size(); }
  Bbox_3 bbox_of(const std::size_t t) const { return m_triangles[t].bbox(); }
  // whether triangle t meets `box`: the predicate the tree's box queries decide with
  bool meets(const Bbox_3& box, const std::size_t t) const
  {
    return Kernel().do_intersect_3_object()(box, m_triangles[t]);
  }
  // calls out(index) for the triangles meeting `box`, in the tree's order
  template <class Out>
  void triangles_meeting(const Bbox_3& box, const Out& out) const
  {
    m_tree.all_intersected_primitives(box, boost::make_function_output_iterator([&](const auto triangle) {
      out(std::size_t(triangle - m_triangles.cbegin()));
    }));
  }
  // The triangles' indices in the tree's order, the order in which its queries list them: a query on the tree's
  // own box lists them all.
  std::vector<std::size_t> tree_order() const
  {
    std::vector<std::size_t> order;
    order.reserve(m_triangles.size());
    if(!m_triangles.empty())
      triangles_meeting(m_tree.bbox(), [&order](const std::size_t t) { order.push_back(t); });
    return order;
  }
  // The closest point to p on the triangles of [first, last) (indices) when one is within `radius` of p, a later
  // one winning a tie as in the tree's own search; false if none is. A triangle whose box lies farther than the
  // nearest so far is passed over unprojected (by a relative 1e-9, so that rounding does not skip a tie).
  template <class Index>
  bool closest_point_among(const Coord3& p, const Index* first, const Index* last, const double radius,
                           Coord3& result) const
  {
    const Kernel kernel;
    const typename Kernel::Point_3 q = to_point(p);
    typename Kernel::Point_3 nearest;
    double bound = radius * radius * (1 + 1e-9);
    bool found = false;
    for(; first != last; ++first)
    {
      if(squared_distance_to_box_of(q, m_triangles[*first]) > bound)
        continue;
      const typename Kernel::Point_3 c = kernel.construct_projected_point_3_object()(m_triangles[*first], q);
      if(found ? kernel.compare_distance_3_object()(q, c, nearest) == LARGER
               : CGAL::to_double(kernel.compute_squared_distance_3_object()(q, c)) > bound)
        continue;
      nearest = c;
      found = true;
      bound = CGAL::to_double(kernel.compute_squared_distance_3_object()(q, c)) * (1 + 1e-9);
    }
    if(found)
      result = to_coord3(nearest);
    return found;
  }
  // `hint`: a point of the input near `p`, which speeds the search up
  Coord3 closest_point(const Coord3& p, const Coord3& hint) const
  {
    return to_coord3(m_tree.closest_point(to_point(p), to_point(hint)));
  }
  // `hint`: a point of the input near `p`, which speeds the search up
  double distance(const Coord3& p, const Coord3& hint) const
  {
    return std::sqrt(CGAL::to_double(m_tree.squared_distance(to_point(p), to_point(hint))));
  }
};

// The input triangles near the boundary vertices. The smoothing asks five or six closest-point questions a vertex,
// each a descent of CGAL's tree from its root (about 2 microseconds, however near the answer); a short list of the
// triangles around the vertex answers most of them. The vertices are grouped by the cube of a grid of side 2 `reach`
// that holds their first position; a group's row holds the triangles meeting its cube widened by `reach` (its box),
// and may hold others whose bounding box meets it. A question at p with a point h of the input is answered from the
// row when the ball around p through h lies in the box: every triangle as near to p as h meets the ball, so it is in
// the row, and the nearest of the row is the nearest of all. Otherwise the tree answers, with h as its hint. At
// near_input_reach a group holds about one vertex (bunny00 at depth 7: 105,498 groups of 111,424 vertices).
template <class Kernel>
class Near_input_triangles
{
  const Input_surface<Kernel>& m_input;
  std::vector<std::size_t> m_group; // of each vertex, by position
  std::vector<Bbox_3> m_boxes;      // of each group
  Adjacency m_rows;                 // of each group
  bool m_rows_by_tree_queries = false;

  using Key = std::array<std::int64_t, 3>; // a group's cube, in steps of the grid's side from its origin

  // The rows of the groups of cube `keys` (increasing, each coordinate at least 0), in the tree's order. One tree query
  // per group took 0.44-0.51 s on bunny00 at depth 7 (one thread); the rows are built from the triangles' side
  // instead: each triangle whose bounding box meets a group's box, found among the groups of the grid columns (x, y)
  // its box can reach. The exact triangle-box test would drop a tenth of those (bunny00 at depth 6: 297,976 to
  // 267,818) for more than the rows' extra triangles cost the queries (doc/BCC_mesh_3/smoothing.md). Unless those
  // columns are many for the groups and the triangles (long thin triangles across the grid): then by the tree
  // queries, which list exactly the triangles meeting each box.
  Adjacency rows(const std::vector<Key>& keys, const Coord3& origin, const double side, const double reach)
  {
    Key top{0, 0, 0}; // the largest key per coordinate
    for(const Key& k : keys)
      for(std::size_t d = 0; d < 3; ++d)
        top[d] = (std::max)(top[d], k[d]);
    if(top[0] >= (std::int64_t(1) << 31) || top[1] >= (std::int64_t(1) << 32))
      throw std::length_error("the smoothing's grid of boundary vertices is more than 2^31 cubes wide");
    // The cubes k (per coordinate) whose boxes can meet [a, b]: (a - reach) / side - 1 <= k <= (b + reach) / side,
    // taken a millionth of a cube wider, far more than the rounding, and clipped to the keys' range (in doubles first,
    // so that a triangle far from every group converts no out-of-range double).
    const auto reached = [&](const Bbox_3& b) {
      std::array<Key, 2> r;
      for(int d = 0; d < 3; ++d)
      {
        const double last = double(top[std::size_t(d)]);
        r[0][std::size_t(d)] = std::int64_t(
          (std::min)((std::max)(std::ceil((b.min(d) - origin[d] - reach) / side - 1 - 1e-6), 0.), last + 1));
        r[1][std::size_t(d)] = std::int64_t(
          (std::min)((std::max)(std::floor((b.max(d) - origin[d] + reach) / side + 1e-6), -1.), last));
      }
      return r;
    };
    const std::vector<std::size_t> order = m_input.tree_order();
    std::size_t columns_reached = 0;
    for(const std::size_t t : order)
    {
      const std::array<Key, 2> r = reached(m_input.bbox_of(t));
      if(r[0][0] <= r[1][0] && r[0][1] <= r[1][1])
        columns_reached += std::size_t(r[1][0] - r[0][0] + 1) * std::size_t(r[1][1] - r[0][1] + 1);
    }
    m_rows_by_tree_queries = columns_reached > columns_per_item * (keys.size() + order.size());
    if(m_rows_by_tree_queries)
      return rows_from_tree_queries();

    const auto column = [](const std::int64_t x, const std::int64_t y) {
      return (std::uint64_t(x) << 32) | std::uint64_t(y);
    };
    Packed_key_index columns; // the first group of each column
    for(std::size_t g = 0; g < keys.size(); ++g)
      if(g == 0 || keys[g][0] != keys[g - 1][0] || keys[g][1] != keys[g - 1][1])
        columns.insert(column(keys[g][0], keys[g][1]), Adjacency::checked(g));
    const std::vector<std::array<std::uint32_t, 2> > pairs = parallel_gather<std::array<std::uint32_t, 2> >(
      order.size(), [&](std::size_t first, std::size_t last, std::vector<std::array<std::uint32_t, 2> >& out) {
        for(std::size_t k = first; k < last; ++k)
        {
          const std::size_t t = order[k];
          const Bbox_3 b = m_input.bbox_of(t);
          const std::array<Key, 2> r = reached(b);
          for(std::int64_t x = r[0][0]; x <= r[1][0]; ++x)
            for(std::int64_t y = r[0][1]; y <= r[1][1]; ++y)
            {
              const std::uint32_t* start = columns.find(column(x, y));
              for(std::size_t g = start ? *start : keys.size();
                  g < keys.size() && keys[g][0] == x && keys[g][1] == y && keys[g][2] <= r[1][2]; ++g)
                if(keys[g][2] >= r[0][2] && do_overlap(m_boxes[g], b))
                  out.push_back({std::uint32_t(g), Adjacency::checked(t)});
            }
        }
      });
    return Adjacency(keys.size(), [&pairs](auto&& add) {
      for(const auto& p : pairs)
        add(p[0], p[1]);
    });
  }

  Adjacency rows_from_tree_queries() const
  {
    std::vector<std::size_t> counts(m_boxes.size());
    Adjacency result;
    result.items = parallel_gather<Adjacency::Item>(
      m_boxes.size(), [&](std::size_t first, std::size_t last, std::vector<Adjacency::Item>& out) {
        for(std::size_t g = first; g < last; ++g)
        {
          const std::size_t before = out.size();
          m_input.triangles_meeting(m_boxes[g], [&out](const std::size_t t) { out.push_back(Adjacency::checked(t)); });
          counts[g] = out.size() - before;
        }
      });
    result.offsets.assign(m_boxes.size() + 1, 0);
    std::partial_sum(counts.begin(), counts.end(), result.offsets.begin() + 1);
    return result;
  }

  // whether the ball around p of radius r lies in the box of vertex i's group, with a margin for the rounding of r
  // and p (never when there are no groups: no vertices, or no positive reach)
  bool ball_in_box(const std::size_t i, const Coord3& p, const double r) const
  {
    if(m_boxes.empty())
      return false;
    const Bbox_3& box = m_boxes[m_group[i]];
    const double margin = 4 * std::numeric_limits<double>::epsilon() *
                          (std::max)({std::abs(box.xmin()), std::abs(box.xmax()), std::abs(box.ymin()),
                                      std::abs(box.ymax()), std::abs(box.zmin()), std::abs(box.zmax())});
    const double reach = r * (1 + 1e-9) + margin;
    for(int k = 0; k < 3; ++k)
      if(!(p[k] - reach >= box.min(k) && p[k] + reach <= box.max(k)))
        return false;
    return true;
  }
  // the input's closest point to p from the row of vertex i's group, when the ball around p of radius r lies in the box
  bool from_row(const std::size_t i, const Coord3& p, const double r, Coord3& result) const
  {
    const std::size_t g = m_group[i];
    return ball_in_box(i, p, r) && m_input.closest_point_among(p, m_rows.begin(g), m_rows.end(g), r, result);
  }

public:
  Near_input_triangles(const Input_surface<Kernel>& input, const std::vector<Coord3>& centres, const double reach)
    : m_input(input), m_group(centres.size())
  {
    if(centres.empty() || !(reach > 0))
      return;
    const double side = 2 * reach;
    Coord3 origin = centres[0];
    for(const Coord3& c : centres)
      for(int k = 0; k < 3; ++k)
        origin[k] = (std::min)(origin[k], c[k]);
    const auto cube = [&](const Coord3& c) {
      Key key;
      for(int k = 0; k < 3; ++k)
        key[k] = std::int64_t(std::floor((c[k] - origin[k]) / side));
      return key;
    };
    std::vector<std::pair<Key, std::size_t> > keyed(centres.size());
    for(std::size_t i = 0; i < centres.size(); ++i)
      keyed[i] = {cube(centres[i]), i};
    std::sort(keyed.begin(), keyed.end());
    std::vector<Key> keys; // of each group, increasing
    for(std::size_t k = 0; k < keyed.size(); ++k)
    {
      if(k == 0 || keyed[k].first != keyed[k - 1].first)
      {
        const Key& key = keyed[k].first;
        std::array<double, 3> lo, hi;
        for(int d = 0; d < 3; ++d)
        {
          lo[std::size_t(d)] = origin[d] + double(key[std::size_t(d)]) * side - reach;
          hi[std::size_t(d)] = origin[d] + double(key[std::size_t(d)] + 1) * side + reach;
        }
        m_boxes.emplace_back(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
        keys.push_back(key);
      }
      m_group[keyed[k].second] = m_boxes.size() - 1;
    }
    m_rows = rows(keys, origin, side, reach);
  }

  const Input_surface<Kernel>& input() const { return m_input; }
  // whether the rows were built by one tree query per group
  bool built_by_tree_queries() const { return m_rows_by_tree_queries; }
  std::size_t number_of_groups() const { return m_boxes.size(); }
  const Bbox_3& box(const std::size_t g) const { return m_boxes[g]; }
  const Adjacency::Item* row_begin(const std::size_t g) const { return m_rows.begin(g); }
  const Adjacency::Item* row_end(const std::size_t g) const { return m_rows.end(g); }
  // the input's closest point to p, for vertex i
  Coord3 closest_point(const std::size_t i, const Coord3& p) const
  {
    Coord3 c;
    if(m_boxes.empty() || !m_input.closest_point_among(p, m_rows.begin(m_group[i]), m_rows.end(m_group[i]),
                                                       std::numeric_limits<double>::infinity(), c))
      return m_input.closest_point(p);
    return ball_in_box(i, p, norm3(sub3(p, c))) ? c : m_input.closest_point(p, c);
  }
  // the input's closest point to p, for vertex i; `hint`: a point of the input
  Coord3 closest_point(const std::size_t i, const Coord3& p, const Coord3& hint) const
  {
    Coord3 c;
    return from_row(i, p, norm3(sub3(p, hint)), c) ? c : m_input.closest_point(p, hint);
  }
  // the distance from p to the input, for vertex i; `hint`: a point of the input
  double distance(const std::size_t i, const Coord3& p, const Coord3& hint) const
  {
    Coord3 c;
    return from_row(i, p, norm3(sub3(p, hint)), c) ? norm3(sub3(p, c)) : m_input.distance(p, hint);
  }
};

// The triangles around each of `n` points, increasing.
inline Adjacency triangles_around_vertices(const std::size_t n, const std::vector<std::array<std::size_t, 3> >& triangles)
{
  return Adjacency(n, [&](auto&& add) {
    for(std::size_t t = 0; t < triangles.size(); ++t)
      for(std::size_t v : triangles[t])
        add(v, t);
  });
}

// The boundary triangles at the points' positions now, each built when asked for (a list of them cost the pulls 80
// bytes a triangle at every call), the degenerate ones marked: the searches skip them. Those with an edge longer than
// `long_edge` are listed apart: the searches offer them all, and the corner reach is that of the others.
template <class Point_3>
class Current_triangles
{
  using Triangle = typename Kernel_traits<Point_3>::Kernel::Triangle_3;
  const std::vector<Point_3>& m_points;
  const std::vector<std::array<std::size_t, 3> >& m_triangles;
  std::vector<char> m_degenerate;
  std::vector<std::size_t> m_long; // increasing
  bool m_all_degenerate = true;
  double m_corner_reach = 0;

public:
  Current_triangles(const std::vector<Point_3>& points, const std::vector<std::array<std::size_t, 3> >& triangles,
                    const double long_edge = std::numeric_limits<double>::infinity())
    : m_points(points), m_triangles(triangles), m_degenerate(triangles.size(), 0)
  {
    double longest2 = 0; // of the triangles not listed as long
    for(std::size_t f = 0; f < triangles.size(); ++f)
    {
      const Triangle t = triangle(f);
      m_degenerate[f] = t.is_degenerate();
      if(m_degenerate[f])
        continue;
      m_all_degenerate = false;
      double edge2 = 0;
      for(int i = 0; i < 3; ++i)
        edge2 = (std::max)(edge2, CGAL::to_double(CGAL::squared_distance(t.vertex(i), t.vertex(i + 1))));
      if(std::sqrt(edge2) > long_edge)
        m_long.push_back(f);
      else
        longest2 = (std::max)(longest2, edge2);
    }
    // Every point of a triangle lies within its circumradius of a corner if no angle is obtuse, else within half its
    // longest edge; both are at most the longest edge over sqrt(3).
    m_corner_reach = std::sqrt(longest2 / 3);
  }

  Triangle triangle(const std::size_t f) const
  {
    return Triangle(m_points[m_triangles[f][0]], m_points[m_triangles[f][1]], m_points[m_triangles[f][2]]);
  }
  bool is_degenerate(const std::size_t f) const { return m_degenerate[f] != 0; }
  bool all_degenerate() const { return m_all_degenerate; }
  // The farthest a point of a triangle can lie from the nearest of its corners, of the triangles that are neither
  // degenerate (no search considers those) nor long.
  double corner_reach() const { return m_corner_reach; }
  // the triangles with an edge longer than `long_edge`, not degenerate, increasing
  const std::vector<std::size_t>& long_triangles() const { return m_long; }
};

// The boundary triangle nearest to a point, for the pulls: a k-d tree over the triangles' corners as they were when
// it was built, which stays usable while they move, with the triangles around each corner. Over the corners, not the
// triangles: a third as many points, and no tree of triangles to build (bunny00 at depth 7: 0.12 s for CGAL's AABB
// tree over the 222k boundary triangles and its k-d tree, doc/BCC_mesh_3/smoothing.md, "The pulls' search").
// `now` in the searches: the triangles at the current positions.
template <class Point_3>
class Boundary_corner_tree
{
  using Point = Point_3;
  using Kernel = typename Kernel_traits<Point>::Kernel;
  using Position_map = typename Pointer_property_map<Point>::const_type;
  using Traits = Search_traits_adapter<std::size_t, Position_map, Search_traits_3<Kernel> >; // by index in m_positions
  using Tree = Kd_tree<Traits>;
  using Nearest_corner = Orthogonal_k_neighbor_search<
    Traits, Distance_adapter<std::size_t, Position_map, Euclidean_distance<Search_traits_3<Kernel> > > >;
  static constexpr std::size_t none = std::size_t(-1);

  const std::vector<std::array<std::size_t, 3> >& m_triangles;
  const Adjacency& m_vertex_triangles; // the triangles around each point, increasing
  std::vector<std::size_t> m_corners;  // the points that are corners of triangles, increasing
  std::vector<Point> m_positions;      // their positions when the tree was built
  Tree m_tree;

  static std::vector<std::size_t> corners(const std::size_t number_of_points, const Adjacency& vertex_triangles)
  {
    std::vector<std::size_t> result;
    for(std::size_t v = 0; v < number_of_points; ++v)
      if(vertex_triangles.begin(v) != vertex_triangles.end(v))
        result.push_back(v);
    return result;
  }
  std::vector<Point> positions(const std::vector<Point>& points) const
  {
    std::vector<Point> result;
    result.reserve(m_corners.size());
    for(const std::size_t v : m_corners)
      result.push_back(points[v]);
    return result;
  }
  // The nearest to a point of the triangles offered so far, the smallest of those as near; degenerate ones are
  // skipped, and so are those whose bounding box is farther than the nearest so far (by a relative 1e-9, for the
  // rounding): a triangle is no nearer than its box, whose distance takes a few operations against a projection's
  // case analysis.
  struct Nearest_so_far
  {
    const Point& q;
    const Current_triangles<Point>& now;
    std::size_t triangle; // none yet: the number of triangles
    double d2 = std::numeric_limits<double>::infinity();

    void offer(const std::size_t f)
    {
      if(now.is_degenerate(f))
        return;
      const typename Kernel::Triangle_3 t = now.triangle(f);
      if(squared_distance_to_box_of(q, t) > d2 * (1 + 1e-9))
        return;
      const double d = CGAL::to_double(CGAL::squared_distance(q, t));
      if(d < d2 || (d == d2 && f < triangle))
      {
        triangle = f;
        d2 = d;
      }
    }
  };

public:
  // `vertex_triangles`: the triangles around each of `points`, increasing
  Boundary_corner_tree(const std::vector<Point>& points, const std::vector<std::array<std::size_t, 3> >& triangles,
                       const Adjacency& vertex_triangles)
    : m_triangles(triangles), m_vertex_triangles(vertex_triangles),
      m_corners(corners(points.size(), vertex_triangles)), m_positions(positions(points)),
      m_tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(m_corners.size()),
             typename Tree::Splitter(), Traits(make_property_map(static_cast<const std::vector<Point>&>(m_positions))))
  {
    m_tree.build(); // before the parallel queries, which only read it
  }

  // The largest distance a corner moved since the tree was built (`points`: the positions now).
  double drift(const std::vector<Point>& points) const
  {
    double d2 = 0; // sqrt is monotone and correctly rounded: one at the end gives the largest of the distances
    for(std::size_t i = 0; i < m_corners.size(); ++i)
      d2 = (std::max)(d2, CGAL::to_double(CGAL::squared_distance(m_positions[i], points[m_corners[i]])));
    return std::sqrt(d2);
  }

  // A start for nearest(): of the triangles around the corner nearest to q when the tree was built, the nearest now
  // (the smallest of those as near), or none (the number of triangles) if all are degenerate.
  std::size_t first_hint(const Point& q, const Current_triangles<Point>& now) const
  {
    const Nearest_corner search(m_tree, q, 1, 0, true,
                                typename Nearest_corner::Distance(m_tree.traits().point_property_map()));
    const std::size_t v = m_corners[search.begin()->first];
    Nearest_so_far best{q, now, m_triangles.size()};
    for(const Adjacency::Item* f = m_vertex_triangles.begin(v); f != m_vertex_triangles.end(v); ++f)
      best.offer(*f);
    return best.triangle;
  }

  // The closest point to q on the triangles `now` (not all degenerate) and the triangle holding it, the smallest of
  // those as near. `hint`: a triangle, or none (a degenerate one counts as none). A point of a triangle that is not
  // long within d of q now has a corner of the triangle within d + `reach` of q when the tree was built, `reach` the
  // corner reach of `now` plus the drift, so the nearest triangle is a long one or around the corners the tree finds
  // within the hint's distance plus `reach`.
  std::pair<Point, std::size_t> nearest(const Point& q, const std::size_t hint, const double reach,
                                        const Current_triangles<Point>& now) const
  {
    Nearest_so_far best{q, now, m_triangles.size()};
    if(hint != none && !now.is_degenerate(hint))
    {
      // 1e-9: the distances' rounding
      const double r =
        (std::sqrt(CGAL::to_double(CGAL::squared_distance(q, now.triangle(hint)))) + reach) * (1 + 1e-9);
      std::vector<std::size_t> found;
      m_tree.search(std::back_inserter(found), Fuzzy_sphere<Traits>(q, r, 0., m_tree.traits()));
      for(const std::size_t k : found)
      {
        const std::size_t v = m_corners[k];
        for(const Adjacency::Item* f = m_vertex_triangles.begin(v); f != m_vertex_triangles.end(v); ++f)
          best.offer(*f);
      }
      for(const std::size_t f : now.long_triangles())
        best.offer(f);
    }
    if(best.triangle == m_triangles.size()) // no hint, or a `reach` too short to reach the hint's corners: all
      for(std::size_t f = 0; f < m_triangles.size(); ++f)
        best.offer(f);
    return {typename Kernel::Construct_projected_point_3()(now.triangle(best.triangle), q), best.triangle};
  }
};

template <class Point_3>
class Boundary_smoother
{
  using Point = Point_3;
  using Kernel = typename Kernel_traits<Point>::Kernel;
  using Orientation_3 = typename Kernel::Orientation_3;

  static constexpr std::size_t no_vertex = std::size_t(-1);

  // what a vertex did in an iteration; ONTO_TARGET: moved by the whole step onto its target, a point of the input
  // that is then its closest point, to rounding, which spares the next iteration that query
  enum Move : char { STAYED, MOVED, ONTO_TARGET };

  struct Pull
  {
    std::size_t vertex;
    Coord3 shift;
  };

  Tetrahedron_soup<Point>& m_soup;
  double m_bound_deg;
  std::vector<std::array<std::size_t, 3> > m_triangles; // boundary triangles, out of the input's interior
  std::vector<std::size_t> m_vertices;                  // boundary vertices, increasing
  using Tetrahedron = typename Tetrahedron_soup<Point>::Tetrahedron;
  Adjacency m_vertex_triangles;
  // The tetrahedra around each boundary vertex, copies of the soup's, which the smoothing never changes: a star's
  // tetrahedra are read one after another instead of from all over the soup.
  Rows<Tetrahedron> m_stars;
  Adjacency m_triangle_neighbours;
  double m_mean_edge_length;
  std::vector<std::vector<std::size_t> > m_levels; // positions in m_vertices by level of the sweep (sweep_levels)
  double m_floor;                                  // the smallest angle no star may go below (floor())
  // Per boundary vertex, by position in m_vertices: arrays over all the soup's points would touch pages for the
  // many that never move (bunny00 at depth 7: 111k boundary vertices, 310k lattice nodes alone).
  std::vector<Coord3> m_nearest;          // the input's closest point to each vertex at the last iteration
  std::vector<char> m_moved;              // how each vertex moved at the last iteration (Move)
  // a boundary triangle near each input vertex: the nearest at the last pulls() that queried the vertex, else its
  // first hint (Boundary_corner_tree::first_hint)
  std::vector<std::size_t> m_pull_hints;
  // built by the first pulls() and kept for the later calls: the corners move little, and rebuilding the tree would
  // cost those calls more than their few queries
  std::unique_ptr<Boundary_corner_tree<Point> > m_pull_tree;
  // built at the first iteration, around the vertices' positions then
  std::unique_ptr<Near_input_triangles<Kernel> > m_near;

  // The triangles oriented out of the input's interior, each starting at its smallest vertex, in the order of their
  // sorted vertex triples: the same list whichever side the domain is on (inside, outside and both give the same
  // surface with other labels), so that the smoothing moves the same vertices the same way.
  static std::vector<std::array<std::size_t, 3> > boundary_triangles(const Tetrahedron_soup<Point>& soup)
  {
    // the larger index is the outside's when the outside is meshed (2 against 1 or 0), else the inside's (1 against 0)
    const bool from_outside = std::find(soup.subdomain_indices.begin(), soup.subdomain_indices.end(),
                                        outside_subdomain_index) != soup.subdomain_indices.end();
    std::vector<std::array<std::size_t, 3> > result;
    for(const Face_id f : interface_boundary_faces(soup))
    {
      // the face as its larger-index tetrahedron has it, turned out of the interior
      const std::array<Soup_index, 4>& T = soup.tetrahedra[f / 4];
      const int k = int(f % 4);
      std::array<std::size_t, 3> t = {T[face_vertex(k, 0)], T[face_vertex(k, 1)], T[face_vertex(k, 2)]};
      if(from_outside)
        std::swap(t[1], t[2]);
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
      result.push_back(t);
    }
    return result;
  }

  // the tetrahedra around each boundary vertex (a vertex with boundary triangles), in the soup's order
  static Rows<Tetrahedron> stars(const Tetrahedron_soup<Point>& soup, const Adjacency& vertex_triangles)
  {
    return Rows<Tetrahedron>(soup.points.size(), [&](auto&& add) {
      for(const Tetrahedron& tet : soup.tetrahedra)
        for(std::size_t v : tet)
          if(vertex_triangles.begin(v) != vertex_triangles.end(v))
            add(v, tet);
    });
  }

  // The triangles sharing at least a vertex with each triangle (itself included), each once, increasing: the merge of
  // its corners' rows, increasing since vertex_triangles lists them in triangle order. Counted, then written at
  // the offsets, in parallel blocks.
  static Adjacency triangle_neighbours(const std::vector<std::array<std::size_t, 3> >& triangles,
                                       const Adjacency& vertex_triangles)
  {
    const auto merge_ring = [&](const std::size_t t, auto&& out) {
      std::array<const Adjacency::Item*, 3> at, end;
      for(std::size_t i = 0; i < 3; ++i)
      {
        at[i] = vertex_triangles.begin(triangles[t][i]);
        end[i] = vertex_triangles.end(triangles[t][i]);
      }
      for(;;)
      {
        const std::size_t none = triangles.size();
        std::size_t smallest = none;
        for(std::size_t i = 0; i < 3; ++i)
          if(at[i] != end[i])
            smallest = (std::min)(smallest, std::size_t(*at[i]));
        if(smallest == none)
          return;
        out(smallest);
        for(std::size_t i = 0; i < 3; ++i)
          if(at[i] != end[i] && *at[i] == smallest)
            ++at[i];
      }
    };
    Adjacency result;
    result.offsets = vector_in_huge_pages<std::size_t>(triangles.size() + 1, 0);
    parallel_for_blocks(triangles.size(), [&](std::size_t first, std::size_t last) {
      for(std::size_t t = first; t < last; ++t)
        merge_ring(t, [&](std::size_t) { ++result.offsets[t + 1]; });
    });
    std::partial_sum(result.offsets.begin(), result.offsets.end(), result.offsets.begin());
    result.items = vector_in_huge_pages<Adjacency::Item>(result.offsets.back());
    parallel_for_blocks(triangles.size(), [&](std::size_t first, std::size_t last) {
      for(std::size_t t = first; t < last; ++t)
      {
        Adjacency::Item* out = result.items.data() + result.offsets[t];
        merge_ring(t, [&out](const std::size_t g) { *out++ = Adjacency::checked(g); });
      }
    });
    return result;
  }

  Coord3 position(const std::size_t v) const { return to_coord3(m_soup.points[v]); }

  // the corners of tetrahedron `tet` with its vertex v at x (v: a vertex of it, or none to take it as it is)
  std::array<Coord3, 4> corners(const Tetrahedron& tet, const std::size_t v, const Coord3& x) const
  {
    std::array<Coord3, 4> c;
    for(std::size_t i = 0; i < 4; ++i)
      c[i] = (tet[i] == v) ? x : position(tet[i]);
    return c;
  }

  // min(smallest dihedral angle of `tet` with its vertex v at x, upper), given cos_upper = cos(upper), and its
  // cosine in `cos_result` when below `upper` (see min_dihedral_angle_deg_capped); -1 if it is not positively
  // oriented. v: a vertex of `tet`, or none to take it as it is. The orientation is exact: the angles' own volume
  // decides it when its rounding error bound does, the exact predicate otherwise (a near-flat tetrahedron).
  double tet_min_angle(const Tetrahedron& tet, const std::size_t v, const Coord3& x, const double upper = 180,
                       const double cos_upper = -1, double* cos_result = nullptr) const
  {
    const std::array<Coord3, 4> c = corners(tet, v, x);
    const Tet_normals<double> normals = tet_normals<double>(c[0], c[1], c[2], c[3]);
    const auto point = [&c](const std::size_t i) { return Point(c[i][0], c[i][1], c[i][2]); };
    if(!certainly_positive_volume(normals, extent_for_error_bounds(c[0], c[1], c[2], c[3])) &&
       Orientation_3()(point(0), point(1), point(2), point(3)) != POSITIVE)
      return -1;
    return min_dihedral_angle_deg_capped(normals, upper, cos_upper, cos_result);
  }

  // smallest dihedral angle of the tetrahedra around v with v at `x`; -1 if one is not positively oriented.
  // Stops at the first tetrahedron below `enough` (the value returned is then below `enough` too). The tetrahedron at
  // position `first` of v's star is measured first: the one that was smallest, likeliest to end a rejected step early.
  // `*smallest_at` (if given) gets the position of the smallest measured (the one that ended the loop, if one did).
  // The order changes no decision: the minimum of all is the same to the bit in any order, and any one below `enough`
  // or not positively oriented rejects.
  double star_min_angle(const std::size_t v, const Coord3& x, const double enough = -1, const std::size_t first = 0,
                        std::size_t* smallest_at = nullptr) const
  {
    const Tetrahedron* star = m_stars.begin(v);
    const std::size_t n = std::size_t(m_stars.end(v) - star);
    double result = 180, cos_result = -1; // cos_result: what min_dihedral_angle_deg_capped needs to skip tetrahedra
    for(std::size_t k = 0; k < n; ++k)
    {
      const std::size_t i = (k == 0) ? first : (k <= first ? k - 1 : k); // first, then the others in order
      const double angle = tet_min_angle(star[i], v, x, result, cos_result, &cos_result);
      if(angle < result && smallest_at)
        *smallest_at = i;
      if(angle < 0)
        return -1;
      result = angle;
      if(result < enough)
        return result;
    }
    return result;
  }

  // unit normal times twice the area (not normalized) of each boundary triangle, at the current positions
  std::vector<Coord3> area_normals() const
  {
    std::vector<Coord3> n;
    n.reserve(m_triangles.size());
    for(const auto& t : m_triangles)
    {
      const Coord3 a = position(t[0]);
      n.push_back(cross3(sub3(position(t[1]), a), sub3(position(t[2]), a)));
    }
    return n;
  }

  // `unit`: the area normals, made unit in place
  std::vector<Coord3> filtered_normals(std::vector<Coord3> unit) const
  {
    std::vector<Coord3> filtered(unit.size());
    std::vector<double> length(unit.size());
    for(std::size_t f = 0; f < unit.size(); ++f)
    {
      length[f] = norm3(unit[f]);
      unit[f] = (length[f] > 0) ? scale3(1. / length[f], unit[f]) : Coord3{0, 0, 0};
    }
    parallel_for_blocks(unit.size(), [&](std::size_t first, std::size_t last) {
      for(std::size_t f = first; f < last; ++f)
      {
        Coord3 sum{0, 0, 0};
        for(const Adjacency::Item* g = m_triangle_neighbours.begin(f); g != m_triangle_neighbours.end(f); ++g)
        {
          const double c = dot3(unit[f], unit[*g]) - smoothing_normal_threshold;
          if(c > 0)
            sum = add3(sum, scale3(c * c * length[*g], unit[*g]));
        }
        const double l = norm3(sum);
        filtered[f] = (l > 0) ? scale3(1. / l, sum) : unit[f];
      }
    });
    return filtered;
  }

  // The pull of the features the mesh misses: for each input vertex q farther than `min_distance` from the
  // mesh surface, with c its nearest surface point, the corners of the triangle holding c are pulled by
  // q - c (the translation that would bring c onto q). A corner pulled by several keeps the longest pull (the
  // first of those as long, relative tie `pull_tie`). Returns the pulled corners only, by increasing index: they
  // are few, and arrays over all the soup's points would cost it 33 bytes a point. When c lies on an edge or a
  // vertex, several triangles hold it and rounding decides which is nearest: the pulled triangle is the one of
  // smallest index among those as near to q (relative tie `pull_tie`), so that the choice does not depend on the
  // input's scale or offset.
  // Only the input vertices farther than `min_distance` from their hint (m_pull_hints) are queried: the others are
  // near enough already, and most are (bunny00 at depth 7: 37,706 input vertices, of which 72 and 55 are queried
  // at the second and third calls).
  std::vector<Pull> pulls(const std::vector<Coord3>& input_vertices, const double min_distance)
  {
    const Current_triangles<Point> now(m_soup.points, m_triangles, long_triangle_edges * m_mean_edge_length);
    std::vector<Pull> result;
    if(now.all_degenerate())
      return result;
    const auto input_point = [&](const std::size_t i) {
      return Point(input_vertices[i][0], input_vertices[i][1], input_vertices[i][2]);
    };
    const bool first_call = !m_pull_tree;
    if(first_call)
    {
      m_pull_tree = std::make_unique<Boundary_corner_tree<Point> >(m_soup.points, m_triangles, m_vertex_triangles);
      m_pull_hints.assign(input_vertices.size(), m_triangles.size());
      parallel_for_blocks(input_vertices.size(), [&](std::size_t first, std::size_t last) {
        for(std::size_t i = first; i < last; ++i)
          m_pull_hints[i] = m_pull_tree->first_hint(input_point(i), now);
      }, 256);
    }
    const auto hint_of = [&](const std::size_t i) {
      const std::size_t h = m_pull_hints[i];
      return h < m_triangles.size() && !now.is_degenerate(h) ? h : std::size_t(-1);
    };
    const std::vector<std::size_t> far = parallel_gather<std::size_t>(
      input_vertices.size(), [&](std::size_t first, std::size_t last, std::vector<std::size_t>& out) {
        for(std::size_t i = first; i < last; ++i)
        {
          const std::size_t h = hint_of(i);
          if(h == std::size_t(-1) ||
             std::sqrt(CGAL::to_double(CGAL::squared_distance(input_point(i), now.triangle(h)))) > min_distance)
            out.push_back(i);
        }
      });
    if(far.empty())
      return result;
    // (closest point, boundary triangle) per far vertex
    std::vector<std::pair<Point, std::size_t> > hits(far.size());
    const double reach = now.corner_reach() + (first_call ? 0. : m_pull_tree->drift(m_soup.points));
    parallel_for_blocks(far.size(), [&](std::size_t first, std::size_t last) {
      for(std::size_t k = first; k < last; ++k)
        hits[k] = m_pull_tree->nearest(input_point(far[k]), hint_of(far[k]), reach, now);
    }, 256);
    const auto nearest_triangle = [&](const Point& q, const std::size_t hit) {
      const double d2 = CGAL::to_double(CGAL::squared_distance(q, now.triangle(hit)));
      std::size_t best = hit;
      for(const std::size_t corner : m_triangles[hit])
        for(const Adjacency::Item* f = m_vertex_triangles.begin(corner); f != m_vertex_triangles.end(corner); ++f)
          if(*f < best && !now.is_degenerate(*f) &&
             CGAL::to_double(CGAL::squared_distance(q, now.triangle(*f))) <= d2 * (1 + pull_tie))
            best = *f;
      return best;
    };
    std::vector<Pull> candidates; // in the order of `far`, which the stable sort keeps per corner
    for(std::size_t k = 0; k < far.size(); ++k)
    {
      const std::size_t hit = hits[k].second;
      m_pull_hints[far[k]] = hit;
      const Coord3 pull = sub3(input_vertices[far[k]], to_coord3(hits[k].first));
      if(norm3(pull) > min_distance * (1 + pull_tie))
        for(std::size_t v : m_triangles[nearest_triangle(input_point(far[k]), hit)])
          candidates.push_back({v, pull});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Pull& a, const Pull& b) { return a.vertex < b.vertex; });
    double longest = 0;
    for(const Pull& c : candidates)
    {
      const bool same_vertex = !result.empty() && result.back().vertex == c.vertex;
      if(same_vertex && !(norm3(c.shift) > longest * (1 + pull_tie)))
        continue;
      longest = norm3(c.shift);
      if(same_vertex)
        result.back() = c;
      else
        result.push_back(c);
    }
    return result;
  }

  // v's pull in `pulls` (sorted by vertex), or none
  static const Coord3* pull_of(const std::vector<Pull>& pulls, const std::size_t v)
  {
    const auto it = std::lower_bound(pulls.begin(), pulls.end(), v,
                                     [](const Pull& p, const std::size_t w) { return p.vertex < w; });
    return (it != pulls.end() && it->vertex == v) ? &it->shift : nullptr;
  }

  // The gradient (degrees per unit length) of star_min_angle at v's position x, where it is `smallest`: the limit of
  // central differences as their step goes to 0, that is per coordinate the mean of the smallest and the largest
  // partial derivative among the angles of the star within angle_tie_deg of `smallest`. A coordinate below
  // gradient_tie_deg per mean boundary edge length counts as 0: at a symmetric maximum the derivatives cancel, and
  // rounding would pick the sign.
  Coord3 star_min_angle_gradient(const std::size_t v, const Coord3& x, const double smallest) const
  {
    constexpr double infinity = std::numeric_limits<double>::infinity();
    Coord3 lowest{infinity, infinity, infinity}, highest{-infinity, -infinity, -infinity};
    const double upper = smallest + angle_tie_deg;
    const double cos_upper = std::cos(upper * (3.14159265358979323846 / 180.));
    for(const Tetrahedron* t = m_stars.begin(v); t != m_stars.end(v); ++t)
    {
      const std::array<Coord3, 4> c = corners(*t, v, x);
      const int corner = int(std::find(t->begin(), t->end(), v) - t->begin());
      const Tet_normals<double> normals = tet_normals<double>(c[0], c[1], c[2], c[3]);
      for_each_dihedral_angle_up_to(normals, upper, cos_upper, [&](const int e, double) {
        const Coord3 g = edge_dihedral_angle_gradient_deg(c, normals, e, corner);
        for(std::size_t i = 0; i < 3; ++i)
        {
          lowest[i] = (std::min)(lowest[i], g[i]);
          highest[i] = (std::max)(highest[i], g[i]);
        }
      });
    }
    Coord3 g{0, 0, 0};
    for(std::size_t i = 0; i < 3; ++i)
      if(lowest[i] <= highest[i])
      {
        const double mean = 0.5 * (lowest[i] + highest[i]);
        g[i] = (std::abs(mean) * m_mean_edge_length <= gradient_tie_deg) ? 0. : mean;
      }
    return g;
  }

  // Moves v by `step`, or half or a quarter or an eighth of it, if rule 3 accepts and v does not end
  // farther from the input than max(its distance now, `slack`); returns whether it moved.
  // `near_x`, `on_input`: the input's closest point to x, and another point of the input. The distance to
  // either bounds the distance to the input from above, which spares most closest-point queries.
  // `tightest`: the position in v's star of its smallest angle at x.
  bool try_step(const std::size_t v, const std::size_t i, const Coord3& x, const Coord3& near_x, const Coord3& on_input,
                const double before, const std::size_t tightest, const Coord3& step,
                const Near_input_triangles<Kernel>& near, const double slack)
  {
    const double max_distance = (std::max)(norm3(sub3(x, near_x)), slack);
    // A star clear of the floor may lose a tie's worth, which then cannot reach the floor; one at the floor must
    // gain as much. Either way a tie is decided the same whatever the rounding.
    const double needed =
      (std::max)(before > m_floor + angle_tie_deg ? before - angle_tie_deg : before + angle_tie_deg, m_bound_deg);
    const auto near_enough = [&](const Coord3& y) {
      return (std::min)(norm3(sub3(y, near_x)), norm3(sub3(y, on_input))) <= max_distance ||
             near.distance(i, y, near_x) <= max_distance;
    };
    std::size_t first = tightest; // then the one that rejected the last trial
    for(const double s : {1., 0.5, 0.25, 0.125})
    {
      const Coord3 y = add3(x, scale3(s, step));
      if(star_min_angle(v, y, needed, first, &first) >= needed && near_enough(y))
      {
        m_soup.points[v] = Point(y[0], y[1], y[2]);
        return true;
      }
    }
    return false;
  }

  // Moves v toward x + step as far as rule 3 allows. When the step itself lowers the smallest angle
  // around v, its part along the gradient of that angle is removed: the rest still gets closer to the
  // target (it is the step's projection onto the half-space of directions that do not lower the angle).
  // `near_v`, `on_input`: the input's closest point to v's position, and another point of the input.
  // `i`: v's position in m_vertices.
  bool move(const std::size_t v, const std::size_t i, const Coord3& near_v, const Coord3& on_input,
            const Coord3& target, const Near_input_triangles<Kernel>& near, const double slack)
  {
    const Coord3 x = position(v);
    const Coord3 step = sub3(target, x);
    if(!(norm3(step) > negligible_step * m_mean_edge_length))
      return false;
    std::size_t tightest = 0;
    const double before = star_min_angle(v, x, -1, 0, &tightest);
    if(try_step(v, i, x, near_v, on_input, before, tightest, step, near, slack))
      return true;
    const Coord3 g = star_min_angle_gradient(v, x, before);
    const double gg = dot3(g, g), gs = dot3(g, step);
    return gg > 0 && gs < -level_step_cos * std::sqrt(gg * dot3(step, step)) &&
           try_step(v, i, x, near_v, on_input, before, tightest, sub3(step, scale3(gs / gg, g)), near, slack);
  }

  // the mean length of the boundary edges (each counted once per triangle side)
  double mean_edge_length() const
  {
    double sum = 0;
    for(const auto& t : m_triangles)
      for(int i = 0; i < 3; ++i)
        sum += norm3(sub3(position(t[std::size_t(i)]), position(t[std::size_t((i + 1) % 3)])));
    return m_triangles.empty() ? 0. : sum / double(3 * m_triangles.size());
  }

  // the position of v that fits the planes through its triangles' centroids with the filtered normals
  Coord3 normal_fit(const std::size_t v, const std::vector<Coord3>& normals) const
  {
    const Coord3 x = position(v);
    Coord3 shift{0, 0, 0};
    std::size_t n = 0;
    for(const Adjacency::Item* f = m_vertex_triangles.begin(v); f != m_vertex_triangles.end(v); ++f, ++n)
    {
      const auto& t = m_triangles[*f];
      const Coord3 c = scale3(1. / 3, add3(add3(position(t[0]), position(t[1])), position(t[2])));
      shift = add3(shift, scale3(dot3(normals[*f], sub3(c, x)), normals[*f]));
    }
    return add3(x, scale3(1. / double(n), shift));
  }

  // The levels of the sweep: a vertex's level is one more than the highest level of the smaller movable
  // vertices it shares a tetrahedron with. A move reads only the vertex's star, so the vertices of one level
  // move independently, each seeing its smaller neighbours moved and its larger ones not, exactly as in the
  // sweep in index order: levels in turn, each in parallel, give that sweep's result to the bit.
  std::vector<std::vector<std::size_t> > sweep_levels() const
  {
    // 0: not movable, or not reached yet
    std::vector<std::size_t> level = vector_in_huge_pages<std::size_t>(m_soup.points.size(), 0);
    std::vector<std::vector<std::size_t> > levels;
    for(std::size_t i = 0; i < m_vertices.size(); ++i)
    {
      const std::size_t v = m_vertices[i];
      std::size_t l = 0;
      for(const Tetrahedron* t = m_stars.begin(v); t != m_stars.end(v); ++t)
        for(const std::size_t w : *t)
          if(w < v)
            l = (std::max)(l, level[w]);
      level[v] = l + 1;
      if(levels.size() <= l)
        levels.resize(l + 1);
      levels[l].push_back(i);
    }
    return levels;
  }

  // The smallest dihedral angle of the tetrahedra around the movable vertices, the only ones a move changes: no
  // star may end below it, so the soup's minimum does not decrease. All of them, whatever their subdomain index,
  // so that the inside moves the same whichever side the domain is. Each block keeps a running minimum, which lets
  // tet_min_angle skip the atan2 of every tetrahedron whose angles all exceed it (most); the minimum is the same to
  // the bit in any order.
  double floor() const
  {
    std::vector<char> movable(m_soup.points.size(), 0);
    for(const std::size_t v : m_vertices)
      movable[v] = 1;
    const auto in_a_star = [&](const Tetrahedron& tet) {
      return movable[tet[0]] || movable[tet[1]] || movable[tet[2]] || movable[tet[3]];
    };
    const std::size_t n = m_soup.tetrahedra.size();
    const std::size_t blocks = (n + parallel_grain - 1) / parallel_grain;
    std::vector<double> block_min(blocks, 180.);
    parallel_for_blocks(blocks, [&](std::size_t first, std::size_t last) {
      for(std::size_t b = first; b < last; ++b)
      {
        double smallest = 180, cos_smallest = -1;
        for(std::size_t t = b * parallel_grain; t < (std::min)(n, (b + 1) * parallel_grain); ++t)
          if(in_a_star(m_soup.tetrahedra[t]))
            smallest =
              tet_min_angle(m_soup.tetrahedra[t], no_vertex, Coord3{0, 0, 0}, smallest, cos_smallest, &cos_smallest);
        block_min[b] = smallest;
      }
    }, 1);
    return block_min.empty() ? 180. : *std::min_element(block_min.begin(), block_min.end());
  }

  // The vertices of `triangles` not on the hull of the fill, which must stay, increasing. The tetrahedra fill the box
  // of their vertices (is_valid_tetrahedron_soup), so a vertex is on a hull face exactly when it is on that box's
  // boundary (exact comparisons).
  static std::vector<std::size_t> movable_vertices(const Tetrahedron_soup<Point>& soup,
                                                   const std::vector<std::array<std::size_t, 3> >& triangles)
  {
    std::vector<char> used(soup.points.size(), 0);
    for(const auto& t : triangles)
      for(std::size_t v : t)
        used[v] = 1;
    std::vector<std::size_t> result;
    if(soup.tetrahedra.empty())
      return result;
    const auto box = fill_box(soup);
    const auto on_hull = [&](const Point& p) {
      for(int i = 0; i < 3; ++i)
        if(p[i] == box[0][i] || p[i] == box[1][i])
          return true;
      return false;
    };
    for(std::size_t v = 0; v < used.size(); ++v)
      if(used[v] && !on_hull(soup.points[v]))
        result.push_back(v);
    return result;
  }

public:
  Boundary_smoother(Tetrahedron_soup<Point>& soup, const double bound_deg)
    : m_soup(soup), m_bound_deg(bound_deg), m_triangles(boundary_triangles(soup)),
      m_vertices(movable_vertices(soup, m_triangles)),
      m_vertex_triangles(triangles_around_vertices(soup.points.size(), m_triangles)),
      m_stars(stars(soup, m_vertex_triangles)),
      m_triangle_neighbours(triangle_neighbours(m_triangles, m_vertex_triangles)),
      m_mean_edge_length(mean_edge_length()), m_levels(sweep_levels()), m_floor(floor())
  {}

  const std::vector<std::size_t>& boundary_vertices() const { return m_vertices; }

  // One iteration; returns the number of vertices moved. `input`: the same at every iteration.
  std::size_t iterate(const Input_surface<Kernel>& input)
  {
    const std::vector<Coord3> normals = filtered_normals(area_normals());
    // A vertex moves once an iteration, so these closest points still hold when its turn comes.
    const bool first_iteration = m_nearest.empty();
    if(first_iteration)
    {
      m_nearest.resize(m_vertices.size());
      std::vector<Coord3> first_positions(m_vertices.size());
      for(std::size_t i = 0; i < m_vertices.size(); ++i)
        first_positions[i] = position(m_vertices[i]);
      m_near = std::make_unique<Near_input_triangles<Kernel> >(input, first_positions,
                                                              near_input_reach * m_mean_edge_length);
    }
    CGAL_precondition(&m_near->input() == &input);
    const Near_input_triangles<Kernel>& near = *m_near;
    std::vector<Coord3>& nearest = m_nearest;
    std::vector<double> distance(m_vertices.size());
    parallel_for_blocks(m_vertices.size(), [&](std::size_t first, std::size_t last) {
      for(std::size_t i = first; i < last; ++i)
      {
        const std::size_t v = m_vertices[i];
        if(first_iteration)
          nearest[i] = near.closest_point(i, position(v));
        else if(m_moved[i] == MOVED) // one that stayed keeps its closest point, one moved onto its target has that
          nearest[i] = near.closest_point(i, position(v), nearest[i]);
        distance[i] = norm3(sub3(position(v), nearest[i]));
      }
    }, 256);
    const double farthest = distance.empty() ? 0. : *std::max_element(distance.begin(), distance.end());
    const double slack = distance_slack * farthest;
    const std::vector<Pull> pull = pulls(input.vertices(), attraction_distance * m_mean_edge_length);
    m_moved.assign(m_vertices.size(), STAYED);
    for(const std::vector<std::size_t>& level : m_levels)
      parallel_for_blocks(level.size(), [&](std::size_t first, std::size_t last) {
        for(std::size_t k = first; k < last; ++k)
        {
          const std::size_t i = level[k], v = m_vertices[i];
          const Coord3 x = position(v);
          const Coord3* p = pull_of(pull, v);
          // a pull's target is off the input: near_v stands in for the other input point
          const Coord3 target = p ? add3(x, *p) : near.closest_point(i, normal_fit(v, normals), nearest[i]);
          if(!move(v, i, nearest[i], p ? nearest[i] : target, target, near, p ? pull_slack * norm3(*p) : slack))
            continue;
          // the whole step lands within rounding of the target (try_step's first trial)
          const bool onto_target = !p && position(v) == add3(x, sub3(target, x));
          m_moved[i] = onto_target ? ONTO_TARGET : MOVED;
          if(onto_target)
            nearest[i] = target;
        }
      }, 8);
    return m_vertices.size() - std::size_t(std::count(m_moved.begin(), m_moved.end(), STAYED));
  }
};

// Runs `iterations` smoothing iterations on `soup` toward the surface of `input_triangles` (see the top of
// this file), keeping the dihedral angles around every moved vertex at or above `bound_deg`; returns the
// number of accepted moves.
template <class Point_3>
std::size_t smooth_boundary(Tetrahedron_soup<Point_3>& soup, std::vector<std::array<Coord3, 3> > input_triangles,
                            const int iterations, const double bound_deg)
{
  const Input_surface<typename Kernel_traits<Point_3>::Kernel> input(input_triangles);
  // `input` holds them in its own order: freed now, the list's pages serve the smoothing's arrays
  std::vector<std::array<Coord3, 3> >().swap(input_triangles);
  if(input.empty() || iterations <= 0)
    return 0;
  Boundary_smoother<Point_3> smoother(soup, bound_deg);
  std::size_t moved = 0;
  for(int i = 0; i < iterations; ++i)
    moved += smoother.iterate(input);
  return moved;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_SMOOTH_BOUNDARY_H
