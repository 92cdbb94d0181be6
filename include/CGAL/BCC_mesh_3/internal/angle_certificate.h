// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_ANGLE_CERTIFICATE_H
#define CGAL_BCC_MESH_3_INTERNAL_ANGLE_CERTIFICATE_H

// The enumeration behind the angle guarantee (paper section 3.2, made complete). For each lattice
// tetrahedron class, each sign pattern in {+,-,0}^4 and cut positions t in [lambda, 1 - lambda] on
// each cut edge (what snapping leaves), it runs the mesher's own face rule, stencil table and
// decomposition choice, then the extra snap for the angle bound exactly as the mesher applies it
// (snap_for_angle_bound.h: same test, same choice of the node), and records the minimum dihedral angle of
// the inside part and of both parts, and how far from the surface the extra snap moved a node.
// Sampling gives the attained minimum; the interval branch and bound gives a proved lower bound over
// the continuous range. Used by benchmark/BCC_mesh_3/Certificate/bcc_angle_bound.cpp and the tests.

#include <CGAL/BCC_mesh_3/internal/BCC_mesher_3.h>
#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/build_graded_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/decompose_stencils.h>
#include <CGAL/BCC_mesh_3/internal/snap_for_angle_bound.h>
#include <CGAL/BCC_mesh_3/internal/dihedral_angles.h>
#include <CGAL/BCC_mesh_3/internal/stencil_table.h>

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {
namespace certificate {

struct Settings
{
  double lambda = 0.2;
  int samples = 24;       // cut positions per cut edge
  int threads = 2;
  bool paper = false;     // the paper's reading: inside parts, at most three cut points, no extra snap
  Lattice_mode mode = Lattice_mode::GRADED; // which classes can be cut
  double angle_bound = -1;                  // extra snap target; negative: the mode's default, 0: none
  bool certify = false;   // interval branch and bound
  double tolerance_deg = 0.04; // proved bound may lie this far below the sampled minimum
  std::size_t max_boxes_per_case = 60000; // per case; the bound left is still a proof
};

// A class of lattice tetrahedra and whether the lattice can cut it.
struct Tet_class
{
  std::string name;
  std::array<Coord3, 4> shape;
  bool can_be_cut;
};

inline double angle_bound_of(const Settings& st)
{
  if(st.paper)
    return 0;
  return st.angle_bound < 0 ? default_angle_bound_deg(st.mode) : st.angle_bound;
}

// Classes up to congruence (build_graded_bcc_lattice.h: four shapes). The box-boundary classes are
// never cut: a leaf touching both the cube's boundary and the surface is at max_depth (build_octree.h),
// and the surface keeps one finest cell of margin from the cube. Uniform lattice: only regular
// tetrahedra are cut. Uniform surface: every leaf touching the surface is at max_depth, so a
// tetrahedron inside a coarser leaf or between two is never cut, but the small cell's half of a
// 1-depth-disparity face is (its leaf may touch the surface). Graded: every non-box class.
inline std::vector<Tet_class> tet_classes(const Settings& st)
{
  using G = Graded_tet_class;
  const auto regular = graded_tet_class_shape(G::REGULAR);
  const auto half_pyramid = graded_tet_class_shape(G::SMALL_FACE_TRANSITION);
  if(st.paper) // the paper's Fig. 11 classes: regular and the small cell's 1-depth-disparity tetrahedron
    return {{"regular", regular, true}, {"small_cell_transition", half_pyramid, true}};
  switch(st.mode)
  {
  case Lattice_mode::UNIFORM:
    return {{"regular", regular, true}, {"box_boundary", half_pyramid, false}};
  case Lattice_mode::UNIFORM_SURFACE:
    return {{"regular", regular, true},
            {"small_face_transition", half_pyramid, true},
            {"edge_midpoint_half", graded_tet_class_shape(G::EDGE_MIDPOINT_HALF), false},
            {"large_face_transition", graded_tet_class_shape(G::LARGE_FACE_TRANSITION), false}};
  case Lattice_mode::GRADED:
  default:
    return {{"regular", regular, true},
            {"small_face_transition", half_pyramid, true},
            {"edge_midpoint_half", graded_tet_class_shape(G::EDGE_MIDPOINT_HALF), true},
            {"large_face_transition", graded_tet_class_shape(G::LARGE_FACE_TRANSITION), true}};
  }
}

inline const char* mode_name(Lattice_mode m)
{
  return m == Lattice_mode::UNIFORM ? "uniform" : (m == Lattice_mode::UNIFORM_SURFACE ? "uniform_surface" : "graded");
}

struct Case_result
{
  std::string tet_class;
  std::array<int, 4> signs{};
  int cut_edges = 0;
  double min_inside = 180, min_both = 180;          // sampled
  std::array<double, 6> argmin_inside{}, argmin_both{}; // t per edge (from the inside end), -1 if uncut
  double certified_inside = -1, certified_both = -1;  // proved lower bounds (with --certify)
  double snap_inside = 0, snap_both = 0; // farthest extra snap (fraction of an edge), domain inside / both
  std::size_t boxes = 0;
  std::array<double, 6> worst_box_lo{}, worst_box_hi{}; // the box holding the smallest proved bound
};

struct Report
{
  double min_inside = 180, min_both = 180;
  double snap_inside = 0, snap_both = 0;
  double certified_inside = -1, certified_both = -1;
  std::vector<Case_result> cases;
};

inline std::string pattern_string(const std::array<int, 4>& s)
{
  std::string r;
  for(int v : s)
    r += v > 0 ? '+' : (v < 0 ? '-' : '0');
  return r;
}

inline std::vector<int> cut_edges_of(const std::array<int, 4>& s)
{
  std::vector<int> e;
  for(int k = 0; k < 6; ++k)
    if(s[stencil::edge_ends[k][0]] * s[stencil::edge_ends[k][1]] < 0)
      e.push_back(k);
  return e;
}

// Positions of corners and cut points for cut parameters t (from each edge's inside end).
inline std::array<Coord3, 11> local_positions(const std::array<Coord3, 4>& shape, const std::array<int, 4>& s,
                                              const std::array<double, 6>& t)
{
  std::array<Coord3, 11> pos{};
  for(int i = 0; i < 4; ++i)
    pos[i] = shape[i];
  for(int k = 0; k < 6; ++k)
  {
    int i = stencil::edge_ends[k][0], j = stencil::edge_ends[k][1];
    if(s[i] * s[j] >= 0)
      continue;
    if(s[i] < 0)
      std::swap(i, j);
    for(int c = 0; c < 3; ++c)
      pos[4 + k][c] = shape[i][c] + t[k] * (shape[j][c] - shape[i][c]);
  }
  return pos;
}

// Face diagonal variants the mesher can pick. Ties between exact positions are broken by the
// corners' global ids, which a class does not fix: every order of the four corners is tried.
// `compare(e1, e2)` compares the parameters of cut edges e1, e2 (from their inside ends).
template <class CompareEdges>
std::vector<unsigned> face_bit_variants(const std::array<int, 4>& s, const CompareEdges& compare)
{
  const auto compare_from_lone = [&](int lone, int b0, int b1) {
    const int r = compare(stencil::cut_vertex(lone, b0) - 4, stencil::cut_vertex(lone, b1) - 4);
    const Comparison_result from_inside = r < 0 ? SMALLER : (r > 0 ? LARGER : EQUAL);
    return s[lone] > 0 ? from_inside : Comparison_result(-int(from_inside));
  };
  std::array<int, 4> order = {0, 1, 2, 3};
  std::vector<unsigned> variants;
  do
  {
    variants.push_back(face_diagonal_bits(s, compare_from_lone, [&](int i) { return order[i]; }));
  } while(std::next_permutation(order.begin(), order.end()));
  std::sort(variants.begin(), variants.end());
  variants.erase(std::unique(variants.begin(), variants.end()), variants.end());
  return variants;
}

// For a box of parameters: the variants of every strict order of the cut parameters that the box
// allows (the mesher's exact comparisons at any point of the box agree with one of them).
template <class CompareIntervals>
std::vector<unsigned> box_face_bit_variants(const std::array<int, 4>& s, const std::vector<int>& edges,
                                            const CompareIntervals& certain)
{
  std::vector<int> order = edges;
  std::sort(order.begin(), order.end());
  std::vector<unsigned> variants;
  do
  {
    std::array<int, 6> rank{};
    bool allowed = true;
    for(std::size_t i = 0; i < order.size(); ++i)
      rank[order[i]] = int(i);
    for(std::size_t i = 0; i < order.size() && allowed; ++i)
      for(std::size_t j = i + 1; j < order.size(); ++j)
        if(certain(order[i], order[j]) > 0) // the box says order[i] > order[j]
          allowed = false;
    if(!allowed)
      continue;
    const std::vector<unsigned> v =
      face_bit_variants(s, [&](int e1, int e2) { return rank[e1] < rank[e2] ? -1 : (rank[e1] > rank[e2] ? 1 : 0); });
    variants.insert(variants.end(), v.begin(), v.end());
  } while(std::next_permutation(order.begin(), order.end()));
  std::sort(variants.begin(), variants.end());
  variants.erase(std::unique(variants.begin(), variants.end()), variants.end());
  return variants;
}

struct Angles
{
  double inside, both;
};

struct Outcome
{
  double angle;     // smallest dihedral angle of the pieces the domain keeps
  double max_snap;  // farthest extra snap on the way, fraction of an edge
};

// The mesher's decomposition and extra snap for one configuration, measured on the domain's pieces
// (INSIDE or BOTH), worst over the face-diagonal variants it could take. A snapped corner leaves the other cut positions as
// they are, which is what the mesher sees when it examines the tetrahedron again.
inline Outcome evaluate(const Tet_class& c, const std::array<int, 4>& s, const std::array<double, 6>& t,
                        Domain domain, double bound)
{
  if(!stencil::is_cut_pattern(s))
    return {min_dihedral_angle_deg(c.shape[0], c.shape[1], c.shape[2], c.shape[3]), 0};
  std::array<Coord3, 11> pos = local_positions(c.shape, s, t);
  const auto compare = [&](int e1, int e2) { return t[e1] < t[e2] ? -1 : (t[e1] > t[e2] ? 1 : 0); };
  Outcome worst{180, 0};
  for(unsigned bits : face_bit_variants(s, compare))
  {
    const Chosen_decomposition d = choose_decomposition(stencil::find_stencil(s, bits), pos);
    Outcome o{domain == Domain::INSIDE ? d.min_angle_inside : (std::min)(d.min_angle_inside, d.min_angle_outside), 0};
    if(bound > 0 && !meets_angle_bound(d, pos, bound))
    {
      const std::pair<int, double> snap = corner_to_snap(s, t, [](int i) { return i; });
      std::array<int, 4> snapped = s;
      snapped[snap.first] = 0;
      o = evaluate(c, snapped, t, domain, bound);
      o.max_snap = (std::max)(o.max_snap, snap.second);
    }
    worst.angle = (std::min)(worst.angle, o.angle);
    worst.max_snap = (std::max)(worst.max_snap, o.max_snap);
  }
  return worst;
}

inline double sample_value(const Settings& st, int k)
{
  return st.lambda + (1 - 2 * st.lambda) * double(k) / double(st.samples - 1);
}

inline void sample_case(const Settings& st, const Tet_class& c, Case_result& r)
{
  const std::vector<int> edges = cut_edges_of(r.signs);
  r.cut_edges = int(edges.size());
  std::array<double, 6> t;
  t.fill(-1);
  std::size_t total = 1;
  for(std::size_t i = 0; i < edges.size(); ++i)
    total *= std::size_t(st.samples);
  for(std::size_t index = 0; index < total; ++index)
  {
    std::size_t rest = index;
    for(int e : edges)
    {
      t[e] = sample_value(st, int(rest % std::size_t(st.samples)));
      rest /= std::size_t(st.samples);
    }
    const double bound = angle_bound_of(st);
    const Outcome in = evaluate(c, r.signs, t, Domain::INSIDE, bound);
    const Outcome both = evaluate(c, r.signs, t, Domain::BOTH, bound);
    if(in.angle < r.min_inside) { r.min_inside = in.angle; r.argmin_inside = t; }
    if(both.angle < r.min_both) { r.min_both = both.angle; r.argmin_both = t; }
    r.snap_inside = (std::max)(r.snap_inside, in.max_snap);
    r.snap_both = (std::max)(r.snap_both, both.max_snap);
  }
}

// ---- interval branch and bound -------------------------------------------------------------
//
// Each quantity is bounded twice over a box of cut parameters and the tighter bound kept: by plain
// interval arithmetic, and by the mean value form f(centre) + sum_k df/dt_k(box) * [-r_k, r_k],
// whose overestimation shrinks quadratically with the box. Derivatives come from forward-mode
// differentiation with interval coefficients (one slot per cut edge).

using I = Interval_nt<false>;
constexpr int max_slots = 4; // at most four cut edges in a lattice tetrahedron

// An interval value with interval partial derivatives.
struct D
{
  I v;
  std::array<I, max_slots> g;
  D() : v(0) { g.fill(I(0)); }
  explicit D(const I& x) : v(x) { g.fill(I(0)); }
};
inline D operator+(const D& a, const D& b) { D r; r.v = a.v + b.v; for(int k = 0; k < max_slots; ++k) r.g[k] = a.g[k] + b.g[k]; return r; }
inline D operator-(const D& a, const D& b) { D r; r.v = a.v - b.v; for(int k = 0; k < max_slots; ++k) r.g[k] = a.g[k] - b.g[k]; return r; }
inline D operator*(const D& a, const D& b) { D r; r.v = a.v * b.v; for(int k = 0; k < max_slots; ++k) r.g[k] = a.g[k] * b.v + a.v * b.g[k]; return r; }
inline D operator*(double s, const D& a) { D r; r.v = s * a.v; for(int k = 0; k < max_slots; ++k) r.g[k] = s * a.g[k]; return r; }

using DVec = std::array<D, 3>;
inline DVec dsub(const DVec& a, const DVec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline DVec dcross(const DVec& a, const DVec& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline D ddot(const DVec& a, const DVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The box and its centre, as differentiable points.
struct Bounds { double lo, hi; };

struct Box_points
{
  std::array<DVec, 11> box, centre;
  std::array<double, max_slots> radius{};
  // Tetrahedra recur across face variants, cut options and cones: their bounds are computed once
  // per box, in a table indexed by the local ids.
  mutable std::array<Bounds, 11 * 11 * 11 * 11>* memo = nullptr;
  mutable std::vector<int> used;
};

// Value of f over the box: plain bound intersected with the mean value form.
inline I tight(const D& at_box, const D& at_centre, const std::array<double, max_slots>& radius)
{
  I mv = at_centre.v;
  for(int k = 0; k < max_slots; ++k)
    mv += at_box.g[k] * I(-radius[k], radius[k]);
  const double lo = (std::max)(mv.inf(), at_box.v.inf()), hi = (std::min)(mv.sup(), at_box.v.sup());
  return lo <= hi ? I(lo, hi) : at_box.v;
}

struct Tet_quantities
{
  D volume;                   // six times the signed volume
  std::array<D, 6> cosine;    // cosine of the dihedral angle at each edge
  std::array<I, 6> edge_sq;   // squared edge lengths
  std::array<I, 4> normal_sq; // squared norms of the face normals (twice the areas)
};

// The same formula as dihedral_angles_deg: angle between face normals.
inline Tet_quantities tet_quantities(const DVec& p0, const DVec& p1, const DVec& p2, const DVec& p3)
{
  const DVec e01 = dsub(p1, p0), e02 = dsub(p2, p0), e03 = dsub(p3, p0), e12 = dsub(p2, p1), e13 = dsub(p3, p1),
             e23 = dsub(p3, p2);
  Tet_quantities q;
  q.volume = ddot(dcross(e01, e02), e03);
  const std::array<DVec, 4> n = {dcross(e12, e13), dcross(e02, e03), dcross(e01, e03), dcross(e01, e02)};
  const std::array<const DVec*, 6> edges = {&e01, &e02, &e03, &e12, &e13, &e23};
  for(int f = 0; f < 4; ++f)
    q.normal_sq[f] = ddot(n[f], n[f]).v;
  for(int e = 0; e < 6; ++e)
  {
    q.edge_sq[e] = ddot(*edges[e], *edges[e]).v;
    const int k = tet_edge_faces[e][0], l = tet_edge_faces[e][1];
    const D nn = ddot(n[k], n[k]) * ddot(n[l], n[l]);
    const D dot = -(face_normal_sign[k] * face_normal_sign[l]) * ddot(n[k], n[l]);
    // cosine = dot / sqrt(nn), differentiated by hand: d(a / sqrt(b)) = da / sqrt(b) - a db / (2 b sqrt(b))
    D c;
    if(nn.v.inf() > 0)
    {
      const I root = CGAL::sqrt(nn.v);
      c.v = dot.v / root;
      for(int s = 0; s < max_slots; ++s)
        c.g[s] = dot.g[s] / root - dot.v * nn.g[s] / (2 * nn.v * root);
    }
    else
    {
      c.v = I(-1, 1);
      for(int s = 0; s < max_slots; ++s)
        c.g[s] = I(-1e300, 1e300);
    }
    q.cosine[e] = c;
  }
  return q;
}

// Bounds on the minimum dihedral angle (degrees) over the box. Lower bound: the larger of
// acos(upper bound of the cosine) and asin(lower bound of sin = 6V |e| / (|n_k| |n_l|)), the latter
// valid for acute and obtuse angles alike and far less sensitive to wide boxes. acos and asin are
// monotone; a margin of 1e-12 rad covers libm's rounding.
inline Bounds tet_min_angle_bounds(const Box_points& bp, const stencil::Local_tet& t)
{
  const Tet_quantities at_box = tet_quantities(bp.box[t[0]], bp.box[t[1]], bp.box[t[2]], bp.box[t[3]]);
  const Tet_quantities at_centre =
    tet_quantities(bp.centre[t[0]], bp.centre[t[1]], bp.centre[t[2]], bp.centre[t[3]]);
  const I volume = tight(at_box.volume, at_centre.volume, bp.radius);
  if(volume.sup() <= 0)
    return {0, 0};
  const double to_deg = 180. / 3.14159265358979323846;
  double lo = 180, hi = 180;
  for(int e = 0; e < 6; ++e)
  {
    const I c = tight(at_box.cosine[e], at_centre.cosine[e], bp.radius);
    const double c_hi = (std::min)(1., c.sup()), c_lo = (std::max)(-1., c.inf());
    double lo_e = std::acos(c_hi) - 1e-12;
    if(volume.inf() > 0)
    {
      const I sine = volume * CGAL::sqrt(at_box.edge_sq[e]) /
                     CGAL::sqrt(at_box.normal_sq[tet_edge_faces[e][0]] * at_box.normal_sq[tet_edge_faces[e][1]]);
      lo_e = (std::max)(lo_e, std::asin((std::min)(1., sine.inf())) - 1e-12);
    }
    lo = (std::min)(lo, lo_e * to_deg);
    hi = (std::min)(hi, (std::acos(c_lo) + 1e-12) * to_deg);
  }
  if(volume.inf() <= 0)
    lo = 0;
  return {(std::max)(0., lo), hi};
}

inline Bounds cone_bounds(const stencil::Cone& cone, const Box_points& bp)
{
  Bounds b{180, 180};
  for(const stencil::Local_tet& t : cone)
  {
    const int key = ((t[0] * 11 + t[1]) * 11 + t[2]) * 11 + t[3];
    Bounds& x = (*bp.memo)[std::size_t(key)];
    if(x.lo < 0)
    {
      x = tet_min_angle_bounds(bp, t);
      bp.used.push_back(key);
    }
    b.lo = (std::min)(b.lo, x.lo);
    b.hi = (std::min)(b.hi, x.hi);
  }
  return b;
}

// A side's angle is the best of its cones (the mesher takes the best): max of the bounds.
inline Bounds side_bounds(const std::vector<stencil::Cone>& cones, const Box_points& bp)
{
  Bounds b{-1, -1};
  for(const stencil::Cone& c : cones)
  {
    const Bounds x = cone_bounds(c, bp);
    b.lo = (std::max)(b.lo, x.lo);
    b.hi = (std::max)(b.hi, x.hi);
  }
  return b;
}

// The Steiner point is the centre of the four cut points (the cut quad of a 2+2 pattern).
inline void set_steiner_point(const std::vector<int>& edges, std::array<DVec, 11>& pos)
{
  DVec c;
  for(int e : edges)
    for(int k = 0; k < 3; ++k)
      c[k] = c[k] + 0.25 * pos[4 + e][k];
  pos[stencil::steiner_vertex] = c;
}

// Lower bounds of the inside angle and of the both-sides angle of whatever choose_decomposition
// can pick when the parameters range over the box. choose_decomposition compares computed angles with a tie
// tolerance tau (decomposition_tie_deg): the cone it keeps is within tau of the best computed one, the option it
// keeps within tau of the best computed score (so within 2 tau of the best exact one), and a Steiner option must
// beat the free one by tau. Every bound below is lowered, and every "can be chosen" test widened, by 4 tau, which
// covers these 2 tau and the rounding of the computed angles (about 1e-13 degrees).
inline Angles stencil_lower_bounds(const stencil::Stencil& st, const Box_points& bp)
{
  struct Option_bounds { Bounds in, score; bool steiner; };
  std::vector<Option_bounds> ob;
  double free_lo = -1, free_hi = -1, steiner_lo = -1, steiner_hi = -1;
  for(const stencil::Cut_option& o : st.options)
  {
    const Bounds in = side_bounds(o.inside_cones, bp), out = side_bounds(o.outside_cones, bp);
    const Bounds score{(std::min)(in.lo, out.lo), (std::min)(in.hi, out.hi)};
    ob.push_back({in, score, o.uses_steiner});
    if(o.uses_steiner) { steiner_lo = score.lo; steiner_hi = score.hi; }
    else { free_lo = (std::max)(free_lo, score.lo); free_hi = (std::max)(free_hi, score.hi); }
  }
  // The best Steiner-free score lies in [free_lo, free_hi]. The chosen option scores at least
  // that, and at least min(threshold, best of all) (see choose_decomposition).
  const double slack = 4 * decomposition_tie_deg;
  const double both =
    (std::max)(free_lo, (std::min)(steiner_threshold_deg, (std::max)(free_lo, steiner_lo))) - slack;
  // Inside: worst inside angle among the options that can be chosen somewhere in the box.
  const bool has_steiner = steiner_hi >= 0;
  const bool steiner_certain =
    has_steiner && free_hi + slack < steiner_threshold_deg && steiner_lo - slack > free_hi + slack;
  const bool steiner_possible =
    has_steiner && free_lo - slack < steiner_threshold_deg && steiner_hi + slack > free_lo;
  double inside = 180;
  for(const Option_bounds& o : ob)
  {
    const bool possible = o.steiner ? steiner_possible : (!steiner_certain && o.score.hi + slack >= free_lo);
    if(possible)
      inside = (std::min)(inside, o.in.lo - slack);
  }
  // Angles are not negative: the slack must not turn an unproved 0 into a negative figure.
  return {(std::max)(0., inside), (std::max)(0., both)};
}

struct Box { std::array<double, 6> lo, hi; };

inline Angles box_lower_bounds(const Tet_class& c, const std::array<int, 4>& s, const std::vector<int>& edges,
                               const Box& box)
{
  Protect_FPU_rounding<true> guard;
  static thread_local std::array<Bounds, 11 * 11 * 11 * 11> memo = [] {
    std::array<Bounds, 11 * 11 * 11 * 11> m;
    m.fill(Bounds{-1, -1});
    return m;
  }();
  Box_points bp;
  bp.memo = &memo;
  for(int i = 0; i < 4; ++i)
    for(int k = 0; k < 3; ++k)
      bp.box[i][k] = bp.centre[i][k] = D(I(c.shape[i][k]));
  std::array<I, 6> t;
  for(std::size_t slot = 0; slot < edges.size(); ++slot)
  {
    const int e = edges[slot];
    t[e] = I(box.lo[e], box.hi[e]);
    const I centre_t = (I(box.lo[e]) + I(box.hi[e])) / 2;
    // Rounding of the centre is harmless: the radius is taken from the rounded centre to both ends.
    const double mid = CGAL::to_double(centre_t);
    bp.radius[slot] = (std::max)((I(box.hi[e]) - I(mid)).sup(), (I(mid) - I(box.lo[e])).sup());
    int i = stencil::edge_ends[e][0], j = stencil::edge_ends[e][1];
    if(s[i] < 0)
      std::swap(i, j);
    for(int k = 0; k < 3; ++k)
    {
      const I dir = I(c.shape[j][k]) - I(c.shape[i][k]);
      D at_box(I(c.shape[i][k]) + t[e] * dir), at_centre(I(c.shape[i][k]) + I(mid) * dir);
      at_box.g[slot] = at_centre.g[slot] = dir;
      bp.box[4 + e][k] = at_box;
      bp.centre[4 + e][k] = at_centre;
    }
  }
  if(edges.size() == 4)
  {
    set_steiner_point(edges, bp.box);
    set_steiner_point(edges, bp.centre);
  }
  const auto certain = [&](int e1, int e2) {
    const I d = t[e1] - t[e2];
    return d.sup() < 0 ? -1 : (d.inf() > 0 ? 1 : 0);
  };
  Angles worst{180, 180};
  for(unsigned bits : box_face_bit_variants(s, edges, certain))
  {
    const Angles a = stencil_lower_bounds(stencil::find_stencil(s, bits), bp);
    worst.inside = (std::min)(worst.inside, a.inside);
    worst.both = (std::min)(worst.both, a.both);
  }
  for(int key : bp.used)
    memo[std::size_t(key)] = Bounds{-1, -1};
  return worst;
}

// Best-first branch and bound: always splits the box with the smallest lower bound, until every
// remaining box reaches the targets or the box budget runs out; the case's proved bound is the
// smallest lower bound left (a valid bound at any point of the search).
inline void certify_case(const Settings& st, const Tet_class& c, double target_inside, double target_both,
                         Case_result& r)
{
  const std::vector<int> edges = cut_edges_of(r.signs);
  if(edges.empty())
  {
    r.certified_inside = r.min_inside;
    r.certified_both = r.min_both;
    return;
  }
  struct Node
  {
    Box box;
    Angles lower;
    double key; // how far below its targets the box still is
  };
  const auto make_node = [&](const Box& b) {
    const Angles a = box_lower_bounds(c, r.signs, edges, b);
    return Node{b, a, (std::min)(a.inside - target_inside, a.both - target_both)};
  };
  const auto later = [](const Node& x, const Node& y) { return x.key > y.key; };
  Box root;
  for(int e : edges)
  {
    root.lo[e] = st.lambda;
    root.hi[e] = 1 - st.lambda;
  }
  std::vector<Node> heap(1, make_node(root));
  r.boxes = 1;
  while(heap.front().key < 0 && r.boxes < st.max_boxes_per_case)
  {
    std::pop_heap(heap.begin(), heap.end(), later);
    const Box b = heap.back().box;
    heap.pop_back();
    int widest = edges.front();
    for(int e : edges)
      if(b.hi[e] - b.lo[e] > b.hi[widest] - b.lo[widest])
        widest = e;
    const double mid = (b.lo[widest] + b.hi[widest]) / 2;
    Box left = b, right = b;
    left.hi[widest] = mid;
    right.lo[widest] = mid;
    for(const Box& child : {left, right})
    {
      heap.push_back(make_node(child));
      std::push_heap(heap.begin(), heap.end(), later);
      ++r.boxes;
    }
  }
  r.certified_inside = r.certified_both = 180;
  for(const Node& n : heap)
  {
    if(n.lower.both < r.certified_both || n.lower.inside < r.certified_inside)
    {
      r.worst_box_lo = n.box.lo;
      r.worst_box_hi = n.box.hi;
    }
    r.certified_inside = (std::min)(r.certified_inside, n.lower.inside);
    r.certified_both = (std::min)(r.certified_both, n.lower.both);
  }
}

// Runs `job(i)` for i in [0, n) on `threads` threads.
template <class Job>
void parallel_for(std::size_t n, int threads, const Job& job)
{
  std::mutex m;
  std::size_t next = 0;
  std::vector<std::thread> pool;
  for(int k = 0; k < threads; ++k)
    pool.emplace_back([&] {
      for(;;)
      {
        std::size_t i;
        {
          std::lock_guard<std::mutex> lock(m);
          if(next >= n) return;
          i = next++;
        }
        job(i);
      }
    });
  for(std::thread& th : pool)
    th.join();
}

inline Report run(const Settings& st)
{
  Report report;
  std::vector<Tet_class> classes = tet_classes(st);
  std::vector<std::size_t> class_of;
  for(std::size_t ci = 0; ci < classes.size(); ++ci)
    for(int p = 0; p < 81; ++p)
    {
      const std::array<int, 4> s = stencil::pattern_signs(p);
      const bool cut = stencil::is_cut_pattern(s);
      if(cut && !classes[ci].can_be_cut)
        continue;
      if(st.paper && cut_edges_of(s).size() > 3)
        continue;
      Case_result r;
      r.tet_class = classes[ci].name;
      r.signs = s;
      report.cases.push_back(r);
      class_of.push_back(ci);
    }
  stencil::stencil_table(); // built once before the threads start
  parallel_for(report.cases.size(), st.threads,
               [&](std::size_t i) { sample_case(st, classes[class_of[i]], report.cases[i]); });
  for(const Case_result& r : report.cases)
  {
    report.min_inside = (std::min)(report.min_inside, r.min_inside);
    report.min_both = (std::min)(report.min_both, r.min_both);
    report.snap_inside = (std::max)(report.snap_inside, r.snap_inside);
    report.snap_both = (std::max)(report.snap_both, r.snap_both);
  }
  if(st.certify && angle_bound_of(st) > 0)
  {
    // The extra snap stops only when the interval test of meets_angle_bound proves every kept piece
    // above the bound, or when no cut point is left (a lattice tetrahedron, 45 degrees or more): the
    // bound holds over the whole continuous range by construction.
    for(Case_result& r : report.cases)
    {
      const bool cut = r.cut_edges > 0;
      r.certified_inside = cut ? (std::min)(r.min_inside, angle_bound_of(st)) : r.min_inside;
      r.certified_both = cut ? (std::min)(r.min_both, angle_bound_of(st)) : r.min_both;
    }
  }
  else if(st.certify)
  {
    const double ti = report.min_inside - st.tolerance_deg, tb = report.min_both - st.tolerance_deg;
    parallel_for(report.cases.size(), st.threads,
                 [&](std::size_t i) { certify_case(st, classes[class_of[i]], ti, tb, report.cases[i]); });
  }
  if(st.certify)
  {
    report.certified_inside = report.certified_both = 180;
    for(const Case_result& r : report.cases)
    {
      report.certified_inside = (std::min)(report.certified_inside, r.certified_inside);
      report.certified_both = (std::min)(report.certified_both, r.certified_both);
    }
  }
  return report;
}

inline void write_json(std::ostream& os, const Settings& st, const Report& r)
{
  os << std::setprecision(6) << std::fixed;
  os << "{\n  \"lambda\": " << st.lambda << ",\n  \"samples\": " << st.samples
     << ",\n  \"paper\": " << (st.paper ? "true" : "false")
     << ",\n  \"lattice\": \"" << mode_name(st.mode) << "\",\n  \"angle_bound_deg\": " << angle_bound_of(st)
     << ",\n  \"max_snap_distance\": " << r.snap_inside << ",\n  \"max_snap_distance_both\": " << r.snap_both
     << ",\n  \"min_dihedral_deg\": " << r.min_inside << ",\n  \"min_dihedral_deg_both\": " << r.min_both;
  if(st.certify)
    os << ",\n  \"certified_min_dihedral_deg\": " << r.certified_inside
       << ",\n  \"certified_min_dihedral_deg_both\": " << r.certified_both;
  os << ",\n  \"cases\": [";
  for(std::size_t i = 0; i < r.cases.size(); ++i)
  {
    const Case_result& c = r.cases[i];
    const auto params = [&](const std::array<double, 6>& t) {
      std::string s = "[";
      bool first = true;
      for(int e = 0; e < 6; ++e)
        if(c.signs[stencil::edge_ends[e][0]] * c.signs[stencil::edge_ends[e][1]] < 0)
        {
          s += (first ? "" : ", ") + std::string("{\"edge\": \"") + char('0' + stencil::edge_ends[e][0]) +
               char('0' + stencil::edge_ends[e][1]) + "\", \"t\": " + std::to_string(t[e]) + "}";
          first = false;
        }
      return s + "]";
    };
    os << (i ? "," : "") << "\n    {\"class\": \"" << c.tet_class << "\", \"signs\": \"" << pattern_string(c.signs)
       << "\", \"cut_edges\": " << c.cut_edges << ", \"min_dihedral_deg\": " << c.min_inside
       << ", \"min_dihedral_deg_both\": " << c.min_both << ", \"max_snap_distance\": " << c.snap_inside
       << ", \"max_snap_distance_both\": " << c.snap_both;
    if(st.certify)
      os << ", \"certified_min_dihedral_deg\": " << c.certified_inside
         << ", \"certified_min_dihedral_deg_both\": " << c.certified_both << ", \"boxes\": " << c.boxes;
    os << ", \"argmin\": " << params(c.argmin_inside) << ", \"argmin_both\": " << params(c.argmin_both) << "}";
  }
  os << "\n  ]\n}\n";
}

inline void write_text(std::ostream& os, const Settings& st, const Report& r)
{
  os << std::setprecision(4) << std::fixed;
  os << "lambda " << st.lambda << ", " << st.samples << " samples per cut edge"
     << (st.paper ? ", paper's reading" : ", this package's rules") << "\n";
  os << "class                  signs cuts  inside     both";
  if(st.certify) os << "   proved_in proved_both";
  os << "\n";
  for(const Case_result& c : r.cases)
  {
    if(c.cut_edges == 0 && stencil::is_cut_pattern(c.signs))
      continue;
    os << std::left << std::setw(22) << c.tet_class << " " << pattern_string(c.signs) << "  " << c.cut_edges
       << "   " << std::right << std::setw(8) << c.min_inside << " " << std::setw(8) << c.min_both;
    if(st.certify) os << "  " << std::setw(9) << c.certified_inside << " " << std::setw(9) << c.certified_both;
    os << "\n";
  }
  os << "min_dihedral_deg " << r.min_inside << "\nmin_dihedral_deg_both " << r.min_both << "\n";
  if(st.certify)
    os << "certified_min_dihedral_deg " << r.certified_inside << "\ncertified_min_dihedral_deg_both "
       << r.certified_both << "\n";
}

// A bar chart of the minimum dihedral angle per cut case (the paper's Fig. 12): one group per
// (class, sign pattern), bars for the inside part and for both parts, ticks at the proved bounds.
inline void write_svg(std::ostream& os, const Settings& st, const Report& r)
{
  std::vector<const Case_result*> cut;
  for(const Case_result& c : r.cases)
    if(c.cut_edges > 0)
      cut.push_back(&c);
  const double bar = 5, gap = 4, left = 60, top = 50, height = 300;
  const double width = left + double(cut.size()) * (2 * bar + gap) + 20;
  double y_max = 5;
  for(const Case_result* c : cut)
    y_max = (std::max)(y_max, c->min_inside);
  y_max = 5 * std::ceil(y_max / 5);
  const auto y = [&](double deg) { return top + height * (1 - deg / y_max); };
  os << std::fixed << std::setprecision(2);
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << top + height + 110
     << "\" font-family=\"sans-serif\" font-size=\"10\">\n";
  os << "<text x=\"" << left << "\" y=\"20\" font-size=\"13\">Minimum dihedral angle per cut case, lambda = "
     << st.lambda << (st.paper ? " (paper's reading)" : " (this package's rules)") << ": inside (blue), both parts (orange)"
     << (st.certify ? ", proved bounds (black ticks)" : "") << "</text>\n";
  for(double deg = 0; deg <= y_max + 1e-9; deg += 5)
    os << "<line x1=\"" << left << "\" x2=\"" << width - 10 << "\" y1=\"" << y(deg) << "\" y2=\"" << y(deg)
       << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y(deg) + 3 << "\" text-anchor=\"end\">" << deg
       << "</text>\n";
  os << "<text x=\"14\" y=\"" << top + height / 2 << "\" transform=\"rotate(-90 14 " << top + height / 2
     << ")\" text-anchor=\"middle\">degrees</text>\n";
  os << "<line x1=\"" << left << "\" x2=\"" << width - 10 << "\" y1=\"" << y(r.min_both) << "\" y2=\"" << y(r.min_both)
     << "\" stroke=\"red\" stroke-dasharray=\"4 2\"/><text x=\"" << left << "\" y=\"34\" fill=\"red\">dashed: overall minimum "
     << r.min_both << " degrees; labels: sign pattern of corners 0-3 (t: second tetrahedron class)</text>\n";
  double x = left + gap;
  for(const Case_result* c : cut)
  {
    const double values[2] = {c->min_inside, c->min_both};
    const double proved[2] = {c->certified_inside, c->certified_both};
    const char* colour[2] = {"#3b6fb6", "#e08a2c"};
    for(int k = 0; k < 2; ++k)
    {
      const double bx = x + k * bar;
      os << "<rect x=\"" << bx << "\" y=\"" << y(values[k]) << "\" width=\"" << bar << "\" height=\""
         << y(0) - y(values[k]) << "\" fill=\"" << colour[k] << "\"/>\n";
      if(st.certify && proved[k] >= 0)
        os << "<line x1=\"" << bx << "\" x2=\"" << bx + bar << "\" y1=\"" << y(proved[k]) << "\" y2=\"" << y(proved[k])
           << "\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
    }
    os << "<text x=\"" << x + bar << "\" y=\"" << y(0) + 8 << "\" transform=\"rotate(90 " << x + bar << " " << y(0) + 8
       << ")\" font-family=\"monospace\">" << (c->tet_class == "regular" ? "" : "t:") << pattern_string(c->signs)
       << "</text>\n";
    x += 2 * bar + gap;
  }
  os << "</svg>\n";
}

} // namespace certificate
} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_ANGLE_CERTIFICATE_H
