// Robust inside/outside (issue 5): corrupted versions of the public meshes elephant and bunny00,
// written here, one per defect class, each meshed through the automatic inside test (and the winding number forced where the automatic
// choice is the exact path), must give a valid conforming mesh, the certified angle bound and a
// volume within a stated tolerance of the intended solid; inputs that enclose no volume must be
// rejected with a message. The open, self-intersecting ChineseDragon-10kv and the self-intersecting
// cow must mesh with the bound and a plausible volume. Coordinates scaled by 1e-6 and 1e6 and
// translated by 1e6 give the same mesh up to the transform.

#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/BCC_mesh_3/internal/local_frame.h>
#include <CGAL/BCC_mesh_3/internal/oracles/Winding_number_oracle.h>
#include <CGAL/BCC_mesh_3/internal/polygon_soup_is_mesh.h>
#include <CGAL/BCC_mesh_3/internal/validation.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef std::vector<std::size_t> Polygon;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace BCC = CGAL::BCC_mesh_3;
namespace PMP = CGAL::Polygon_mesh_processing;
using BCC::Inside_test;

struct Soup
{
  std::vector<Point> points;
  std::vector<Polygon> polygons;
};

std::string mesh_path(const std::string& name)
{
  const char* env = std::getenv("BCC_DATA_DIR");
  return ((env != nullptr && *env != '\0') ? std::string(env) : std::string(BCC_DEFAULT_DATA_DIR)) + "/meshes/" +
         name + ".off";
}

Soup read_soup(const std::string& name)
{
  Soup s;
  if(!CGAL::IO::read_polygon_soup(mesh_path(name), s.points, s.polygons) || s.polygons.empty())
    throw std::runtime_error("cannot read " + mesh_path(name) + " (scripts/setup.sh installs the public meshes)");
  return s;
}

// The corruptions are applied to elephant (5,558 faces: fast), the holes also to bunny00.
const Soup& base_mesh()
{
  static const Soup s = read_soup("elephant");
  return s;
}

Mesh to_mesh(const Soup& s)
{
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(s.points, s.polygons, m);
  return m;
}

double base_volume()
{
  static const double v = PMP::volume(to_mesh(base_mesh()));
  return v;
}

Point centroid(const Soup& s)
{
  double c[3] = {0, 0, 0};
  for(const Point& p : s.points)
    for(int k = 0; k < 3; ++k)
      c[k] += p[k] / double(s.points.size());
  return Point(c[0], c[1], c[2]);
}

// The points of `s` moved by x -> center + scale (x - center) + shift, polygons appended to `out`.
void append_transformed(const Soup& s, const Point& center, double scale, const K::Vector_3& shift, Soup& out)
{
  const std::size_t offset = out.points.size();
  for(const Point& p : s.points)
    out.points.push_back(center + scale * (p - center) + shift);
  for(Polygon poly : s.polygons)
  {
    for(std::size_t& v : poly)
      v += offset;
    out.polygons.push_back(poly);
  }
}

Soup with_faces_removed(const Soup& s, std::size_t every)
{
  Soup r = s;
  r.polygons.clear();
  for(std::size_t i = 0; i < s.polygons.size(); ++i)
    if(i % every != every / 2)
      r.polygons.push_back(s.polygons[i]);
  return r;
}

// All faces within `rings` rings of the vertices `seeds` removed: holes a few triangles wide.
Soup with_holes(const Soup& s, const std::vector<std::size_t>& seeds, int rings)
{
  std::vector<bool> marked(s.points.size(), false);
  for(std::size_t v : seeds)
    marked[v] = true;
  for(int r = 0; r < rings; ++r)
  {
    std::vector<bool> next = marked;
    for(const Polygon& p : s.polygons)
      if(std::any_of(p.begin(), p.end(), [&](std::size_t v) { return marked[v]; }))
        for(std::size_t v : p)
          next[v] = true;
    marked = next;
  }
  Soup h = s;
  h.polygons.clear();
  for(const Polygon& p : s.polygons)
    if(!std::all_of(p.begin(), p.end(), [&](std::size_t v) { return marked[v]; }))
      h.polygons.push_back(p);
  return h;
}

struct Meshed
{
  BCC::Tetrahedron_soup<Point> mesh;
  BCC::Statistics stats;
  double volume = 0;
  double min_dihedral = 0;
};

constexpr int depth = 6;

Meshed mesh(const Soup& s, Inside_test test = Inside_test::AUTOMATIC, int max_depth = depth, bool smoothing = true)
{
  Meshed r;
  r.mesh = BCC::make_tetrahedron_soup(
    s.points, s.polygons,
    BCC::parameters::max_depth(max_depth).inside_test(test).smoothing(smoothing).statistics(&r.stats));
  std::string why;
  EXPECT_TRUE(BCC::internal::is_valid_tetrahedron_soup(r.mesh, &why)) << why;
  r.volume = BCC::volume(r.mesh, BCC::inside_subdomain_index);
  r.min_dihedral = BCC::dihedral_statistics(r.mesh).min;
  EXPECT_GE(r.min_dihedral, r.stats.certified_min_dihedral_deg);
  return r;
}

// Meshes `s` and checks the volume against `intended` within `tolerance` (relative).
Meshed expect_solid(const std::string& what, const Soup& s, double intended, double tolerance, Inside_test test,
                 bool winding_number_expected)
{
  const Meshed r = mesh(s, test);
  EXPECT_EQ(r.stats.winding_number, winding_number_expected) << what;
  EXPECT_NEAR(r.volume / intended, 1., tolerance) << what;
  std::cout << "[ robust   ] " << what << (r.stats.winding_number ? " (winding number)" : " (exact)")
            << ": volume " << r.volume << " vs intended " << intended << " (" << 100 * (r.volume / intended - 1)
            << "%), min dihedral " << r.min_dihedral << " deg >= " << r.stats.certified_min_dihedral_deg << std::endl;
  return r;
}

// The lattice at depth 5 rounds off thin parts: 1.5% of the intended volume covers it (the clean
// input is within 0.6%); the corruptions must not cost more than that.
constexpr double volume_tolerance = 0.015;

TEST(Robust_input, Clean_input_exact_and_winding_number_agree)
{
  const Meshed exact = expect_solid("clean", base_mesh(), base_volume(), volume_tolerance, Inside_test::AUTOMATIC, false);
  const Meshed wn = expect_solid("clean, winding number forced", base_mesh(), base_volume(), volume_tolerance,
                              Inside_test::WINDING_NUMBER, true);
  EXPECT_NEAR(exact.volume / wn.volume, 1., 1e-3);
}

TEST(Robust_input, Holes)
{
  const Soup& b = base_mesh();
  const Soup holes = with_holes(b, {0, b.points.size() / 3, 2 * b.points.size() / 3}, 3);
  ASSERT_LT(holes.polygons.size(), b.polygons.size());
  expect_solid("holes (" + std::to_string(b.polygons.size() - holes.polygons.size()) + " faces removed)", holes,
               base_volume(), volume_tolerance, Inside_test::AUTOMATIC, true);
  const Soup bunny = read_soup("bunny00");
  const Soup bunny_holes = with_holes(bunny, {0, bunny.points.size() / 3, 2 * bunny.points.size() / 3}, 3);
  expect_solid("bunny00 with holes (" + std::to_string(bunny.polygons.size() - bunny_holes.polygons.size()) +
                 " faces removed)",
               bunny_holes, PMP::volume(to_mesh(bunny)), volume_tolerance, Inside_test::AUTOMATIC, true);
}

TEST(Robust_input, Overlapping_components_are_a_union)
{
  const Soup& b = base_mesh();
  const K::Iso_cuboid_3 box = CGAL::bounding_box(b.points.begin(), b.points.end());
  const K::Vector_3 shift(0.3 * (box.xmax() - box.xmin()), 0.1 * (box.ymax() - box.ymin()), 0);
  Soup two = b;
  Soup moved;
  append_transformed(b, CGAL::ORIGIN, 1, shift, moved);
  append_transformed(moved, CGAL::ORIGIN, 1, CGAL::NULL_VECTOR, two);
  Mesh a = to_mesh(b), c = to_mesh(moved), u;
  ASSERT_TRUE(PMP::corefine_and_compute_union(a, c, u));
  const double union_volume = PMP::volume(u);
  expect_solid("two overlapping elephants (self-intersecting soup)", two, union_volume, volume_tolerance,
               Inside_test::AUTOMATIC, true);
  // The second one inverted: still the union.
  for(std::size_t i = b.polygons.size(); i < two.polygons.size(); ++i)
    std::reverse(two.polygons[i].begin(), two.polygons[i].end());
  expect_solid("two overlapping elephants, one inverted", two, union_volume, volume_tolerance, Inside_test::AUTOMATIC,
               true);
}

TEST(Robust_input, Duplicated_faces_and_vertices)
{
  const Soup& b = base_mesh();
  Soup d = b;
  // every vertex twice; the second half of the faces uses the copies
  d.points.insert(d.points.end(), b.points.begin(), b.points.end());
  for(std::size_t i = d.polygons.size() / 2; i < d.polygons.size(); ++i)
    for(std::size_t& v : d.polygons[i])
      v += b.points.size();
  // every 10th face once more, every 20th once more reversed
  for(std::size_t i = 0; i < b.polygons.size(); i += 10)
  {
    d.polygons.push_back(b.polygons[i]);
    if(i % 20 == 0)
      d.polygons.emplace_back(b.polygons[i].rbegin(), b.polygons[i].rend());
  }
  expect_solid("duplicated vertices and faces", d, base_volume(), volume_tolerance, Inside_test::AUTOMATIC, false);
  expect_solid("duplicated vertices and faces, winding number", d, base_volume(), volume_tolerance,
               Inside_test::WINDING_NUMBER, true);
}

TEST(Robust_input, Flipped_faces)
{
  Soup partly = base_mesh(), wholly = base_mesh();
  for(std::size_t i = 0; i < partly.polygons.size(); i += 7)
    std::reverse(partly.polygons[i].begin(), partly.polygons[i].end());
  for(Polygon& p : wholly.polygons)
    std::reverse(p.begin(), p.end());
  expect_solid("every 7th face flipped", partly, base_volume(), volume_tolerance, Inside_test::AUTOMATIC, false);
  expect_solid("all faces flipped", wholly, base_volume(), volume_tolerance, Inside_test::AUTOMATIC, false);
  // the winding number's own reorientation of a wholly inverted component
  expect_solid("all faces flipped, winding number", wholly, base_volume(), volume_tolerance,
               Inside_test::WINDING_NUMBER, true);
  // Holes and flips together: no exact path, the soup's orientation is repaired for the winding number.
  Soup both = with_holes(partly, {10, 20000}, 2);
  expect_solid("holes and every 7th face flipped", both, base_volume(), volume_tolerance, Inside_test::AUTOMATIC, true);
}

// The mesher's check that a repaired soup is a polygon mesh (polygon_soup_is_mesh.h) must answer as CGAL's
// is_polygon_soup_a_polygon_mesh() does: on closed and open meshes, quads and polygons of more than 16 vertices, a
// vertex in 40 polygons, points of no polygon, and on each way a soup fails (short polygon, repeated vertex,
// repeated or flipped face, an edge of three faces, two fans at a vertex).
TEST(Robust_input, Polygon_mesh_check_agrees_with_CGAL)
{
  const std::vector<Polygon> tetrahedron = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const auto with = [](std::vector<Polygon> polygons, const std::vector<Polygon>& more) {
    polygons.insert(polygons.end(), more.begin(), more.end());
    return polygons;
  };
  // a prism over a 20-gon: two 20-vertex caps and 20 quads
  std::vector<Polygon> prism(2);
  for(std::size_t i = 0; i < 20; ++i)
  {
    prism[0].push_back(19 - i);
    prism[1].push_back(20 + i);
    prism.push_back({i, (i + 1) % 20, 20 + (i + 1) % 20, 20 + i});
  }
  std::vector<Polygon> prism_repeated = prism;
  prism_repeated[0][10] = prism_repeated[0][3];
  const std::vector<Polygon> cube = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::vector<Polygon> one_flipped = base_mesh().polygons;
  std::reverse(one_flipped[7].begin(), one_flipped[7].end());
  // the tetrahedron and a copy of it sharing vertex 0 (a pinch), and the same with one face of the copy removed
  std::vector<Polygon> pinched = tetrahedron;
  for(const Polygon& f : tetrahedron)
  {
    Polygon g = f;
    for(std::size_t& v : g)
      v = (v == 0) ? 0 : v + 3;
    pinched.push_back(g);
  }
  // a pyramid over a 40-gon: the apex's row holds 40 edges; and a tetrahedron on points 0, 2, 3 and 5 of six
  std::vector<Polygon> pyramid(1);
  for(std::size_t i = 0; i < 40; ++i)
  {
    pyramid[0].push_back(39 - i);
    pyramid.push_back({i, (i + 1) % 40, 40});
  }
  std::vector<Polygon> pyramid_torn = pyramid;
  // two fans at the apex: side faces 8 and 28 lose the edges they shared with faces 7 and 27
  pyramid_torn[1 + 8][0] = 41;
  pyramid_torn[1 + 28][0] = 42;
  std::vector<Polygon> sparse = tetrahedron;
  for(Polygon& f : sparse)
    for(std::size_t& v : f)
      v = std::size_t(std::array<int, 4>{0, 2, 3, 5}[v]);
  std::vector<Polygon> pinched_open = pinched;
  pinched_open.pop_back();
  pinched_open.erase(pinched_open.begin() + 4);
  const struct
  {
    const char* what;
    std::vector<Polygon> polygons;
    bool is_mesh;
  } cases[] = {
    {"no polygon", {}, true},
    {"tetrahedron", tetrahedron, true},
    {"tetrahedron, one face removed", {tetrahedron.begin(), tetrahedron.end() - 1}, true},
    {"one triangle", {{0, 1, 2}}, true},
    {"cube of quads", cube, true},
    {"prism of 20-gons", prism, true},
    {"pyramid over a 40-gon", pyramid, true},
    {"tetrahedron on points 0, 2, 3, 5 of six", sparse, true},
    {"elephant", base_mesh().polygons, true},
    {"elephant, one face removed", {base_mesh().polygons.begin() + 1, base_mesh().polygons.end()}, true},
    {"a polygon of two vertices", with(tetrahedron, {{0, 1}}), false},
    {"a vertex twice in a row", with(tetrahedron, {{4, 4, 5}}), false},
    {"a vertex twice apart", with(cube, {{0, 8, 0, 9}}), false},
    {"a 20-gon with a vertex twice", prism_repeated, false},
    {"a face twice", with(tetrahedron, {tetrahedron[2]}), false},
    {"a face flipped", one_flipped, false},
    {"an edge of three faces", with({{0, 1, 2}, {1, 0, 3}}, {{0, 1, 4}}), false},
    {"two closed fans at a vertex", pinched, false},
    {"two open fans at a vertex", {{0, 1, 2}, {0, 3, 4}}, false},
    {"pyramid over a 40-gon, two fans at the apex", pyramid_torn, false},
    {"a closed and an open fan at a vertex", pinched_open, false},
    {"elephant, every 9th face removed (a vertex between two holes)", with_faces_removed(base_mesh(), 9).polygons,
     false},
  };
  for(const auto& c : cases)
  {
    EXPECT_EQ(PMP::is_polygon_soup_a_polygon_mesh(c.polygons), c.is_mesh) << c.what << " (CGAL)";
    EXPECT_EQ(BCC::internal::is_polygon_soup_a_polygon_mesh(c.polygons), c.is_mesh) << c.what;
  }
}

// repair_polygon_soup_into_polygon_mesh() skips CGAL's repair only where the repair changes nothing: on every soup
// it gives the points and polygons repair_polygon_soup() gives and says whether they form a polygon mesh; it skips
// the repair on clean soups and runs it on each kind of soup the repair changes (a repeated point, -0 against +0
// included, an unused point, a face twice in either orientation, a short polygon, a pinched one, a non-manifold edge).
TEST(Robust_input, Repair_skipped_only_where_it_changes_nothing)
{
  const Soup& elephant = base_mesh();
  const auto with_point = [](Soup s, const Point& p) {
    s.points.push_back(p);
    return s;
  };
  const auto with_polygon = [](Soup s, const Polygon& p) {
    s.polygons.push_back(p);
    return s;
  };
  const Soup tetrahedron{{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)},
                         {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
  // the tetrahedron's point 3 again, as a fifth point, used by a copy of face {0, 1, 3}: a repeated point
  Soup repeated_point = with_point(tetrahedron, Point(0, 0, 1));
  repeated_point.polygons[1] = {0, 1, 4};
  // point (0, 0, 0) written with -0: equal to +0, merged by the repair
  Soup negative_zero = with_point(tetrahedron, Point(-0.0, 0, 0));
  negative_zero.polygons[0] = {4, 2, 1};
  Soup pillow{{Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)}, {{0, 1, 2}, {0, 2, 1}}};
  const struct
  {
    const char* what;
    Soup soup;
    bool skipped;
  } cases[] = {
    {"tetrahedron", tetrahedron, true},
    {"elephant", elephant, true},
    {"elephant, one face removed", {elephant.points, {elephant.polygons.begin() + 1, elephant.polygons.end()}}, true},
    {"a point repeated", repeated_point, false},
    {"a point repeated as -0", negative_zero, false},
    {"an unused point", with_point(tetrahedron, Point(5, 5, 5)), false},
    {"a face twice", with_polygon(tetrahedron, {0, 2, 1}), false},
    {"a face twice, the second flipped", with_polygon(tetrahedron, {0, 1, 2}), false},
    {"two triangles on the same vertices, opposite (a pillow)", pillow, false},
    {"a polygon of two vertices", with_polygon(tetrahedron, {0, 1}), false},
    {"a polygon with a vertex twice (pinched)", with_polygon(tetrahedron, {1, 2, 3, 2}), false},
    {"an edge of three faces", with_polygon(with_point(tetrahedron, Point(1, 1, 1)), {0, 1, 4}), false},
  };
  for(const auto& c : cases)
  {
    Soup expected = c.soup, got = c.soup;
    PMP::repair_polygon_soup(expected.points, expected.polygons);
    bool repaired = false;
    const bool is_mesh = BCC::internal::repair_polygon_soup_into_polygon_mesh(got.points, got.polygons, repaired);
    EXPECT_EQ(repaired, !c.skipped) << c.what;
    EXPECT_EQ(got.points, expected.points) << c.what;
    EXPECT_EQ(got.polygons, expected.polygons) << c.what;
    EXPECT_EQ(is_mesh, PMP::is_polygon_soup_a_polygon_mesh(expected.polygons)) << c.what;
  }
  EXPECT_FALSE(BCC::internal::has_polygons_on_the_same_vertices(elephant.polygons));
  EXPECT_TRUE(
    BCC::internal::has_polygons_on_the_same_vertices(std::vector<Polygon>{{0, 1, 2, 3}, {1, 5, 2}, {3, 2, 0, 1}}));
  EXPECT_FALSE(BCC::internal::has_polygons_on_the_same_vertices(std::vector<Polygon>{{0, 1, 2, 3}, {0, 1, 2}}));
}

// A fin of two triangles on an edge pointing inward (a non-manifold edge), and a small tetrahedron
// outside touching one vertex (a non-manifold vertex).
TEST(Robust_input, Non_manifold_edges_and_vertices)
{
  Soup s = base_mesh();
  const Point c = centroid(s);
  const Polygon& f = s.polygons[100];
  const std::size_t a = f[0], b = f[1];
  const std::size_t inner = s.points.size();
  s.points.push_back(s.points[a] + 0.5 * (c - s.points[a]));
  s.polygons.push_back({a, b, inner});
  s.polygons.push_back({b, a, inner});
  // outside: from the vertex of largest x, a tetrahedron further along +x
  const std::size_t v = std::size_t(std::max_element(s.points.begin(), s.points.end(), [](const Point& p, const Point& q) {
                                      return p.x() < q.x();
                                    }) - s.points.begin());
  const K::Iso_cuboid_3 box = CGAL::bounding_box(s.points.begin(), s.points.end());
  const double h = 0.15 * (box.xmax() - box.xmin());
  const Point p = s.points[v];
  const std::size_t t0 = s.points.size();
  s.points.push_back(p + K::Vector_3(h, 0, 0));
  s.points.push_back(p + K::Vector_3(h, h, 0));
  s.points.push_back(p + K::Vector_3(h, 0, h));
  const std::array<std::size_t, 4> tet{v, t0, t0 + 1, t0 + 2};
  for(const auto& tri : {std::array<int, 3>{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}})
    s.polygons.push_back({tet[tri[0]], tet[tri[1]], tet[tri[2]]});
  const double tet_volume = std::abs(CGAL::volume(s.points[tet[0]], s.points[tet[1]], s.points[tet[2]], s.points[tet[3]]));
  expect_solid("inner fin and a tetrahedron on a vertex", s, base_volume() + tet_volume, volume_tolerance,
               Inside_test::AUTOMATIC, true);
}

TEST(Robust_input, Degenerate_faces_and_unused_vertices)
{
  const Soup& b = base_mesh();
  Soup s = b;
  // zero-area faces: a repeated vertex, a coincident copy of a vertex, and exactly collinear points
  const Point c = centroid(b);
  for(std::size_t i = 0; i < b.polygons.size(); i += 25)
  {
    const Polygon& f = b.polygons[i];
    s.polygons.push_back({f[0], f[1], f[1]});
    s.points.push_back(b.points[f[0]]);
    s.polygons.push_back({f[0], f[1], s.points.size() - 1});
  }
  const std::size_t l = s.points.size();
  for(int k = 0; k < 3; ++k)
    s.points.push_back(Point(c.x() + k * 0x1p-10, c.y(), c.z()));
  s.polygons.push_back({l, l + 1, l + 2});
  // unused vertices, far away: they must not widen the lattice box
  for(int k = 0; k < 100; ++k)
    s.points.push_back(Point(1e3 * k, -1e3 * k, 7.5e2));
  const Meshed clean = mesh(b);
  const Meshed r = expect_solid("zero-area faces and unused far vertices", s, base_volume(), volume_tolerance,
                             Inside_test::AUTOMATIC, true);
  EXPECT_NEAR(r.volume / clean.volume, 1., 1e-3);
}

// The centre of mass of the solid a closed, outward soup bounds.
Point solid_centroid(const Soup& s)
{
  double v = 0, c[3] = {0, 0, 0};
  for(const Polygon& f : s.polygons)
  {
    const double w = CGAL::volume(Point(CGAL::ORIGIN), s.points[f[0]], s.points[f[1]], s.points[f[2]]);
    v += w;
    for(int k = 0; k < 3; ++k)
      c[k] += w * (s.points[f[0]][k] + s.points[f[1]][k] + s.points[f[2]][k]) / 4;
  }
  return Point(c[0] / v, c[1] / v, c[2] / v);
}

// A hollow elephant: the elephant and, inside it, the elephant scaled by 0.2 about its centre of mass.
TEST(Robust_input, Nested_shells_are_hollow)
{
  const Soup& b = base_mesh();
  const Mesh outer = to_mesh(b);
  const Point c = solid_centroid(b);
  Soup inner;
  append_transformed(b, c, 0.2, CGAL::NULL_VECTOR, inner);
  {
    // the premise: the inner shell lies inside the outer one, without touching it
    const CGAL::Side_of_triangle_mesh<Mesh, K> side(outer);
    for(const Point& p : inner.points)
      ASSERT_EQ(side(p), CGAL::ON_BOUNDED_SIDE);
    ASSERT_FALSE(PMP::do_intersect(outer, to_mesh(inner)));
  }
  const double hollow = base_volume() * (1 - 0.2 * 0.2 * 0.2);
  for(const bool inner_inward : {false, true})
  {
    Soup s = b;
    Soup shell = inner;
    if(inner_inward)
      for(Polygon& p : shell.polygons)
        std::reverse(p.begin(), p.end());
    append_transformed(shell, CGAL::ORIGIN, 1, CGAL::NULL_VECTOR, s);
    const std::string what = inner_inward ? "nested shells, inner inward" : "nested shells, both outward";
    expect_solid(what, s, hollow, volume_tolerance, Inside_test::AUTOMATIC, false);
    expect_solid(what + ", winding number", s, hollow, volume_tolerance, Inside_test::WINDING_NUMBER, true);
  }
}

TEST(Robust_input, Polygons_with_more_than_three_vertices)
{
  // pairs of consecutive faces sharing an edge merged into quads
  const Soup& b = base_mesh();
  Soup q = b;
  q.polygons.clear();
  std::vector<bool> used(b.polygons.size(), false);
  for(std::size_t i = 0; i + 1 < b.polygons.size(); ++i)
  {
    if(used[i])
      continue;
    used[i] = true;
    const Polygon& f = b.polygons[i];
    const Polygon& g = b.polygons[i + 1];
    bool merged = false;
    for(int e = 0; e < 3 && !merged && !used[i + 1]; ++e)
      for(int k = 0; k < 3 && !merged; ++k)
        if(g[k] == f[(e + 1) % 3] && g[(k + 1) % 3] == f[e])
        {
          q.polygons.push_back({f[e], g[(k + 2) % 3], f[(e + 1) % 3], f[(e + 2) % 3]});
          used[i + 1] = merged = true;
        }
    if(!merged)
      q.polygons.push_back(f);
  }
  if(!used.back())
    q.polygons.push_back(b.polygons.back());
  ASSERT_LT(q.polygons.size(), b.polygons.size() * 9 / 10);
  expect_solid("quads", q, base_volume(), volume_tolerance, Inside_test::AUTOMATIC, false);
  expect_solid("quads, winding number", q, base_volume(), volume_tolerance, Inside_test::WINDING_NUMBER, true);
  expect_solid("quads with holes", with_faces_removed(q, 40), base_volume(), volume_tolerance,
               Inside_test::AUTOMATIC, true);
}

// Regression (fuzz_pipeline found it): a quad that PMP::triangulate_faces cannot triangulate made
// the polygon-mesh path recurse without end (stack overflow). Such a face now goes to the winding
// number, which fans it, or is refused when the exact test is forced.
TEST(Robust_input, Polygon_that_cannot_be_triangulated)
{
  Soup s;
  s.points = {Point(0, 0, 0), Point(1, 0, 0), Point(3, 1, 1), Point(1, 1, 1)};
  s.polygons = {{0, 2, 1, 3}, {0, 0, 3}, {0, 3, 2}, {1, 2, 3}};
  Mesh quad_mesh;
  PMP::polygon_soup_to_polygon_mesh(s.points, std::vector<Polygon>{{0, 2, 1, 3}, {0, 3, 2}, {1, 2, 3}}, quad_mesh);
  Mesh copy = quad_mesh;
  ASSERT_FALSE(PMP::triangulate_faces(copy)) << "the quad no longer exercises the failing triangulation";
  for(const Inside_test test : {Inside_test::AUTOMATIC, Inside_test::WINDING_NUMBER})
  {
    for(int route = 0; route < 2; ++route)
    {
      try
      {
        const auto np = BCC::parameters::max_depth(3).inside_test(test);
        const auto soup = route == 0 ? BCC::make_tetrahedron_soup(s.points, s.polygons, np)
                                     : BCC::make_tetrahedron_soup(quad_mesh, np);
        std::string why;
        EXPECT_TRUE(BCC::internal::is_valid_tetrahedron_soup(soup, &why)) << why;
      }
      catch(const std::invalid_argument& e)
      {
        EXPECT_NE(std::string(e.what()).find("encloses no volume"), std::string::npos) << e.what();
      }
    }
  }
  try
  {
    BCC::make_tetrahedron_soup(quad_mesh,
                               BCC::parameters::max_depth(3).inside_test(Inside_test::EXACT_SIDE_OF_TRIANGLE_MESH));
    ADD_FAILURE() << "an untriangulable polygon meshed with the exact inside test";
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("cannot be triangulated"), std::string::npos) << e.what();
  }
}

void expect_rejected(const Soup& s, const std::string& needle)
{
  try
  {
    BCC::make_tetrahedron_soup(s.points, s.polygons, BCC::parameters::max_depth(depth));
    ADD_FAILURE() << "no error; expected one containing '" << needle << "'";
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Robust_input, No_enclosed_volume_is_rejected)
{
  // a flat disk: a 32-gon fan
  Soup disk;
  disk.points.push_back(Point(0, 0, 0));
  for(int i = 0; i < 32; ++i)
    disk.points.push_back(Point(std::cos(i * CGAL_PI / 16), std::sin(i * CGAL_PI / 16), 0));
  for(std::size_t i = 0; i < 32; ++i)
    disk.polygons.push_back({0, 1 + i, 1 + (i + 1) % 32});
  expect_rejected(disk, "encloses no volume");
  // the same as one polygon
  Soup polygon = disk;
  polygon.polygons.assign(1, Polygon());
  for(std::size_t i = 0; i < 32; ++i)
    polygon.polygons[0].push_back(1 + i);
  expect_rejected(polygon, "encloses no volume");
  // only zero-area faces
  Soup flat;
  flat.points = {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0), Point(0, 1, 0)};
  flat.polygons = {{0, 1, 2}, {2, 1, 0}};
  expect_rejected(flat, "non-zero area");
  // the exact test forced on an open surface
  try
  {
    BCC::make_tetrahedron_soup(disk.points, disk.polygons,
                               BCC::parameters::max_depth(depth).inside_test(Inside_test::EXACT_SIDE_OF_TRIANGLE_MESH));
    ADD_FAILURE() << "an open surface meshed with the exact inside test";
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
}

// Volume of a soup through the divergence theorem, after the winding number's preparation (the
// volume a nearly closed surface encloses; overlaps count twice).
double soup_volume(const Soup& s)
{
  std::vector<BCC::internal::Coord3> pts;
  for(const Point& p : s.points)
    pts.push_back({p.x(), p.y(), p.z()});
  double v = 0;
  for(const auto& t : BCC::internal::prepare_winding_number_soup(pts, s.polygons))
    v += CGAL::volume(Point(CGAL::ORIGIN), s.points[t[0]], s.points[t[1]], s.points[t[2]]);
  return v;
}

TEST(Robust_input, Dragon_and_cow)
{
  for(const std::string name : {"ChineseDragon-10kv", "cow"})
  {
    const Soup s = read_soup(name);
    const double reference = soup_volume(s);
    const Meshed r = mesh(s, Inside_test::AUTOMATIC, 6);
    EXPECT_TRUE(r.stats.winding_number) << name;
    // Overlaps count twice in the reference, and depth 6 loses thin parts: within 10% below, 2% above.
    EXPECT_GT(r.volume / reference, 0.9) << name;
    EXPECT_LT(r.volume / reference, 1.02) << name;
    std::cout << "[ robust   ] " << name << " at depth 6: volume " << r.volume << " vs divergence volume "
              << reference << " (" << 100 * (r.volume / reference - 1) << "%), min dihedral " << r.min_dihedral
              << " deg >= " << r.stats.certified_min_dihedral_deg << ", " << r.mesh.tetrahedra.size() << " tets"
              << std::endl;
  }
}

// x -> scale x + shift for every point.
Soup transformed(const Soup& s, double scale, double shift)
{
  Soup t = s;
  for(Point& p : t.points)
    p = Point(scale * p.x() + shift, scale * p.y() + shift, scale * p.z() + shift);
  return t;
}

// Every coordinate rounded to a multiple of 2^-20: adding 1e6 (whose unit in the last place is 2^-33) is then exact.
Soup on_binary_grid(const Soup& s)
{
  const auto round = [](double x) { return std::ldexp(std::nearbyint(std::ldexp(x, 20)), -20); };
  Soup t = s;
  for(Point& p : t.points)
    p = Point(round(p.x()), round(p.y()), round(p.z()));
  return t;
}

// Largest |untransformed point - reference point| over the vertices, and how many of them are farther than `tol`.
std::pair<double, std::size_t> untransformed_deviation(const BCC::Tetrahedron_soup<Point>& m,
                                                       const BCC::Tetrahedron_soup<Point>& reference, double scale,
                                                       double shift, double tol)
{
  double deviation = 0;
  std::size_t far = 0;
  for(std::size_t i = 0; i < m.points.size(); ++i)
  {
    double d = 0;
    for(int k = 0; k < 3; ++k)
      d = (std::max)(d, std::abs((m.points[i][k] - shift) / scale - reference.points[i][k]));
    deviation = (std::max)(deviation, d);
    far += d > tol;
  }
  return {deviation, far};
}

// `base` and `base` transformed by x -> scale x + shift mesh to the same tetrahedra, in the same order, with the
// same labels; at most a fraction `moved` of the vertices are farther than 1e-9 of the box from where the transform
// puts them.
void expect_same_mesh(const Soup& base, const double scale, const double shift, const Inside_test test,
                      const int max_depth, const bool smoothing, const double moved)
{
  const Meshed reference = mesh(base, test, max_depth, smoothing);
  const K::Iso_cuboid_3 box = CGAL::bounding_box(reference.mesh.points.begin(), reference.mesh.points.end());
  const double extent = box.xmax() - box.xmin();
  const std::string what = std::string(smoothing ? "smoothing, " : "") + "depth " + std::to_string(max_depth) +
                           ", scale " + std::to_string(scale) + ", offset " + std::to_string(shift);
  const Meshed r = mesh(transformed(base, scale, shift), test, max_depth, smoothing);
  ASSERT_EQ(r.mesh.points.size(), reference.mesh.points.size()) << what;
  EXPECT_EQ(r.mesh.tetrahedra, reference.mesh.tetrahedra) << what;
  EXPECT_EQ(r.mesh.subdomain_indices, reference.mesh.subdomain_indices) << what;
  const auto dev = untransformed_deviation(r.mesh, reference.mesh, scale, shift, 1e-9 * extent);
  std::cout << "[ robust   ] " << what << ": largest vertex deviation " << dev.first / extent << " of the box, "
            << dev.second << " of " << r.mesh.points.size() << " vertices beyond 1e-9 of it" << std::endl;
  EXPECT_LE(double(dev.second), moved * double(r.mesh.points.size())) << what;
  EXPECT_LE(dev.first, (moved == 0 ? 1e-9 : 1e-6) * extent) << what;
  EXPECT_NEAR(r.volume / (scale * scale * scale) / reference.volume, 1., 1e-9) << what;
}

// The same mesh up to the transform. The signs, snaps and cut points are exact decisions on the doubles, the
// decompositions compare angles with a tie tolerance (decompose_stencils.h, decomposition_tie_deg), the smoothing
// treats angles within a tolerance as equal (smooth_boundary.h, angle_tie_deg), and the mesher works in a frame
// near the input (local_frame.h). Scaling rounds the input at 1e-16 and every vertex stays in place. An offset of
// 1e6 that is exact (the input on a binary grid) gives the same input in the local frame, so the same mesh to the
// last bit before the output's rounding. An offset that rounds the input (at 1e-10 of the box) makes another input:
// with smoothing, a move whose angle change lands within that of a tie's edge goes the other way; measured on
// elephant, none at depths 4 and 6 (before the local frame, 8 of 55,765 vertices at depth 6, up to 3.5e-6 of the
// box), asserted as at most 1 in 1,000 and 1e-6 of the box (README, "Any surface in"). Depth 6 is the regression
// test of a tie tolerance too small for the offset: with 1e-9 degrees, 60 of its 103,943 tetrahedra changed.
void expect_invariance(const Soup& base, const Inside_test test, const int max_depth, const bool smoothing)
{
  expect_same_mesh(base, 1e-6, 0, test, max_depth, smoothing, 0);
  expect_same_mesh(base, 1e6, 0, test, max_depth, smoothing, 0);
  expect_same_mesh(on_binary_grid(base), 1, 1e6, test, max_depth, smoothing, 0);
  expect_same_mesh(base, 1, 1e6, test, max_depth, smoothing, smoothing ? 1e-3 : 0);
}

// The local frame moves an input only where the translation is exact, by a multiple of a power of two at least as
// large as the input.
TEST(Robust_input, Local_frame)
{
  const auto frame_of = [](const std::vector<Point>& points) {
    return BCC::internal::Local_frame(points, [](const Point& p) -> const Point& { return p; });
  };
  EXPECT_FALSE(frame_of({Point(-1, -2, -3), Point(1, 4, 0.5)}).moves()) << "boxes across the origin stay";
  const Point p(1e6 + 0.25, 7, -3);
  const auto far = frame_of({p, Point(1e6 + 0.75, 7.5, -2.5)});
  ASSERT_TRUE(far.moves());
  const Point local = far.to_local(p);
  for(int k = 0; k < 3; ++k)
    EXPECT_LE(std::abs(local[k]), 0.5) << "near the origin, at the input's scale";
  BCC::Tetrahedron_soup<Point> soup;
  soup.points = {local};
  far.to_input(soup);
  EXPECT_EQ(soup.points[0], p) << "and back exactly";
  // the origin of x would be 1, and 1 - 0.3 rounds (0.3's last bit is below the unit in the last place of 0.7):
  // x stays, y moves by 7
  const auto rounding = frame_of({Point(0.3, 7, 0), Point(1.2, 7.5, 0.5)});
  EXPECT_EQ(rounding.to_local(Point(0.3, 7, 0)), Point(0.3, 0, 0));
}

// A sizing field is asked in input coordinates: the same field, translated with the input, gives the same mesh.
TEST(Robust_input, Sizing_field_in_input_coordinates)
{
  const Soup base = on_binary_grid(base_mesh());
  const double cut = base.points[0].x();
  const auto mesh_with_field = [](const Soup& s, const double x_fine) {
    BCC::Tetrahedron_soup<Point> r = BCC::make_tetrahedron_soup(
      s.points, s.polygons,
      BCC::parameters::max_depth(5).smoothing(false).sizing_field(
        [x_fine](const CGAL::Epick::Point_3& p) { return p.x() < x_fine ? 0.02 : 1.; }));
    return r;
  };
  const auto reference = mesh_with_field(base, cut);
  const auto moved = mesh_with_field(transformed(base, 1, 1e6), cut + 1e6);
  EXPECT_EQ(moved.tetrahedra, reference.tetrahedra);
  EXPECT_GT(reference.tetrahedra.size(), mesh_with_field(base, -1e9).tetrahedra.size()) << "the field refines";
}

TEST(Robust_input, Scale_and_offset_invariance)
{
  const Soup holes = with_faces_removed(base_mesh(), 50);
  for(const bool smoothing : {false, true})
  {
    for(const Inside_test test : {Inside_test::AUTOMATIC, Inside_test::WINDING_NUMBER})
      for(const Soup* base : {&base_mesh(), &holes})
        expect_invariance(*base, test, 4, smoothing);
    expect_invariance(base_mesh(), Inside_test::AUTOMATIC, 6, smoothing);
  }
}

} // namespace
