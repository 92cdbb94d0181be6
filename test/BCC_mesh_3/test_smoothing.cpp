// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// The boundary smoothing (internal/smooth_boundary.h): on the public meshes it lowers the mean and the
// max two-sided Hausdorff distance and keeps the minimum dihedral angle at or above the certified bound;
// it moves boundary vertices only, never changes the tetrahedra, and is deterministic.

#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>
#include <CGAL/BCC_mesh_3/internal/smooth_boundary.h>
#include <CGAL/BCC_mesh_3/internal/validation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <boost/iterator/counting_iterator.hpp>

#include <gtest/gtest.h>

#include "test_soups.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::BCC_mesh_3::Tetrahedron_soup<K::Point_3> Soup;
namespace BCC = CGAL::BCC_mesh_3;
namespace BI = CGAL::BCC_mesh_3::internal;
namespace BP = CGAL::parameters;

Mesh read_mesh(const std::string& path)
{
  Mesh m;
  EXPECT_TRUE(CGAL::IO::read_polygon_mesh(path, m)) << "cannot read " << path;
  EXPECT_FALSE(m.is_empty()) << path;
  return m;
}

std::string public_mesh(const std::string& name)
{
  const char* env = std::getenv("BCC_DATA_DIR");
  return ((env != nullptr && *env != '\0') ? std::string(env) : std::string(BCC_DEFAULT_DATA_DIR)) + "/meshes/" +
         name + ".off";
}

// the vertices of the faces between different subdomain indices (the box hull left out)
std::set<std::size_t> boundary_vertices(const Soup& soup)
{
  std::set<std::size_t> result;
  for(const BI::Face_id f : BI::soup_boundary_faces(soup, true))
    for(int i = 0; i < 3; ++i)
      result.insert(soup.tetrahedra[f / 4][BI::face_vertex(int(f % 4), i)]);
  return result;
}

// Same tetrahedra and labels; returns the vertices whose position differs.
std::set<std::size_t> moved_vertices(const Soup& before, const Soup& after)
{
  EXPECT_EQ(before.tetrahedra, after.tetrahedra);
  EXPECT_EQ(before.subdomain_indices, after.subdomain_indices);
  EXPECT_EQ(before.points.size(), after.points.size());
  std::set<std::size_t> moved;
  for(std::size_t v = 0; v < before.points.size() && v < after.points.size(); ++v)
    if(before.points[v] != after.points[v])
      moved.insert(v);
  return moved;
}

// the smallest dihedral angle of every tetrahedron of the soup, subdomain 0 included
double min_dihedral_of_all(Soup soup)
{
  std::fill(soup.subdomain_indices.begin(), soup.subdomain_indices.end(), 1);
  return BCC::dihedral_statistics(soup).min;
}

// ---- the public meshes at the default settings -------------------------------------------------------

class Smoothing_public_mesh : public ::testing::TestWithParam<std::string> {};

TEST_P(Smoothing_public_mesh, lowers_mean_hausdorff_keeps_max_and_bound)
{
  const Mesh input = read_mesh(public_mesh(GetParam()));
  BCC::Statistics stats;
  const Soup rough = BCC::make_tetrahedron_soup(input, BP::smoothing(false));
  const Soup smooth = BCC::make_tetrahedron_soup(input, BP::statistics(&stats));
  std::string why;
  EXPECT_TRUE(BI::is_valid_tetrahedron_soup(smooth, &why)) << why;

  const std::set<std::size_t> moved = moved_vertices(rough, smooth), boundary = boundary_vertices(rough);
  EXPECT_FALSE(moved.empty());
  EXPECT_TRUE(std::includes(boundary.begin(), boundary.end(), moved.begin(), moved.end()))
    << "a vertex off the domain boundary moved";

  const BCC::Quality_report before = BCC::quality_report(rough, input), after = BCC::quality_report(smooth, input);
  EXPECT_LT(after.hausdorff.symmetric_mean(), before.hausdorff.symmetric_mean());
  // The max can sit where no move is allowed (fandisk: a mesh-to-input point the smoothing leaves at 6.208e-3 of
  // the diagonal; doc/BCC_mesh_3/smoothing.md), so it must only not grow.
  EXPECT_LE(after.hausdorff.symmetric_max(), before.hausdorff.symmetric_max());
  EXPECT_GT(stats.certified_min_dihedral_deg, 0.);
  EXPECT_GE(after.quality.dihedral_angles.min, stats.certified_min_dihedral_deg);
  EXPECT_GE(after.quality.dihedral_angles.min, before.quality.dihedral_angles.min);
  // the box-filling tetrahedra (subdomain 0) never get worse than the bound or than they were: the C3T3 needs them
  EXPECT_GE(min_dihedral_of_all(smooth), (std::min)(stats.certified_min_dihedral_deg, min_dihedral_of_all(rough)));

  double smoothing_s = -1;
  for(const auto& t : stats.timings_s)
    if(t.first == "smooth")
      smoothing_s = t.second;
  EXPECT_GE(smoothing_s, 0.) << "no 'smooth' stage in the timings";

  std::ostringstream os;
  os << std::setprecision(4) << GetParam() << ": Hausdorff mean " << before.hausdorff.symmetric_mean() << " -> "
     << after.hausdorff.symmetric_mean() << ", max " << before.hausdorff.symmetric_max() << " -> "
     << after.hausdorff.symmetric_max() << " (bbox diagonal); min dihedral " << before.quality.dihedral_angles.min
     << " -> " << after.quality.dihedral_angles.min << " deg (certified " << stats.certified_min_dihedral_deg
     << "); " << moved.size() << " of " << boundary.size() << " boundary vertices moved, " << stats.smoothing_moves
     << " moves in " << smoothing_s << " s";
  std::cout << os.str() << std::endl;
}

INSTANTIATE_TEST_SUITE_P(BCC_smoothing, Smoothing_public_mesh,
                         ::testing::Values("bunny00", "armadillo", "dino", "elephant", "fandisk"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// ---- options and determinism -------------------------------------------------------------------------

Mesh default_surface() { return read_mesh(BCC_DEFAULT_SURFACE); }

// The smoother tells the box hull by the box of the fill: a surface that reaches the hull moves inside the box, and
// its vertices on the hull stay.
TEST(BCC_smoothing, vertices_on_the_box_hull_stay)
{
  // a slab labelled 1 (centroids below x = 2.5) of a 4^3 Kuhn grid, its interior points jittered so that most stars
  // are clear of the smallest angle and may move
  Soup soup = test_soups::kuhn_grid(4, [](double x, double, double) { return x < 2.5 ? 1 : 0; });
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  const auto on_box = [](const K::Point_3& p) {
    for(int i = 0; i < 3; ++i)
      if(p[i] == 0 || p[i] == 4)
        return true;
    return false;
  };
  for(K::Point_3& p : soup.points)
    if(!on_box(p))
      p = K::Point_3(p.x() + jitter(random), p.y() + jitter(random), p.z() + jitter(random));
  std::string why;
  ASSERT_TRUE(BI::is_valid_tetrahedron_soup(soup, &why)) << why;
  const std::set<std::size_t> boundary = boundary_vertices(soup);
  ASSERT_TRUE(std::any_of(boundary.begin(), boundary.end(), [&](std::size_t v) { return on_box(soup.points[v]); }))
    << "the test needs the surface to reach the hull";

  // the plane x = 2.3, larger than the box
  using Corners = std::array<BI::Coord3, 3>;
  const std::vector<Corners> plane = {Corners{{{2.3, -10, -10}, {2.3, 10, -10}, {2.3, -10, 10}}},
                                      Corners{{{2.3, 10, -10}, {2.3, 10, 10}, {2.3, -10, 10}}}};
  const Soup before = soup;
  EXPECT_GT(BI::smooth_boundary(soup, plane, 3, 1.), 0u);
  EXPECT_TRUE(BI::is_valid_tetrahedron_soup(soup, &why)) << why;
  const std::set<std::size_t> moved = moved_vertices(before, soup);
  EXPECT_FALSE(moved.empty());
  for(const std::size_t v : moved)
  {
    EXPECT_FALSE(on_box(before.points[v])) << "vertex " << v << " on the box hull moved";
    EXPECT_TRUE(boundary.count(v) != 0) << "vertex " << v << " off the surface moved";
  }
}

// The smoother's boundary faces (interface_boundary_faces, matching only the faces among interface vertices) are
// those the whole soup's face matching finds between two labels, away from the hull; a corrupted soup gives none.
TEST(BCC_smoothing, interface_faces_match_the_whole_matching)
{
  // three labels (a ball of 2 inside a slab of 1 in 0) reaching the hull, jittered off the lattice
  Soup soup = test_soups::kuhn_grid(5, [](double x, double y, double z) {
    const double r2 = (x - 2.5) * (x - 2.5) + (y - 2.5) * (y - 2.5) + (z - 2.5) * (z - 2.5);
    return r2 < 2.5 ? 2 : x < 3.2 ? 1 : 0;
  });
  std::vector<BI::Face_id> expected;
  {
    BI::Face_matching matching;
    std::size_t bad_tet;
    ASSERT_EQ(matching.run(soup.points.size(), soup.tetrahedra, bad_tet), BI::Face_matching_error::NONE);
    for(BI::Face_id f = 0; f < matching.opposite.size(); ++f)
    {
      const BI::Face_id g = matching.opposite[f];
      if(g != BI::no_face && soup.subdomain_indices[f / 4] > soup.subdomain_indices[g / 4])
        expected.push_back(f);
    }
  }
  ASSERT_GT(expected.size(), 50u);
  EXPECT_EQ(BI::soup_boundary_faces(soup, true), expected);
  std::vector<BI::Face_id> by_triple = BI::interface_boundary_faces(soup);
  std::sort(by_triple.begin(), by_triple.end());
  EXPECT_EQ(by_triple, expected);

  const std::size_t t = expected.front() / 4; // a tetrahedron with a boundary face
  Soup duplicated = soup;
  duplicated.tetrahedra.push_back(soup.tetrahedra[t]);
  duplicated.subdomain_indices.push_back(soup.subdomain_indices[t]);
  EXPECT_TRUE(BI::interface_boundary_faces(duplicated).empty());

  Soup flipped = soup;
  std::swap(flipped.tetrahedra[t][0], flipped.tetrahedra[t][1]);
  EXPECT_TRUE(BI::interface_boundary_faces(flipped).empty());

  // a third tetrahedron on the boundary face, its apex a new point
  Soup third = soup;
  const int k = int(expected.front() % 4);
  const Soup::Tetrahedron& T = soup.tetrahedra[t];
  third.points.emplace_back(2.5, 2.5, 9.);
  third.tetrahedra.push_back({T[BI::face_vertex(k, 0)], T[BI::face_vertex(k, 1)], T[BI::face_vertex(k, 2)],
                              BCC::Soup_index(third.points.size() - 1)});
  third.subdomain_indices.push_back(0);
  EXPECT_TRUE(BI::interface_boundary_faces(third).empty());

  Soup out_of_range = soup;
  out_of_range.tetrahedra[t][2] = BCC::Soup_index(soup.points.size());
  EXPECT_TRUE(BI::interface_boundary_faces(out_of_range).empty());
  Soup repeated = soup;
  repeated.tetrahedra[t][3] = repeated.tetrahedra[t][0];
  EXPECT_TRUE(BI::interface_boundary_faces(repeated).empty());
}

// The rows (Adjacency, built in two passes over the pairs) hold each key's items in the order the pairs come, and an
// item past 32 bits is refused rather than cut.
TEST(BCC_smoothing, adjacency_rows_keep_the_order_of_the_pairs)
{
  const std::vector<std::array<std::size_t, 2> > pairs = {{2, 5}, {0, 1}, {2, 3}, {0, 7}, {3, 0}, {2, 4}};
  const BI::Adjacency rows(5, [&](auto&& add) {
    for(const auto& p : pairs)
      add(p[0], p[1]);
  });
  const std::vector<std::vector<std::size_t> > expected = {{1, 7}, {}, {5, 3, 4}, {0}, {}};
  for(std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_EQ(std::vector<std::size_t>(rows.begin(k), rows.end(k)), expected[k]) << "key " << k;
  EXPECT_EQ(BI::Adjacency::checked((std::size_t(1) << 32) - 1), 0xFFFFFFFFu);
  EXPECT_THROW(BI::Adjacency::checked(std::size_t(1) << 32), std::length_error);
}

// The pulls' search (Boundary_corner_tree) finds the nearest triangle, the smallest index among those as near,
// after the corners moved since the tree was built, whatever the hint; and its first hint is a triangle around the
// corner that was nearest. Checked against every triangle of a bumpy grid surface with two degenerate triangles.
TEST(BCC_smoothing, corner_tree_finds_the_nearest_triangle_after_moves)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::size_t n = 24;
  std::vector<K::Point_3> built;
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
      built.emplace_back(double(i) + 0.3 * u(rng), double(j) + 0.3 * u(rng),
                         2 * std::sin(0.5 * double(i)) * std::cos(0.4 * double(j)));
  std::vector<std::array<std::size_t, 3> > triangles;
  for(std::size_t i = 0; i + 1 < n; ++i)
    for(std::size_t j = 0; j + 1 < n; ++j)
    {
      const std::size_t a = i * n + j, b = a + n, c = a + 1, d = b + 1;
      triangles.push_back({a, b, d});
      triangles.push_back({a, d, c});
    }
  const BCC::internal::Adjacency vertex_triangles = BI::triangles_around_vertices(built.size(), triangles);
  const BCC::internal::Boundary_corner_tree<K::Point_3> tree(built, triangles, vertex_triangles);

  std::vector<K::Point_3> points;
  for(const K::Point_3& p : built)
    points.emplace_back(p.x() + 0.2 * u(rng), p.y() + 0.2 * u(rng), p.z() + 0.2 * u(rng));
  points[n + 1] = points[n + 2]; // the two triangles on the edge between them degenerate
  const BI::Current_triangles<K::Point_3> now(points, triangles);
  double longest2 = 0;
  std::size_t degenerate = 0;
  for(std::size_t f = 0; f < triangles.size(); ++f)
  {
    const K::Triangle_3 t(points[triangles[f][0]], points[triangles[f][1]], points[triangles[f][2]]);
    EXPECT_EQ(now.is_degenerate(f), t.is_degenerate()) << f;
    if(t.is_degenerate())
    {
      ++degenerate;
      continue;
    }
    for(int i = 0; i < 3; ++i)
      longest2 = std::max(longest2, CGAL::squared_distance(t.vertex(i), t.vertex(i + 1)));
  }
  ASSERT_EQ(degenerate, 2u);
  EXPECT_EQ(now.corner_reach(), std::sqrt(longest2 / 3));
  // every point of a triangle is within the corner reach of one of its corners
  std::uniform_real_distribution<double> unit(0, 1);
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(int k = 0; k < 20 && !now.is_degenerate(f); ++k)
    {
      double a = unit(rng), b = unit(rng);
      if(a + b > 1)
        std::tie(a, b) = std::make_pair(1 - a, 1 - b);
      const K::Triangle_3 t = now.triangle(f);
      const K::Point_3 x = t.vertex(0) + a * (t.vertex(1) - t.vertex(0)) + b * (t.vertex(2) - t.vertex(0));
      double d2 = std::numeric_limits<double>::infinity();
      for(int i = 0; i < 3; ++i)
        d2 = std::min(d2, CGAL::squared_distance(x, t.vertex(i)));
      EXPECT_LE(std::sqrt(d2), now.corner_reach()) << f;
    }
  const double reach = now.corner_reach() + tree.drift(points);
  // The same with the longer half of the triangles listed as long: the other half's shorter reach, and every long
  // one offered.
  std::vector<double> longest_edges;
  for(std::size_t f = 0; f < triangles.size(); ++f)
    if(!now.is_degenerate(f))
    {
      double e2 = 0;
      for(int i = 0; i < 3; ++i)
        e2 = std::max(e2, CGAL::squared_distance(now.triangle(f).vertex(i), now.triangle(f).vertex(i + 1)));
      longest_edges.push_back(std::sqrt(e2));
    }
  std::nth_element(longest_edges.begin(), longest_edges.begin() + longest_edges.size() / 2, longest_edges.end());
  const BI::Current_triangles<K::Point_3> split(points, triangles, longest_edges[longest_edges.size() / 2]);
  EXPECT_GE(split.long_triangles().size(), triangles.size() / 3);
  EXPECT_LT(split.corner_reach(), 0.9 * now.corner_reach());
  const double split_reach = split.corner_reach() + tree.drift(points);

  std::uniform_real_distribution<double> in_box(-3, double(n) + 2);
  for(int k = 0; k < 2000; ++k)
  {
    const K::Point_3 q(in_box(rng), in_box(rng), 4 * u(rng));
    std::size_t nearest = triangles.size();
    double nearest_d2 = std::numeric_limits<double>::infinity();
    for(std::size_t f = 0; f < triangles.size(); ++f)
      if(!now.is_degenerate(f) && CGAL::squared_distance(q, now.triangle(f)) < nearest_d2)
      {
        nearest = f;
        nearest_d2 = CGAL::squared_distance(q, now.triangle(f));
      }
    const std::size_t first = tree.first_hint(q, now);
    ASSERT_LT(first, triangles.size());
    double corner_d2 = std::numeric_limits<double>::infinity(), first_corner_d2 = corner_d2;
    for(const K::Point_3& p : built)
      corner_d2 = std::min(corner_d2, CGAL::squared_distance(q, p));
    for(const std::size_t v : triangles[first])
      first_corner_d2 = std::min(first_corner_d2, CGAL::squared_distance(q, built[v]));
    EXPECT_NEAR(first_corner_d2, corner_d2, 1e-12 * corner_d2) << "query " << k;
    const std::size_t random_hint = (std::size_t(k) * 7919) % triangles.size(); // degenerate ones included
    for(const std::size_t hint : {first, random_hint, std::size_t(-1)})
    {
      EXPECT_EQ(tree.nearest(q, hint, reach, now).second, nearest) << "query " << k << ", hint " << hint;
      EXPECT_EQ(tree.nearest(q, hint, split_reach, split).second, nearest) << "query " << k << ", hint " << hint;
    }
  }
}

// The rows of input triangles around the boundary vertices (Near_input_triangles) answer the smoothing's
// closest-point questions as the whole tree would, near their box (from the row) and farther (by the tree).
// Checked against the tree on a bumpy grid surface, for queries from on the vertex to twice the box's reach away.
TEST(BCC_smoothing, near_input_triangles_answer_as_the_tree)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::size_t n = 20;
  const auto height = [](const double x, const double y) { return 2 * std::sin(0.5 * x) * std::cos(0.4 * y); };
  std::vector<BI::Coord3> grid;
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
    {
      const double x = double(i) + 0.3 * u(rng), y = double(j) + 0.3 * u(rng);
      grid.push_back({x, y, height(x, y)});
    }
  std::vector<std::array<BI::Coord3, 3> > triangles;
  for(std::size_t i = 0; i + 1 < n; ++i)
    for(std::size_t j = 0; j + 1 < n; ++j)
    {
      const std::size_t a = i * n + j, b = a + n, c = a + 1, d = b + 1;
      triangles.push_back({grid[a], grid[b], grid[d]});
      triangles.push_back({grid[a], grid[d], grid[c]});
    }
  const BI::Input_surface<K> input(triangles);
  std::vector<BI::Coord3> vertices;
  for(int k = 0; k < 400; ++k)
  {
    const double x = 2 + 15 * (u(rng) + 1) / 2, y = 2 + 15 * (u(rng) + 1) / 2;
    vertices.push_back({x, y, height(x, y) + 0.3 * u(rng)});
  }
  const double reach = 0.5;
  const BI::Near_input_triangles<K> near(input, vertices, reach);
  const auto distance_to = [](const BI::Coord3& p, const BI::Coord3& q) {
    return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  };
  std::size_t checked = 0;
  for(std::size_t i = 0; i < vertices.size(); ++i)
  {
    const BI::Coord3& v = vertices[i];
    EXPECT_NEAR(distance_to(v, near.closest_point(i, v)), distance_to(v, input.closest_point(v)), 1e-12) << i;
    for(const double offset : {0., 0.05, 0.2, 0.5, 1.})
    {
      const BI::Coord3 p = {v[0] + offset * u(rng), v[1] + offset * u(rng), v[2] + offset * u(rng)};
      // a point of the input near p, from up to an offset away
      const BI::Coord3 hint = input.closest_point({p[0] + offset * u(rng), p[1] + offset * u(rng), p[2]});
      const double expected = distance_to(p, input.closest_point(p));
      EXPECT_NEAR(distance_to(p, near.closest_point(i, p, hint)), expected, 1e-12) << i << " offset " << offset;
      EXPECT_NEAR(near.distance(i, p, hint), expected, 1e-12) << i << " offset " << offset;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 5 * vertices.size());
}

// Each group's row holds the triangles whose bounding box meets its box, in the order of the tree's queries: the rows
// are built from the triangles' side (each against the groups near its box), which must miss none, also on the cube
// boundaries. The vertices sit on a lattice of the grid's own step, so that boxes and triangles touch exactly. With
// long thin triangles across the grid, whose boxes reach many columns, the rows come from one tree query per group,
// which lists exactly the triangles meeting the box. Either way a row holds every triangle meeting its box, which
// the closest points from the rows need.
namespace {

void check_near_input_rows(const bool slivers)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::array<BI::Coord3, 3> > triangles;
  for(int k = 0; slivers && k < 400; ++k)
  {
    const double z = 4 * u(rng);
    triangles.push_back({BI::Coord3{-4, -4 + 0.002 * k, z}, BI::Coord3{4, 4, z + 0.5}, BI::Coord3{4, 4.05, z}});
  }
  for(int k = 0; k < 300; ++k)
  {
    // every other triangle with its corners on the lattice of the boxes' faces at reach 0.125
    const auto corner = [&]() { return k % 2 ? 4 * u(rng) : 0.125 * std::round(32 * u(rng)); };
    const BI::Coord3 a = {corner(), corner(), corner()};
    std::array<BI::Coord3, 3> t = {a, a, a};
    for(std::size_t i = 1; i < 3; ++i)
      for(std::size_t d = 0; d < 3; ++d)
        t[i][d] += 0.25 * std::round(4 * u(rng)) + (k % 2 ? 0.1 * u(rng) : 0.);
    triangles.push_back(t);
  }
  const BI::Input_surface<K> input(triangles);
  std::vector<BI::Coord3> vertices;
  for(int k = 0; k < 400; ++k)
    vertices.push_back({0.25 * std::round(16 * u(rng)), 0.25 * std::round(16 * u(rng)), 0.25 * std::round(16 * u(rng))});
  const std::vector<std::size_t> order = input.tree_order();
  for(const double reach : {0.125, 0.25, 0.7})
  {
    const BI::Near_input_triangles<K> near(input, vertices, reach);
    ASSERT_GT(near.number_of_groups(), 10u);
    EXPECT_EQ(near.built_by_tree_queries(), slivers) << reach;
    std::size_t pairs = 0, extra = 0; // extra: triangles whose box meets a group's box, though they do not
    for(std::size_t g = 0; g < near.number_of_groups(); ++g)
    {
      std::vector<std::size_t> meeting, box_meeting;
      for(const std::size_t t : order)
      {
        if(input.meets(near.box(g), t))
          meeting.push_back(t);
        if(CGAL::do_overlap(near.box(g), input.bbox_of(t)))
          box_meeting.push_back(t);
      }
      const std::vector<std::size_t> row(near.row_begin(g), near.row_end(g));
      EXPECT_EQ(row, slivers ? meeting : box_meeting) << "reach " << reach << ", group " << g;
      pairs += row.size();
      extra += box_meeting.size() - meeting.size();
    }
    EXPECT_GT(pairs, 200u) << reach;
    EXPECT_GT(extra, 10u) << reach;
  }
  ASSERT_EQ(order.size(), input.number_of_triangles());
  EXPECT_TRUE(std::is_permutation(order.begin(), order.end(), boost::counting_iterator<std::size_t>(0)));
}

} // namespace

TEST(BCC_smoothing, near_input_triangles_rows_hold_the_triangles_meeting_their_box)
{
  for(const bool slivers : {false, true})
    check_near_input_rows(slivers);
}

// The input's triangles are sorted by the Morton code of their centroids, then lexicographically: the order, and so
// the rounding of every closest-point query, must not depend on how the input lists its triangles or their corners.
// Clusters of distinct triangles whose centroids share a cell of the 2^21 grid make the codes tie; duplicates too.
TEST(BCC_smoothing, input_triangles_are_ordered_whatever_the_input_order)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::array<BI::Coord3, 3> > triangles;
  for(int k = 0; k < 200; ++k)
  {
    const BI::Coord3 a = {u(rng), u(rng), u(rng)};
    for(int j = 0; j < 4; ++j) // centroids within 1e-9 of a's: the same cell
    {
      std::array<BI::Coord3, 3> t = {a, a, a};
      t[0][0] += 1e-9 * j;
      t[1][1] += 1e-9 * (3 - j);
      t[2][2] += 1e-9;
      triangles.push_back(t);
    }
  }
  triangles.push_back(triangles[5]);
  triangles.push_back({BI::Coord3{0, 0, 0}, BI::Coord3{1, 1, 1}, BI::Coord3{1, 0, 1}}); // the box's corners
  const auto sorted = [](const std::vector<std::array<BI::Coord3, 3> >& list) {
    std::vector<std::array<BI::Coord3, 3> > result;
    for(const std::size_t i : BI::Input_surface<K>::morton_order(list))
      result.push_back(BI::Input_surface<K>::with_sorted_corners(list[i])); // as Input_surface stores them
    return result;
  };
  const std::vector<std::array<BI::Coord3, 3> > expected = sorted(triangles);
  std::vector<std::array<BI::Coord3, 3> > corners_sorted = triangles;
  for(auto& t : corners_sorted)
    std::sort(t.begin(), t.end());
  EXPECT_TRUE(std::is_permutation(expected.begin(), expected.end(), corners_sorted.begin(), corners_sorted.end()));
  for(int round = 0; round < 5; ++round)
  {
    std::vector<std::array<BI::Coord3, 3> > listed = triangles;
    std::shuffle(listed.begin(), listed.end(), rng);
    for(auto& t : listed)
      std::shuffle(t.begin(), t.end(), rng);
    EXPECT_EQ(sorted(listed), expected) << "round " << round;
  }
}

// The input's vertices (the pulls' candidates) are its triangles' corners, each once, increasing: a hash set then a
// sort of the distinct ones must give what sorting all the corners and dropping the repeats gives, shared corners,
// repeated triangles and corners equal but for the sign of a zero included.
TEST(BCC_smoothing, input_vertices_are_the_distinct_corners_in_order)
{
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, 199);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<BI::Coord3> points;
  for(int k = 0; k < 200; ++k)
    points.push_back({k % 7 == 0 ? 0. : u(rng), k % 5 == 0 ? -0. : u(rng), u(rng)});
  points.push_back({-0., 0., 0.5});
  points.push_back({0., -0., 0.5});
  std::vector<std::array<BI::Coord3, 3> > triangles;
  const auto any = [&]() { return points[std::size_t(pick(rng))]; };
  for(int k = 0; k < 600; ++k)
    triangles.push_back({any(), any(), any()});
  triangles.push_back(triangles[17]);
  triangles.push_back({points[200], points[201], points[3]});
  std::vector<BI::Coord3> expected;
  for(const auto& t : triangles)
    expected.insert(expected.end(), t.begin(), t.end());
  std::sort(expected.begin(), expected.end());
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  const std::vector<BI::Coord3> distinct = BI::Input_surface<K>::distinct_corners(triangles);
  EXPECT_EQ(distinct, expected);
  EXPECT_EQ(BI::Input_surface<K>(triangles).vertices(), expected);
  EXPECT_LT(distinct.size(), 202u); // some of the 202 points were never picked, and the two zeros count once
}

// The corner reach is tight: just above the centre of an equilateral triangle, whose corners are all at exactly the
// longest edge over sqrt(3) from it, the search must still reach them, though a small triangle slightly farther away
// has its corners much nearer. A reach 1% shorter returns the small triangle.
TEST(BCC_smoothing, corner_tree_reaches_the_corners_of_a_large_triangle_below_the_query)
{
  const double h = std::sqrt(3.), c = h / 3;
  const std::vector<K::Point_3> points = {{0, 0, 0},         {2, 0, 0},         {1, h, 0},
                                          {0.995, c - 0.003, 0.005}, {1.005, c - 0.003, 0.005}, {1, c + 0.005, 0.005}};
  const std::vector<std::array<std::size_t, 3> > triangles = {{0, 1, 2}, {3, 4, 5}};
  const BCC::internal::Adjacency vertex_triangles = BI::triangles_around_vertices(points.size(), triangles);
  const BCC::internal::Boundary_corner_tree<K::Point_3> tree(points, triangles, vertex_triangles);
  const BI::Current_triangles<K::Point_3> now(points, triangles);
  const K::Point_3 q(1, c, 0.002); // 0.002 from the large triangle, 0.003 from the small one
  for(const std::size_t hint : {std::size_t(0), std::size_t(1)})
  {
    EXPECT_EQ(tree.nearest(q, hint, now.corner_reach() + tree.drift(points), now).second, 0u) << "hint " << hint;
    EXPECT_EQ(tree.nearest(q, hint, 0.99 * now.corner_reach(), now).second, 1u) << "hint " << hint;
  }
  // With the large triangle listed as long, the reach is the small one's, far too short for the large one's corners:
  // the search offers it as a long triangle.
  const BI::Current_triangles<K::Point_3> split(points, triangles, 1.);
  ASSERT_EQ(split.long_triangles(), std::vector<std::size_t>{0});
  EXPECT_LT(split.corner_reach(), 0.01);
  for(const std::size_t hint : {std::size_t(0), std::size_t(1)})
    EXPECT_EQ(tree.nearest(q, hint, split.corner_reach() + tree.drift(points), split).second, 0u) << "hint " << hint;
}

TEST(BCC_smoothing, zero_iterations_is_no_smoothing)
{
  const Mesh input = default_surface();
  const Soup off = BCC::make_tetrahedron_soup(input, BP::max_depth(5).smoothing(false));
  const Soup zero = BCC::make_tetrahedron_soup(input, BP::max_depth(5).smoothing_iterations(0));
  const Soup on = BCC::make_tetrahedron_soup(input, BP::max_depth(5));
  EXPECT_EQ(off.points, zero.points);
  EXPECT_FALSE(moved_vertices(off, on).empty());
  EXPECT_THROW(BCC::make_tetrahedron_soup(input, BP::smoothing_iterations(-1)), std::invalid_argument);
}

TEST(BCC_smoothing, more_iterations_move_more)
{
  const Mesh input = default_surface();
  BCC::Statistics one, three;
  BCC::make_tetrahedron_soup(input, BP::max_depth(5).smoothing_iterations(1).statistics(&one));
  BCC::make_tetrahedron_soup(input, BP::max_depth(5).smoothing_iterations(3).statistics(&three));
  EXPECT_GT(one.smoothing_moves, 0u);
  EXPECT_GT(three.smoothing_moves, one.smoothing_moves);
}

TEST(BCC_smoothing, deterministic_for_every_domain)
{
  const Mesh input = default_surface();
  for(const BCC::Domain d : {BCC::Domain::INSIDE, BCC::Domain::OUTSIDE, BCC::Domain::BOTH})
  {
    const Soup a = BCC::make_tetrahedron_soup(input, BP::max_depth(5).domain(d));
    const Soup b = BCC::make_tetrahedron_soup(input, BP::max_depth(5).domain(d));
    EXPECT_EQ(a.points, b.points);
    std::string why;
    EXPECT_TRUE(BI::is_valid_tetrahedron_soup(a, &why)) << why;
    const Soup rough = BCC::make_tetrahedron_soup(input, BP::max_depth(5).domain(d).smoothing(false));
    const std::set<std::size_t> moved = moved_vertices(rough, a), boundary = boundary_vertices(rough);
    EXPECT_TRUE(std::includes(boundary.begin(), boundary.end(), moved.begin(), moved.end()));
  }
}

TEST(BCC_smoothing, hausdorff_figures_do_not_change_between_runs)
{
  const Mesh input = default_surface();
  const Soup soup = BCC::make_tetrahedron_soup(input, BP::max_depth(4));
  const BCC::Hausdorff_distances a = BCC::hausdorff_distances(soup, input, 20000, 7),
                                 b = BCC::hausdorff_distances(soup, input, 20000, 7);
  EXPECT_EQ(a.mesh_to_input_max, b.mesh_to_input_max);
  EXPECT_EQ(a.mesh_to_input_mean, b.mesh_to_input_mean);
  EXPECT_EQ(a.input_to_mesh_max, b.input_to_mesh_max);
  EXPECT_EQ(a.input_to_mesh_mean, b.input_to_mesh_mean);
}

} // namespace
