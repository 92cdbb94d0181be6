// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_ORACLES_TRIANGLE_MESH_ORACLE_H
#define CGAL_BCC_MESH_3_INTERNAL_ORACLES_TRIANGLE_MESH_ORACLE_H

#include <CGAL/BCC_mesh_3/internal/predicates.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <memory>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// Domain oracle (model of BCCDomainOracle_3) for a closed, consistently oriented triangle mesh free
// of self-intersections: signs from CGAL::Side_of_triangle_mesh, exact for Epick; crossings from
// the AABB tree's segment queries with exact orientation predicates.
template <class TriangleMesh, class GeomTraits, class VertexPointMap>
class Triangle_mesh_oracle
{
public:
  using Point_3 = typename GeomTraits::Point_3;

private:
  // The triangles are stored in the primitives (CacheDatum): every ray and segment test otherwise rebuilds its
  // triangle from the face's halfedges. 72 bytes a face; the signs stage got a quarter faster (bunny00 at depth 7).
  using Primitive = AABB_face_graph_triangle_primitive<TriangleMesh, VertexPointMap, Tag_true, Tag_true>;
  using Tree = AABB_tree<AABB_traits<GeomTraits, Primitive> >;
  using Side = Side_of_triangle_mesh<TriangleMesh, GeomTraits, VertexPointMap, Tree>;

  const TriangleMesh& m_tm;
  VertexPointMap m_vpm;
  GeomTraits m_gt;
  Tree m_tree;
  std::unique_ptr<Side> m_side;

public:
  Triangle_mesh_oracle(const TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt)
    : m_tm(tm), m_vpm(vpm), m_gt(gt), m_tree(faces(tm).first, faces(tm).second, tm, vpm)
  {
    // no distance queries here (rays and segments only): the tree's search tree for them would be wasted
    m_tree.do_not_accelerate_distance_queries();
    m_side = std::make_unique<Side>(m_tree, m_gt);
  }

  // POSITIVE inside, NEGATIVE outside, ZERO on the surface.
  Sign sign(const Coord3& p) const
  {
    switch((*m_side)(Point_3(p[0], p[1], p[2])))
    {
      case ON_BOUNDED_SIDE: return POSITIVE;
      case ON_UNBOUNDED_SIDE: return NEGATIVE;
      default: return ZERO;
    }
  }

  // The crossing nearest to the inside end `p` of the segment from `p` (inside) to `q` (outside).
  // Precondition: sign(p) == POSITIVE and sign(q) == NEGATIVE.
  Crossing_parameter crossing(const Coord3& p, const Coord3& q) const
  {
    std::vector<Crossing_parameter> c;
    crossings({{p, q}}, c);
    return c.front();
  }

  // crossing() of every segment {p, q} of `segments`, in `out`. A run of consecutive segments whose box stays
  // within a few lengths of its first segment shares one tree query for that box: the cut points pass their edges
  // ordered by node, so that neighbours follow each other, and one query per segment (a descent from the root,
  // some 2 microseconds) was most of that stage's time.
  void crossings(const std::vector<std::array<Coord3, 2> >& segments, std::vector<Crossing_parameter>& out) const
  {
    out.resize(segments.size());
    std::vector<typename Primitive::Id> ids;
    std::vector<Near_triangle> near;
    for(std::size_t first = 0; first < segments.size();)
    {
      Bbox_3 run = box_of(segments[first]);
      const double reach = run_reach * (std::max)({run.x_span(), run.y_span(), run.z_span()});
      std::size_t last = first + 1;
      for(; last < segments.size() && last - first < max_run; ++last)
      {
        const Bbox_3 wider = run + box_of(segments[last]);
        if((std::max)({wider.x_span(), wider.y_span(), wider.z_span()}) > reach)
          break;
        run = wider;
      }
      ids.clear();
      m_tree.all_intersected_primitives(run, std::back_inserter(ids));
      near.clear();
      for(const auto f : ids)
      {
        const auto h = halfedge(f, m_tm);
        const typename GeomTraits::Triangle_3 t(get(m_vpm, source(h, m_tm)), get(m_vpm, target(h, m_tm)),
                                                get(m_vpm, target(next(h, m_tm), m_tm)));
        near.push_back({t.bbox(), t});
      }
      for(std::size_t i = first; i < last; ++i)
        out[i] = nearest_crossing(segments[i][0], segments[i][1], near);
      first = last;
    }
  }

private:
  static constexpr double run_reach = 4; // a run's box is at most this many times its first segment's widest span
  static constexpr std::size_t max_run = 64;

  struct Near_triangle
  {
    Bbox_3 box;
    typename GeomTraits::Triangle_3 triangle;
  };

  static Bbox_3 box_of(const std::array<Coord3, 2>& s)
  {
    return Bbox_3((std::min)(s[0][0], s[1][0]), (std::min)(s[0][1], s[1][1]), (std::min)(s[0][2], s[1][2]),
                  (std::max)(s[0][0], s[1][0]), (std::max)(s[0][1], s[1][1]), (std::max)(s[0][2], s[1][2]));
  }

  // The crossing nearest to p among the triangles of `near` (those meeting a box around the segment pq).
  Crossing_parameter nearest_crossing(const Coord3& p, const Coord3& q, const std::vector<Near_triangle>& near) const
  {
    const Point_3 pp(p[0], p[1], p[2]), qq(q[0], q[1], q[2]);
    const typename GeomTraits::Segment_3 segment(pp, qq);
    const Bbox_3 box = box_of({p, q});
    auto orientation = m_gt.orientation_3_object();
    auto do_intersect = m_gt.do_intersect_3_object();
    bool found = false;
    Crossing_parameter best;
    for(const Near_triangle& n : near)
    {
      if(!do_overlap(box, n.box) || !do_intersect(segment, n.triangle))
        continue;
      const Point_3 &t0 = n.triangle[0], &t1 = n.triangle[1], &t2 = n.triangle[2];
      // A triangle coplanar with the segment, or touched only at an end, defines no crossing
      // parameter; the surface's sign change is then carried by a non-coplanar neighbour.
      const Orientation op = orientation(t0, t1, t2, pp), oq = orientation(t0, t1, t2, qq);
      if(op == COPLANAR || oq == COPLANAR || op == oq)
        continue;
      const Crossing_parameter c(p, q, {Coord3{t0.x(), t0.y(), t0.z()}, Coord3{t1.x(), t1.y(), t1.z()},
                                        Coord3{t2.x(), t2.y(), t2.z()}});
      // Among crossings at the same position (through an input edge or vertex) the smallest plane
      // wins, so that the choice does not depend on the order of the input faces either.
      const Comparison_result r = found ? compare_positions(c, true, best, true) : SMALLER;
      if(r == SMALLER || (r == EQUAL && c.plane < best.plane))
      {
        best = c;
        found = true;
      }
    }
    if(!found)
      best = midpoint_crossing(p, q);
    return best;
  }
};

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_ORACLES_TRIANGLE_MESH_ORACLE_H
