// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// The Gmsh (.msh 2.2) and TetGen (.node/.ele) writers: files read back with the counts, indices,
// orientation and labels of the soup, and the same vertices, triangles and tetrahedra as the Medit file.

#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/BCC_mesh_3/IO/write_tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::BCC_mesh_3::Tetrahedron_soup<K::Point_3> Soup;
namespace BCC = CGAL::BCC_mesh_3;
namespace BI = CGAL::BCC_mesh_3::internal;

Soup soup_of_default_surface(const BCC::Domain domain)
{
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  EXPECT_TRUE(CGAL::IO::read_polygon_soup(BCC_DEFAULT_SURFACE, points, polygons));
  return BCC::make_tetrahedron_soup(points, polygons, CGAL::parameters::max_depth(4).domain(domain));
}

// A mesh as read back from a file: coordinates, tetrahedra (0-based) with labels, triangles with labels.
struct Read_mesh
{
  std::vector<BI::Coord3> points;
  std::vector<std::array<std::size_t, 4> > tets;
  std::vector<int> tet_labels;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<int> triangle_labels;
};

// Reads "<keyword>\n<count>\n" and then the lines of a Medit section (only Vertices, Triangles, Tetrahedra).
Read_mesh read_medit(std::istream& is)
{
  Read_mesh m;
  std::string word;
  while(is >> word && word != "End")
  {
    std::size_t n = 0;
    if(word == "Vertices" || word == "Triangles" || word == "Tetrahedra")
      is >> n;
    for(std::size_t i = 0; i < n; ++i)
    {
      if(word == "Vertices")
      {
        BI::Coord3 c;
        int ref;
        is >> c[0] >> c[1] >> c[2] >> ref;
        m.points.push_back(c);
      }
      else if(word == "Triangles")
      {
        std::array<std::size_t, 3> t;
        int ref;
        is >> t[0] >> t[1] >> t[2] >> ref;
        m.triangles.push_back({t[0] - 1, t[1] - 1, t[2] - 1});
        m.triangle_labels.push_back(ref);
      }
      else
      {
        std::array<std::size_t, 4> t;
        int ref;
        is >> t[0] >> t[1] >> t[2] >> t[3] >> ref;
        m.tets.push_back({t[0] - 1, t[1] - 1, t[2] - 1, t[3] - 1});
        m.tet_labels.push_back(ref);
      }
    }
  }
  return m;
}

// n lines "<i> <x> <y> <z>", i from 1 (Gmsh's $Nodes, TetGen's .node)
void read_numbered_points(std::istream& is, const std::size_t n, Read_mesh& m)
{
  for(std::size_t i = 0; i < n; ++i)
  {
    std::size_t id;
    BI::Coord3 c;
    is >> id >> c[0] >> c[1] >> c[2];
    EXPECT_EQ(id, i + 1);
    m.points.push_back(c);
  }
}

// Reads a Gmsh 2.2 ASCII file; fails the test on anything unexpected.
Read_mesh read_gmsh(std::istream& is)
{
  Read_mesh m;
  std::string line;
  std::getline(is, line);
  EXPECT_EQ(line, "$MeshFormat");
  std::getline(is, line);
  EXPECT_EQ(line, "2.2 0 8");
  std::getline(is, line);
  EXPECT_EQ(line, "$EndMeshFormat");
  std::getline(is, line);
  EXPECT_EQ(line, "$Nodes");
  std::size_t n = 0;
  is >> n;
  read_numbered_points(is, n, m);
  std::string word;
  is >> word;
  EXPECT_EQ(word, "$EndNodes");
  is >> word;
  EXPECT_EQ(word, "$Elements");
  is >> n;
  for(std::size_t i = 0; i < n; ++i)
  {
    std::size_t id;
    int type, tags, physical, elementary;
    is >> id >> type >> tags >> physical >> elementary;
    EXPECT_EQ(id, i + 1);
    EXPECT_EQ(tags, 2);
    EXPECT_EQ(physical, elementary);
    EXPECT_TRUE(type == 2 || type == 4) << type;
    std::array<std::size_t, 4> v{};
    for(int k = 0; k < (type == 2 ? 3 : 4); ++k)
    {
      is >> v[std::size_t(k)];
      --v[std::size_t(k)];
    }
    if(type == 2)
    {
      m.triangles.push_back({v[0], v[1], v[2]});
      m.triangle_labels.push_back(physical);
    }
    else
    {
      m.tets.push_back(v);
      m.tet_labels.push_back(physical);
    }
  }
  is >> word;
  EXPECT_EQ(word, "$EndElements");
  return m;
}

Read_mesh read_tetgen(std::istream& node, std::istream& ele)
{
  Read_mesh m;
  std::size_t n = 0;
  int dimension, attributes, markers;
  node >> n >> dimension >> attributes >> markers;
  EXPECT_EQ(dimension, 3);
  EXPECT_EQ(attributes, 0);
  EXPECT_EQ(markers, 0);
  read_numbered_points(node, n, m);
  int corners, region;
  ele >> n >> corners >> region;
  EXPECT_EQ(corners, 4);
  EXPECT_EQ(region, 1);
  for(std::size_t i = 0; i < n; ++i)
  {
    std::size_t id;
    std::array<std::size_t, 4> v;
    int label;
    ele >> id >> v[0] >> v[1] >> v[2] >> v[3] >> label;
    EXPECT_EQ(id, i + 1);
    m.tets.push_back({v[0] - 1, v[1] - 1, v[2] - 1, v[3] - 1});
    m.tet_labels.push_back(label);
  }
  EXPECT_TRUE(bool(node) && bool(ele));
  return m;
}

// The soup's figures a written file must reproduce.
struct Expected_counts
{
  std::size_t vertices = 0, tets = 0;
  std::map<int, std::size_t> tets_per_label;
};

Expected_counts expected_counts(const Soup& soup)
{
  Expected_counts e;
  std::set<std::size_t> used;
  for(std::size_t t = 0; t < soup.tetrahedra.size(); ++t)
    if(soup.subdomain_indices[t] != 0)
    {
      ++e.tets;
      ++e.tets_per_label[soup.subdomain_indices[t]];
      used.insert(soup.tetrahedra[t].begin(), soup.tetrahedra[t].end());
    }
  e.vertices = used.size();
  return e;
}

void expect_counts_and_orientation(const Read_mesh& m, const Expected_counts& e)
{
  EXPECT_EQ(m.points.size(), e.vertices);
  EXPECT_EQ(m.tets.size(), e.tets);
  std::map<int, std::size_t> per_label;
  for(int l : m.tet_labels)
    ++per_label[l];
  EXPECT_EQ(per_label, e.tets_per_label);
  std::size_t bad = 0;
  for(const auto& t : m.tets)
  {
    bool in_range = true;
    for(std::size_t v : t)
      in_range = in_range && v < m.points.size();
    if(!in_range || !(BI::signed_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) > 0))
      ++bad;
  }
  EXPECT_EQ(bad, 0u) << "tetrahedra out of range or not positively oriented";
}

class Export : public ::testing::TestWithParam<BCC::Domain> {};

TEST_P(Export, gmsh_reads_back_like_the_medit_file)
{
  const Soup soup = soup_of_default_surface(GetParam());
  std::ostringstream msh, medit;
  ASSERT_TRUE(BCC::IO::write_gmsh(msh, soup));
  ASSERT_TRUE(BCC::IO::write_medit(medit, soup));
  std::istringstream msh_in(msh.str()), medit_in(medit.str());
  const Read_mesh g = read_gmsh(msh_in), r = read_medit(medit_in);
  expect_counts_and_orientation(g, expected_counts(soup));
  EXPECT_FALSE(g.triangles.empty());
  EXPECT_EQ(g.points, r.points);
  EXPECT_EQ(g.tets, r.tets);
  EXPECT_EQ(g.tet_labels, r.tet_labels);
  EXPECT_EQ(g.triangles, r.triangles);
  EXPECT_EQ(g.triangle_labels, r.triangle_labels);
}

TEST_P(Export, tetgen_reads_back_like_the_medit_file)
{
  const Soup soup = soup_of_default_surface(GetParam());
  std::ostringstream node, ele, medit;
  ASSERT_TRUE(BCC::IO::write_tetgen(node, ele, soup));
  ASSERT_TRUE(BCC::IO::write_medit(medit, soup));
  std::istringstream node_in(node.str()), ele_in(ele.str()), medit_in(medit.str());
  const Read_mesh t = read_tetgen(node_in, ele_in), r = read_medit(medit_in);
  expect_counts_and_orientation(t, expected_counts(soup));
  EXPECT_EQ(t.points, r.points);
  EXPECT_EQ(t.tets, r.tets);
  EXPECT_EQ(t.tet_labels, r.tet_labels);
}

INSTANTIATE_TEST_SUITE_P(Export, Export,
                         ::testing::Values(BCC::Domain::INSIDE, BCC::Domain::OUTSIDE, BCC::Domain::BOTH),
                         [](const ::testing::TestParamInfo<BCC::Domain>& info) {
                           return info.param == BCC::Domain::INSIDE ? "inside"
                                                                    : (info.param == BCC::Domain::OUTSIDE ? "outside" : "both");
                         });

TEST(Export, invalid_soup_writes_nothing)
{
  Soup soup = soup_of_default_surface(BCC::Domain::INSIDE);
  soup.subdomain_indices.pop_back();
  std::ostringstream msh, node, ele;
  EXPECT_FALSE(BCC::IO::write_gmsh(msh, soup));
  EXPECT_FALSE(BCC::IO::write_tetgen(node, ele, soup));
  EXPECT_TRUE(msh.str().empty());
  EXPECT_TRUE(node.str().empty() && ele.str().empty());
}

} // namespace
