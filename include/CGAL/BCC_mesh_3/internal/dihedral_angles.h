// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_DIHEDRAL_ANGLES_H
#define CGAL_BCC_MESH_3_INTERNAL_DIHEDRAL_ANGLES_H

#include <CGAL/BCC_mesh_3/internal/types.h>

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// The six dihedral angles (degrees) of the tetrahedron p0p1p2p3, one per edge in the order
// (01)(02)(03)(12)(13)(23). One routine serves the stencil choice, the certificate and the quality
// reports, so that all three measure the same number. Plain double: it ranks and reports shapes and
// never decides topology. A tetrahedron that is flat or inverted gets all angles 0 (its signed volume
// is not positive), so that "min angle > 0" means "valid".
// The two faces (named by their opposite corner) sharing each edge of tet_edge_ends.
constexpr int tet_edge_faces[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};
// Face k's normal as computed below, n_0 = e12 x e13, n_1 = e02 x e03, n_2 = e01 x e03, n_3 = e01 x e02, times this
// sign points the same way (inward or outward) for every face of a positively oriented tetrahedron.
constexpr double face_normal_sign[4] = {1., -1., 1., -1.};

template <class V>
V vector_cross(const V& a, const V& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

template <class V>
auto vector_dot(const V& a, const V& b) -> decltype(a[0] * b[0])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Six times the signed volume of p0p1p2p3 and its face normals n_0..n_3 (see face_normal_sign), in
// the number type NT: double to measure, intervals to decide.
template <class NT>
struct Tet_normals
{
  NT six_volume;
  std::array<std::array<NT, 3>, 4> n;
};

template <class NT, class Coord3>
Tet_normals<NT> tet_normals(const Coord3& p0, const Coord3& p1, const Coord3& p2, const Coord3& p3)
{
  using V = std::array<NT, 3>;
  auto sub = [](const Coord3& a, const Coord3& b) -> V {
    return {NT(double(a[0])) - NT(double(b[0])), NT(double(a[1])) - NT(double(b[1])),
            NT(double(a[2])) - NT(double(b[2]))};
  };
  const V e01 = sub(p1, p0), e02 = sub(p2, p0), e03 = sub(p3, p0);
  const V e12 = sub(p2, p1), e13 = sub(p3, p1);
  return {vector_dot(vector_cross(e01, e02), e03),
          {vector_cross(e12, e13), vector_cross(e02, e03), vector_cross(e01, e03), vector_cross(e01, e02)}};
}

// The interior angle (degrees) at edge e (of tet_edge_ends) of a tetrahedron of positive volume: pi minus
// the angle between the consistently signed normals of the two faces sharing e.
inline double edge_dihedral_angle_deg(const Tet_normals<double>& t, int e)
{
  const int k = tet_edge_faces[e][0], l = tet_edge_faces[e][1];
  const double s = face_normal_sign[k] * face_normal_sign[l];
  const std::array<double, 3> c = vector_cross(t.n[k], t.n[l]);
  return std::atan2(std::sqrt(vector_dot(c, c)), -s * vector_dot(t.n[k], t.n[l])) * (180. / 3.14159265358979323846);
}

template <class Coord3>
std::array<double, 6> dihedral_angles_deg(const Coord3& p0, const Coord3& p1,
                                          const Coord3& p2, const Coord3& p3)
{
  const Tet_normals<double> t = tet_normals<double>(p0, p1, p2, p3);
  std::array<double, 6> angles{};
  if(!(t.six_volume > 0))
    return angles;
  for(int e = 0; e < 6; ++e)
    angles[e] = edge_dihedral_angle_deg(t, e);
  return angles;
}

// Cosines computed here are within a few 1e-16 of the true ones; an edge whose cosine is lower than the
// largest by more than this has an angle larger than the smallest by more than any rounding of atan2.
constexpr double min_angle_cosine_margin = 1e-12;

// The cosines of the six dihedral angles of a tetrahedron of positive volume, in the order of tet_edge_ends.
inline std::array<double, 6> edge_dihedral_cosines(const Tet_normals<double>& t)
{
  std::array<double, 4> length;
  for(int k = 0; k < 4; ++k)
    length[k] = std::sqrt(vector_dot(t.n[k], t.n[k]));
  std::array<double, 6> cosine;
  for(int e = 0; e < 6; ++e)
  {
    const int k = tet_edge_faces[e][0], l = tet_edge_faces[e][1];
    cosine[e] = -face_normal_sign[k] * face_normal_sign[l] * vector_dot(t.n[k], t.n[l]) / (length[k] * length[l]);
  }
  return cosine;
}

// min(min_dihedral_angle_deg(p0, p1, p2, p3), upper), to the bit, given cos_upper = cos(upper) (rounded any way:
// the margin covers it). The smallest angle has the largest cosine, so atan2 (the bulk of the cost) runs only for
// the edges whose cosine is within the margin of the largest, and not at all when even the largest is below
// cos(upper) by the margin: the tetrahedron's angles are then all larger than `upper`. When the result is below
// `upper`, `*cos_result` (if given) gets its cosine as computed here, good for the next call's cos_upper.
// `t`: the tetrahedron's tet_normals<double>, for a caller that needs them for something else too.
inline double min_dihedral_angle_deg_capped(const Tet_normals<double>& t, double upper, double cos_upper,
                                            double* cos_result = nullptr)
{
  if(!(t.six_volume > 0))
  {
    if(cos_result && upper > 0)
      *cos_result = 1;
    return (std::min)(0., upper);
  }
  const std::array<double, 6> cosine = edge_dihedral_cosines(t);
  const double largest = *std::max_element(cosine.begin(), cosine.end());
  if(largest < cos_upper - min_angle_cosine_margin)
    return upper;
  double smallest = upper;
  for(int e = 0; e < 6; ++e)
    if(cosine[e] >= largest - min_angle_cosine_margin)
    {
      const double a = edge_dihedral_angle_deg(t, e);
      if(a < smallest)
      {
        smallest = a;
        if(cos_result)
          *cos_result = cosine[e];
      }
    }
  return smallest;
}

template <class Coord3>
double min_dihedral_angle_deg_capped(const Coord3& p0, const Coord3& p1, const Coord3& p2, const Coord3& p3,
                                     double upper, double cos_upper, double* cos_result = nullptr)
{
  return min_dihedral_angle_deg_capped(tet_normals<double>(p0, p1, p2, p3), upper, cos_upper, cos_result);
}

// Calls f(e, angle) for each edge e of a tetrahedron of positive volume (normals t) whose dihedral angle, as
// edge_dihedral_angle_deg measures it, is at most `upper`, given cos_upper = cos(upper) rounded any way: atan2 runs
// only for the edges whose cosine is not below cos_upper by more than the margin.
template <class F>
void for_each_dihedral_angle_up_to(const Tet_normals<double>& t, double upper, double cos_upper, F f)
{
  const std::array<double, 6> cosine = edge_dihedral_cosines(t);
  for(int e = 0; e < 6; ++e)
    if(cosine[e] >= cos_upper - min_angle_cosine_margin)
    {
      const double a = edge_dihedral_angle_deg(t, e);
      if(a <= upper)
        f(e, a);
    }
}

// The gradient (degrees per unit length) of the dihedral angle at edge e = ab of the tetrahedron p (positive volume,
// normals t) with respect to the position of its corner i. Let c and d be the other corners. Moving c along the
// outward unit normal of face abc turns that face about ab away from d, at the rate 1 / (distance of c from line ab),
// so g_c = n_abc / h_c, and likewise g_d. Translations and rotations about ab leave the angle as it is, which gives
// the edge's corners: g_a = -(1 - s_c) g_c - (1 - s_d) g_d and g_b = -s_c g_c - s_d g_d, with s_c the parameter of
// c's projection onto ab (0 at a, 1 at b).
template <class Coord3>
std::array<double, 3> edge_dihedral_angle_gradient_deg(const std::array<Coord3, 4>& p, const Tet_normals<double>& t,
                                                       const int e, const int i)
{
  using V = std::array<double, 3>;
  const auto sub = [](const Coord3& u, const Coord3& w) -> V {
    return {double(u[0]) - double(w[0]), double(u[1]) - double(w[1]), double(u[2]) - double(w[2])};
  };
  const int a = tet_edge_ends[e][0], b = tet_edge_ends[e][1];
  // face l (opposite corner l) holds a, b and corner k, and the other way round
  const int k = tet_edge_faces[e][0], l = tet_edge_faces[e][1];
  const V ab = sub(p[b], p[a]);
  const double ab2 = vector_dot(ab, ab), ab_length = std::sqrt(ab2);
  const auto rate = [&](const int face) -> V { // g of the corner off ab in `face`: outward normal / height
    const double s = face_normal_sign[face] * ab_length / vector_dot(t.n[face], t.n[face]);
    return {s * t.n[face][0], s * t.n[face][1], s * t.n[face][2]};
  };
  const V g_k = rate(l), g_l = rate(k);
  const double s_k = vector_dot(sub(p[k], p[a]), ab) / ab2, s_l = vector_dot(sub(p[l], p[a]), ab) / ab2;
  const auto combine = [&](const double u, const double w) -> V {
    const double r = 180. / 3.14159265358979323846;
    return {r * (u * g_k[0] + w * g_l[0]), r * (u * g_k[1] + w * g_l[1]), r * (u * g_k[2] + w * g_l[2])};
  };
  if(i == k)
    return combine(1, 0);
  if(i == l)
    return combine(0, 1);
  if(i == a)
    return combine(s_k - 1, s_l - 1);
  return combine(-s_k, -s_l);
}

// The minimum of dihedral_angles_deg, to the bit.
template <class Coord3>
double min_dihedral_angle_deg(const Coord3& p0, const Coord3& p1, const Coord3& p2, const Coord3& p3)
{
  return min_dihedral_angle_deg_capped(p0, p1, p2, p3, 180., -1.);
}

// A priori bounds on the rounding of tet_normals<double>, valid in any rounding mode, so each operation's relative
// error is at most v = 2^-52. With M at least every coordinate difference of the corners (the largest extent of their
// box):
// - a normal's coordinate (two products of rounded differences, their difference) is off by at most 8vM^2, and at most
//   2M^2 in size;
// - a dot product of two normals (three products of perturbed normals, their rounding, two sums) by at most
//   3 (4M^2 8vM^2) + 3 v 4M^4 + 2v 12M^4 = 132vM^4 < 3e-14 M^4, to first order;
// - the six-fold volume (a normal dotted with a rounded difference) by at most 48vM^3 < 1.1e-14 M^3.
// 1e-12 M^4 and 1e-12 M^3 cover these with a margin of 30 for the higher-order terms and the rounding of M, of the
// bounds and of the last comparison (which takes a relative 1e-14 more). M within [1e-30, 1e30] keeps M^8 clear of
// overflow and makes underflow's absolute errors negligible against the bounds; outside it, they are not used.

// M for the corners p0p1p2p3: the largest extent of their box, or 0 outside [1e-30, 1e30].
template <class Coord3>
double extent_for_error_bounds(const Coord3& p0, const Coord3& p1, const Coord3& p2, const Coord3& p3)
{
  double m = 0;
  for(int k = 0; k < 3; ++k)
  {
    const double lo = (std::min)((std::min)(double(p0[k]), double(p1[k])), (std::min)(double(p2[k]), double(p3[k])));
    const double hi = (std::max)((std::max)(double(p0[k]), double(p1[k])), (std::max)(double(p2[k]), double(p3[k])));
    m = (std::max)(m, hi - lo);
  }
  return (m >= 1e-30 && m <= 1e30) ? m : 0.;
}

// Whether the tetrahedron of normals `t` (tet_normals<double>), of corners whose extent_for_error_bounds is `m`,
// certainly has a positive volume: its six-fold volume exceeds 1e-12 M^3. False also when that leaves it open
// (m = 0 included), for the caller to decide exactly.
inline bool certainly_positive_volume(const Tet_normals<double>& t, const double m)
{
  return m > 0 && t.six_volume > 1e-12 * (m * m * m);
}

// The interval test below, first in plain double with the bounds above, which decide all but the near ties at a
// fraction of the intervals' cost (37% of the snap stage was the interval test, bunny00 at depth 7).
// True only when every dihedral angle of p0p1p2p3 is certainly larger than the angle whose squared cosine is at least
// `cos_bound_sq_lower`; false also when the bounds leave it open (then the intervals decide).
template <class Coord3>
bool certainly_above_angle_by_error_bound(const Coord3& p0, const Coord3& p1, const Coord3& p2, const Coord3& p3,
                                          const double cos_bound_sq_lower)
{
  const double m = extent_for_error_bounds(p0, p1, p2, p3);
  const Tet_normals<double> t = tet_normals<double>(p0, p1, p2, p3);
  if(!certainly_positive_volume(t, m))
    return false;
  const double m2 = m * m, error_of_dot = 1e-12 * (m2 * m2);
  std::array<double, 4> squared_length_lower;
  for(int k = 0; k < 4; ++k)
  {
    squared_length_lower[k] = vector_dot(t.n[k], t.n[k]) - error_of_dot;
    if(!(squared_length_lower[k] > 0))
      return false;
  }
  for(int e = 0; e < 6; ++e)
  {
    const int k = tet_edge_faces[e][0], l = tet_edge_faces[e][1];
    // at least -s n_k.n_l: the cosine's numerator, whose square is compared when it may be positive
    const double upper = -(face_normal_sign[k] * face_normal_sign[l]) * vector_dot(t.n[k], t.n[l]) + error_of_dot;
    if(upper <= 0)
      continue; // the angle is at least 90 degrees
    if(!(upper * upper < cos_bound_sq_lower * (squared_length_lower[k] * squared_length_lower[l]) * (1 - 1e-14)))
      return false;
  }
  return true;
}

// Whether every dihedral angle of p0p1p2p3 is certainly larger than the angle whose squared cosine is in
// `cos_bound_sq`, decided with interval arithmetic on the given doubles: false also when rounding leaves it open.
// Precondition: the rounding mode is upward (Protect_FPU_rounding), as Interval_nt<false> needs.
// Angle at edge e > bound  <=>  -s n_k.n_l < cos(bound) |n_k| |n_l|, squared when the left side may be positive.
template <class Coord3>
bool certainly_above_angle(const Coord3& p0, const Coord3& p1, const Coord3& p2, const Coord3& p3,
                           const Interval_nt<false>& cos_bound_sq)
{
  using I = Interval_nt<false>;
  const Tet_normals<I> t = tet_normals<I>(p0, p1, p2, p3);
  if(!(t.six_volume.inf() > 0))
    return false;
  for(int e = 0; e < 6; ++e)
  {
    const int k = tet_edge_faces[e][0], l = tet_edge_faces[e][1];
    const I lhs = -(face_normal_sign[k] * face_normal_sign[l]) * vector_dot(t.n[k], t.n[l]);
    if(lhs.sup() <= 0)
      continue; // the angle is at least 90 degrees
    // lhs <= lhs.sup() > 0, so lhs.sup()^2 < cos^2 |n_k|^2 |n_l|^2 suffices (and covers angles near 90).
    const I top(lhs.sup());
    if(!((top * top - cos_bound_sq * vector_dot(t.n[k], t.n[k]) * vector_dot(t.n[l], t.n[l])).sup() < 0))
      return false;
  }
  return true;
}

// Whether every dihedral angle of every tetrahedron in `tets` (each four indices into `points`) is certainly larger
// than `bound_deg` (in (0, 90)). This is the test behind the enforced angle bound, so it must never accept a
// tetrahedron below the bound. The cosine and the rounding mode are set once for all of `tets`: per tetrahedron they
// cost about as much as its test.
template <class Tetrahedra, class Points>
bool certainly_above_angle(const Tetrahedra& tets, const Points& points, double bound_deg)
{
  using I = Interval_nt<false>;
  // cos is computed before the rounding mode changes; glibc rounds it to within one ulp: widen by a few.
  const double c = std::cos(bound_deg * (3.14159265358979323846 / 180.));
  Protect_FPU_rounding<true> protect;
  const I cos_bound(c * (1 - 4e-16), c * (1 + 4e-16));
  const I cos_bound_sq = cos_bound * cos_bound;
  for(const auto& t : tets)
    if(!certainly_above_angle_by_error_bound(points[t[0]], points[t[1]], points[t[2]], points[t[3]],
                                             cos_bound_sq.inf()) &&
       !certainly_above_angle(points[t[0]], points[t[1]], points[t[2]], points[t[3]], cos_bound_sq))
      return false;
  return true;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_DIHEDRAL_ANGLES_H
