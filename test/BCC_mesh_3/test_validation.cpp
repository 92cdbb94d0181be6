// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

// Tests of stage 7 (build_c3t3), of the validation checks and of the quality module, on soups built
// by hand: decompositions of a cube and Kuhn (Freudenthal) grids of 6 tetrahedra per cube.

#include <CGAL/BCC_mesh_3/Default_c3t3.h>
#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/build_c3t3.h>
#include <CGAL/BCC_mesh_3/internal/validation.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>

#include "test_soups.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::BCC_mesh_3::Tetrahedron_soup<Point> Soup;
typedef CGAL::BCC_mesh_3::Default_c3t3<K> C3t3;
typedef C3t3::Triangulation Tr;
// the same complex with integral surface patch indices
typedef CGAL::Mesh_complex_3_in_triangulation_3<
  CGAL::Mesh_triangulation_3<CGAL::Labeled_mesh_domain_3<K, int, int> >::type> C3t3_int_patches;

using CGAL::BCC_mesh_3::internal::build_c3t3;
using CGAL::BCC_mesh_3::internal::is_valid_c3t3;
using CGAL::BCC_mesh_3::internal::is_valid_tetrahedron_soup;
using test_soups::kuhn_grid;


// 4x4x4 cubes, labelled 1 inside the sphere of radius 1.5 around the center, `outside` elsewhere
Soup sphere_grid(const int outside)
{
  return kuhn_grid(4, [outside](double x, double y, double z) {
    return ((x - 2) * (x - 2) + (y - 2) * (y - 2) + (z - 2) * (z - 2) < 1.5 * 1.5) ? 1 : outside;
  });
}

// Brute force: the triangles between two tetrahedra with different labels, or on the hull of a
// tetrahedron with a nonzero label.
std::size_t count_label_boundary_triangles(const Soup& s)
{
  std::map<std::array<std::size_t, 3>, std::vector<int> > faces;
  for(std::size_t t = 0; t < s.tetrahedra.size(); ++t)
    for(int k = 0; k < 4; ++k)
    {
      std::array<std::size_t, 3> f;
      int n = 0;
      for(int j = 0; j < 4; ++j)
        if(j != k)
          f[n++] = s.tetrahedra[t][j];
      std::sort(f.begin(), f.end());
      faces[f].push_back(s.subdomain_indices[t]);
    }
  std::size_t count = 0;
  for(const auto& f : faces)
    count += (f.second.size() == 1) ? (f.second[0] != 0) : (f.second[0] != f.second[1]);
  return count;
}

std::size_t count_label(const Soup& s, const int label)
{
  return std::size_t(std::count(s.subdomain_indices.begin(), s.subdomain_indices.end(), label));
}

Soup corner_tetrahedron()
{
  Soup s;
  s.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)};
  s.tetrahedra = {{0, 1, 2, 3}};
  s.subdomain_indices = {1};
  return s;
}

// The 5-tetrahedron split of the unit cube: the regular tetrahedron on the even corners, and four
// corner tetrahedra. Corner c of the cube is (c & 1, (c >> 1) & 1, (c >> 2) & 1).
Soup five_tet_cube()
{
  Soup s;
  for(int c = 0; c < 8; ++c)
    s.points.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
  const std::array<Soup::Tetrahedron, 5> tets = {{{0, 3, 5, 6}, {1, 0, 3, 5}, {2, 0, 6, 3}, {4, 0, 5, 6}, {7, 3, 6, 5}}};
  for(Soup::Tetrahedron T : tets)
  {
    if(CGAL::orientation(s.points[T[0]], s.points[T[1]], s.points[T[2]], s.points[T[3]]) != CGAL::POSITIVE)
      std::swap(T[2], T[3]);
    s.tetrahedra.push_back(T);
    s.subdomain_indices.push_back(0);
  }
  s.subdomain_indices[0] = 1; // the central tetrahedron
  return s;
}

template <class C>
void expect_valid_build(const Soup& soup, C& c3t3, const std::size_t cells_in_complex)
{
  std::string why;
  EXPECT_TRUE(is_valid_tetrahedron_soup(soup, &why)) << why;
  ASSERT_TRUE(build_c3t3(soup, c3t3));
  EXPECT_TRUE(is_valid_c3t3(c3t3, &why)) << why;
  EXPECT_EQ(c3t3.triangulation().number_of_finite_cells(), soup.tetrahedra.size());
  EXPECT_EQ(c3t3.number_of_cells_in_complex(), cells_in_complex);
  EXPECT_EQ(c3t3.number_of_facets_in_complex(), count_label_boundary_triangles(soup));
}

// Vertices on a facet of the complex have dimension 2, the others 3.
template <class C>
void expect_vertex_dimensions(const C& c3t3)
{
  const auto& tr = c3t3.triangulation();
  std::set<typename C::Vertex_handle> on_surface;
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f)
    for(int i = 1; i < 4; ++i)
      on_surface.insert(f->first->vertex((f->second + i) & 3));
  for(auto v : tr.finite_vertex_handles())
    EXPECT_EQ(v->in_dimension(), on_surface.count(v) ? 2 : 3);
}

// --- build_c3t3 and is_valid_c3t3 on valid soups -----------------------------------------------

// four corners uniform in [-1, 1]^3, any orientation
std::array<CGAL::BCC_mesh_3::internal::Coord3, 4> random_tetrahedron(std::mt19937_64& random)
{
  std::uniform_real_distribution<double> unit(-1, 1);
  std::array<CGAL::BCC_mesh_3::internal::Coord3, 4> t;
  for(auto& p : t)
    p = {unit(random), unit(random), unit(random)};
  return t;
}

// min_dihedral_angle_deg skips atan2 for edges whose cosine rules them out, and the capped version (the
// smoothing's) whole tetrahedra; they must still return the minimum of the six angles, or that capped, bit for
// bit (stencil choices, the certificate and the smoothing's acceptance compare these numbers).
TEST(DihedralAngles, MinimumIsTheSmallestOfTheSixToTheBit)
{
  namespace I = CGAL::BCC_mesh_3::internal;
  std::mt19937_64 random(20261212);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<std::array<I::Coord3, 4> > tets = {
    {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},                             // corner of a cube
    {{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}},                        // regular: six equal angles
    {{{0, 0, 0}, {2, 0, 0}, {1, 1, 1}, {1, -1, 1}}},                             // BCC lattice tet
    {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 1e-9}}},                      // sliver
    {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}};                            // inverted
  for(int i = 0; i < 20000; ++i)
  {
    std::array<I::Coord3, 4> t = random_tetrahedron(random);
    if(i % 4 == 1) // near-flat: the fourth corner close to the plane of the others
      for(int k = 0; k < 3; ++k)
        t[3][k] = (t[0][k] + t[1][k] + t[2][k]) / 3 + 1e-7 * unit(random);
    if(i % 4 == 2) // scaled and offset as in the invariance test
      for(auto& p : t)
        for(double& c : p)
          c = c * 1e-6 + 1e6;
    tets.push_back(t);
  }
  std::size_t valid = 0;
  for(const auto& t : tets)
  {
    const std::array<double, 6> a = I::dihedral_angles_deg(t[0], t[1], t[2], t[3]);
    const double m = I::min_dihedral_angle_deg(t[0], t[1], t[2], t[3]);
    ASSERT_EQ(m, *std::min_element(a.begin(), a.end())) << t[0][0] << " " << t[3][2];
    valid += m > 0;
    // capped at the angle itself, at values around it and at far ones: min(angle, cap) to the bit
    for(const double cap : {m, std::nextafter(m, 0.), std::nextafter(m, 180.), m + 1e-9, m - 1e-9, m * 1.5, m / 2, 180.})
    {
      const double capped = I::min_dihedral_angle_deg_capped(t[0], t[1], t[2], t[3], cap, std::cos(cap * CGAL_PI / 180));
      ASSERT_EQ(capped, (std::min)(m, cap)) << "cap " << cap << " angle " << m;
    }
  }
  EXPECT_GT(valid, tets.size() / 3);
}

// The smoothing's projected steps follow these gradients: each must match central differences of the angle, for
// every edge and every corner, on random tetrahedra with room for the differences (volume and angles not too small).
TEST(DihedralAngles, GradientMatchesCentralDifferences)
{
  namespace I = CGAL::BCC_mesh_3::internal;
  std::mt19937_64 random(20261213);
  std::size_t checked = 0;
  for(int n = 0; n < 2000; ++n)
  {
    const std::array<I::Coord3, 4> p = random_tetrahedron(random);
    const I::Tet_normals<double> t = I::tet_normals<double>(p[0], p[1], p[2], p[3]);
    const std::array<double, 6> a = I::dihedral_angles_deg(p[0], p[1], p[2], p[3]);
    if(!(t.six_volume > 0.05) || *std::min_element(a.begin(), a.end()) < 5) // differences need room to be accurate
      continue;
    const double h = 1e-6;
    for(int e = 0; e < 6; ++e)
      for(int corner = 0; corner < 4; ++corner)
      {
        const I::Coord3 g = I::edge_dihedral_angle_gradient_deg(p, t, e, corner);
        for(std::size_t i = 0; i < 3; ++i)
        {
          std::array<I::Coord3, 4> plus = p, minus = p;
          plus[std::size_t(corner)][i] += h;
          minus[std::size_t(corner)][i] -= h;
          const double difference = (I::dihedral_angles_deg(plus[0], plus[1], plus[2], plus[3])[std::size_t(e)] -
                                     I::dihedral_angles_deg(minus[0], minus[1], minus[2], minus[3])[std::size_t(e)]) /
                                    (2 * h);
          ASSERT_NEAR(g[i], difference, 1e-4 * (1 + std::abs(difference))) << "edge " << e << " corner " << corner;
        }
      }
    ++checked;
  }
  EXPECT_GT(checked, 100u);
  // a regular tetrahedron: moving a corner off an edge along the outward normal of their face opens the angle at
  // the rate 1 / height of that corner in the face, in radians
  const std::array<I::Coord3, 4> r = {{{1, 1, 1}, {-1, 1, -1}, {1, -1, -1}, {-1, -1, 1}}};
  const I::Tet_normals<double> t = I::tet_normals<double>(r[0], r[1], r[2], r[3]);
  ASSERT_GT(t.six_volume, 0);
  const I::Coord3 g = I::edge_dihedral_angle_gradient_deg(r, t, 0, 2); // edge 01, corner 2 (face 012)
  const double height = std::sqrt(8.) * std::sqrt(3.) / 2;            // edge sqrt(8)
  EXPECT_NEAR(std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]), 180 / CGAL_PI / height, 1e-9);
  EXPECT_GT(g[0] * (r[2][0] - r[3][0]) + g[1] * (r[2][1] - r[3][1]) + g[2] * (r[2][2] - r[3][2]), 0);
}

// for_each_dihedral_angle_up_to must report exactly the edges whose angle (as measured) is at most the limit.
TEST(DihedralAngles, AnglesUpToALimitAreExactlyThoseAtMostIt)
{
  namespace I = CGAL::BCC_mesh_3::internal;
  std::mt19937_64 random(20261214);
  std::size_t reported = 0;
  for(int n = 0; n < 5000; ++n)
  {
    const std::array<I::Coord3, 4> p = random_tetrahedron(random);
    const I::Tet_normals<double> t = I::tet_normals<double>(p[0], p[1], p[2], p[3]);
    if(!(t.six_volume > 0))
      continue;
    const std::array<double, 6> a = I::dihedral_angles_deg(p[0], p[1], p[2], p[3]);
    for(const double limit : {a[std::size_t(n % 6)], std::nextafter(a[std::size_t(n % 6)], 0.), 45., 90., 180.})
    {
      std::array<bool, 6> seen{};
      I::for_each_dihedral_angle_up_to(t, limit, std::cos(limit * CGAL_PI / 180), [&](const int e, const double angle) {
        seen[std::size_t(e)] = true;
        EXPECT_EQ(angle, a[std::size_t(e)]);
        ++reported;
      });
      for(std::size_t e = 0; e < 6; ++e)
        ASSERT_EQ(seen[e], a[e] <= limit) << "edge " << e << " angle " << a[e] << " limit " << limit;
    }
  }
  EXPECT_GT(reported, 10000u);
}

// The angle-bound test in exact rationals on the given doubles: every dihedral angle larger than the angle whose
// squared cosine is `cos_sq` (the filter's inequality, with no rounding anywhere).
bool exactly_above_angle(const std::array<CGAL::BCC_mesh_3::internal::Coord3, 4>& p, const double cos_sq)
{
  namespace I = CGAL::BCC_mesh_3::internal;
  using Q = CGAL::Exact_rational;
  using V = std::array<Q, 3>;
  const auto sub = [&](const std::size_t a, const std::size_t b) {
    V d;
    for(std::size_t k = 0; k < 3; ++k)
      d[k] = Q(p[a][k]) - Q(p[b][k]);
    return d;
  };
  const auto cross = [](const V& a, const V& b) {
    V c;
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
    return c;
  };
  const auto dot = [](const V& a, const V& b) {
    Q d = a[0] * b[0];
    d += a[1] * b[1];
    d += a[2] * b[2];
    return d;
  };
  const V e01 = sub(1, 0), e02 = sub(2, 0), e03 = sub(3, 0), e12 = sub(2, 1), e13 = sub(3, 1);
  const std::array<V, 4> n = {cross(e12, e13), cross(e02, e03), cross(e01, e03), cross(e01, e02)};
  if(!(dot(n[3], e03) > 0))
    return false;
  for(int e = 0; e < 6; ++e)
  {
    const int k = I::tet_edge_faces[e][0], l = I::tet_edge_faces[e][1];
    const V& nk = n[std::size_t(k)];
    const V& nl = n[std::size_t(l)];
    const Q lhs = -(I::face_normal_sign[k] * I::face_normal_sign[l]) * dot(nk, nl);
    if(lhs > 0 && !(lhs * lhs < Q(cos_sq) * dot(nk, nk) * dot(nl, nl)))
      return false;
  }
  return true;
}

// The double filter in front of the angle bound's interval test must never accept a tetrahedron that exact
// arithmetic rejects, near ties included (bounds from a relative 1e-6 to one ulp on either side of each tetrahedron's
// own smallest angle; the needles' errors reach past the filter's bound when that bound is 0), and must decide the clear
// cases, or it would only move the cost.
TEST(DihedralAngles, AngleBoundFilterNeverAcceptsWhatExactArithmeticRejects)
{
  namespace I = CGAL::BCC_mesh_3::internal;
  std::mt19937_64 random(20261219);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::size_t near_ties = 0, left_to_the_intervals = 0, clear = 0, clear_decided = 0;
  for(int i = 0; i < 4000; ++i)
  {
    std::array<I::Coord3, 4> t = random_tetrahedron(random);
    if(i % 4 == 1) // near-flat
      for(int k = 0; k < 3; ++k)
        t[3][k] = (t[0][k] + t[1][k] + t[2][k]) / 3 + 1e-7 * unit(random);
    if(i % 4 == 2) // a needle: corners 2 and 3 near the line of corners 0 and 1, so that the faces at edge 01 are
                   // tiny and their normals carry large relative rounding errors
      for(int k = 0; k < 3; ++k)
      {
        t[2][k] = t[0][k] + 0.3 * (t[1][k] - t[0][k]) + 1e-6 * unit(random);
        t[3][k] = t[0][k] + 0.7 * (t[1][k] - t[0][k]) + 1e-6 * unit(random);
      }
    if(i % 4 == 3) // scaled and offset
      for(auto& p : t)
        for(double& c : p)
          c = c * 1e-6 + 1e6;
    const double m = I::min_dihedral_angle_deg(t[0], t[1], t[2], t[3]);
    const double own = std::cos(m * CGAL_PI / 180) * std::cos(m * CGAL_PI / 180);
    // around the tie at the tetrahedron's own smallest angle, from far to one ulp, on both sides
    std::vector<double> near = {own, std::nextafter(own, 0.), std::nextafter(own, 2.)};
    for(double offset = 1e-6; offset > 1e-16; offset /= 10)
    {
      near.push_back(own * (1 + offset));
      near.push_back(own * (1 - offset));
    }
    for(const double cos_sq : near)
    {
      const bool accepted = I::certainly_above_angle_by_error_bound(t[0], t[1], t[2], t[3], cos_sq);
      const bool exact = exactly_above_angle(t, cos_sq);
      ASSERT_FALSE(accepted && !exact) << "tetrahedron " << i << ", squared cosine " << cos_sq;
      ++near_ties;
      left_to_the_intervals += exact && !accepted;
    }
    // the random and the scaled ones clearly above a 5.72-degree bound: the filter must decide (slivers and needles,
    // whose tiny faces' normals have large relative errors, may go to the intervals)
    if((i % 4 == 0 || i % 4 == 3) && m > 5.72 * 1.01)
    {
      const double c = std::cos(5.72 * CGAL_PI / 180);
      ++clear;
      clear_decided += I::certainly_above_angle_by_error_bound(t[0], t[1], t[2], t[3], c * c);
    }
  }
  EXPECT_GT(left_to_the_intervals, near_ties / 10) << "the near ties did not reach the filter's limit";
  ASSERT_GT(clear, 500u);
  EXPECT_GE(double(clear_decided), 0.99 * double(clear));
}

// The smoothing takes a tetrahedron's orientation from the six-fold volume its angles are computed with when the
// rounding error bound decides it. That must never certify a tetrahedron that the exact predicate finds flat or
// inverted: corners within 1e-12 to 1e-17 of the plane of the others (on either side, or exactly on it) put the
// rounded volume's sign at stake. It must also decide the clear cases, or it would only move the cost.
TEST(DihedralAngles, VolumeFilterNeverCertifiesWhatTheExactOrientationRejects)
{
  namespace I = CGAL::BCC_mesh_3::internal;
  std::mt19937_64 random(20261222);
  std::uniform_real_distribution<double> unit(-1, 1);
  const auto point = [](const I::Coord3& c) { return Point(c[0], c[1], c[2]); };
  std::size_t rounded_positive_but_not = 0, clear = 0, clear_decided = 0;
  for(int i = 0; i < 8000; ++i)
  {
    std::array<I::Coord3, 4> t = random_tetrahedron(random);
    const bool near_flat = i % 2 == 1;
    if(near_flat) // the fourth corner on the segment between two points of the other corners' plane, off it by e
    {
      const double a = unit(random), b = unit(random), e = std::pow(10., -12 - i % 6) * unit(random);
      for(int k = 0; k < 3; ++k)
        t[3][k] = t[0][k] + a * (t[1][k] - t[0][k]) + b * (t[2][k] - t[0][k]) + (i % 10 == 1 ? 0. : e);
    }
    if(i % 4 >= 2) // scaled and offset
      for(auto& p : t)
        for(double& c : p)
          c = c * 1e-6 + 1e6;
    const I::Tet_normals<double> normals = I::tet_normals<double>(t[0], t[1], t[2], t[3]);
    const bool certified = I::certainly_positive_volume(normals, I::extent_for_error_bounds(t[0], t[1], t[2], t[3]));
    const bool positive = K().orientation_3_object()(point(t[0]), point(t[1]), point(t[2]), point(t[3])) ==
                          CGAL::POSITIVE;
    ASSERT_FALSE(certified && !positive) << "tetrahedron " << i;
    rounded_positive_but_not += normals.six_volume > 0 && !positive;
    if(!near_flat && positive)
    {
      ++clear;
      clear_decided += certified;
    }
  }
  EXPECT_GT(rounded_positive_but_not, 20u) << "no rounded volume was positive for a tetrahedron that is not";
  ASSERT_GT(clear, 1000u);
  EXPECT_GE(double(clear_decided), 0.99 * double(clear));
}

TEST(BuildC3t3, KuhnCubeOneTetrahedronLabelled)
{
  Soup soup = kuhn_grid(1, [](double, double, double) { return 0; });
  ASSERT_EQ(soup.tetrahedra.size(), 6u);
  soup.subdomain_indices[2] = 1;
  C3t3 c3t3;
  expect_valid_build(soup, c3t3, 1);
  EXPECT_EQ(c3t3.number_of_facets_in_complex(), 4u);
  EXPECT_EQ(c3t3.triangulation().number_of_vertices(), 8u);
  // 6 finite cells + one infinite cell per hull triangle (2 per cube face)
  EXPECT_EQ(c3t3.triangulation().number_of_cells(), 6u + 12u);
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f)
    EXPECT_EQ(c3t3.surface_patch_index(*f), std::make_pair(0, 1));
  expect_vertex_dimensions(c3t3);
}

TEST(BuildC3t3, FiveTetrahedronCube)
{
  const Soup soup = five_tet_cube();
  C3t3 c3t3;
  expect_valid_build(soup, c3t3, 1);
  EXPECT_EQ(c3t3.number_of_facets_in_complex(), 4u);
  expect_vertex_dimensions(c3t3);
  EXPECT_NEAR(CGAL::BCC_mesh_3::volume(c3t3, 1), 1. / 3., 1e-15);
  EXPECT_NEAR(CGAL::BCC_mesh_3::volume(c3t3, 0), 2. / 3., 1e-15);
}

TEST(BuildC3t3, SphereInGridRestUnlabelled)
{
  const Soup soup = sphere_grid(0);
  ASSERT_EQ(soup.tetrahedra.size(), 384u);
  const std::size_t inside = count_label(soup, 1);
  ASSERT_GT(inside, 0u);
  ASSERT_LT(inside, soup.tetrahedra.size());
  C3t3 c3t3;
  expect_valid_build(soup, c3t3, inside);
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f)
    EXPECT_EQ(c3t3.surface_patch_index(*f), std::make_pair(0, 1));
  expect_vertex_dimensions(c3t3);
  EXPECT_NEAR(CGAL::BCC_mesh_3::volume(c3t3, 1), CGAL::BCC_mesh_3::volume(soup, 1), 1e-12);
  EXPECT_NEAR(CGAL::BCC_mesh_3::volume(soup, 1), double(inside) / 6., 1e-12);
}

TEST(BuildC3t3, SphereInGridRestOutside)
{
  const Soup soup = sphere_grid(2);
  const std::size_t inside = count_label(soup, 1);
  C3t3 c3t3;
  expect_valid_build(soup, c3t3, soup.tetrahedra.size());
  std::size_t interface = 0, hull = 0;
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f)
  {
    const std::pair<int, int> p = c3t3.surface_patch_index(*f);
    interface += (p == std::make_pair(1, 2));
    hull += (p == std::make_pair(0, 2));
  }
  EXPECT_EQ(hull, 6u * 4u * 4u * 2u);
  EXPECT_EQ(interface + hull, c3t3.number_of_facets_in_complex());
  EXPECT_EQ(interface, count_label_boundary_triangles(sphere_grid(0)));
  expect_vertex_dimensions(c3t3);
  EXPECT_EQ(std::size_t(std::distance(c3t3.cells_in_complex_begin(1), c3t3.cells_in_complex_end())), inside);
  EXPECT_NEAR(CGAL::BCC_mesh_3::volume(c3t3, 1) + CGAL::BCC_mesh_3::volume(c3t3, 2), 64., 1e-12);
}

TEST(BuildC3t3, IntegralSurfacePatchIndices)
{
  const Soup soup = sphere_grid(2);
  C3t3_int_patches c3t3;
  expect_valid_build(soup, c3t3, soup.tetrahedra.size());
  std::size_t ones = 0, twos = 0;
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f)
  {
    const int p = c3t3.surface_patch_index(*f);
    ones += (p == 1);
    twos += (p == 2);
  }
  EXPECT_EQ(twos, 6u * 4u * 4u * 2u);
  EXPECT_EQ(ones, count_label_boundary_triangles(sphere_grid(0)));
  EXPECT_EQ(ones + twos, c3t3.number_of_facets_in_complex());
}

TEST(BuildC3t3, IntegralPatchIndicesRejectOtherLabels)
{
  Soup soup = sphere_grid(2);
  soup.subdomain_indices[0] = 3;
  C3t3_int_patches c3t3;
  EXPECT_FALSE(build_c3t3(soup, c3t3));
  EXPECT_EQ(c3t3.triangulation().number_of_vertices(), 0u);
  C3t3 pair_c3t3; // std::pair patches accept any label
  EXPECT_TRUE(build_c3t3(soup, pair_c3t3));
}

TEST(BuildC3t3, RebuildIntoUsedComplex)
{
  C3t3 c3t3;
  ASSERT_TRUE(build_c3t3(sphere_grid(2), c3t3));
  expect_valid_build(five_tet_cube(), c3t3, 1);
}

TEST(IsValidC3t3, DetectsMissingComplexFacet)
{
  const Soup soup = sphere_grid(0);
  C3t3 c3t3;
  ASSERT_TRUE(build_c3t3(soup, c3t3));
  c3t3.remove_from_complex(*c3t3.facets_in_complex_begin());
  std::string why;
  EXPECT_FALSE(is_valid_c3t3(c3t3, &why));
  EXPECT_NE(why.find("not in the complex"), std::string::npos) << why;
}

// --- negative cases ------------------------------------------------------------------------------

// Each defective soup must be rejected by the validator with the expected reason, and by build_c3t3
// (which leaves the complex empty) without crashing.
void expect_invalid(const Soup& soup, const std::string& reason, const bool build_detects = true)
{
  std::string why;
  EXPECT_FALSE(is_valid_tetrahedron_soup(soup, &why));
  EXPECT_NE(why.find(reason), std::string::npos) << "reason given: " << why;
  if(build_detects)
  {
    C3t3 c3t3;
    EXPECT_FALSE(build_c3t3(soup, c3t3));
    EXPECT_EQ(c3t3.triangulation().number_of_vertices(), 0u);
    EXPECT_EQ(c3t3.number_of_cells_in_complex(), 0u);
  }
}

TEST(InvalidSoup, ValidGridIsAccepted)
{
  std::string why;
  EXPECT_TRUE(is_valid_tetrahedron_soup(sphere_grid(2), &why)) << why;
  EXPECT_TRUE(is_valid_tetrahedron_soup(sphere_grid(0), &why)) << why;
  EXPECT_TRUE(is_valid_tetrahedron_soup(five_tet_cube(), &why)) << why;
  EXPECT_TRUE(why.empty());
}

TEST(InvalidSoup, InvertedTetrahedron)
{
  Soup soup = sphere_grid(2);
  std::swap(soup.tetrahedra[100][0], soup.tetrahedra[100][1]);
  expect_invalid(soup, "tetrahedron 100 is negatively oriented");
}

TEST(InvalidSoup, FlatTetrahedron)
{
  Soup soup = five_tet_cube();
  soup.points.emplace_back(0.5, 0.5, 0); // on the bottom face, in the plane of corners 0, 1, 2
  soup.tetrahedra.push_back({0, 1, 2, CGAL::BCC_mesh_3::Soup_index(soup.points.size() - 1)});
  soup.subdomain_indices.push_back(0);
  expect_invalid(soup, "is flat");
}

// Face_matching's pairs and first tetrahedra against a map from sorted vertex triples to faces: on a grid with its
// point indices shuffled (the faces filed under a vertex come in any order) and on a fan of 48 tetrahedra around
// one vertex (144 faces filed under it, more than the pairing's smallest hash table holds).
void expect_matching_as_by_triples(const Soup& soup)
{
  namespace I = CGAL::BCC_mesh_3::internal;
  I::Face_matching matching;
  std::size_t bad_tet;
  ASSERT_EQ(matching.run(soup.points.size(), soup.tetrahedra, bad_tet), I::Face_matching_error::NONE);
  std::map<std::array<std::size_t, 3>, std::vector<I::Face_id> > by_triple;
  std::vector<std::uint32_t> first(soup.points.size(), I::Face_matching::no_tetrahedron);
  for(std::size_t t = 0; t < soup.tetrahedra.size(); ++t)
    for(int k = 0; k < 4; ++k)
    {
      const Soup::Tetrahedron& T = soup.tetrahedra[t];
      first[T[std::size_t(k)]] = (std::min)(first[T[std::size_t(k)]], std::uint32_t(t));
      std::array<std::size_t, 3> key = {T[std::size_t(I::outward_face_vertices[k][0])],
                                        T[std::size_t(I::outward_face_vertices[k][1])],
                                        T[std::size_t(I::outward_face_vertices[k][2])]};
      std::sort(key.begin(), key.end());
      by_triple[key].push_back(I::Face_id(4 * t + std::size_t(k)));
    }
  std::size_t pairs = 0;
  for(const auto& entry : by_triple)
  {
    const std::vector<I::Face_id>& f = entry.second;
    ASSERT_LE(f.size(), 2u);
    if(f.size() == 1)
      EXPECT_EQ(matching.opposite[f[0]], I::no_face);
    else
    {
      EXPECT_EQ(matching.opposite[f[0]], f[1]);
      EXPECT_EQ(matching.opposite[f[1]], f[0]);
      ++pairs;
    }
  }
  EXPECT_GT(pairs, 0u);
  EXPECT_EQ(matching.first_tetrahedron, first);
}

TEST(FaceMatching, PairsTrianglesAsAMapOfTriplesDoes)
{
  const Soup grid = kuhn_grid(4, [](double, double, double) { return 1; });
  std::vector<CGAL::BCC_mesh_3::Soup_index> place(grid.points.size());
  std::iota(place.begin(), place.end(), 0);
  std::shuffle(place.begin(), place.end(), std::mt19937(7));
  Soup shuffled = grid;
  for(std::size_t v = 0; v < grid.points.size(); ++v)
    shuffled.points[place[v]] = grid.points[v];
  for(Soup::Tetrahedron& T : shuffled.tetrahedra)
    for(auto& v : T)
      v = place[v];
  expect_matching_as_by_triples(shuffled);

  Soup fan;
  const int ring = 24;
  fan.points.emplace_back(0, 0, 0);
  fan.points.emplace_back(0, 0, 1);
  fan.points.emplace_back(0, 0, -1);
  for(int i = 0; i < ring; ++i)
    fan.points.emplace_back(std::cos(2 * CGAL_PI * i / ring), std::sin(2 * CGAL_PI * i / ring), 0);
  for(int i = 0; i < ring; ++i)
    for(const CGAL::BCC_mesh_3::Soup_index apex : {1u, 2u})
    {
      Soup::Tetrahedron T = {0, apex, CGAL::BCC_mesh_3::Soup_index(3 + i), CGAL::BCC_mesh_3::Soup_index(3 + (i + 1) % ring)};
      if(CGAL::orientation(fan.points[T[0]], fan.points[T[1]], fan.points[T[2]], fan.points[T[3]]) != CGAL::POSITIVE)
        std::swap(T[2], T[3]);
      fan.tetrahedra.push_back(T);
      fan.subdomain_indices.push_back(1);
    }
  expect_matching_as_by_triples(fan);
}

TEST(InvalidSoup, DuplicatedTetrahedron)
{
  Soup soup = sphere_grid(2);
  soup.tetrahedra.push_back(soup.tetrahedra[57]);
  soup.subdomain_indices.push_back(soup.subdomain_indices[57]);
  expect_invalid(soup, "has the same vertices as another tetrahedron");
}

TEST(InvalidSoup, DuplicatedTetrahedronWithOtherVertexOrder)
{
  Soup soup = sphere_grid(2);
  Soup::Tetrahedron T = soup.tetrahedra[200];
  soup.tetrahedra.push_back({T[1], T[0], T[3], T[2]}); // an even permutation: still positive
  soup.subdomain_indices.push_back(2);
  expect_invalid(soup, "has the same vertices as another tetrahedron");
}

TEST(InvalidSoup, TriangleSharedByThreeTetrahedra)
{
  Soup soup = five_tet_cube();
  // an inner face of the central tetrahedron, shared with a corner tetrahedron; a third tetrahedron
  // on it, with its apex at the center of the cube
  const Soup::Tetrahedron C = soup.tetrahedra[0];
  soup.points.emplace_back(0.5, 0.5, 0.5);
  Soup::Tetrahedron T = {C[1], C[2], C[3], CGAL::BCC_mesh_3::Soup_index(soup.points.size() - 1)};
  if(CGAL::orientation(soup.points[T[0]], soup.points[T[1]], soup.points[T[2]], soup.points[T[3]]) != CGAL::POSITIVE)
    std::swap(T[0], T[1]);
  soup.tetrahedra.push_back(T);
  soup.subdomain_indices.push_back(0);
  expect_invalid(soup, "is shared by three or more tetrahedra");
}

TEST(InvalidSoup, OverlappingTetrahedraOnOneSide)
{
  Soup soup = corner_tetrahedron();
  // a second tetrahedron on the same side of the face (1,2,3) as the first one
  soup.points.emplace_back(0.1, 0.1, 0.1);
  Soup::Tetrahedron T = {1, 2, 3, 4};
  if(CGAL::orientation(soup.points[1], soup.points[2], soup.points[3], soup.points[4]) != CGAL::POSITIVE)
    T = {2, 1, 3, 4};
  soup.tetrahedra.push_back(T);
  soup.subdomain_indices.push_back(0);
  expect_invalid(soup, "same side of a triangle");
}

TEST(InvalidSoup, IndexOutOfRange)
{
  Soup soup = sphere_grid(2);
  soup.tetrahedra[5][3] = CGAL::BCC_mesh_3::Soup_index(soup.points.size());
  expect_invalid(soup, "tetrahedron 5 has vertex index 125 >= 125 points");
}

TEST(InvalidSoup, RepeatedIndex)
{
  Soup soup = sphere_grid(2);
  soup.tetrahedra[7][2] = soup.tetrahedra[7][0];
  expect_invalid(soup, "tetrahedron 7 repeats vertex");
}

TEST(InvalidSoup, LabelOutOfRange)
{
  Soup soup = sphere_grid(2);
  soup.subdomain_indices[9] = 5;
  expect_invalid(soup, "tetrahedron 9 has subdomain index 5", false); // build_c3t3 accepts pair labels
}

TEST(InvalidSoup, HoleInTheFill)
{
  Soup soup = sphere_grid(2);
  // a tetrahedron of the cube (1,1,1), inside the grid
  const std::size_t t = 6 * (1 + 4 * (1 + 4 * 1)) + 3;
  soup.tetrahedra.erase(soup.tetrahedra.begin() + t);
  soup.subdomain_indices.erase(soup.subdomain_indices.begin() + t);
  expect_invalid(soup, "total volume");
}

TEST(InvalidSoup, MissingLabelsOrTetrahedra)
{
  Soup soup = sphere_grid(2);
  soup.subdomain_indices.pop_back();
  expect_invalid(soup, "subdomain indices for");
  expect_invalid(Soup(), "no tetrahedra");
}

TEST(InvalidSoup, OpenLabelBoundaryIsReported)
{
  // Not reachable from a valid fill (the boundary of a union of cells is always closed), so the check
  // is exercised directly: two triangles of one tetrahedron's boundary only.
  const Soup soup = corner_tetrahedron();
  std::vector<CGAL::BCC_mesh_3::internal::Face_id> opposite = {1, 0, CGAL::BCC_mesh_3::internal::no_face,
                                                               CGAL::BCC_mesh_3::internal::no_face};
  std::string why;
  EXPECT_FALSE(CGAL::BCC_mesh_3::internal::is_label_boundary_closed(soup.tetrahedra, soup.subdomain_indices,
                                                                    opposite, 1, &why));
  EXPECT_NE(why.find("is not closed"), std::string::npos) << why;
}

// --- quality ---------------------------------------------------------------------------------------

TEST(Quality, CornerTetrahedron)
{
  const Soup soup = corner_tetrahedron();
  const double acute = std::acos(1. / std::sqrt(3.)) * 180. / 3.14159265358979323846; // 54.7356...
  EXPECT_NEAR(acute, 54.7356103172, 1e-9);

  const CGAL::BCC_mesh_3::Quality_statistics q = CGAL::BCC_mesh_3::quality_statistics(soup);
  const CGAL::BCC_mesh_3::Dihedral_statistics& d = q.dihedral_angles;
  EXPECT_EQ(d.count, 1u);
  EXPECT_NEAR(d.min, acute, 1e-9);
  EXPECT_NEAR(d.max, 90., 1e-9);
  EXPECT_NEAR(d.mean, (3 * acute + 3 * 90.) / 6., 1e-9);
  EXPECT_EQ(d.histogram[54], 3u);
  EXPECT_EQ(d.histogram[89] + d.histogram[90], 3u);
  std::size_t total = 0;
  for(std::size_t h : d.histogram)
    total += h;
  EXPECT_EQ(total, 6u);

  // every vertex is on the boundary (all four faces are on the hull)
  EXPECT_EQ(q.boundary_dihedral_angles.count, 1u);
  EXPECT_NEAR(q.boundary_dihedral_angles.min, acute, 1e-9);

  // three right isosceles triangles and one equilateral one
  EXPECT_EQ(q.boundary_triangle_angles.count, 4u);
  EXPECT_NEAR(q.boundary_triangle_angles.min, 45., 1e-9);
  EXPECT_NEAR(q.boundary_triangle_angles.max, 90., 1e-9);
  EXPECT_NEAR(q.boundary_triangle_angles.mean, 60., 1e-9);
  EXPECT_EQ(q.boundary_triangle_angles.histogram[44] + q.boundary_triangle_angles.histogram[45], 6u);
  EXPECT_EQ(q.boundary_triangle_angles.histogram[59] + q.boundary_triangle_angles.histogram[60], 3u);

  EXPECT_EQ(q.radius_ratios.count, 1u);
  EXPECT_NEAR(q.radius_ratios.min, std::sqrt(3.) - 1., 1e-12);
  EXPECT_NEAR(q.radius_ratios.mean, std::sqrt(3.) - 1., 1e-12);
  EXPECT_NEAR(CGAL::BCC_mesh_3::volume(soup, 1), 1. / 6., 1e-15);
  EXPECT_EQ(CGAL::BCC_mesh_3::volume(soup, 0), 0.);

  const CGAL::BCC_mesh_3::Dihedral_statistics d2 = CGAL::BCC_mesh_3::dihedral_statistics(soup);
  EXPECT_EQ(d2.count, 1u);
  EXPECT_EQ(d2.min, d.min);
  EXPECT_EQ(d2.histogram, d.histogram);
}

TEST(Quality, RegularTetrahedronRadiusRatio)
{
  Soup soup;
  soup.points = {Point(1, 1, 1), Point(1, -1, -1), Point(-1, 1, -1), Point(-1, -1, 1)};
  Soup::Tetrahedron T = {0, 1, 2, 3};
  if(CGAL::orientation(soup.points[0], soup.points[1], soup.points[2], soup.points[3]) != CGAL::POSITIVE)
    T = {1, 0, 2, 3};
  soup.tetrahedra = {T};
  soup.subdomain_indices = {2};
  const CGAL::BCC_mesh_3::Quality_statistics q = CGAL::BCC_mesh_3::quality_statistics(soup);
  EXPECT_NEAR(q.radius_ratios.min, 1., 1e-12);
  EXPECT_NEAR(q.dihedral_angles.min, std::acos(1. / 3.) * 180. / 3.14159265358979323846, 1e-9); // 70.5288
  EXPECT_NEAR(q.dihedral_angles.max, q.dihedral_angles.min, 1e-9);
  EXPECT_NEAR(q.boundary_triangle_angles.min, 60., 1e-9);
  EXPECT_NEAR(CGAL::BCC_mesh_3::volume(soup, 2), 8. / 3., 1e-12);
}

TEST(Quality, SoupAndC3t3Agree)
{
  const Soup soup = sphere_grid(0);
  C3t3 c3t3;
  ASSERT_TRUE(build_c3t3(soup, c3t3));
  const CGAL::BCC_mesh_3::Quality_statistics a = CGAL::BCC_mesh_3::quality_statistics(soup);
  const CGAL::BCC_mesh_3::Quality_statistics b = CGAL::BCC_mesh_3::quality_statistics(c3t3);
  EXPECT_EQ(a.dihedral_angles.count, count_label(soup, 1));
  EXPECT_EQ(b.dihedral_angles.count, a.dihedral_angles.count);
  EXPECT_EQ(b.dihedral_angles.histogram, a.dihedral_angles.histogram);
  EXPECT_NEAR(b.dihedral_angles.mean, a.dihedral_angles.mean, 1e-9);
  // Kuhn tetrahedra: dihedral angles 45, 60 and 90 degrees only
  EXPECT_NEAR(a.dihedral_angles.min, 45., 1e-9);
  EXPECT_NEAR(a.dihedral_angles.max, 90., 1e-9);
  EXPECT_EQ(b.boundary_dihedral_angles.count, a.boundary_dihedral_angles.count);
  EXPECT_GT(a.boundary_dihedral_angles.count, 0u);
  EXPECT_LE(a.boundary_dihedral_angles.count, a.dihedral_angles.count);
  EXPECT_EQ(a.boundary_triangle_angles.count, count_label_boundary_triangles(soup));
  EXPECT_EQ(b.boundary_triangle_angles.count, a.boundary_triangle_angles.count);
  EXPECT_EQ(b.boundary_triangle_angles.histogram, a.boundary_triangle_angles.histogram);
  EXPECT_NEAR(b.radius_ratios.min, a.radius_ratios.min, 1e-12);
  EXPECT_NEAR(b.radius_ratios.mean, a.radius_ratios.mean, 1e-12);
  EXPECT_EQ(CGAL::BCC_mesh_3::dihedral_statistics(c3t3).histogram, a.dihedral_angles.histogram);
}

// A box [1,3]^2 x [1, 3 + dz] as a triangle mesh
CGAL::Surface_mesh<Point> box_mesh(const double dz)
{
  CGAL::Surface_mesh<Point> m;
  std::vector<CGAL::Surface_mesh<Point>::Vertex_index> v;
  for(int c = 0; c < 8; ++c)
    v.push_back(m.add_vertex(Point(1 + 2 * (c & 1), 1 + 2 * ((c >> 1) & 1), 1 + (2 + dz) * ((c >> 2) & 1))));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for(const auto& q : quads)
  {
    m.add_face(v[q[0]], v[q[1]], v[q[2]]);
    m.add_face(v[q[0]], v[q[2]], v[q[3]]);
  }
  return m;
}

TEST(Quality, HausdorffDistances)
{
  // the 2x2x2 block of cubes in the middle of a 4x4x4 grid: its surface is the box [1,3]^3
  const Soup soup = kuhn_grid(4, [](double x, double y, double z) {
    return (x > 1 && x < 3 && y > 1 && y < 3 && z > 1 && z < 3) ? 1 : 0;
  });
  const CGAL::Surface_mesh<Point> same = box_mesh(0), taller = box_mesh(0.2);
  ASSERT_TRUE(CGAL::is_closed(same));

  const CGAL::BCC_mesh_3::Hausdorff_distances h0 = CGAL::BCC_mesh_3::hausdorff_distances(soup, same, 20000, 1);
  EXPECT_NEAR(h0.input_bbox_diagonal, std::sqrt(12.), 1e-12);
  EXPECT_LT(h0.symmetric_max(), 1e-12);
  EXPECT_LT(h0.mesh_to_input_mean, 1e-12);
  EXPECT_EQ(h0.mesh_samples, 20000u + 26u); // 26 lattice nodes on the surface of the block
  EXPECT_EQ(h0.input_samples, 20000u + 8u);

  // the top of the input is 0.2 higher: both maxima are 0.2, reached on the top faces
  const double diagonal = std::sqrt(4. + 4. + 2.2 * 2.2);
  const CGAL::BCC_mesh_3::Hausdorff_distances h = CGAL::BCC_mesh_3::hausdorff_distances(soup, taller, 20000, 1);
  EXPECT_NEAR(h.input_bbox_diagonal, diagonal, 1e-12);
  EXPECT_NEAR(h.mesh_to_input_max, 0.2 / diagonal, 1e-9);
  EXPECT_NEAR(h.input_to_mesh_max, 0.2 / diagonal, 1e-9);
  // mesh -> input: only the top face (1/6 of the area) is away, by at most 0.2
  EXPECT_GT(h.mesh_to_input_mean, 0.);
  EXPECT_LT(h.mesh_to_input_mean, 0.2 / diagonal / 6. * 1.1);
  EXPECT_GT(h.input_to_mesh_mean, 0.);

  C3t3 c3t3;
  ASSERT_TRUE(build_c3t3(soup, c3t3));
  const CGAL::BCC_mesh_3::Hausdorff_distances hc = CGAL::BCC_mesh_3::hausdorff_distances(c3t3, taller, 20000, 1);
  EXPECT_NEAR(hc.mesh_to_input_max, 0.2 / diagonal, 1e-9);
  EXPECT_NEAR(hc.input_to_mesh_max, 0.2 / diagonal, 1e-9);
  EXPECT_EQ(hc.mesh_samples, h.mesh_samples);
}

} // namespace
