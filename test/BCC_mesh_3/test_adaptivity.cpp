// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// What the octree grading does to the mesh (issue 3):
//   (a) on bunny00 at max depth 7 the graded mesh has at most a third of the tetrahedra of the uniform
//       lattice's, both valid and above their certified bounds;
//   (b) on fandisk and elephant (depth 6) the boundary edges are shorter where the input is curved than where
//       it is flat (internal/grading_measures.h), and more so than without grading;
//   (c) a sizing field bounds the size of every tetrahedron, inside the domain too.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>
#include <CGAL/BCC_mesh_3/internal/grading_measures.h>
#include <CGAL/BCC_mesh_3/internal/validation.h>

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::BCC_mesh_3::Tetrahedron_soup<K::Point_3> Soup;
namespace BP = CGAL::BCC_mesh_3::parameters;
namespace BI = CGAL::BCC_mesh_3::internal;
using CGAL::BCC_mesh_3::Statistics;

std::size_t inside_tets(const Soup& soup)
{
  return std::size_t(std::count(soup.subdomain_indices.begin(), soup.subdomain_indices.end(),
                                CGAL::BCC_mesh_3::inside_subdomain_index));
}

void expect_valid_and_certified(const Soup& soup, const Statistics& stats, const std::string& what)
{
  std::string why;
  EXPECT_TRUE(BI::is_valid_tetrahedron_soup(soup, &why)) << what << ": " << why;
  EXPECT_GT(CGAL::BCC_mesh_3::dihedral_statistics(soup).min, stats.certified_min_dihedral_deg) << what;
}

TEST(BCC_adaptivity, bunny_depth_7_graded_has_at_most_a_third_of_the_uniform_tets)
{
  const Mesh input = test_meshes::read_mesh<Mesh>(test_meshes::public_mesh_path("bunny00"));
  Statistics graded_stats, uniform_stats;
  std::size_t graded_tets = 0, uniform_tets = 0;
  {
    const Soup graded = CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(7).statistics(&graded_stats));
    expect_valid_and_certified(graded, graded_stats, "graded");
    graded_tets = inside_tets(graded);
  }
  {
    const Soup uniform =
      CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(7).grading(false).statistics(&uniform_stats));
    expect_valid_and_certified(uniform, uniform_stats, "no grading");
    uniform_tets = inside_tets(uniform);
  }
  std::cout << "bunny00 depth 7: graded " << graded_tets << " tets (" << graded_stats.octree_leaves
            << " octree leaves), no grading " << uniform_tets << " tets, ratio "
            << double(graded_tets) / double(uniform_tets) << "\n";
  EXPECT_GT(graded_tets, 0u);
  EXPECT_LE(3 * graded_tets, uniform_tets);
}

struct Curved_case
{
  const char* mesh;
  double max_ratio; // measured at depth 6 (default face-size rule NONE): fandisk 0.59, elephant 0.95
};

// what ctest and gtest print for a case
void PrintTo(const Curved_case& c, std::ostream* os) { *os << c.mesh; }

class Curved_mesh : public ::testing::TestWithParam<Curved_case> {};

TEST_P(Curved_mesh, boundary_edges_are_shorter_where_the_input_is_curved)
{
  const std::string name = GetParam().mesh;
  const Mesh input = test_meshes::read_mesh<Mesh>(test_meshes::public_mesh_path(name));
  Statistics graded_stats, uniform_stats;
  const Soup graded = CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(6).statistics(&graded_stats));
  expect_valid_and_certified(graded, graded_stats, name);
  const BI::Curvature_grading g = BI::curvature_grading(graded, input, K());
  const Soup uniform =
    CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(6).grading(false).statistics(&uniform_stats));
  const BI::Curvature_grading u = BI::curvature_grading(uniform, input, K());
  std::cout << name << " depth 6: mean boundary edge curved / flat tenth " << g.curved_mean_edge << " / "
            << g.flat_mean_edge << " = " << g.ratio() << " (no grading: " << u.ratio() << ")\n";
  ASSERT_GT(g.boundary_triangles, 100u);
  EXPECT_LT(g.ratio(), GetParam().max_ratio);
  EXPECT_LT(g.ratio(), u.ratio());
}

// fandisk: flat faces and sharp creases; elephant: coarse and curved almost everywhere (69% of its edges bend by
// more than the flatness threshold), with faces longer than the finest cells, which the SPLIT_LONG_FACES rule
// refines uniformly (ratio 1.01; doc/BCC_mesh_3/decisions.md, "Face-size rule").
INSTANTIATE_TEST_SUITE_P(BCC_adaptivity, Curved_mesh,
                         ::testing::Values(Curved_case{"fandisk", 0.7}, Curved_case{"elephant", 0.98}),
                         [](const ::testing::TestParamInfo<Curved_case>& info) { return std::string(info.param.mesh); });

double longest_edge(const Soup& soup)
{
  double longest2 = 0;
  for(std::size_t t = 0; t < soup.tetrahedra.size(); ++t)
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
        longest2 = (std::max)(longest2, CGAL::to_double(CGAL::squared_distance(soup.points[soup.tetrahedra[t][i]],
                                                                                soup.points[soup.tetrahedra[t][j]])));
  return std::sqrt(longest2);
}

// Every lattice tetrahedron lies in one leaf or in two face-adjacent leaves, so with leaves no larger than h its
// edges are at most the diameter of an h x h x 2h box, sqrt(6) h; cutting only shortens them.
TEST(BCC_adaptivity, sizing_field_bounds_every_tetrahedron)
{
  const Mesh input = test_meshes::read_mesh<Mesh>(BCC_DEFAULT_SURFACE);
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(input);
  const double h = (box.xmax() - box.xmin()) / 16;
  Statistics plain_stats, sized_stats;
  const Soup plain = CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(6).statistics(&plain_stats));
  const Soup sized = CGAL::BCC_mesh_3::make_tetrahedron_soup(
    input, BP::max_depth(6).sizing_field([h](const K::Point_3&) { return h; }).statistics(&sized_stats));
  expect_valid_and_certified(sized, sized_stats, "sized");
  std::cout << "default surface depth 6: longest edge " << longest_edge(plain) << " without, " << longest_edge(sized)
            << " with a sizing field of " << h << "; tets " << inside_tets(plain) << " / " << inside_tets(sized) << "\n";
  EXPECT_GT(longest_edge(plain), std::sqrt(6.) * h); // the field changes something
  EXPECT_LE(longest_edge(sized), std::sqrt(6.) * h);
  EXPECT_GT(inside_tets(sized), inside_tets(plain));
}

} // namespace
