// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_ORACLES_WINDING_NUMBER_ORACLE_H
#define CGAL_BCC_MESH_3_INTERNAL_ORACLES_WINDING_NUMBER_ORACLE_H

// Domain oracle (model of BCCDomainOracle_3) for any triangle soup: inside is where the generalized
// winding number w (Jacobson et al. 2013) exceeds 1/2. w is evaluated on a bounding volume hierarchy
// of the triangles with the far-field expansion of Barill et al. 2018 (dipole and quadrupole terms of
// the clusters far from the query) and the exact solid angles of the triangles near it, so the sign
// near the surface never depends on the expansion. What "inside" means for each defect class, and
// how the soup is prepared (prepare_winding_number_soup), is in doc/BCC_mesh_3/robust_input.md.

#include <CGAL/BCC_mesh_3/internal/coord3_operations.h>
#include <CGAL/BCC_mesh_3/internal/predicates.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

using Soup_triangle = std::array<std::uint32_t, 3>;

// Solid angle of triangle (a, b, c) seen from the origin, signed by the orientation of the
// triangle (Van Oosterom and Strackee 1983); a, b, c are relative to the query point.
inline double solid_angle(const Coord3& a, const Coord3& b, const Coord3& c, double la, double lb, double lc)
{
  const double num = dot3(a, cross3(b, c));
  const double den = la * lb * lc + dot3(a, b) * lc + dot3(a, c) * lb + dot3(b, c) * la;
  return 2 * std::atan2(num, den);
}

// Direct winding number of a set of triangles at q (no hierarchy): for small sets and checks.
inline double direct_winding_number(const std::vector<Coord3>& points, const std::vector<Soup_triangle>& triangles,
                                    const Coord3& q)
{
  double sum = 0;
  for(const Soup_triangle& t : triangles)
  {
    const Coord3 a = sub3(points[t[0]], q), b = sub3(points[t[1]], q), c = sub3(points[t[2]], q);
    sum += solid_angle(a, b, c, norm3(a), norm3(b), norm3(c));
  }
  return sum / (4 * CGAL_PI);
}

// Turns an oriented polygon soup (after CGAL's repair_polygon_soup and orient_polygon_soup) into the
// triangles the winding number is computed on:
//  - polygons with more than three vertices become fans from their first vertex (w depends only on a
//    polygon's boundary loop, so any triangulation gives the same w);
//  - every connected component (triangles linked through shared vertices) is turned outward: its
//    signed volume about its vertex centroid is made positive, so a wholly inverted component still
//    bounds its solid;
//  - a closed component lying inside an odd number of other closed components (all its sampled
//    vertices have their w above 1/2) is turned inward: it is a cavity, as for Side_of_triangle_mesh's
//    ray parity and orient_to_bound_a_volume.
// Throws std::invalid_argument if an index does not fit in 32 bits.
inline std::vector<Soup_triangle> prepare_winding_number_soup(const std::vector<Coord3>& points,
                                                              const std::vector<std::vector<std::size_t> >& polygons)
{
  if(points.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("the input surface has too many points for the winding number oracle");
  std::vector<Soup_triangle> triangles;
  for(const auto& poly : polygons)
    for(std::size_t i = 1; i + 1 < poly.size(); ++i)
      triangles.push_back({std::uint32_t(poly[0]), std::uint32_t(poly[i]), std::uint32_t(poly[i + 1])});

  // connected components through shared vertices
  std::vector<std::uint32_t> parent(points.size());
  std::iota(parent.begin(), parent.end(), 0u);
  const auto root = [&](std::uint32_t v) {
    while(parent[v] != v)
      v = parent[v] = parent[parent[v]];
    return v;
  };
  for(const Soup_triangle& t : triangles)
    for(int i = 1; i < 3; ++i)
      parent[root(t[i])] = root(t[0]);
  std::vector<std::uint32_t> component_of_root(points.size(), std::numeric_limits<std::uint32_t>::max());
  std::vector<std::vector<std::size_t> > components; // triangle ids
  for(std::size_t i = 0; i < triangles.size(); ++i)
  {
    std::uint32_t& c = component_of_root[root(triangles[i][0])];
    if(c == std::numeric_limits<std::uint32_t>::max())
    {
      c = std::uint32_t(components.size());
      components.emplace_back();
    }
    components[c].push_back(i);
  }

  struct Component_data
  {
    std::vector<Soup_triangle> triangles;
    std::vector<Coord3> samples;
    Coord3 lo, hi;
    bool closed;
  };
  std::vector<Component_data> data(components.size());
  for(std::size_t c = 0; c < components.size(); ++c)
  {
    Component_data& d = data[c];
    std::vector<std::uint32_t> vertices;
    for(std::size_t i : components[c])
      vertices.insert(vertices.end(), triangles[i].begin(), triangles[i].end());
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    Coord3 o{0, 0, 0};
    d.lo = d.hi = points[vertices[0]];
    for(std::uint32_t v : vertices)
      for(int k = 0; k < 3; ++k)
      {
        o[k] += points[v][k] / double(vertices.size());
        d.lo[k] = (std::min)(d.lo[k], points[v][k]);
        d.hi[k] = (std::max)(d.hi[k], points[v][k]);
      }
    const std::size_t step = (std::max<std::size_t>)(1, vertices.size() / 16);
    for(std::size_t i = 0; i < vertices.size(); i += step)
      d.samples.push_back(points[vertices[i]]);
    double volume = 0;
    for(std::size_t i : components[c])
    {
      const Soup_triangle& t = triangles[i];
      volume += dot3(sub3(points[t[0]], o), cross3(sub3(points[t[1]], o), sub3(points[t[2]], o)));
    }
    if(volume < 0)
      for(std::size_t i : components[c])
        std::swap(triangles[i][1], triangles[i][2]);
    // closed: every directed edge has its opposite
    std::vector<std::uint64_t> edges, opposite;
    for(std::size_t i : components[c])
    {
      d.triangles.push_back(triangles[i]);
      for(int e = 0; e < 3; ++e)
      {
        const std::uint64_t u = triangles[i][e], v = triangles[i][(e + 1) % 3];
        edges.push_back((u << 32) | v);
        opposite.push_back((v << 32) | u);
      }
    }
    std::sort(edges.begin(), edges.end());
    std::sort(opposite.begin(), opposite.end());
    d.closed = edges == opposite;
  }

  for(std::size_t c = 0; c < data.size(); ++c)
  {
    if(!data[c].closed)
      continue;
    int depth = 0;
    for(std::size_t e = 0; e < data.size(); ++e)
    {
      if(e == c || !data[e].closed)
        continue;
      bool box_inside = true;
      for(int k = 0; k < 3; ++k)
        box_inside = box_inside && data[e].lo[k] <= data[c].lo[k] && data[c].hi[k] <= data[e].hi[k];
      if(box_inside && std::all_of(data[c].samples.begin(), data[c].samples.end(), [&](const Coord3& x) {
           return direct_winding_number(points, data[e].triangles, x) > 0.5;
         }))
        ++depth;
    }
    if(depth % 2 == 1)
      for(std::size_t i : components[c])
        std::swap(triangles[i][1], triangles[i][2]);
  }
  return triangles;
}

class Winding_number_oracle
{
  using EK = Exact_predicates_inexact_constructions_kernel;

  // A cluster of triangles [first, first + count) of m_order: bounding box for segment queries,
  // and the far-field moments about `center`: N = sum of area vectors, M(i,j) = sum of
  // area_vector(i) * (centroid - center)(j).
  struct Node
  {
    Coord3 lo, hi, center;
    double radius;
    Coord3 normal_sum;
    std::array<double, 9> moment;
    std::uint32_t first, count, left, right; // left == 0: leaf (the root is never a child)
  };

  static constexpr std::uint32_t leaf_size = 8;
  // A cluster is expanded when the query is closer than beta times its radius (Barill et al.: 2).
  // Signs are first evaluated with the loose `fast_beta` (eight times faster on bunny00); a value
  // within `recheck_margin` of 1/2 is evaluated again with the accurate `beta`. Both are >= 1, so a
  // cluster holding a triangle the query lies on is always expanded (the exact on-surface test).
  static constexpr double beta = 2.3;
  static constexpr double fast_beta = 1.2;
  static constexpr double recheck_margin = 0.25;
  static constexpr int bisection_steps = 16;

  std::vector<Coord3> m_points;
  std::vector<Soup_triangle> m_triangles; // in hierarchy order
  std::vector<Node> m_nodes;

  EK::Point_3 point(const Coord3& c) const { return EK::Point_3(c[0], c[1], c[2]); }
  EK::Point_3 vertex(const Soup_triangle& t, int i) const { return point(m_points[t[i]]); }

  Coord3 centroid(const Soup_triangle& t) const
  {
    Coord3 c;
    for(int k = 0; k < 3; ++k)
      c[k] = (m_points[t[0]][k] + m_points[t[1]][k] + m_points[t[2]][k]) / 3;
    return c;
  }

  Coord3 area_vector(const Soup_triangle& t) const
  {
    const Coord3 n = cross3(sub3(m_points[t[1]], m_points[t[0]]), sub3(m_points[t[2]], m_points[t[0]]));
    return {n[0] / 2, n[1] / 2, n[2] / 2};
  }

  std::uint32_t build(std::uint32_t first, std::uint32_t count, std::vector<Coord3>& centroids)
  {
    const std::uint32_t id = std::uint32_t(m_nodes.size());
    m_nodes.emplace_back();
    Node n{};
    n.first = first;
    n.count = count;
    n.lo.fill(std::numeric_limits<double>::infinity());
    n.hi.fill(-std::numeric_limits<double>::infinity());
    Coord3 clo = n.lo, chi = n.hi, weighted{0, 0, 0};
    double area = 0;
    for(std::uint32_t i = first; i < first + count; ++i)
    {
      for(int v = 0; v < 3; ++v)
        for(int k = 0; k < 3; ++k)
        {
          n.lo[k] = (std::min)(n.lo[k], m_points[m_triangles[i][v]][k]);
          n.hi[k] = (std::max)(n.hi[k], m_points[m_triangles[i][v]][k]);
        }
      const double a = norm3(area_vector(m_triangles[i]));
      area += a;
      for(int k = 0; k < 3; ++k)
      {
        clo[k] = (std::min)(clo[k], centroids[i][k]);
        chi[k] = (std::max)(chi[k], centroids[i][k]);
        weighted[k] += a * centroids[i][k];
      }
    }
    for(int k = 0; k < 3; ++k)
      n.center[k] = area > 0 ? weighted[k] / area : (n.lo[k] + n.hi[k]) / 2;
    n.radius = 0;
    n.normal_sum = {0, 0, 0};
    n.moment.fill(0);
    for(std::uint32_t i = first; i < first + count; ++i)
    {
      for(int v = 0; v < 3; ++v)
        n.radius = (std::max)(n.radius, norm3(sub3(m_points[m_triangles[i][v]], n.center)));
      const Coord3 an = area_vector(m_triangles[i]), d = sub3(centroids[i], n.center);
      for(int r = 0; r < 3; ++r)
      {
        n.normal_sum[r] += an[r];
        for(int c = 0; c < 3; ++c)
          n.moment[3 * r + c] += an[r] * d[c];
      }
    }
    if(count > leaf_size)
    {
      int axis = 0;
      for(int k = 1; k < 3; ++k)
        if(chi[k] - clo[k] > chi[axis] - clo[axis])
          axis = k;
      const std::uint32_t half = count / 2;
      std::vector<std::uint32_t> order(count);
      std::iota(order.begin(), order.end(), first);
      std::nth_element(order.begin(), order.begin() + half, order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return centroids[a][axis] < centroids[b][axis] || (centroids[a][axis] == centroids[b][axis] && a < b);
      });
      std::vector<Soup_triangle> tris(count);
      std::vector<Coord3> cents(count);
      for(std::uint32_t i = 0; i < count; ++i)
      {
        tris[i] = m_triangles[order[i]];
        cents[i] = centroids[order[i]];
      }
      std::copy(tris.begin(), tris.end(), m_triangles.begin() + first);
      std::copy(cents.begin(), cents.end(), centroids.begin() + first);
      n.left = build(first, half, centroids);
      n.right = build(first + half, count - half, centroids);
    }
    m_nodes[id] = n;
    return id;
  }

  // Exactly: does q lie on the closed triangle t?
  bool on_triangle(const Soup_triangle& t, const Coord3& q) const
  {
    const EK::Point_3 a = vertex(t, 0), b = vertex(t, 1), c = vertex(t, 2), p = point(q);
    if(CGAL::orientation(a, b, c, p) != COPLANAR)
      return false;
    const Orientation o0 = CGAL::coplanar_orientation(a, b, p), o1 = CGAL::coplanar_orientation(b, c, p),
                      o2 = CGAL::coplanar_orientation(c, a, p);
    return !((o0 == POSITIVE || o1 == POSITIVE || o2 == POSITIVE) && (o0 == NEGATIVE || o1 == NEGATIVE || o2 == NEGATIVE));
  }

  // 4 pi w(q), clusters farther than `expansion` times their radius by their expansion;
  // `on_surface` is set when q lies exactly on a triangle.
  double winding_sum(const Coord3& q, double expansion, bool& on_surface) const
  {
    on_surface = false;
    double sum = 0;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while(top > 0)
    {
      const Node& n = m_nodes[stack[--top]];
      const Coord3 r = sub3(n.center, q);
      const double d2 = dot3(r, r);
      if(d2 > expansion * expansion * n.radius * n.radius)
      {
        const double d = std::sqrt(d2), inv3 = 1 / (d2 * d), inv5 = inv3 / d2;
        double s = dot3(n.normal_sum, r) * inv3;
        for(int i = 0; i < 3; ++i)
          for(int j = 0; j < 3; ++j)
            s += n.moment[3 * i + j] * ((i == j ? inv3 : 0) - 3 * r[i] * r[j] * inv5);
        sum += s;
      }
      else if(n.left == 0)
      {
        for(std::uint32_t i = n.first; i < n.first + n.count; ++i)
        {
          const Soup_triangle& t = m_triangles[i];
          const Coord3 a = sub3(m_points[t[0]], q), b = sub3(m_points[t[1]], q), c = sub3(m_points[t[2]], q);
          const double la = norm3(a), lb = norm3(b), lc = norm3(c);
          // A query (nearly) in the plane of a triangle is checked exactly: on it, w is undefined.
          if(std::abs(dot3(a, cross3(b, c))) <= 1e-12 * la * lb * lc && on_triangle(t, q))
            on_surface = true;
          sum += solid_angle(a, b, c, la, lb, lc);
        }
      }
      else
      {
        CGAL_assertion(top + 2 <= 128);
        stack[top++] = n.left;
        stack[top++] = n.right;
      }
    }
    return sum;
  }

  // 4 pi w(q), accurate where it decides the sign.
  double sign_sum(const Coord3& q, bool& on_surface) const
  {
    const double fast = winding_sum(q, fast_beta, on_surface);
    if(on_surface || std::abs(fast - 2 * CGAL_PI) > recheck_margin * 4 * CGAL_PI)
      return fast;
    return winding_sum(q, beta, on_surface);
  }

  bool is_inside(const Coord3& q) const
  {
    bool on_surface;
    return sign_sum(q, on_surface) > 2 * CGAL_PI;
  }

  static Coord3 along(const Coord3& p, const Coord3& q, double t)
  {
    return {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])};
  }

  static bool box_meets_segment(const Node& n, const Coord3& p, const Coord3& q)
  {
    // Slab test on a box grown by a relative margin: it may only report too many boxes.
    double t0 = 0, t1 = 1;
    for(int k = 0; k < 3; ++k)
    {
      const double margin = 1e-9 * ((std::abs(n.lo[k]) + std::abs(n.hi[k])) + (n.hi[k] - n.lo[k])) + 1e-300;
      const double lo = n.lo[k] - margin, hi = n.hi[k] + margin, d = q[k] - p[k];
      if(d == 0)
      {
        if(p[k] < lo || p[k] > hi)
          return false;
        continue;
      }
      double a = (lo - p[k]) / d, b = (hi - p[k]) / d;
      if(a > b)
        std::swap(a, b);
      t0 = (std::max)(t0, a - 1e-9);
      t1 = (std::min)(t1, b + 1e-9);
      if(t0 > t1)
        return false;
    }
    return true;
  }

  // The crossings of segment pq with triangles that have p and q strictly on opposite sides of their
  // plane (the only ones that define a crossing parameter), in no particular order.
  std::vector<Crossing_parameter> triangle_crossings(const Coord3& p, const Coord3& q) const
  {
    std::vector<Crossing_parameter> found;
    const EK::Point_3 pp = point(p), qq = point(q);
    const EK::Segment_3 segment(pp, qq);
    std::vector<std::uint32_t> stack{0};
    while(!stack.empty())
    {
      const Node& n = m_nodes[stack.back()];
      stack.pop_back();
      if(!box_meets_segment(n, p, q))
        continue;
      if(n.left != 0)
      {
        stack.push_back(n.left);
        stack.push_back(n.right);
        continue;
      }
      for(std::uint32_t i = n.first; i < n.first + n.count; ++i)
      {
        const Soup_triangle& t = m_triangles[i];
        const EK::Point_3 a = vertex(t, 0), b = vertex(t, 1), c = vertex(t, 2);
        const Orientation op = CGAL::orientation(a, b, c, pp), oq = CGAL::orientation(a, b, c, qq);
        if(op == COPLANAR || oq == COPLANAR || op == oq || !CGAL::do_intersect(segment, EK::Triangle_3(a, b, c)))
          continue;
        found.emplace_back(p, q, std::array<Coord3, 3>{m_points[t[0]], m_points[t[1]], m_points[t[2]]});
      }
    }
    return found;
  }

  // No triangle explains the sign change (the edge passes through a hole): bisection of w along the
  // edge, then the plane orthogonal to the edge's dominant axis through the point found.
  Crossing_parameter bisection_crossing(const Coord3& p, const Coord3& q) const
  {
    double lo = 0, hi = 1;
    for(int i = 0; i < bisection_steps; ++i)
    {
      const double mid = (lo + hi) / 2;
      (is_inside(along(p, q, mid)) ? lo : hi) = mid;
    }
    return axis_plane_crossing(p, q, along(p, q, (lo + hi) / 2));
  }

public:
  // `triangles` index `points`. Degenerate (collinear) triangles add nothing to w and are dropped;
  // throws std::invalid_argument if none remains.
  Winding_number_oracle(std::vector<Coord3> points, const std::vector<Soup_triangle>& triangles)
    : m_points(std::move(points))
  {
    for(const Soup_triangle& t : triangles)
      if(!CGAL::collinear(vertex(t, 0), vertex(t, 1), vertex(t, 2)))
        m_triangles.push_back(t);
    if(m_triangles.empty())
      throw std::invalid_argument("the input surface has no face with a non-zero area");
    std::vector<Coord3> centroids(m_triangles.size());
    for(std::size_t i = 0; i < m_triangles.size(); ++i)
      centroids[i] = centroid(m_triangles[i]);
    m_nodes.reserve(2 * m_triangles.size() / leaf_size + 1);
    build(0, std::uint32_t(m_triangles.size()), centroids);
  }

  // The triangles w is computed on (non-degenerate, oriented as prepared), in hierarchy order.
  const std::vector<Soup_triangle>& triangles() const { return m_triangles; }

  // The generalized winding number at q, through the hierarchy.
  double winding_number(const Coord3& q) const
  {
    bool on_surface;
    return winding_sum(q, beta, on_surface) / (4 * CGAL_PI);
  }

  // POSITIVE where w > 1/2, ZERO exactly on a triangle, NEGATIVE elsewhere.
  Sign sign(const Coord3& p) const
  {
    bool on_surface;
    const double w = sign_sum(p, on_surface);
    if(on_surface)
      return ZERO;
    return w > 2 * CGAL_PI ? POSITIVE : NEGATIVE;
  }

  // From inside p to outside q: among the triangles crossing pq (sorted from p, equal positions
  // grouped, the smallest plane of a group standing for it), the first after which w at the middle
  // of the gap to the next crossing (or q) is at most 1/2, i.e. where the segment leaves the solid.
  // Without such a triangle (a hole), bisection_crossing.
  Crossing_parameter crossing(const Coord3& p, const Coord3& q) const
  {
    std::vector<Crossing_parameter> c = triangle_crossings(p, q);
    if(c.empty())
      return bisection_crossing(p, q);
    std::sort(c.begin(), c.end(), [](const Crossing_parameter& x, const Crossing_parameter& y) {
      const Comparison_result r = compare_positions(x, true, y, true);
      return r == SMALLER || (r == EQUAL && x.plane < y.plane);
    });
    std::vector<std::size_t> groups; // first crossing of every group of equal positions
    for(std::size_t i = 0; i < c.size(); ++i)
      if(i == 0 || compare_positions(c[i - 1], true, c[i], true) != EQUAL)
        groups.push_back(i);
    for(std::size_t g = 0; g + 1 < groups.size(); ++g)
    {
      const double gap_middle = (c[groups[g]].t() + c[groups[g + 1]].t()) / 2;
      if(!is_inside(along(p, q, gap_middle)))
        return c[groups[g]];
    }
    return c[groups.back()];
  }

  // crossing() of every segment {p, q} of `segments`, in `out`
  void crossings(const std::vector<std::array<Coord3, 2> >& segments, std::vector<Crossing_parameter>& out) const
  {
    out.resize(segments.size());
    for(std::size_t i = 0; i < segments.size(); ++i)
      out[i] = crossing(segments[i][0], segments[i][1]);
  }
};

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_ORACLES_WINDING_NUMBER_ORACLE_H
