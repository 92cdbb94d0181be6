// Tests of the cutting stencils (stencil_table.h) and of the decomposition choice
// (decompose_stencils.h) on single lattice tetrahedra, without any input surface.
//
// For both lattice tetrahedron classes, every sign pattern with a + and a -, cut positions on a grid
// over [lambda, 1 - lambda] (5 values per cut edge) and random ones (fixed seed), and face diagonals
// from the mesher's own rule `face_diagonal_bits` (every corner id order that makes a difference):
//   (a) every piece is positively oriented (exact orientation of the Epick points);
//   (b) the pieces tile the lattice tetrahedron: signed and absolute volumes add up to its volume,
//       every inner triangle is shared by exactly two pieces lying on opposite sides of it, the lattice
//       faces are covered, and the inside / outside pieces only meet along the cut surface;
//   (c) the triangles a lattice face carries are exactly those the neighbour across that face
//       (the reflected tetrahedron, any sign at its new corner, the same cuts on shared edges) carries;
//   (d) vertex 10 (the Steiner point) only appears when the cut polygon is a quad;
//   (e) uncut patterns have no stencil;
// and the angle certificate as an oracle: every configuration's minimum dihedral angle is at least the
// bound stored for its case in doc/BCC_mesh_3/certificate/bcc_angle_bound_lambda_0.2.json.

#include <CGAL/BCC_mesh_3/internal/angle_certificate.h>
#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/decompose_stencils.h>
#include <CGAL/BCC_mesh_3/internal/dihedral_angles.h>
#include <CGAL/BCC_mesh_3/internal/predicates.h>
#include <CGAL/BCC_mesh_3/internal/stencil_table.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/determinant.h>

#include "stored_certificate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;

namespace I = CGAL::BCC_mesh_3::internal;
namespace S = CGAL::BCC_mesh_3::internal::stencil;
using I::Coord3;

const double lambda = 0.2;

using namespace stored_certificate;

// The bound a configuration must reach: the certified value, or the sampled one minus 0.05 degree.
// 1e-6 covers the 6 decimals the file is written with. A configuration whose cut positions lie on
// the stored run's 25-sample grid must also reach the sampled minimum itself (it is one of the
// configurations that minimum was taken over; 1e-5 covers the file's rounding and an ulp of t).
struct Bound
{
  double inside, both;
  double sampled_inside, sampled_both;
};

std::map<std::string, Bound> certificate_bounds(const std::vector<Stored_case>& cases, bool& all_certified)
{
  std::map<std::string, Bound> bounds;
  all_certified = true;
  for(const Stored_case& c : cases)
  {
    Bound b;
    if(c.has_certified)
      b = {c.certified_inside - 1e-6, c.certified_both - 1e-6, 0, 0};
    else
    {
      b = {c.min_inside - 0.05, c.min_both - 0.05, 0, 0};
      all_certified = false;
    }
    b.sampled_inside = c.min_inside - 1e-5;
    b.sampled_both = c.min_both - 1e-5;
    bounds[c.tet_class + " " + c.signs] = b;
  }
  return bounds;
}

// ---- one lattice tetrahedron and its decomposition ------------------------------------------

Point to_point(const Coord3& c) { return Point(c[0], c[1], c[2]); }

double signed_volume(const Coord3& a, const Coord3& b, const Coord3& c, const Coord3& d)
{
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.;
}

double triangle_area(const Coord3& a, const Coord3& b, const Coord3& c)
{
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

std::string signs_string(const std::array<int, 4>& s)
{
  std::string r;
  for(int v : s)
    r += v > 0 ? '+' : (v < 0 ? '-' : '0');
  return r;
}

// A configuration: corners, signs, cut parameter per cut edge measured from its inside end (-1 when
// the edge is not cut), and the global ids that order the corners for ties.
struct Config
{
  std::array<Coord3, 4> corners;
  std::array<int, 4> s;
  std::array<double, 6> t;
  std::array<int, 4> ids;
};

bool is_cut_edge(const std::array<int, 4>& s, int e)
{
  return s[S::edge_ends[e][0]] * s[S::edge_ends[e][1]] < 0;
}

// The mesher's face rule, fed with the t values: compares the positions of the cut points on edges
// (lone, b0) and (lone, b1) measured from corner `lone`.
unsigned face_bits(const Config& c)
{
  const auto compare = [&](int lone, int b0, int b1) {
    const double t0 = c.t[S::cut_vertex(lone, b0) - 4], t1 = c.t[S::cut_vertex(lone, b1) - 4];
    // from the outside end the positions are 1 - t: compare the other way round (no rounding)
    const double x = c.s[lone] > 0 ? t0 : t1, y = c.s[lone] > 0 ? t1 : t0;
    return x < y ? CGAL::SMALLER : (x > y ? CGAL::LARGER : CGAL::EQUAL);
  };
  return I::face_diagonal_bits(c.s, compare, [&](int i) { return c.ids[i]; });
}

struct Decomposition
{
  std::array<Coord3, 11> pos;
  const S::Stencil* stencil = nullptr;
  unsigned bits = 0;
  I::Chosen_decomposition chosen;
  std::vector<S::Local_tet> pieces; // inside pieces first
  std::size_t inside_count = 0;
};

Decomposition decompose(const Config& c)
{
  Decomposition d;
  for(int i = 0; i < 4; ++i)
    d.pos[i] = c.corners[i];
  for(int e = 0; e < 6; ++e)
  {
    if(!is_cut_edge(c.s, e))
      continue;
    int i = S::edge_ends[e][0], j = S::edge_ends[e][1];
    if(c.s[i] < 0)
      std::swap(i, j);
    for(int k = 0; k < 3; ++k)
      d.pos[4 + e][k] = c.corners[i][k] + c.t[e] * (c.corners[j][k] - c.corners[i][k]);
  }
  d.bits = face_bits(c);
  d.stencil = &S::find_stencil(c.s, d.bits);
  d.chosen = I::choose_decomposition(*d.stencil, d.pos);
  if(d.chosen.inside)
    d.pieces = *d.chosen.inside;
  d.inside_count = d.pieces.size();
  if(d.chosen.outside)
    d.pieces.insert(d.pieces.end(), d.chosen.outside->begin(), d.chosen.outside->end());
  return d;
}

// ---- keys of vertices across two tetrahedra sharing a face ------------------------------------

// A local vertex of a tetrahedron whose corners carry labels `label[0..3]` is identified by the
// label of its corner, or by the (unordered) pair of labels of its cut edge.
int vertex_key(S::Local_id v, const std::array<int, 4>& label)
{
  if(v < 4)
    return label[v];
  if(v < 10)
  {
    const int a = label[S::edge_ends[v - 4][0]], b = label[S::edge_ends[v - 4][1]];
    return 100 + 10 * (std::min)(a, b) + (std::max)(a, b);
  }
  return 1000; // Steiner point: never on a lattice face
}

// The triangles of the pieces lying in face k (opposite corner k), as sorted key triples with
// 0 (inside piece) or 1 (outside piece) in front.
std::vector<std::array<int, 4> > face_triangles(const Decomposition& d, const Config& c, int k,
                                                const std::array<int, 4>& label)
{
  std::vector<std::array<int, 4> > result;
  if(!S::is_cut_pattern(c.s))
  {
    // uncut: the face itself, on the side the tetrahedron is on
    const bool inside = std::find(c.s.begin(), c.s.end(), 1) != c.s.end();
    std::array<int, 3> tri;
    int n = 0;
    for(int i = 0; i < 4; ++i)
      if(i != k)
        tri[n++] = label[i];
    std::sort(tri.begin(), tri.end());
    result.push_back({inside ? 0 : 1, tri[0], tri[1], tri[2]});
    return result;
  }
  for(std::size_t p = 0; p < d.pieces.size(); ++p)
  {
    const S::Local_tet& T = d.pieces[p];
    for(int skip = 0; skip < 4; ++skip)
    {
      std::array<int, 3> tri;
      int n = 0;
      bool on_face = true;
      for(int i = 0; i < 4; ++i)
        if(i != skip)
        {
          on_face = on_face && ((S::face_mask(T[i]) >> k) & 1u);
          tri[n++] = vertex_key(T[i], label);
        }
      if(!on_face)
        continue;
      std::sort(tri.begin(), tri.end());
      result.push_back({p < d.inside_count ? 0 : 1, tri[0], tri[1], tri[2]});
    }
  }
  std::sort(result.begin(), result.end());
  return result;
}

// ---- checks of one configuration ---------------------------------------------------------------

struct Checker
{
  const std::map<std::string, Bound>* bounds = nullptr; // certificate oracle, for class "regular"
  std::string class_name;
  std::mt19937* rng = nullptr;
  std::size_t configurations = 0, failures = 0, oracle_checks = 0, grid_oracle_checks = 0, neighbour_checks = 0;
  bool on_sample_grid = false; // the current configuration's cut positions are on the 25-sample grid
  double min_inside_seen = 180, min_both_seen = 180;

  bool report(const Config& c, const Decomposition& d, const std::string& what)
  {
    if(++failures > 20)
      return false; // enough said
    std::ostringstream os;
    os << class_name << " signs " << signs_string(c.s) << " t = (";
    for(int e = 0; e < 6; ++e)
      os << (e ? ", " : "") << c.t[e];
    os << ") ids (" << c.ids[0] << c.ids[1] << c.ids[2] << c.ids[3] << ") face bits " << d.bits << ": " << what;
    ADD_FAILURE() << os.str();
    return false;
  }

  void check(const Config& c, const std::vector<double>& neighbour_t)
  {
    ++configurations;
    const Decomposition d = decompose(c);
    const S::Stencil& st = *d.stencil;
    if(!d.chosen.inside || !d.chosen.outside || d.inside_count == 0 || d.pieces.size() == d.inside_count)
    {
      report(c, d, "no cone chosen for a side");
      return;
    }

    // (d) the Steiner vertex only for a quad (and a quad exactly for the 2+2 patterns)
    const int plus = int(std::count(c.s.begin(), c.s.end(), 1)), minus = int(std::count(c.s.begin(), c.s.end(), -1));
    if((st.cut_polygon_size == 4) != (plus == 2 && minus == 2))
      report(c, d, "cut polygon has " + std::to_string(st.cut_polygon_size) + " vertices");
    bool uses_10 = false;
    for(const S::Local_tet& T : d.pieces)
      uses_10 = uses_10 || std::find(T.begin(), T.end(), S::steiner_vertex) != T.end();
    if(uses_10 && st.cut_polygon_size != 4)
      report(c, d, "vertex 10 used without a cut quad");
    if(uses_10 != d.chosen.uses_steiner)
      report(c, d, "uses_steiner does not match the pieces");

    // vertices of each side: cut points, the Steiner point and corners of that side or on the surface
    for(std::size_t p = 0; p < d.pieces.size(); ++p)
      for(S::Local_id v : d.pieces[p])
        if(v < 4 && (p < d.inside_count ? c.s[v] < 0 : c.s[v] > 0))
          report(c, d, "a piece of one side uses corner " + std::to_string(int(v)) + " of the other side");
        else if(v > 10)
          report(c, d, "local vertex id out of range");

    // (a) orientation, (b) volumes
    const double tet_volume = signed_volume(c.corners[0], c.corners[1], c.corners[2], c.corners[3]);
    double sum = 0, sum_abs = 0, min_inside = 180, min_both = 180;
    for(std::size_t p = 0; p < d.pieces.size(); ++p)
    {
      const S::Local_tet& T = d.pieces[p];
      if(CGAL::orientation(to_point(d.pos[T[0]]), to_point(d.pos[T[1]]), to_point(d.pos[T[2]]), to_point(d.pos[T[3]])) !=
         CGAL::POSITIVE)
        report(c, d, "piece (" + std::to_string(int(T[0])) + " " + std::to_string(int(T[1])) + " " +
                       std::to_string(int(T[2])) + " " + std::to_string(int(T[3])) + ") is not positively oriented");
      const double v = signed_volume(d.pos[T[0]], d.pos[T[1]], d.pos[T[2]], d.pos[T[3]]);
      sum += v;
      sum_abs += std::abs(v);
      const double a = I::min_dihedral_angle_deg(d.pos[T[0]], d.pos[T[1]], d.pos[T[2]], d.pos[T[3]]);
      if(p < d.inside_count)
        min_inside = (std::min)(min_inside, a);
      min_both = (std::min)(min_both, a);
    }
    if(!(std::abs(sum - tet_volume) <= 1e-12 * tet_volume))
      report(c, d, "volumes add up to " + std::to_string(sum) + " instead of " + std::to_string(tet_volume));
    if(!(std::abs(sum_abs - tet_volume) <= 1e-12 * tet_volume))
      report(c, d, "absolute volumes add up to " + std::to_string(sum_abs) + " (overlap)");
    check_tiling(c, d);

    // the certificate as an oracle
    min_inside_seen = (std::min)(min_inside_seen, min_inside);
    min_both_seen = (std::min)(min_both_seen, min_both);
    if(bounds != nullptr)
    {
      const auto it = bounds->find("regular " + signs_string(c.s));
      if(it == bounds->end())
        report(c, d, "no case regular " + signs_string(c.s) + " in the certificate");
      else
      {
        ++oracle_checks;
        if(!(min_inside >= it->second.inside))
          report(c, d, "inside min dihedral " + std::to_string(min_inside) + " below the certified " +
                         std::to_string(it->second.inside));
        if(!(min_both >= it->second.both))
          report(c, d, "min dihedral (both sides) " + std::to_string(min_both) + " below the certified " +
                         std::to_string(it->second.both));
        if(on_sample_grid)
        {
          ++grid_oracle_checks;
          if(!(min_inside >= it->second.sampled_inside))
            report(c, d, "inside min dihedral " + std::to_string(min_inside) + " below the stored sampled minimum " +
                           std::to_string(it->second.sampled_inside));
          if(!(min_both >= it->second.sampled_both))
            report(c, d, "min dihedral (both sides) " + std::to_string(min_both) +
                           " below the stored sampled minimum " + std::to_string(it->second.sampled_both));
        }
      }
    }

    // (c) conformity with the neighbour across every face
    for(int k = 0; k < 4; ++k)
      for(int new_sign = -1; new_sign <= 1; ++new_sign)
        check_neighbour(c, d, k, new_sign, neighbour_t);
  }

  // Every face of a piece is either on a lattice face, or shared by exactly two pieces on opposite
  // sides of it; a face shared by an inside and an outside piece lies on the cut surface; the
  // triangles on each lattice face cover it.
  void check_tiling(const Config& c, const Decomposition& d)
  {
    std::map<std::array<int, 3>, std::vector<std::pair<std::size_t, S::Local_id> > > faces; // -> (piece, apex)
    for(std::size_t p = 0; p < d.pieces.size(); ++p)
      for(int skip = 0; skip < 4; ++skip)
      {
        std::array<int, 3> tri;
        int n = 0;
        for(int i = 0; i < 4; ++i)
          if(i != skip)
            tri[n++] = d.pieces[p][i];
        std::sort(tri.begin(), tri.end());
        faces[tri].push_back({p, d.pieces[p][skip]});
      }
    std::array<double, 4> covered{0, 0, 0, 0};
    for(const auto& f : faces)
    {
      const std::array<int, 3>& tri = f.first;
      const unsigned common = S::face_mask(S::Local_id(tri[0])) & S::face_mask(S::Local_id(tri[1])) &
                              S::face_mask(S::Local_id(tri[2]));
      if(f.second.size() == 1)
      {
        if(common == 0)
          report(c, d, "a triangle inside the tetrahedron belongs to one piece only (a hole)");
        for(int k = 0; k < 4; ++k)
          if((common >> k) & 1u)
            covered[k] += triangle_area(d.pos[tri[0]], d.pos[tri[1]], d.pos[tri[2]]);
      }
      else if(f.second.size() == 2)
      {
        if(common != 0)
          report(c, d, "a triangle on a lattice face is shared by two pieces");
        const Point a = to_point(d.pos[tri[0]]), b = to_point(d.pos[tri[1]]), e = to_point(d.pos[tri[2]]);
        const CGAL::Orientation o1 = CGAL::orientation(a, b, e, to_point(d.pos[f.second[0].second]));
        const CGAL::Orientation o2 = CGAL::orientation(a, b, e, to_point(d.pos[f.second[1].second]));
        if(o1 == CGAL::COPLANAR || o1 != -o2)
          report(c, d, "two pieces on the same side of a common triangle (overlap)");
        const bool in1 = f.second[0].first < d.inside_count, in2 = f.second[1].first < d.inside_count;
        if(in1 != in2)
          for(int v : tri)
            if(v < 4 && c.s[v] != 0)
              report(c, d, "the inside and outside parts meet at a triangle through a signed corner");
      }
      else
        report(c, d, "a triangle shared by " + std::to_string(f.second.size()) + " pieces");
    }
    for(int k = 0; k < 4; ++k)
    {
      const int* f = S::inward_faces[k];
      const double area = triangle_area(c.corners[f[0]], c.corners[f[1]], c.corners[f[2]]);
      if(!(std::abs(covered[k] - area) <= 1e-12 * area))
        report(c, d, "face " + std::to_string(k) + " is covered by triangles of area " + std::to_string(covered[k]) +
                       " instead of " + std::to_string(area));
    }
  }

  // The neighbour across face k: the face's corners and corner k reflected through the face's plane,
  // ordered (f0, f2, f1, new) so that it is positively oriented.
  void check_neighbour(const Config& c, const Decomposition& d, int k, int new_sign, const std::vector<double>& new_t)
  {
    const int* f = S::inward_faces[k];
    const Coord3 &a = c.corners[f[0]], &b = c.corners[f[1]], &e = c.corners[f[2]], &p = c.corners[k];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {e[0] - a[0], e[1] - a[1], e[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double dist = ((p[0] - a[0]) * n[0] + (p[1] - a[1]) * n[1] + (p[2] - a[2]) * n[2]) /
                        (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const Coord3 reflected{p[0] - 2 * dist * n[0], p[1] - 2 * dist * n[1], p[2] - 2 * dist * n[2]};

    Config nb;
    const std::array<int, 4> from = {f[0], f[2], f[1], -1}; // neighbour corner -> corner of c (-1: new)
    std::array<int, 4> label_c = {0, 1, 2, 3}, label_nb;
    for(int i = 0; i < 4; ++i)
    {
      nb.corners[i] = from[i] >= 0 ? c.corners[from[i]] : reflected;
      nb.s[i] = from[i] >= 0 ? c.s[from[i]] : new_sign;
      nb.ids[i] = from[i] >= 0 ? c.ids[from[i]] : 4;
      label_nb[i] = from[i] >= 0 ? from[i] : 4;
    }
    if(CGAL::orientation(to_point(nb.corners[0]), to_point(nb.corners[1]), to_point(nb.corners[2]),
                         to_point(nb.corners[3])) != CGAL::POSITIVE)
    {
      report(c, d, "the reflected neighbour is not positively oriented (test error)");
      return;
    }
    std::size_t next_t = 0;
    for(int e2 = 0; e2 < 6; ++e2)
    {
      nb.t[e2] = -1;
      if(!is_cut_edge(nb.s, e2))
        continue;
      const int i = S::edge_ends[e2][0], j = S::edge_ends[e2][1];
      if(from[i] >= 0 && from[j] >= 0)
        nb.t[e2] = c.t[S::cut_vertex(from[i], from[j]) - 4]; // shared edge: the same cut (same inside end)
      else
        nb.t[e2] = new_t[next_t++ % new_t.size()];
    }
    const Decomposition dn = S::is_cut_pattern(nb.s) ? decompose(nb) : Decomposition();
    // the neighbour's face is its face opposite its new corner, 3
    const std::vector<std::array<int, 4> > mine = face_triangles(d, c, k, label_c);
    const std::vector<std::array<int, 4> > theirs = face_triangles(dn, nb, 3, label_nb);
    ++neighbour_checks;
    if(mine != theirs)
    {
      std::ostringstream os;
      os << "face " << k << " is triangulated differently by the neighbour (new corner sign " << new_sign << "):";
      for(const auto& t : mine)
        os << " [" << t[0] << ": " << t[1] << " " << t[2] << " " << t[3] << "]";
      os << " vs";
      for(const auto& t : theirs)
        os << " [" << t[0] << ": " << t[1] << " " << t[2] << " " << t[3] << "]";
      report(c, d, os.str());
    }
  }
};

// Corner id orders that give different face diagonals for `c` (one representative per result).
std::vector<std::array<int, 4> > distinct_id_orders(Config c)
{
  std::array<int, 4> order = {0, 1, 2, 3};
  std::map<unsigned, std::array<int, 4> > by_bits;
  do
  {
    c.ids = order;
    by_bits.emplace(face_bits(c), order);
  } while(std::next_permutation(order.begin(), order.end()));
  std::vector<std::array<int, 4> > result;
  for(const auto& b : by_bits)
    result.push_back(b.second);
  return result;
}

void run_class(I::Lattice_tet_class tet_class, const std::map<std::string, Bound>* bounds, Checker& checker)
{
  const std::array<Coord3, 4> shape = I::lattice_tet_class_shape(tet_class);
  ASSERT_EQ(CGAL::orientation(to_point(shape[0]), to_point(shape[1]), to_point(shape[2]), to_point(shape[3])),
            CGAL::POSITIVE);
  checker.bounds = bounds;
  std::mt19937 rng(20260611u);
  std::uniform_real_distribution<double> uniform(lambda, 1 - lambda);
  // 5 values per cut edge, computed as the certificate computes its 25-sample grid (every 6th value)
  std::vector<double> grid;
  for(int k = 0; k < 5; ++k)
    grid.push_back(lambda + (1 - 2 * lambda) * double(6 * k) / double(24));

  for(int p = 0; p < 81; ++p)
  {
    Config c;
    c.corners = shape;
    c.s = S::pattern_signs(p);
    if(!S::is_cut_pattern(c.s))
      continue;
    std::vector<int> cut;
    for(int e = 0; e < 6; ++e)
      if(is_cut_edge(c.s, e))
        cut.push_back(e);

    // the grid, with every id order that changes the face diagonals (ties are frequent on a grid)
    std::size_t total = 1;
    for(std::size_t i = 0; i < cut.size(); ++i)
      total *= grid.size();
    for(std::size_t index = 0; index < total; ++index)
    {
      c.t.fill(-1);
      std::size_t rest = index;
      for(int e : cut)
      {
        c.t[e] = grid[rest % grid.size()];
        rest /= grid.size();
      }
      const std::vector<double> neighbour_t = {grid[index % 5], grid[(index / 5 + 2) % 5], grid[(index + 4) % 5]};
      checker.on_sample_grid = true;
      for(const std::array<int, 4>& ids : distinct_id_orders(c))
      {
        c.ids = ids;
        checker.check(c, neighbour_t);
      }
    }
    // random positions and a random id order
    for(int r = 0; r < 150; ++r)
    {
      c.t.fill(-1);
      for(int e : cut)
        c.t[e] = uniform(rng);
      c.ids = {0, 1, 2, 3};
      std::shuffle(c.ids.begin(), c.ids.end(), rng);
      const std::vector<double> neighbour_t = {uniform(rng), uniform(rng), uniform(rng)};
      checker.on_sample_grid = false;
      checker.check(c, neighbour_t);
    }
    // extreme positions: all at lambda or 1 - lambda, mixed
    for(unsigned mask = 0; mask < (1u << cut.size()); ++mask)
    {
      c.t.fill(-1);
      for(std::size_t i = 0; i < cut.size(); ++i)
        c.t[cut[i]] = ((mask >> i) & 1u) ? grid.back() : grid.front();
      checker.on_sample_grid = true;
      for(const std::array<int, 4>& ids : distinct_id_orders(c))
      {
        c.ids = ids;
        checker.check(c, {grid.front(), grid.back(), grid[2]});
      }
    }
  }
}

TEST(BCC_stencils, regular_class_decompositions_are_valid_conforming_and_certified)
{
  Stored_run run;
  std::string error;
  const bool have_certificate = read_certificate(run, error);
  const std::vector<Stored_case>& cases = run.cases;
  bool all_certified = false;
  const std::map<std::string, Bound> bounds = have_certificate ? certificate_bounds(cases, all_certified)
                                                               : std::map<std::string, Bound>();
  Checker checker;
  checker.class_name = "regular";
  run_class(I::Lattice_tet_class::REGULAR, have_certificate ? &bounds : nullptr, checker);
  EXPECT_EQ(checker.failures, 0u);
  EXPECT_GT(checker.configurations, 5000u);
  EXPECT_EQ(checker.neighbour_checks, 12 * checker.configurations);
  std::cout << "regular: " << checker.configurations << " configurations, " << checker.neighbour_checks
            << " neighbour checks, min dihedral inside " << checker.min_inside_seen << ", both "
            << checker.min_both_seen << " (certificate " << (all_certified ? "certified" : "sampled - 0.05")
            << " bounds)\n";
  // The oracle part needs the stored certificate: its absence is a failure, not a skip.
  ASSERT_TRUE(have_certificate) << error;
  EXPECT_EQ(checker.oracle_checks, checker.configurations);
  EXPECT_GT(checker.grid_oracle_checks, 10000u);
}

TEST(BCC_stencils, box_boundary_class_decompositions_are_valid_and_conforming)
{
  // The lattice never cuts these (they lie in the margin cell), but the stencils are generic: check
  // them on this shape too.
  Checker checker;
  checker.class_name = "box_boundary";
  run_class(I::Lattice_tet_class::BOX_BOUNDARY, nullptr, checker);
  EXPECT_EQ(checker.failures, 0u);
  EXPECT_GT(checker.configurations, 5000u);
  EXPECT_GT(checker.min_both_seen, 0.);
}

TEST(BCC_stencils, steiner_vertex_only_with_a_cut_quad_in_the_table)
{
  std::size_t quads = 0, steiner_options = 0;
  for(int p = 0; p < 81; ++p)
  {
    const std::array<int, 4> s = S::pattern_signs(p);
    if(!S::is_cut_pattern(s))
      continue;
    const int plus = int(std::count(s.begin(), s.end(), 1)), minus = int(std::count(s.begin(), s.end(), -1));
    for(unsigned bits = 0; bits < 16; ++bits)
    {
      const S::Stencil& st = S::find_stencil(s, bits);
      EXPECT_EQ(st.cut_polygon_size == 4, plus == 2 && minus == 2) << signs_string(s);
      EXPECT_TRUE(st.cut_polygon_size == 3 || st.cut_polygon_size == 4) << signs_string(s);
      EXPECT_FALSE(st.options.empty()) << signs_string(s);
      quads += st.cut_polygon_size == 4;
      for(const S::Cut_option& o : st.options)
      {
        EXPECT_FALSE(o.inside_cones.empty() && o.outside_cones.empty()) << signs_string(s) << " bits " << bits;
        if(o.uses_steiner)
        {
          ++steiner_options;
          EXPECT_EQ(st.cut_polygon_size, 4) << signs_string(s) << " bits " << bits;
        }
        for(const auto* cones : {&o.inside_cones, &o.outside_cones})
          for(const S::Cone& cone : *cones)
          {
            bool has_10 = false;
            for(const S::Local_tet& T : cone)
              has_10 = has_10 || std::find(T.begin(), T.end(), S::steiner_vertex) != T.end();
            EXPECT_EQ(has_10, o.uses_steiner) << signs_string(s) << " bits " << bits;
          }
      }
    }
  }
  EXPECT_EQ(quads, 6u * 16u);          // the six 2+2 patterns
  EXPECT_EQ(steiner_options, 6u * 16u); // one Steiner option each
}

TEST(BCC_stencils, uncut_patterns_are_not_in_the_table)
{
  int uncut = 0;
  for(int p = 0; p < 81; ++p)
  {
    const std::array<int, 4> s = S::pattern_signs(p);
    EXPECT_EQ(S::pattern_index(s), p);
    const bool has_plus = std::count(s.begin(), s.end(), 1) > 0, has_minus = std::count(s.begin(), s.end(), -1) > 0;
    EXPECT_EQ(S::is_cut_pattern(s), has_plus && has_minus) << signs_string(s);
    if(S::is_cut_pattern(s))
      continue;
    ++uncut;
    for(unsigned bits = 0; bits < 16; ++bits)
    {
      const S::Stencil& st = S::find_stencil(s, bits);
      EXPECT_TRUE(st.options.empty()) << signs_string(s);
      EXPECT_EQ(st.cut_polygon_size, 0) << signs_string(s);
    }
  }
  EXPECT_EQ(uncut, 31);
  EXPECT_EQ(S::stencil_table().size(), 81u * 16u);
}

// The stored certificate's rows for uncut patterns are the lattice tetrahedra themselves.
TEST(BCC_stencils, certificate_rows_of_uncut_patterns_match_the_lattice_shapes)
{
  Stored_run run;
  std::string error;
  ASSERT_TRUE(read_certificate(run, error)) << error;
  const std::vector<Stored_case>& cases = run.cases;
  std::size_t uncut_rows = 0;
  for(const Stored_case& c : cases)
  {
    ASSERT_EQ(c.signs.size(), 4u);
    std::array<int, 4> s;
    for(int i = 0; i < 4; ++i)
      s[i] = c.signs[i] == '+' ? 1 : (c.signs[i] == '-' ? -1 : 0);
    if(S::is_cut_pattern(s))
    {
      EXPECT_EQ(c.tet_class, "regular") << "only regular tetrahedra can be cut: " << c.signs;
      continue;
    }
    ASSERT_TRUE(c.tet_class == "regular" || c.tet_class == "box_boundary") << c.tet_class;
    const auto shape = I::lattice_tet_class_shape(c.tet_class == "regular" ? I::Lattice_tet_class::REGULAR
                                                                           : I::Lattice_tet_class::BOX_BOUNDARY);
    const double a = I::min_dihedral_angle_deg(shape[0], shape[1], shape[2], shape[3]);
    EXPECT_NEAR(c.min_inside, a, 1e-5) << c.tet_class << " " << c.signs;
    EXPECT_NEAR(c.min_both, a, 1e-5) << c.tet_class << " " << c.signs;
    ++uncut_rows;
  }
  EXPECT_EQ(uncut_rows, 62u); // 31 uncut patterns for each class
}

// ---- the exact comparisons of cut positions (predicates.h) -------------------------------------------------------

// t = a / (a + b) from `from_inside`'s end, in rationals, by CGAL's determinant rather than predicates.h's expansion.
CGAL::Exact_rational exact_position(const I::Crossing_parameter& c, const bool from_inside)
{
  using Q = CGAL::Exact_rational;
  const auto det = [&](const Coord3& x) -> Q {
    const auto d = [&](int i, int k) -> Q { return Q(c.plane[i][k]) - Q(c.plane[0][k]); };
    const auto e = [&](int k) -> Q { return Q(x[k]) - Q(c.plane[0][k]); };
    return CGAL::abs(CGAL::determinant(d(1, 0), d(1, 1), d(1, 2), d(2, 0), d(2, 1), d(2, 2), e(0), e(1), e(2)));
  };
  const Q a = det(c.p), b = det(c.q);
  return (from_inside ? a : b) / (a + b);
}

// Crossings of edges from p to points of the plane z = 1 with a plane z = h given by three points of unrelated
// coordinates: every such edge is cut at exactly h from p, which the interval filter cannot see (the compared
// difference is 0), so the exact fallback decides.
I::Crossing_parameter level_crossing(const Coord3& q, const double h, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.7, 2.3);
  return I::Crossing_parameter({0.1, -0.3, 0.}, q, {Coord3{u(rng), u(rng), h}, Coord3{u(rng), u(rng), h},
                                                     Coord3{u(rng), u(rng), h}});
}

TEST(BCC_predicates, cut_position_comparisons_are_exact_on_ties_and_near_ties)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1., 1.);
  std::size_t ties = 0;
  for(int k = 0; k < 500; ++k)
  {
    const double h = (k % 5 == 0) ? 0.2 : std::uniform_real_distribution<double>(0.05, 0.95)(rng);
    const I::Crossing_parameter c1 = level_crossing({u(rng), u(rng), 1.}, h, rng);
    // the same plane for a tie, a plane one ulp higher or lower for a near tie
    const double h2 = (k % 3 == 0) ? h : (k % 3 == 1 ? std::nextafter(h, 1.) : std::nextafter(h, 0.));
    const I::Crossing_parameter c2 = level_crossing({u(rng), u(rng), 1.}, h2, rng);
    for(const bool from1 : {true, false})
      for(const bool from2 : {true, false})
      {
        const CGAL::Comparison_result expected = CGAL::compare(exact_position(c1, from1), exact_position(c2, from2));
        ASSERT_EQ(I::compare_positions(c1, from1, c2, from2), expected) << k << " " << from1 << from2;
        ties += (expected == CGAL::EQUAL);
      }
    // c1 at lambda = 0.2 exactly is a tie, c2 one ulp off a near tie
    for(const I::Crossing_parameter* c : {&c1, &c2})
      for(const bool from : {true, false})
        ASSERT_EQ(I::compare_position_to_lambda(*c, from, 0.2), CGAL::compare(exact_position(*c, from),
                                                                              CGAL::Exact_rational(0.2)))
          << k << " " << from;
  }
  EXPECT_GT(ties, 300u); // the exact fallback was exercised
}

} // namespace
