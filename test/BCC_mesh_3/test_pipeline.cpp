// Tests of the whole pipeline (make_tetrahedron_soup, make_bcc_mesh_3):
//   (a) conforming meshes of the bundled default surface at depths 4 and 5, for every domain;
//   (b) exactly placed degenerate inputs (faces on lattice planes, vertices on lattice nodes, lattice
//       edges inside input faces, cut points on input edges and vertices, a cavity) in the frames L = 14, depth 4 and L = 30, depth 5, where the lattice
//       nodes have integer (corners) and half-integer (centres) coordinates;
//   (c) cuts exactly at lambda: ties do not snap, a lambda one hair larger snaps them;
//   (d) the public meshes at depth 6: valid, volume within 1%, angle bound; figures printed;
//   (e) determinism;
//   (f) bad input and bad options throw std::invalid_argument with a message.

#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/BCC_mesh_3/IO/write_tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/BCC_mesher_3.h>
#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/oracles/Triangle_mesh_oracle.h>
#include <CGAL/BCC_mesh_3/internal/validation.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/convex_hull_3.h>

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <random>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::BCC_mesh_3::Tetrahedron_soup<Point> Soup;
typedef CGAL::BCC_mesh_3::Default_c3t3<K> C3t3;
typedef CGAL::BCC_mesh_3::Statistics Statistics;
using CGAL::BCC_mesh_3::Domain;

namespace BP = CGAL::BCC_mesh_3::parameters;
namespace BI = CGAL::BCC_mesh_3::internal;
namespace PMP = CGAL::Polygon_mesh_processing;

std::string domain_name(Domain d)
{
  return d == Domain::INSIDE ? "inside" : (d == Domain::OUTSIDE ? "outside" : "both");
}

Mesh read_mesh(const std::string& path) { return test_meshes::read_mesh<Mesh>(path); }
using test_meshes::data_dir;

// A closed mesh from triangles (points deduplicated exactly), oriented to bound a volume.
Mesh mesh_from_triangles(const std::vector<std::array<Point, 3> >& triangles)
{
  std::vector<Point> points;
  std::map<Point, std::size_t> index;
  std::vector<std::vector<std::size_t> > polygons;
  for(const auto& t : triangles)
  {
    std::vector<std::size_t> poly;
    for(const Point& p : t)
    {
      const auto it = index.emplace(p, points.size());
      if(it.second)
        points.push_back(p);
      poly.push_back(it.first->second);
    }
    polygons.push_back(poly);
  }
  EXPECT_TRUE(PMP::orient_polygon_soup(points, polygons));
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
  EXPECT_TRUE(CGAL::is_closed(m));
  PMP::orient_to_bound_a_volume(m);
  EXPECT_GT(PMP::volume(m), 0.);
  return m;
}

// The box [lo, hi] with every face cut into a grid of m x m rectangles, each split into two triangles
// (diagonals alternating like a checkerboard).
Mesh box(const std::array<double, 3>& lo, const std::array<double, 3>& hi, int m)
{
  std::vector<std::array<Point, 3> > triangles;
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto at = [&](int i, int j) {
        std::array<double, 3> c;
        c[axis] = side ? hi[axis] : lo[axis];
        c[u] = lo[u] + (hi[u] - lo[u]) * i / m;
        c[v] = lo[v] + (hi[v] - lo[v]) * j / m;
        return Point(c[0], c[1], c[2]);
      };
      for(int i = 0; i < m; ++i)
        for(int j = 0; j < m; ++j)
        {
          const Point a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
          if((i + j) % 2 == 0)
          {
            triangles.push_back({a, b, c});
            triangles.push_back({a, c, d});
          }
          else
          {
            triangles.push_back({a, b, d});
            triangles.push_back({b, c, d});
          }
        }
    }
  return mesh_from_triangles(triangles);
}

// The faces of a triangle mesh as point triples.
std::vector<std::array<Point, 3> > triangles_of(const Mesh& m)
{
  std::vector<std::array<Point, 3> > triangles;
  for(auto f : faces(m))
  {
    std::array<Point, 3> t;
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m))
      t[i++] = m.point(v);
    triangles.push_back(t);
  }
  return triangles;
}

// The box [0, L]^3 with the cubic cavity [L/2 - r, L/2 + r]^3 (both boxes' faces split m x m).
Mesh box_with_cavity(double L, double r, int m)
{
  std::vector<std::array<Point, 3> > triangles = triangles_of(box({0, 0, 0}, {L, L, L}, m));
  const std::vector<std::array<Point, 3> > cavity =
    triangles_of(box({L / 2 - r, L / 2 - r, L / 2 - r}, {L / 2 + r, L / 2 + r, L / 2 + r}, m));
  triangles.insert(triangles.end(), cavity.begin(), cavity.end());
  return mesh_from_triangles(triangles);
}

// The octahedron with tips at the centres of the faces of [0, L]^3.
Mesh octahedron(double L)
{
  const double c = L / 2;
  const Point tip[6] = {Point(0, c, c), Point(L, c, c), Point(c, 0, c), Point(c, L, c), Point(c, c, 0), Point(c, c, L)};
  std::vector<std::array<Point, 3> > triangles;
  for(int x = 0; x < 2; ++x)
    for(int y = 2; y < 4; ++y)
      for(int z = 4; z < 6; ++z)
        triangles.push_back({tip[x], tip[y], tip[z]});
  return mesh_from_triangles(triangles);
}

// The convex hull of lattice nodes of the frame: the octahedron's tips (cell corners) and six cell
// centres near corners of the box.
Mesh hull_of_lattice_nodes(double L)
{
  const double c = L / 2, a = L / 2 - 2.5;
  std::vector<Point> points = {Point(0, c, c), Point(L, c, c), Point(c, 0, c), Point(c, L, c), Point(c, c, 0), Point(c, c, L),
                               Point(c - a, c - a, c - a), Point(c + a, c + a, c - a), Point(c - a, c + a, c + a),
                               Point(c + a, c - a, c + a), Point(c + a, c + a, c + a), Point(c - a, c - a, c + a)};
  Mesh m;
  CGAL::convex_hull_3(points.begin(), points.end(), m);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_TRUE(CGAL::is_triangle_mesh(m));
  return m;
}

// ---- independent checks of a soup ------------------------------------------------------------

// Faces opposite vertex k of a positively oriented tetrahedron, seen from outside.
const int outward[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// No two tetrahedra on one vertex set, every triangle in at most two tetrahedra (on opposite sides),
// and the boundary of the union of the tetrahedra labelled `label` is closed and consistently oriented.
void check_soup_topology(const Soup& soup, int label)
{
  const std::size_t m = soup.tetrahedra.size();
  std::vector<Soup::Tetrahedron> sets(soup.tetrahedra);
  for(auto& s : sets)
    std::sort(s.begin(), s.end());
  std::sort(sets.begin(), sets.end());
  EXPECT_TRUE(std::adjacent_find(sets.begin(), sets.end()) == sets.end()) << "two tetrahedra with the same vertices";

  struct Face
  {
    std::array<std::size_t, 3> key; // sorted
    std::size_t tet;
    int k;
    bool operator<(const Face& o) const { return key < o.key || (key == o.key && tet < o.tet); }
  };
  std::vector<Face> faces;
  faces.reserve(4 * m);
  for(std::size_t t = 0; t < m; ++t)
    for(int k = 0; k < 4; ++k)
    {
      Face f{{soup.tetrahedra[t][outward[k][0]], soup.tetrahedra[t][outward[k][1]], soup.tetrahedra[t][outward[k][2]]}, t, k};
      std::sort(f.key.begin(), f.key.end());
      faces.push_back(f);
    }
  std::sort(faces.begin(), faces.end());
  std::size_t non_manifold = 0;
  std::vector<std::pair<std::size_t, std::size_t> > boundary_edges; // directed
  for(std::size_t i = 0; i < faces.size();)
  {
    std::size_t j = i;
    while(j < faces.size() && faces[j].key == faces[i].key)
      ++j;
    if(j - i > 2)
      ++non_manifold;
    int in_label = 0;
    for(std::size_t x = i; x < j; ++x)
      in_label += soup.subdomain_indices[faces[x].tet] == label;
    if(in_label == 1)
      for(std::size_t x = i; x < j; ++x)
        if(soup.subdomain_indices[faces[x].tet] == label)
        {
          const auto& T = soup.tetrahedra[faces[x].tet];
          const int* o = outward[faces[x].k];
          for(int e = 0; e < 3; ++e)
            boundary_edges.emplace_back(T[o[e]], T[o[(e + 1) % 3]]);
        }
    i = j;
  }
  EXPECT_EQ(non_manifold, 0u) << "triangles in three or more tetrahedra";
  std::vector<std::pair<std::size_t, std::size_t> > reversed;
  reversed.reserve(boundary_edges.size());
  for(const auto& e : boundary_edges)
    reversed.emplace_back(e.second, e.first);
  std::sort(boundary_edges.begin(), boundary_edges.end());
  std::sort(reversed.begin(), reversed.end());
  EXPECT_TRUE(boundary_edges == reversed) << "the boundary of subdomain " << label << " is not closed";
  if(label == 1)
    EXPECT_FALSE(boundary_edges.empty()) << "subdomain 1 has no boundary";
}

double box_volume_of(const Soup& soup)
{
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::max());
  hi.fill(-std::numeric_limits<double>::max());
  for(const auto& T : soup.tetrahedra)
    for(std::size_t v : T)
      for(int i = 0; i < 3; ++i)
      {
        lo[i] = (std::min)(lo[i], soup.points[v][i]);
        hi[i] = (std::max)(hi[i], soup.points[v][i]);
      }
  return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
}

void check_labels(const Soup& soup, Domain domain)
{
  std::size_t count[3] = {0, 0, 0};
  for(int l : soup.subdomain_indices)
    if(l >= 0 && l <= 2)
      ++count[l];
  EXPECT_EQ(count[0] + count[1] + count[2], soup.tetrahedra.size());
  switch(domain)
  {
  case Domain::INSIDE: EXPECT_EQ(count[2], 0u); EXPECT_GT(count[1], 0u); EXPECT_GT(count[0], 0u); break;
  case Domain::OUTSIDE: EXPECT_EQ(count[1], 0u); EXPECT_GT(count[2], 0u); EXPECT_GT(count[0], 0u); break;
  case Domain::BOTH: EXPECT_EQ(count[0], 0u); EXPECT_GT(count[1], 0u); EXPECT_GT(count[2], 0u); break;
  }
}

std::size_t cells_in_domain(const Soup& soup)
{
  return std::size_t(std::count_if(soup.subdomain_indices.begin(), soup.subdomain_indices.end(), [](int l) { return l != 0; }));
}

// ---- (a) the default surface -----------------------------------------------------------------

class Default_surface : public ::testing::TestWithParam<std::tuple<int, Domain> > {};

TEST_P(Default_surface, soup_and_c3t3_are_conforming)
{
  const int depth = std::get<0>(GetParam());
  const Domain domain = std::get<1>(GetParam());
  const Mesh surface = read_mesh(BCC_DEFAULT_SURFACE);
  ASSERT_TRUE(CGAL::is_closed(surface));

  const Soup soup = CGAL::BCC_mesh_3::make_tetrahedron_soup(surface, BP::max_depth(depth).domain(domain));
  std::string why;
  EXPECT_TRUE(BI::is_valid_tetrahedron_soup(soup, &why)) << why;
  check_labels(soup, domain);
  check_soup_topology(soup, domain == Domain::OUTSIDE ? 2 : 1);
  if(domain == Domain::BOTH)
    check_soup_topology(soup, 2);

  Statistics stats;
  const C3t3 c3t3 = CGAL::make_bcc_mesh_3(surface, BP::max_depth(depth).domain(domain).statistics(&stats));
  EXPECT_TRUE(BI::is_valid_c3t3(c3t3, &why)) << why;
  EXPECT_EQ(c3t3.number_of_cells_in_complex(), cells_in_domain(soup));
  EXPECT_EQ(c3t3.triangulation().number_of_finite_cells(), soup.tetrahedra.size());
  EXPECT_GT(c3t3.number_of_facets_in_complex(), 0u);
  EXPECT_GT(stats.octree_leaves, 0u); // the default, graded lattice
  // Without grading: the uniform lattice, 12 tetrahedra per pair of face-adjacent cells and 4 per box face.
  Statistics uniform;
  const Soup uniform_soup = CGAL::BCC_mesh_3::make_tetrahedron_soup(
    surface, BP::max_depth(depth).domain(domain).grading(false).statistics(&uniform));
  EXPECT_TRUE(BI::is_valid_tetrahedron_soup(uniform_soup, &why)) << why;
  EXPECT_EQ(uniform.octree_leaves, 0u);
  EXPECT_EQ(uniform.lattice_tetrahedra, std::size_t(3 * (1 << depth) * (1 << depth) * ((1 << depth) - 1) * 4 +
                                                     6 * (1 << depth) * (1 << depth) * 2));
  EXPECT_LT(stats.lattice_tetrahedra, uniform.lattice_tetrahedra);

  // the same volumes in the soup and the complex; the sides add up to the box
  const double inside = CGAL::BCC_mesh_3::volume(soup, 1), outside = CGAL::BCC_mesh_3::volume(soup, 2),
               rest = CGAL::BCC_mesh_3::volume(soup, 0), box = box_volume_of(soup);
  EXPECT_NEAR(inside + outside + rest, box, 1e-9 * box);
  if(domain != Domain::OUTSIDE)
    EXPECT_NEAR(CGAL::BCC_mesh_3::volume(c3t3, 1), inside, 1e-9 * box);
  if(domain != Domain::INSIDE)
    EXPECT_NEAR(CGAL::BCC_mesh_3::volume(c3t3, 2), outside, 1e-9 * box);
  // the inside part does not depend on the domain asked for
  if(domain != Domain::INSIDE)
  {
    const Soup inside_only = CGAL::BCC_mesh_3::make_tetrahedron_soup(surface, BP::max_depth(depth));
    const double v = CGAL::BCC_mesh_3::volume(inside_only, 1);
    EXPECT_NEAR(domain == Domain::BOTH ? inside : box - outside, v, 1e-9 * box);
  }
  EXPECT_GE(CGAL::BCC_mesh_3::dihedral_statistics(c3t3).min, stats.certified_min_dihedral_deg);
}

INSTANTIATE_TEST_SUITE_P(BCC_pipeline, Default_surface,
                         ::testing::Combine(::testing::Values(4, 5),
                                            ::testing::Values(Domain::INSIDE, Domain::OUTSIDE, Domain::BOTH)),
                         [](const ::testing::TestParamInfo<std::tuple<int, Domain> >& info) {
                           return "depth" + std::to_string(std::get<0>(info.param)) + "_" +
                                  domain_name(std::get<1>(info.param));
                         });

// ---- (b) degenerate placements ---------------------------------------------------------------

// The frame: [0, L]^3 and depth d with L = 2^d - 2 gives cube side 2^d, h = 1, origin (-1, -1, -1).
void check_frame(const Mesh& m, int depth)
{
  BI::Bcc_lattice lattice;
  BI::build_uniform_bcc_lattice(PMP::bbox(m), depth, lattice);
  const int n = 1 << depth;
  ASSERT_EQ(lattice.cells_per_side, n);
  ASSERT_EQ(lattice.cube_side, double(n));
  for(int i = 0; i < 3; ++i)
    ASSERT_EQ(lattice.origin[i], -1.);
  const std::size_t corners = std::size_t(n + 1) * (n + 1) * (n + 1);
  ASSERT_EQ(lattice.nodes.size(), corners + std::size_t(n) * n * n);
  std::size_t bad = 0;
  for(std::size_t v = 0; v < lattice.nodes.size(); ++v)
    for(int i = 0; i < 3; ++i)
    {
      const double x = lattice.nodes[v][i] + (v < corners ? 0. : 0.5);
      bad += (x != std::floor(x));
    }
  ASSERT_EQ(bad, 0u) << "lattice nodes are not on the integer / half-integer grid";
}

struct Degenerate_case
{
  std::string name;
  std::function<Mesh(double)> make;
  bool exact_volume;
};

class Degenerate : public ::testing::TestWithParam<std::tuple<int, int> > {};

std::vector<Degenerate_case> degenerate_cases()
{
  return {
    {"cube_on_lattice_planes", [](double L) { return box({0, 0, 0}, {L, L, L}, 1); }, true},
    {"cube_faces_split_on_lattice_edges", [](double L) { return box({0, 0, 0}, {L, L, L}, int(L)); }, true},
    {"cube_faces_split_through_cut_points", [](double L) { return box({0, 0, 0}, {L, L, L}, 2 * int(L)); }, true},
    {"cube_with_cavity_on_lattice_planes", [](double L) { return box_with_cavity(L, 3, 1); }, true},
    {"cube_with_cavity_on_centre_planes", [](double L) { return box_with_cavity(L, 3.5, 2); }, true},
    {"octahedron_on_lattice_nodes", [](double L) { return octahedron(L); }, false},
    {"hull_of_lattice_nodes", [](double L) { return hull_of_lattice_nodes(L); }, false},
  };
}

TEST_P(Degenerate, valid_meshes_with_the_right_volume)
{
  const int depth = std::get<0>(GetParam());
  const Degenerate_case c = degenerate_cases()[std::size_t(std::get<1>(GetParam()))];
  const double L = double((1 << depth) - 2);
  const Mesh input = c.make(L);
  check_frame(input, depth);
  const double input_volume = PMP::volume(input);

  // The cases are degenerate with respect to the uniform lattice: no grading, so that they stay so.
  Statistics stats;
  const Soup soup =
    CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(depth).grading(false).statistics(&stats));
  std::string why;
  EXPECT_TRUE(BI::is_valid_tetrahedron_soup(soup, &why)) << c.name << ": " << why;
  check_soup_topology(soup, 1);
  const C3t3 c3t3 = CGAL::make_bcc_mesh_3(input, BP::max_depth(depth).grading(false));
  EXPECT_TRUE(BI::is_valid_c3t3(c3t3, &why)) << c.name << ": " << why;

  const double inside = CGAL::BCC_mesh_3::volume(c3t3, 1);
  EXPECT_NEAR(inside, input_volume, 0.01 * input_volume) << c.name;
  if(c.exact_volume)
    EXPECT_NEAR(inside, input_volume, 1e-9 * input_volume) << c.name;
  const double min_angle = CGAL::BCC_mesh_3::dihedral_statistics(c3t3).min;
  EXPECT_GE(min_angle, stats.certified_min_dihedral_deg) << c.name;
  EXPECT_GT(min_angle, 0.) << c.name;

  // both sides: valid, and the outside part fills the rest of the box
  Statistics both_stats;
  const Soup both = CGAL::BCC_mesh_3::make_tetrahedron_soup(
    input, BP::max_depth(depth).grading(false).domain(Domain::BOTH).statistics(&both_stats));
  EXPECT_TRUE(BI::is_valid_tetrahedron_soup(both, &why)) << c.name << ": " << why;
  check_soup_topology(both, 2);
  EXPECT_NEAR(CGAL::BCC_mesh_3::volume(both, 1), inside, 1e-9 * input_volume) << c.name;
  EXPECT_NEAR(CGAL::BCC_mesh_3::volume(both, 2), box_volume_of(both) - inside, 1e-9 * box_volume_of(both)) << c.name;
  EXPECT_GE(CGAL::BCC_mesh_3::dihedral_statistics(both).min, both_stats.certified_min_dihedral_deg) << c.name;

  // The graded lattice on the same input: valid, closed, within its bound; the lambda snap of coarse
  // nodes costs some volume there (a snap moves the surface by up to lambda of a coarse edge).
  Statistics graded_stats;
  const Soup graded =
    CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(depth).domain(Domain::BOTH).statistics(&graded_stats));
  EXPECT_TRUE(BI::is_valid_tetrahedron_soup(graded, &why)) << c.name << " (graded): " << why;
  check_soup_topology(graded, 1);
  check_soup_topology(graded, 2);
  EXPECT_NEAR(CGAL::BCC_mesh_3::volume(graded, 1), input_volume, 0.02 * input_volume) << c.name;
  EXPECT_GE(CGAL::BCC_mesh_3::dihedral_statistics(graded).min, graded_stats.certified_min_dihedral_deg) << c.name;
  std::cout << c.name << " depth " << depth << ": " << c3t3.number_of_cells_in_complex() << " tets, volume "
            << inside << " / " << input_volume << ", min dihedral " << min_angle << ", snapped "
            << stats.snapped_nodes << ", cut edges " << stats.cut_edges << "; graded volume "
            << CGAL::BCC_mesh_3::volume(graded, 1) << "\n";
}

INSTANTIATE_TEST_SUITE_P(BCC_pipeline, Degenerate,
                         ::testing::Combine(::testing::Values(4, 5), ::testing::Range(0, 7)),
                         [](const ::testing::TestParamInfo<std::tuple<int, int> >& info) {
                           return degenerate_cases()[std::size_t(std::get<1>(info.param))].name + "_depth" +
                                  std::to_string(std::get<0>(info.param));
                         });

// ---- (c) a cut exactly at lambda ---------------------------------------------------------------

// The box [x0, 14] x [0, 14] x [0, 14] and a tiny tetrahedron in the slab 0 <= x <= 0.1 that keeps the
// bounding box [0, 14]^3 (so the lattice is the integer one) without containing a node or touching a
// cut edge. The face x = x0 cuts the x-edges (-0.5, y, z)-(0.5, y, z) between cell centres at x0 + 0.5
// from the outside end, and the cell edges (0, y, z)-(1, y, z) at x0 from their outside end.
Mesh box_with_face_at(double x0)
{
  std::vector<std::array<Point, 3> > triangles = triangles_of(box({x0, 0, 0}, {14, 14, 14}, 1));
  const Point p(0, 6.6, 6.6), q(0.1, 6.6, 6.6), r(0.1, 6.8, 6.6), s(0.1, 6.6, 6.8);
  triangles.push_back({p, q, r});
  triangles.push_back({p, r, s});
  triangles.push_back({p, s, q});
  triangles.push_back({q, s, r});
  return mesh_from_triangles(triangles);
}

typedef BI::Triangle_mesh_oracle<Mesh, K, Mesh::Property_map<Mesh::Vertex_index, Point> > Oracle;

struct Snap_run
{
  std::vector<std::int8_t> signs;
  std::vector<BI::Coord3> nodes;
  std::size_t snapped = 0;
  Soup soup;
};

Snap_run run_by_hand(const Mesh& input, double lambda)
{
  const Oracle oracle(input, input.points(), K());
  BI::Mesher_settings settings;
  settings.lambda = lambda;
  settings.max_depth = 4;
  BI::BCC_mesher_3<Oracle> mesher(oracle, settings);
  Snap_run r;
  mesher(PMP::bbox(input), BI::surface_triangles(input, input.points()), r.soup);
  r.signs = mesher.signs();
  r.nodes = mesher.lattice_nodes();
  r.snapped = mesher.statistics().snapped_nodes;
  return r;
}

// Nodes whose snapping is decided by a tie at relative position exactly x0 (x0 < 0.5): the corners
// (0, y, z) outside (cell edges cut at x0 from them), and the cell centres (0.5, y, z) inside when
// `centres_tie` (centre edges cut at 0.5 - x0 = x0 from them); y, z strictly inside the face.
void check_tie(double x0, double lambda_tie, std::size_t expected_ties, bool centres_tie)
{
  const Mesh input = box_with_face_at(x0);
  check_frame(input, 4);
  const auto is_tie_centre = [](const BI::Coord3& p) {
    return p[0] == 0.5 && p[1] > 0 && p[1] < 14 && p[2] > 0 && p[2] < 14;
  };
  const auto is_tie_corner = [](const BI::Coord3& p) {
    return p[0] == 0 && p[1] > 0 && p[1] < 14 && p[2] > 0 && p[2] < 14;
  };

  const Snap_run tie = run_by_hand(input, lambda_tie);
  const Snap_run above = run_by_hand(input, std::nextafter(lambda_tie, 1.));
  const Snap_run below = run_by_hand(input, std::nextafter(lambda_tie, 0.));
  const Snap_run hair = run_by_hand(input, lambda_tie + 1e-12);
  EXPECT_EQ(tie.snapped, 0u) << "a cut exactly at lambda must not snap";
  EXPECT_EQ(below.snapped, 0u);
  EXPECT_EQ(above.snapped, expected_ties);
  EXPECT_EQ(hair.snapped, expected_ties);

  ASSERT_EQ(tie.nodes.size(), above.nodes.size());
  std::size_t centres = 0, corners = 0, others_changed = 0;
  for(std::size_t v = 0; v < tie.nodes.size(); ++v)
  {
    const BI::Coord3& p = tie.nodes[v];
    if(is_tie_centre(p))
    {
      ++centres;
      EXPECT_EQ(tie.signs[v], 1) << p[0] << " " << p[1] << " " << p[2];
      EXPECT_EQ(above.signs[v], centres_tie ? 0 : 1) << p[0] << " " << p[1] << " " << p[2];
      EXPECT_EQ(hair.signs[v], above.signs[v]);
    }
    else if(is_tie_corner(p))
    {
      ++corners;
      EXPECT_EQ(tie.signs[v], -1) << p[0] << " " << p[1] << " " << p[2];
      EXPECT_EQ(above.signs[v], 0) << p[0] << " " << p[1] << " " << p[2];
      EXPECT_EQ(hair.signs[v], above.signs[v]);
    }
    else
      others_changed += tie.signs[v] != above.signs[v] || tie.signs[v] != hair.signs[v];
    EXPECT_EQ(tie.signs[v], below.signs[v]);
  }
  EXPECT_EQ(centres, 14u * 14u);
  EXPECT_EQ(corners, 13u * 13u);
  EXPECT_EQ(others_changed, 0u);

  // the tie leaves cut points exactly at x0 (t = lambda), and every run gives valid soups
  const bool has_cut_at_x0 = std::any_of(tie.soup.points.begin(), tie.soup.points.end(),
                                         [&](const Point& p) { return p.x() == x0; });
  EXPECT_TRUE(has_cut_at_x0);
  for(const Snap_run* r : {&tie, &above, &below, &hair})
  {
    std::string why;
    EXPECT_TRUE(BI::is_valid_tetrahedron_soup(r->soup, &why)) << why;
    BI::Mesher_settings settings;
    settings.lambda = lambda_tie;
    settings.max_depth = 4;
    EXPECT_GE(CGAL::BCC_mesh_3::dihedral_statistics(r->soup).min, BI::certified_min_dihedral_deg(settings));
  }
  // the public path reports the same counts
  Statistics s_tie, s_hair;
  CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(4).lambda(lambda_tie).statistics(&s_tie));
  CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(4).lambda(lambda_tie + 1e-12).statistics(&s_hair));
  EXPECT_EQ(s_tie.snapped_nodes, 0u);
  EXPECT_EQ(s_hair.snapped_nodes, expected_ties);
}

TEST(BCC_pipeline, cut_exactly_at_lambda_does_not_snap)
{
  // x0 = 0.25: the centre edges are cut at 0.25 from the inside centre, the cell edges at 0.25 from
  // the outside corner: 196 + 169 ties at lambda = 0.25.
  check_tie(0.25, 0.25, 14 * 14 + 13 * 13, true);
}

TEST(BCC_pipeline, cut_exactly_at_default_lambda_does_not_snap)
{
  // x0 = 0.2 (the double): cell edges cut at exactly 0.2 from the outside corner, compared with the
  // double 0.2; the centre edges are cut at 0.3 from the inside centre (no tie).
  check_tie(0.2, 0.2, 13 * 13, false);
}

// The crossing nearest to p over every face, by the rules of Triangle_mesh_oracle::crossing(): the faces the
// segment meets with p and q strictly on either side of their plane, the nearest position, the smallest plane
// among equal positions; none gives the midpoint crossing.
BI::Crossing_parameter crossing_over_all_faces(const Mesh& m, const BI::Coord3& p, const BI::Coord3& q)
{
  const Point pp(p[0], p[1], p[2]), qq(q[0], q[1], q[2]);
  bool found = false;
  BI::Crossing_parameter best;
  for(const auto& t : triangles_of(m))
  {
    const CGAL::Orientation op = CGAL::orientation(t[0], t[1], t[2], pp), oq = CGAL::orientation(t[0], t[1], t[2], qq);
    if(!CGAL::do_intersect(K::Segment_3(pp, qq), K::Triangle_3(t[0], t[1], t[2])) || op == CGAL::COPLANAR ||
       oq == CGAL::COPLANAR || op == oq)
      continue;
    std::array<BI::Coord3, 3> plane;
    for(std::size_t i = 0; i < 3; ++i)
      plane[i] = {t[i].x(), t[i].y(), t[i].z()};
    const BI::Crossing_parameter c(p, q, plane);
    const CGAL::Comparison_result r = found ? BI::compare_positions(c, true, best, true) : CGAL::SMALLER;
    if(r == CGAL::SMALLER || (r == CGAL::EQUAL && c.plane < best.plane))
    {
      best = c;
      found = true;
    }
  }
  return found ? best : BI::midpoint_crossing(p, q);
}

// The oracle answers a batch of segments by runs of nearby segments sharing one tree query: each answer must be
// the one over every face, whatever run the segment falls in. Segments of random length and direction near the
// surface of a box with a cavity (ordered along x, so that runs form, and shuffled), and lattice-aligned ones through
// the faces' edges and corners (the ties between faces).
TEST(BCC_pipeline, oracle_crossings_by_runs_are_those_over_every_face)
{
  const Mesh input = box_with_cavity(8, 2, 4);
  const Oracle oracle(input, input.points(), K());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::array<BI::Coord3, 2> > segments;
  while(segments.size() < 3000)
  {
    const BI::Coord3 p = {-1 + 10 * u(rng), -1 + 10 * u(rng), -1 + 10 * u(rng)};
    const double length = segments.size() % 3 ? 0.5 * u(rng) : 3 * u(rng);
    const BI::Coord3 q = {p[0] + length * (2 * u(rng) - 1), p[1] + length * (2 * u(rng) - 1), p[2] + length * (2 * u(rng) - 1)};
    if(oracle.sign(p) == CGAL::POSITIVE && oracle.sign(q) == CGAL::NEGATIVE)
      segments.push_back({p, q});
  }
  std::sort(segments.begin(), segments.end());
  std::size_t aligned = 0;
  for(int i = 0; i <= 8; ++i)
    for(int j = 0; j <= 8; ++j)
      for(const std::array<BI::Coord3, 2>& s : {std::array<BI::Coord3, 2>{{{i * 1., j * 1., 0.5}, {i * 1., j * 1., -0.5}}},
                                                std::array<BI::Coord3, 2>{{{0.5, i * 1., j * 1.}, {-0.5, i * 1., j * 1.}}},
                                                std::array<BI::Coord3, 2>{{{i * 1., 3.5, j * 1.}, {i * 1., 4.5, j * 1.}}}})
        if(oracle.sign(s[0]) == CGAL::POSITIVE && oracle.sign(s[1]) == CGAL::NEGATIVE)
        {
          segments.push_back(s);
          ++aligned;
        }
  EXPECT_GT(aligned, 50u);
  for(const bool shuffled : {false, true})
  {
    if(shuffled)
      std::shuffle(segments.begin(), segments.end(), rng);
    std::vector<BI::Crossing_parameter> batch;
    oracle.crossings(segments, batch);
    ASSERT_EQ(batch.size(), segments.size());
    for(std::size_t i = 0; i < segments.size(); ++i)
    {
      const BI::Crossing_parameter expected = crossing_over_all_faces(input, segments[i][0], segments[i][1]);
      EXPECT_EQ(batch[i].plane, expected.plane) << i << (shuffled ? " shuffled" : "");
      EXPECT_EQ(batch[i].t(), expected.t()) << i << (shuffled ? " shuffled" : "");
    }
  }
}

// ---- (d) the public meshes -----------------------------------------------------------------------

class Public_mesh : public ::testing::TestWithParam<std::string> {};

TEST_P(Public_mesh, depth_6_is_valid_and_certified)
{
  const std::string path = data_dir() + "/meshes/" + GetParam() + ".off";
  const Mesh input = read_mesh(path);
  ASSERT_TRUE(CGAL::is_closed(input)) << path;
  const double input_volume = PMP::volume(input);
  ASSERT_GT(input_volume, 0.);

  Statistics stats;
  CGAL::Real_timer timer;
  timer.start();
  const C3t3 c3t3 = CGAL::make_bcc_mesh_3(input, BP::max_depth(6).statistics(&stats));
  timer.stop();
  std::string why;
  EXPECT_TRUE(BI::is_valid_c3t3(c3t3, &why)) << why;
  const double volume = CGAL::BCC_mesh_3::volume(c3t3, 1);
  const double error = std::abs(volume - input_volume) / input_volume;
  const double min_angle = CGAL::BCC_mesh_3::dihedral_statistics(c3t3).min;
  EXPECT_LT(error, 0.01);
  // The default (graded) lattice promises the paper's 5.71 degrees, enforced by the extra snap.
  EXPECT_GT(stats.certified_min_dihedral_deg, 5.71);
  EXPECT_GE(min_angle, stats.certified_min_dihedral_deg);
  EXPECT_GT(stats.octree_leaves, 0u);

  std::ostringstream os;
  os << std::fixed << std::setprecision(3) << GetParam() << ": " << c3t3.number_of_cells_in_complex()
     << " tets, min dihedral " << min_angle << " deg (certified " << stats.certified_min_dihedral_deg
     << "), volume error " << std::setprecision(4) << 100 * error << " %, snapped " << stats.snapped_nodes
     << " + " << stats.angle_bound_snapped_nodes << " (farthest " << stats.max_angle_bound_snap_distance
     << " of an edge), steiner " << stats.steiner_points << "; times (s):" << std::setprecision(3);
  for(const auto& t : stats.timings_s)
    os << " " << t.first << " " << t.second;
  os << "; total " << timer.time();
  std::cout << os.str() << std::endl;
}

// The two uniform-boundary modes (soup path: the C3T3 is covered above): valid, conforming, closed,
// above their certified 10 degrees, and the volume of the input.
TEST_P(Public_mesh, depth_6_uniform_surface_and_no_grading_are_valid_and_certified)
{
  const std::string path = data_dir() + "/meshes/" + GetParam() + ".off";
  const Mesh input = read_mesh(path);
  const double input_volume = PMP::volume(input);
  for(const bool grading : {true, false})
  {
    Statistics stats;
    const Soup soup = CGAL::BCC_mesh_3::make_tetrahedron_soup(
      input, BP::max_depth(6).uniform_surface(true).grading(grading).statistics(&stats));
    const char* mode = grading ? "uniform surface" : "no grading";
    std::string why;
    EXPECT_TRUE(BI::is_valid_tetrahedron_soup(soup, &why)) << mode << ": " << why;
    check_soup_topology(soup, 1);
    EXPECT_GE(stats.certified_min_dihedral_deg, 10.) << mode;
    const double min_angle = CGAL::BCC_mesh_3::dihedral_statistics(soup).min;
    EXPECT_GT(min_angle, stats.certified_min_dihedral_deg) << mode;
    const double error = std::abs(CGAL::BCC_mesh_3::volume(soup, 1) - input_volume) / input_volume;
    EXPECT_LT(error, 0.01) << mode;
    std::cout << GetParam() << " " << mode << ": " << std::count(soup.subdomain_indices.begin(), soup.subdomain_indices.end(), 1)
              << " tets, min dihedral " << min_angle << ", volume error " << 100 * error << " %, extra snaps "
              << stats.angle_bound_snapped_nodes << " (farthest " << stats.max_angle_bound_snap_distance << ")\n";
  }
}

INSTANTIATE_TEST_SUITE_P(BCC_pipeline, Public_mesh,
                         ::testing::Values("bunny00", "armadillo", "dino", "elephant", "fandisk"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// ---- (e) determinism -------------------------------------------------------------------------------

TEST(BCC_pipeline, same_input_gives_identical_soups)
{
  const Mesh surface = read_mesh(BCC_DEFAULT_SURFACE);
  const Soup a = CGAL::BCC_mesh_3::make_tetrahedron_soup(surface, BP::max_depth(5).domain(Domain::BOTH));
  const Soup b = CGAL::BCC_mesh_3::make_tetrahedron_soup(surface, BP::max_depth(5).domain(Domain::BOTH));
  ASSERT_EQ(a.points.size(), b.points.size());
  std::size_t differing_points = 0;
  for(std::size_t i = 0; i < a.points.size(); ++i)
    differing_points += !(a.points[i].x() == b.points[i].x() && a.points[i].y() == b.points[i].y() &&
                          a.points[i].z() == b.points[i].z());
  EXPECT_EQ(differing_points, 0u);
  EXPECT_TRUE(a.tetrahedra == b.tetrahedra);
  EXPECT_TRUE(a.subdomain_indices == b.subdomain_indices);
}

// The parallel stages (parallel.h) must not change a bit of the output: the Medit file of bunny00 (exact
// signs) and of the self-intersecting cow (winding number) is the same for 1, 2, 3 and all threads, with
// the default bound and with a bound of 12 degrees that makes the extra snap work through several rounds.
TEST(BCC_pipeline, output_is_byte_identical_for_every_thread_count)
{
#ifndef CGAL_LINKED_WITH_TBB
  ADD_FAILURE() << "built without TBB: only one thread can run (scripts/setup.sh installs libtbb-dev)";
#endif
  for(const std::string name : {"bunny00", "cow"})
  {
    std::vector<K::Point_3> points;
    std::vector<std::vector<std::size_t> > polygons;
    ASSERT_TRUE(CGAL::IO::read_polygon_soup(data_dir() + "/meshes/" + name + ".off", points, polygons)) << name;
    for(const double bound : {-1., 12.})
    {
      std::string reference;
      for(const int threads : {1, 2, 3, 0})
      {
        CGAL::BCC_mesh_3::Statistics stats;
        const Soup soup = CGAL::BCC_mesh_3::make_tetrahedron_soup(
          points, polygons, BP::max_depth(6).angle_bound(bound).threads(threads).statistics(&stats));
        std::ostringstream os;
        ASSERT_TRUE(CGAL::BCC_mesh_3::IO::write_medit(os, soup)) << name;
        if(threads == 1)
        {
          reference = os.str();
          std::cout << name << " bound " << stats.certified_min_dihedral_deg << ": " << soup.tetrahedra.size()
                    << " tets, extra snaps " << stats.angle_bound_snapped_nodes << "\n";
          if(bound > 0)
            EXPECT_GT(stats.angle_bound_snapped_nodes, 0u) << name << ": the extra snap was not exercised";
        }
        else
          EXPECT_TRUE(os.str() == reference) << name << ", bound " << bound << ", " << threads << " threads";
      }
    }
  }
}

// The output depends on the geometry only: the same mesh (same vertices in the same order, same faces
// in the same order and orientation) in which every face starts at another of its vertices gives the
// same soup. Every decision is an exact predicate; a cut point is constructed from t rounded once.
TEST(BCC_pipeline, same_geometry_with_rotated_face_vertices_gives_identical_soups)
{
  const Mesh surface = read_mesh(BCC_DEFAULT_SURFACE);
  Mesh copy;
  for(auto v : vertices(surface))
    copy.add_vertex(surface.point(v));
  std::size_t rotated = 0;
  for(auto f : faces(surface))
  {
    std::vector<Mesh::Vertex_index> vs;
    for(auto v : vertices_around_face(halfedge(f, surface), surface))
      vs.push_back(Mesh::Vertex_index(std::uint32_t(v)));
    ASSERT_EQ(vs.size(), 3u);
    const auto g = copy.add_face(vs[1], vs[2], vs[0]);
    ASSERT_TRUE(g != Mesh::null_face());
    rotated += source(halfedge(g, copy), copy) != source(halfedge(f, surface), surface);
  }
  ASSERT_GT(rotated, 0u) << "the copy must start its faces at other vertices";
  ASSERT_TRUE(CGAL::is_closed(copy));
  const Soup a = CGAL::BCC_mesh_3::make_tetrahedron_soup(surface, BP::max_depth(5).domain(Domain::BOTH));
  const Soup c = CGAL::BCC_mesh_3::make_tetrahedron_soup(copy, BP::max_depth(5).domain(Domain::BOTH));
  ASSERT_EQ(c.points.size(), a.points.size());
  std::size_t moved = 0, first_moved = 0;
  for(std::size_t i = 0; i < a.points.size(); ++i)
    if(!(a.points[i] == c.points[i]) && moved++ == 0)
      first_moved = i;
  std::size_t other_tets = 0, first_other = 0;
  for(std::size_t t = 0; t < (std::min)(a.tetrahedra.size(), c.tetrahedra.size()); ++t)
    if(a.tetrahedra[t] != c.tetrahedra[t] && other_tets++ == 0)
      first_other = t;
  EXPECT_EQ(moved, 0u) << "points that differ; the first: " << first_moved << " at " << a.points[first_moved]
                       << " vs " << c.points[first_moved];
  EXPECT_EQ(c.tetrahedra.size(), a.tetrahedra.size());
  EXPECT_EQ(other_tets, 0u) << "tetrahedra that differ; the first: " << first_other;
  EXPECT_TRUE(c.subdomain_indices == a.subdomain_indices);
}

// ---- (f) bad input ---------------------------------------------------------------------------------

template <class F>
void expect_invalid_argument(const F& f, const std::string& keyword, const std::string& what)
{
  try
  {
    f();
    ADD_FAILURE() << what << ": no exception";
  }
  catch(const std::invalid_argument& e)
  {
    const std::string message = e.what();
    EXPECT_FALSE(message.empty()) << what;
    EXPECT_NE(message.find(keyword), std::string::npos) << what << ": message \"" << message << "\"";
  }
  catch(const std::exception& e)
  {
    ADD_FAILURE() << what << ": wrong exception type (" << e.what() << ")";
  }
  catch(...)
  {
    ADD_FAILURE() << what << ": unknown exception";
  }
}

TEST(BCC_pipeline, bad_input_is_rejected)
{
  const Mesh empty;
  expect_invalid_argument([&] { CGAL::BCC_mesh_3::make_tetrahedron_soup(empty); }, "no faces", "empty mesh (soup)");
  expect_invalid_argument([&] { CGAL::make_bcc_mesh_3(empty); }, "no faces", "empty mesh (c3t3)");

  Mesh open = read_mesh(BCC_DEFAULT_SURFACE);
  CGAL::Euler::remove_face(halfedge(*faces(open).begin(), open), open);
  ASSERT_FALSE(CGAL::is_closed(open));
  // (the automatic inside test meshes it with the winding number: test_robust_input)
  const auto exact = BP::max_depth(4).inside_test(CGAL::BCC_mesh_3::Inside_test::EXACT_SIDE_OF_TRIANGLE_MESH);
  expect_invalid_argument([&] { CGAL::BCC_mesh_3::make_tetrahedron_soup(open, exact); }, "not closed",
                          "open mesh, exact inside test (soup)");
  expect_invalid_argument([&] { CGAL::make_bcc_mesh_3(open, exact); }, "not closed",
                          "open mesh, exact inside test (c3t3)");

  // a closed tetrahedron whose four vertices coincide
  Mesh point;
  const Point p(1, 2, 3);
  const Mesh::Vertex_index v0 = point.add_vertex(p), v1 = point.add_vertex(p), v2 = point.add_vertex(p),
                           v3 = point.add_vertex(p);
  point.add_face(v0, v2, v1);
  point.add_face(v0, v1, v3);
  point.add_face(v0, v3, v2);
  point.add_face(v1, v2, v3);
  ASSERT_TRUE(CGAL::is_closed(point));
  expect_invalid_argument([&] { CGAL::BCC_mesh_3::make_tetrahedron_soup(point, exact); }, "extent",
                          "coincident points (soup)");
  expect_invalid_argument([&] { CGAL::make_bcc_mesh_3(point, exact); }, "extent", "coincident points (c3t3)");

  // a polygon soup that bounds no volume
  const std::vector<Point> points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
  const std::vector<std::vector<std::size_t> > one_triangle = {{0, 1, 2}};
  expect_invalid_argument([&] { CGAL::BCC_mesh_3::make_tetrahedron_soup(points, one_triangle, BP::max_depth(4)); },
                          "encloses no volume", "open polygon soup");
  const std::vector<std::vector<std::size_t> > no_polygons;
  expect_invalid_argument([&] { CGAL::make_bcc_mesh_3(points, no_polygons, BP::max_depth(4)); }, "faces",
                          "empty polygon soup");
}

TEST(BCC_pipeline, bad_options_are_rejected)
{
  const Mesh input = octahedron(14);
  for(double lambda : {0., 0.5, -0.1, 0.7, 1., std::nan("")})
  {
    expect_invalid_argument([&] { CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(4).lambda(lambda)); },
                            "lambda", "lambda " + std::to_string(lambda) + " (soup)");
    expect_invalid_argument([&] { CGAL::make_bcc_mesh_3(input, BP::lambda(lambda).max_depth(4)); }, "lambda",
                            "lambda " + std::to_string(lambda) + " (c3t3)");
  }
  for(int depth : {-1, 0, 1, 11, 30})
  {
    expect_invalid_argument([&] { CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(depth)); }, "max_depth",
                            "max_depth " + std::to_string(depth) + " (soup)");
    expect_invalid_argument([&] { CGAL::make_bcc_mesh_3(input, BP::max_depth(depth)); }, "max_depth",
                            "max_depth " + std::to_string(depth) + " (c3t3)");
  }
  expect_invalid_argument([&] { CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(4).threads(-1)); },
                          "threads", "threads -1");
  // the limits themselves are accepted
  for(double lambda : {1e-3, 0.499})
    EXPECT_NO_THROW(CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(2).lambda(lambda))) << lambda;
  EXPECT_NO_THROW(CGAL::BCC_mesh_3::make_tetrahedron_soup(input, BP::max_depth(2)));
}

} // namespace
