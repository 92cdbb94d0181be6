// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// What the octree grading does to the mesh (issue 3):
//   (a) on bunny00 at max depth 7 the graded mesh has at most a third of the tetrahedra of the uniform
//       lattice's, both valid and above their certified bounds;
//   (b) on fandisk (depth 6) the boundary edges are shorter where the input is curved than where it is
//       flat (internal/grading_measures.h), and more so than without grading.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>
#include <CGAL/BCC_mesh_3/internal/grading_measures.h>
#include <CGAL/BCC_mesh_3/internal/validation.h>

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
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

class Curved_mesh : public ::testing::TestWithParam<std::string> {};

TEST_P(Curved_mesh, boundary_edges_are_shorter_where_the_input_is_curved)
{
  const Mesh input = test_meshes::read_mesh<Mesh>(test_meshes::public_mesh_path(GetParam()));
  Statistics graded_stats, uniform_stats;
  const Soup graded = CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(6).statistics(&graded_stats));
  expect_valid_and_certified(graded, graded_stats, GetParam());
  const BI::Curvature_grading g = BI::curvature_grading(graded, input, K());
  const Soup uniform =
    CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(6).grading(false).statistics(&uniform_stats));
  const BI::Curvature_grading u = BI::curvature_grading(uniform, input, K());
  std::cout << GetParam() << " depth 6: mean boundary edge curved / flat tenth " << g.curved_mean_edge << " / "
            << g.flat_mean_edge << " = " << g.ratio() << " (no grading: " << u.ratio() << ")\n";
  ASSERT_GT(g.boundary_triangles, 100u);
  EXPECT_LT(g.ratio(), 0.75);
  EXPECT_LT(g.ratio(), u.ratio());
}

// fandisk (flat faces, sharp creases) grades by curvature. elephant does not at the default settings:
// its faces are larger than the cells near the surface from depth 5 on, so the face-size rule refines
// every surface cell to max_depth (measured ratios: 1.02 at depth 5, 1.01 at 6, 1.00 at 7; without the
// face-size rule 0.95 at depth 6); doc/BCC_mesh_3/adaptivity.md.
INSTANTIATE_TEST_SUITE_P(BCC_adaptivity, Curved_mesh, ::testing::Values("fandisk"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

} // namespace
