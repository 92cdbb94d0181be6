// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_PREDICATES_H
#define CGAL_BCC_MESH_3_INTERNAL_PREDICATES_H

#include <CGAL/BCC_mesh_3/internal/types.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Number_types/internal/Exact_type_selector.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// The exact number type of the signs that the interval filters leave undecided: products of differences of doubles
// need no division, and CGAL's choice for that (Mpzf with GMP, as in Epick's own predicates) does without the
// rationals' normalisation (fandisk at depth 5: the quad diagonals' exact comparisons were 16% of the run with
// Exact_rational).
using Exact_ring = ::CGAL::internal::Exact_ring_selector<double>::Type;

// The position of a cut point on a lattice edge from its inside end `p` to its outside end `q`:
// t = a / (a + b), with a = |orient(T, p)| and b = |orient(T, q)| the orientation determinants of
// the edge ends against a plane T through three double points (the input triangle crossed). Both are
// strictly positive for a proper crossing. Keeping the determinants instead of t lets every
// comparison that decides topology (snap or not, which quad diagonal) be an exact sign of a
// polynomial in the input doubles: an interval filter first, exact arithmetic (Exact_ring) when it cannot decide.
struct Crossing_parameter
{
  Coord3 p, q;                    // edge ends: inside, outside
  std::array<Coord3, 3> plane;    // three points of the crossed plane
  Interval_nt<false> a, b;        // filtered determinants

  Crossing_parameter() = default;
  // The plane's points are sorted so that the filtered values, hence the rounded t, depend on the
  // plane only and not on how the input lists the triangle's vertices.
  Crossing_parameter(const Coord3& p_, const Coord3& q_, const std::array<Coord3, 3>& plane_)
    : p(p_), q(q_), plane(plane_)
  {
    std::sort(plane.begin(), plane.end());
    Protect_FPU_rounding<true> guard;
    a = CGAL::abs(orientation_determinant<Interval_nt<false> >(p));
    b = CGAL::abs(orientation_determinant<Interval_nt<false> >(q));
  }

  template <class NT>
  NT orientation_determinant(const Coord3& x) const
  {
    const NT ax = NT(plane[1][0]) - NT(plane[0][0]), ay = NT(plane[1][1]) - NT(plane[0][1]),
             az = NT(plane[1][2]) - NT(plane[0][2]);
    const NT bx = NT(plane[2][0]) - NT(plane[0][0]), by = NT(plane[2][1]) - NT(plane[0][1]),
             bz = NT(plane[2][2]) - NT(plane[0][2]);
    const NT cx = NT(x[0]) - NT(plane[0][0]), cy = NT(x[1]) - NT(plane[0][1]),
             cz = NT(x[2]) - NT(plane[0][2]);
    return ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  }

  template <class NT>
  NT exact_a() const { return CGAL::abs(orientation_determinant<NT>(p)); }
  template <class NT>
  NT exact_b() const { return CGAL::abs(orientation_determinant<NT>(q)); }

  // t from the inside end, for constructing the cut point (no decision depends on it): the middle of the
  // filtered quotient when that is narrower than t_tolerance, else the exact quotient rounded once. Either way
  // the cut point lies within t_tolerance / 2 edge lengths of the exact crossing.
  static constexpr double t_tolerance = 1e-12;
  double t() const
  {
    const Interval_nt<false> t_interval = a / (a + b);
    if(t_interval.sup() - t_interval.inf() < t_tolerance)
      return CGAL::to_double(t_interval);
    const Exact_rational ea = exact_a<Exact_rational>();
    return CGAL::to_double(ea / (ea + exact_b<Exact_rational>()));
  }
};

// A crossing for oracles whose signs are not backed by a triangle the segment crosses: the plane
// through `m` (a point of the segment) orthogonal to the dominant axis of pq. When m does not lie
// strictly between p and q along that axis (after rounding), the segment's midpoint is used instead.
inline Crossing_parameter axis_plane_crossing(const Coord3& p, const Coord3& q, Coord3 m)
{
  int axis = 0;
  for(int i = 1; i < 3; ++i)
    if(std::abs(q[i] - p[i]) > std::abs(q[axis] - p[axis]))
      axis = i;
  if(!((p[axis] < m[axis] && m[axis] < q[axis]) || (q[axis] < m[axis] && m[axis] < p[axis])))
    m = {(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2};
  // Offsets of the edge's length keep the plane non-degenerate at any coordinate scale.
  const double length = std::abs(q[axis] - p[axis]);
  Coord3 u = m, v = m;
  u[(axis + 1) % 3] += length;
  v[(axis + 2) % 3] += length;
  return Crossing_parameter(p, q, {m, u, v});
}

// The plane through the middle of the segment orthogonal to its dominant axis.
inline Crossing_parameter midpoint_crossing(const Coord3& p, const Coord3& q)
{
  return axis_plane_crossing(p, q, {(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
}

// Sign of (1 - lambda) * a - lambda * b, i.e. compares the position measured from the inside end
// (`from_inside` true) or from the outside end with lambda. `lambda` is taken as the double it is.
inline Comparison_result compare_position_to_lambda(const Crossing_parameter& c, bool from_inside,
                                                     double lambda)
{
  {
    Protect_FPU_rounding<true> guard;
    const Interval_nt<false> l(lambda), one_minus_l = Interval_nt<false>(1) - l;
    const Interval_nt<false>& near = from_inside ? c.a : c.b;
    const Interval_nt<false>& far = from_inside ? c.b : c.a;
    const Uncertain<Sign> s = CGAL::sign(one_minus_l * near - l * far);
    if(is_certain(s))
      return Comparison_result(get_certain(s));
  }
  const Exact_ring l(lambda);
  const Exact_ring ea = c.exact_a<Exact_ring>(), eb = c.exact_b<Exact_ring>();
  const Exact_ring& near = from_inside ? ea : eb;
  const Exact_ring& far = from_inside ? eb : ea;
  return Comparison_result(CGAL::sign((Exact_ring(1) - l) * near - l * far));
}

// Compares the positions of two crossings, each measured from the end selected by its flag
// (position from the inside end is a/(a+b), from the outside end b/(a+b)).
inline Comparison_result compare_positions(const Crossing_parameter& c1, bool from_inside_1,
                                           const Crossing_parameter& c2, bool from_inside_2)
{
  // x1/(x1+y1) < x2/(x2+y2)  <=>  x1*y2 < x2*y1 for positive x, y
  {
    Protect_FPU_rounding<true> guard;
    const Interval_nt<false>& x1 = from_inside_1 ? c1.a : c1.b;
    const Interval_nt<false>& y1 = from_inside_1 ? c1.b : c1.a;
    const Interval_nt<false>& x2 = from_inside_2 ? c2.a : c2.b;
    const Interval_nt<false>& y2 = from_inside_2 ? c2.b : c2.a;
    const Uncertain<Sign> s = CGAL::sign(x1 * y2 - x2 * y1);
    if(is_certain(s))
      return Comparison_result(get_certain(s));
  }
  const Exact_ring a1 = c1.exact_a<Exact_ring>(), b1 = c1.exact_b<Exact_ring>(), a2 = c2.exact_a<Exact_ring>(),
                   b2 = c2.exact_b<Exact_ring>();
  const Exact_ring& x1 = from_inside_1 ? a1 : b1;
  const Exact_ring& y1 = from_inside_1 ? b1 : a1;
  const Exact_ring& x2 = from_inside_2 ? a2 : b2;
  const Exact_ring& y2 = from_inside_2 ? b2 : a2;
  return Comparison_result(CGAL::sign(x1 * y2 - x2 * y1));
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_PREDICATES_H
