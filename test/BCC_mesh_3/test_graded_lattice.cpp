// Tests of stages 1 and 2 of the graded lattice (build_octree.h, build_graded_bcc_lattice.h):
//   (a) the class representatives: positive orientation, min/max dihedral angles (printed);
//   (b) grading off reproduces the uniform lattice (same nodes, same tet count);
//   (c) adversarial octrees built directly (a refined corner, a checkerboard of depths, the finest level
//       next to the coarsest, random trees) and the octrees of real meshes (bundled default surface,
//       bunny00 at depths 6 and 7): balance across faces and edges, conformity and exact filling of the
//       cube, all checked in exact integer arithmetic on the doubled coordinates:
//       - every tet positively oriented, and the sum of 6*volumes equals 6 * cube volume;
//       - every triangle in at most two tets; the triangles in one tet lie on the cube faces and cover
//         them exactly (area sum);
//       - no node in a tet other than at its vertices (no hanging vertex on an edge or face, no
//         overlap), by scanning every lattice point of each tet's bbox (up to depth 6);
//       - every tet congruent to its class's representative up to a power-of-two scale.
//   With positive orientations, matched interior triangles and an exactly covered box boundary, the
//   tets cover the cube with constant multiplicity, and the volume sum makes it 1: conformity at depth 7
//   rests on this argument (the lattice-point scan is too slow there).

#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/build_graded_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/build_octree.h>
#include <CGAL/BCC_mesh_3/internal/dihedral_angles.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

namespace I = CGAL::BCC_mesh_3::internal;
using I::Graded_tet_class;
using I::Int3;
using Triangle = std::array<std::array<double, 3>, 3>;

std::int64_t orient(const Int3& p, const Int3& q, const Int3& r, const Int3& s)
{
  return I::graded_detail::orient(p, q, r, s);
}

std::array<std::int64_t, 6> edge_lengths2(const std::array<Int3, 4>& p)
{
  std::array<std::int64_t, 6> e{};
  int k = 0;
  for(int i = 0; i < 4; ++i)
    for(int j = i + 1; j < 4; ++j)
    {
      std::int64_t s = 0;
      for(int a = 0; a < 3; ++a)
        s += std::int64_t(p[i][a] - p[j][a]) * (p[i][a] - p[j][a]);
      e[k++] = s;
    }
  std::sort(e.begin(), e.end());
  return e;
}

std::array<Int3, 4> shape_int(Graded_tet_class c)
{
  const auto s = I::graded_tet_class_shape(c);
  std::array<Int3, 4> r;
  for(int i = 0; i < 4; ++i)
    for(int a = 0; a < 3; ++a)
      r[i][a] = std::int32_t(s[i][a]);
  return r;
}

// Leaves that share a face or an edge differ by at most one level.
void expect_balanced(const I::Bcc_octree& t)
{
  std::size_t bad = 0;
  for(std::uint32_t c : t.leaves())
  {
    const auto& cell = t.cells[c];
    const std::int64_t s = t.cell_size(cell.depth);
    for(int dz = -1; dz <= 1; ++dz)
      for(int dy = -1; dy <= 1; ++dy)
        for(int dx = -1; dx <= 1; ++dx)
        {
          const int nz = (dx != 0) + (dy != 0) + (dz != 0);
          if(nz == 0 || nz == 3)
            continue;
          const int dir[3] = {dx, dy, dz};
          // every finest cell along the face / edge
          std::int64_t lo[3], hi[3];
          for(int a = 0; a < 3; ++a)
          {
            lo[a] = dir[a] < 0 ? cell.min[a] - 1 : (dir[a] > 0 ? cell.min[a] + s : cell.min[a]);
            hi[a] = dir[a] == 0 ? cell.min[a] + s - 1 : lo[a];
          }
          for(std::int64_t z = lo[2]; z <= hi[2]; ++z)
            for(std::int64_t y = lo[1]; y <= hi[1]; ++y)
              for(std::int64_t x = lo[0]; x <= hi[0]; ++x)
              {
                const std::int32_t n = t.locate(x, y, z);
                if(n >= 0 && std::abs(int(t.cells[n].depth) - int(cell.depth)) > 1)
                  ++bad;
              }
        }
  }
  EXPECT_EQ(bad, 0u) << "unbalanced leaf pairs";
}

struct Check_report
{
  std::size_t tets = 0, nodes = 0;
  std::array<std::size_t, I::number_of_graded_tet_classes> per_class{};
};

Check_report check_lattice(const I::Graded_bcc_lattice& L, bool scan_lattice_points)
{
  Check_report report;
  report.tets = L.tets.size();
  report.nodes = L.nodes.size();
  const std::int64_t side = 2 * std::int64_t(L.cells_per_side);
  EXPECT_EQ(L.tets.size(), L.tet_classes.size());
  EXPECT_EQ(L.nodes.size(), L.int_nodes.size());

  // Nodes: distinct, inside the cube, double coordinates consistent with the integer ones.
  {
    std::vector<Int3> sorted = L.int_nodes;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << "duplicate node";
    const double step = L.cube_side / double(side);
    std::size_t off = 0;
    for(std::size_t i = 0; i < L.nodes.size(); ++i)
      for(int a = 0; a < 3; ++a)
      {
        const std::int32_t x = L.int_nodes[i][a];
        if(x < 0 || x > side || L.nodes[i][a] != L.origin[a] + double(x) * step)
          ++off;
      }
    EXPECT_EQ(off, 0u);
  }

  // Orientation, volume, class shapes.
  std::int64_t volume6 = 0;
  std::size_t not_positive = 0, wrong_shape = 0;
  std::array<std::array<std::int64_t, 6>, I::number_of_graded_tet_classes> reps;
  for(int c = 0; c < I::number_of_graded_tet_classes; ++c)
    reps[c] = edge_lengths2(shape_int(Graded_tet_class(c)));
  for(std::size_t t = 0; t < L.tets.size(); ++t)
  {
    std::array<Int3, 4> p;
    for(int i = 0; i < 4; ++i)
      p[i] = L.int_nodes[L.tets[t][i]];
    const std::int64_t o = orient(p[0], p[1], p[2], p[3]);
    if(o <= 0)
      ++not_positive;
    volume6 += o;
    const int c = int(L.tet_classes[t]);
    ++report.per_class[c];
    const auto e = edge_lengths2(p);
    const auto& r = reps[c];
    bool same = true;
    for(int i = 0; i < 6; ++i)
      same = same && e[i] * r[0] == r[i] * e[0];
    // the ratio must be a power of 4 (a power-of-two scale)
    if(same && e[0] % r[0] == 0)
    {
      std::int64_t q = e[0] / r[0];
      while(q % 4 == 0)
        q /= 4;
      same = (q == 1);
    }
    else if(same)
    {
      std::int64_t q = r[0] / e[0];
      same = (r[0] % e[0] == 0);
      while(same && q % 4 == 0)
        q /= 4;
      same = same && q == 1;
    }
    if(!same)
      ++wrong_shape;
  }
  EXPECT_EQ(not_positive, 0u);
  EXPECT_EQ(wrong_shape, 0u);
  EXPECT_EQ(volume6, 6 * side * side * side) << "the tets do not fill the cube exactly";

  // Triangles: at most two tets each; the others on the cube faces, covering them exactly.
  {
    std::vector<std::array<I::Node_id, 3> > tris;
    tris.reserve(4 * L.tets.size());
    for(const auto& t : L.tets)
      for(int i = 0; i < 4; ++i)
      {
        std::array<I::Node_id, 3> f;
        int k = 0;
        for(int j = 0; j < 4; ++j)
          if(j != i)
            f[k++] = t[j];
        std::sort(f.begin(), f.end());
        tris.push_back(f);
      }
    std::sort(tris.begin(), tris.end());
    std::size_t over_shared = 0, bad_boundary = 0;
    std::int64_t boundary_area2 = 0;
    for(std::size_t i = 0; i < tris.size();)
    {
      std::size_t j = i;
      while(j < tris.size() && tris[j] == tris[i])
        ++j;
      if(j - i > 2)
        ++over_shared;
      if(j - i == 1)
      {
        const Int3& a = L.int_nodes[tris[i][0]];
        const Int3& b = L.int_nodes[tris[i][1]];
        const Int3& c = L.int_nodes[tris[i][2]];
        int on_axis = -1;
        for(int ax = 0; ax < 3; ++ax)
          if(a[ax] == b[ax] && a[ax] == c[ax] && (a[ax] == 0 || a[ax] == side))
            on_axis = ax;
        if(on_axis < 0)
          ++bad_boundary;
        else
        {
          const int u = (on_axis + 1) % 3, v = (on_axis + 2) % 3;
          boundary_area2 += std::abs(std::int64_t(b[u] - a[u]) * (c[v] - a[v]) -
                                     std::int64_t(b[v] - a[v]) * (c[u] - a[u]));
        }
      }
      i = j;
    }
    EXPECT_EQ(over_shared, 0u) << "triangles in more than two tets";
    EXPECT_EQ(bad_boundary, 0u) << "unmatched triangles inside the cube (hanging vertex?)";
    EXPECT_EQ(boundary_area2, 6 * 2 * side * side);
  }

  // No node inside a tet except at its vertices.
  if(scan_lattice_points)
  {
    const std::int64_t m = side + 1;
    std::vector<std::int32_t> grid(std::size_t(m * m * m), -1);
    for(std::size_t i = 0; i < L.int_nodes.size(); ++i)
    {
      const Int3& p = L.int_nodes[i];
      grid[std::size_t(p[0] + m * (p[1] + m * p[2]))] = std::int32_t(i);
    }
    std::size_t hanging = 0;
    for(const auto& t : L.tets)
    {
      std::array<Int3, 4> p;
      const std::int32_t s32 = std::int32_t(side);
      Int3 lo{s32, s32, s32}, hi{0, 0, 0};
      for(int i = 0; i < 4; ++i)
      {
        p[i] = L.int_nodes[t[i]];
        for(int a = 0; a < 3; ++a)
        {
          lo[a] = (std::min)(lo[a], p[i][a]);
          hi[a] = (std::max)(hi[a], p[i][a]);
        }
      }
      for(std::int64_t z = lo[2]; z <= hi[2]; ++z)
        for(std::int64_t y = lo[1]; y <= hi[1]; ++y)
          for(std::int64_t x = lo[0]; x <= hi[0]; ++x)
          {
            const std::int32_t n = grid[std::size_t(x + m * (y + m * z))];
            if(n < 0 || I::Node_id(n) == t[0] || I::Node_id(n) == t[1] || I::Node_id(n) == t[2] ||
               I::Node_id(n) == t[3])
              continue;
            const Int3 q{std::int32_t(x), std::int32_t(y), std::int32_t(z)};
            if(orient(q, p[1], p[2], p[3]) >= 0 && orient(p[0], q, p[2], p[3]) >= 0 &&
               orient(p[0], p[1], q, p[3]) >= 0 && orient(p[0], p[1], p[2], q) >= 0)
              ++hanging;
          }
    }
    EXPECT_EQ(hanging, 0u) << "nodes inside tets or on their edges/faces";
  }
  return report;
}

void print_report(const std::string& name, const Check_report& r)
{
  std::cout << "[graded] " << name << ": " << r.nodes << " nodes, " << r.tets << " tets;";
  for(int c = 0; c < I::number_of_graded_tet_classes; ++c)
    if(r.per_class[c])
      std::cout << " " << I::graded_tet_class_name(Graded_tet_class(c)) << "=" << r.per_class[c];
  std::cout << std::endl;
}

const CGAL::Bbox_3 unit_box(0, 0, 0, 1, 1, 1);

Check_report balance_build_check(I::Bcc_octree& t, const std::string& name)
{
  I::balance_octree(t);
  expect_balanced(t);
  I::Graded_bcc_lattice L;
  I::build_graded_bcc_lattice(t, L);
  const Check_report r = check_lattice(L, t.max_depth <= 6);
  print_report(name + " (" + std::to_string(t.leaves().size()) + " leaves)", r);
  return r;
}

// Splits the leaf containing finest cell p until it reaches `depth`.
void refine_at(I::Bcc_octree& t, std::int64_t x, std::int64_t y, std::int64_t z, int depth)
{
  for(;;)
  {
    const std::int32_t c = t.locate(x, y, z);
    if(t.cells[c].depth >= depth)
      return;
    t.split(std::size_t(c));
  }
}

TEST(GradedLattice, ClassShapes)
{
  for(int c = 0; c < I::number_of_graded_tet_classes; ++c)
  {
    const auto s = I::graded_tet_class_shape(Graded_tet_class(c));
    const auto p = shape_int(Graded_tet_class(c));
    EXPECT_GT(orient(p[0], p[1], p[2], p[3]), 0) << I::graded_tet_class_name(Graded_tet_class(c));
    const auto a = I::dihedral_angles_deg(s[0], s[1], s[2], s[3]);
    const double lo = *std::min_element(a.begin(), a.end());
    const double hi = *std::max_element(a.begin(), a.end());
    std::cout << "[graded] class " << I::graded_tet_class_name(Graded_tet_class(c)) << ": min dihedral "
              << lo << ", max " << hi << std::endl;
    EXPECT_GT(lo, 44.99);
  }
}

TEST(GradedLattice, GradingOffReproducesUniformLattice)
{
  for(int depth : {2, 3, 4, 5})
  {
    const CGAL::Bbox_3 bbox(-1.5, 0.25, 3, 2, 1, 3.5);
    I::Octree_settings s;
    s.max_depth = depth;
    s.grading = false;
    I::Bcc_octree t;
    I::build_octree(std::vector<Triangle>(), bbox, s, t);
    EXPECT_EQ(t.leaves().size(), std::size_t(1) << (3 * depth));
    I::Graded_bcc_lattice G;
    I::build_graded_bcc_lattice(t, G);
    I::Bcc_lattice U;
    I::build_uniform_bcc_lattice(bbox, depth, U);
    EXPECT_EQ(G.tets.size(), U.tets.size());
    EXPECT_EQ(G.origin, U.origin);
    EXPECT_EQ(G.cube_side, U.cube_side);
    std::vector<I::Coord3> gn = G.nodes, un = U.nodes;
    std::sort(gn.begin(), gn.end());
    std::sort(un.begin(), un.end());
    EXPECT_TRUE(gn == un) << "node sets differ at depth " << depth;
    // Same tets as sets of node positions.
    const auto tet_set = [](const std::vector<I::Coord3>& nodes, const std::vector<std::array<I::Node_id, 4> >& tets) {
      std::vector<std::array<I::Coord3, 4> > r;
      for(const auto& t : tets)
      {
        std::array<I::Coord3, 4> q = {nodes[t[0]], nodes[t[1]], nodes[t[2]], nodes[t[3]]};
        std::sort(q.begin(), q.end());
        r.push_back(q);
      }
      std::sort(r.begin(), r.end());
      return r;
    };
    EXPECT_TRUE(tet_set(G.nodes, G.tets) == tet_set(U.nodes, U.tets)) << "tet sets differ at depth " << depth;
    if(depth <= 4)
      check_lattice(G, true);
  }
}

TEST(GradedLattice, SingleRefinedCorner)
{
  for(int corner = 0; corner < 8; corner += 7)
  {
    I::Bcc_octree t;
    I::init_octree(unit_box, 6, t);
    const std::int64_t n = t.finest_per_side() - 1;
    const std::int64_t x = (corner & 1) ? n : 0, y = (corner & 2) ? n : 0, z = (corner & 4) ? n : 0;
    refine_at(t, x, y, z, 6);
    const auto r = balance_build_check(t, "corner " + std::to_string(corner));
    EXPECT_GT(r.per_class[int(Graded_tet_class::LARGE_FACE_TRANSITION)], 0u);
    EXPECT_GT(r.per_class[int(Graded_tet_class::BOX_BOUNDARY_EIGHTH)], 0u);
  }
}

TEST(GradedLattice, Checkerboard)
{
  I::Bcc_octree t;
  I::init_octree(unit_box, 5, t);
  for(std::int64_t z = 0; z < 32; z += 8)
    for(std::int64_t y = 0; y < 32; y += 8)
      for(std::int64_t x = 0; x < 32; x += 8)
        refine_at(t, x, y, z, 2);
  // depth 3 on the black depth-2 cells, and depth 4 in one octant of each black cell
  for(std::int64_t z = 0; z < 32; z += 8)
    for(std::int64_t y = 0; y < 32; y += 8)
      for(std::int64_t x = 0; x < 32; x += 8)
        if(((x + y + z) / 8) % 2 == 0)
        {
          for(int o = 0; o < 8; ++o)
            refine_at(t, x + ((o & 1) ? 4 : 0), y + ((o & 2) ? 4 : 0), z + ((o & 4) ? 4 : 0), 3);
          refine_at(t, x + 2, y + 6, z, 4);
        }
  const auto r = balance_build_check(t, "checkerboard");
  for(Graded_tet_class c : {Graded_tet_class::REGULAR, Graded_tet_class::EDGE_MIDPOINT_HALF,
                            Graded_tet_class::LARGE_FACE_TRANSITION, Graded_tet_class::SMALL_FACE_TRANSITION,
                            Graded_tet_class::BOX_BOUNDARY, Graded_tet_class::BOX_BOUNDARY_QUARTER,
                            Graded_tet_class::BOX_BOUNDARY_EIGHTH})
    EXPECT_GT(r.per_class[int(c)], 0u) << I::graded_tet_class_name(c);
}

TEST(GradedLattice, FinestNextToCoarsest)
{
  // Finest cells at the centre and on an edge and a face of the cube, the rest as coarse as balance allows.
  I::Bcc_octree t;
  I::init_octree(unit_box, 6, t);
  refine_at(t, 31, 32, 31, 6);
  refine_at(t, 0, 63, 20, 6);
  refine_at(t, 40, 0, 50, 6);
  balance_build_check(t, "finest next to coarsest");
  // Without balancing, the builder refuses the tree.
  I::Bcc_octree u;
  I::init_octree(unit_box, 4, u);
  refine_at(u, 7, 7, 7, 4); // depth 4 at the centre, face-adjacent to depth-1 octants
  I::Graded_bcc_lattice L;
  EXPECT_THROW(I::build_graded_bcc_lattice(u, L), std::logic_error);
}

// An octree over the unit box refined at `refinements` random points to random depths (unbalanced).
I::Bcc_octree random_tree(std::mt19937& rng, int depth, int refinements)
{
  I::Bcc_octree t;
  I::init_octree(unit_box, depth, t);
  std::uniform_int_distribution<std::int64_t> pos(0, std::int64_t(t.finest_per_side()) - 1);
  std::uniform_int_distribution<int> dep(1, depth);
  for(int k = 0; k < refinements; ++k)
    refine_at(t, pos(rng), pos(rng), pos(rng), dep(rng));
  return t;
}

bool same_cells(const I::Bcc_octree& a, const I::Bcc_octree& b)
{
  if(a.cells.size() != b.cells.size())
    return false;
  for(std::size_t c = 0; c < a.cells.size(); ++c)
    if(a.cells[c].min != b.cells[c].min || a.cells[c].depth != b.cells[c].depth ||
       a.cells[c].first_child != b.cells[c].first_child || a.cells[c].touches_surface != b.cells[c].touches_surface)
      return false;
  return true;
}

TEST(GradedLattice, RandomTrees)
{
  std::mt19937 rng(12345);
  for(int trial = 0; trial < 12; ++trial)
  {
    I::Bcc_octree t = random_tree(rng, 3 + trial % 3, 6 + trial);
    balance_build_check(t, "random " + std::to_string(trial));
  }
}

// balance_octree's splits and numbering, by its definition: deepest leaves first, each leaf's 18 neighbours in
// order, each located from the root and split until at most one level coarser, new leaves queued at their depth.
void balance_by_definition(I::Bcc_octree& t)
{
  std::vector<std::vector<std::uint32_t> > by_depth(t.max_depth + 1);
  for(std::uint32_t c : t.leaves())
    by_depth[t.cells[c].depth].push_back(c);
  for(int d = t.max_depth; d >= 2; --d)
    for(std::size_t i = 0; i < by_depth[d].size(); ++i)
      for(int dz = -1; dz <= 1; ++dz)
        for(int dy = -1; dy <= 1; ++dy)
          for(int dx = -1; dx <= 1; ++dx)
          {
            const int nz = (dx != 0) + (dy != 0) + (dz != 0);
            const I::Octree_cell leaf = t.cells[by_depth[d][i]];
            if(nz == 0 || nz == 3 || leaf.first_child >= 0)
              continue;
            const std::int64_t s = t.cell_size(d);
            const auto at = [&](int a, int dir) {
              return std::int64_t(leaf.min[a]) + (dir < 0 ? -1 : dir > 0 ? s : 0);
            };
            for(std::int32_t n = t.locate(at(0, dx), at(1, dy), at(2, dz)); n >= 0 && t.cells[n].depth + 1 < d;
                n = t.locate(at(0, dx), at(1, dy), at(2, dz)))
            {
              const std::int32_t first = t.split(std::size_t(n));
              for(int o = 0; o < 8; ++o)
                by_depth[t.cells[first].depth].push_back(std::uint32_t(first + o));
            }
          }
}

// The balance searches neighbours from the leaf's ancestors and in parallel; it must split the same cells, in the
// same order, as the definition.
TEST(GradedLattice, BalanceSplitsAsItsDefinition)
{
  std::mt19937 rng(777);
  int trials_with_splits = 0;
  for(int trial = 0; trial < 24; ++trial)
  {
    I::Bcc_octree t = random_tree(rng, 3 + trial % 5, 4 + trial);
    I::Bcc_octree reference = t;
    balance_by_definition(reference);
    trials_with_splits += reference.cells.size() > t.cells.size();
    I::balance_octree(t);
    EXPECT_TRUE(same_cells(t, reference)) << "trial " << trial;
  }
  EXPECT_GE(trials_with_splits, 12);
}

std::vector<Triangle> read_triangles(const std::string& path, CGAL::Bbox_3& bbox)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  CGAL::Surface_mesh<K::Point_3> sm;
  std::vector<Triangle> tris;
  if(!CGAL::IO::read_polygon_mesh(path, sm) || sm.is_empty())
    return tris;
  bbox = CGAL::Bbox_3();
  for(auto v : sm.vertices())
    bbox += sm.point(v).bbox();
  for(auto f : sm.faces())
  {
    Triangle t;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(sm.halfedge(f), sm))
    {
      if(k < 3)
        t[k] = {sm.point(v).x(), sm.point(v).y(), sm.point(v).z()};
      ++k;
    }
    if(k == 3)
      tris.push_back(t);
  }
  return tris;
}

using test_meshes::data_dir;

void run_mesh(const std::string& name, const std::string& path, int depth, bool scan)
{
  CGAL::Bbox_3 bbox;
  const std::vector<Triangle> tris = read_triangles(path, bbox);
  // scripts/setup.sh installs the meshes: a missing one is a failure, not a reason to skip.
  ASSERT_FALSE(tris.empty()) << name << ": " << path << " is missing or unreadable";
  I::Octree_settings s;
  s.max_depth = depth;
  I::Bcc_octree t;
  CGAL::Real_timer timer;
  timer.start();
  I::build_octree(tris, bbox, s, t);
  timer.stop();
  const double octree_time = timer.time();
  timer.reset();
  timer.start();
  I::Graded_bcc_lattice L;
  I::build_graded_bcc_lattice(t, L);
  timer.stop();
  const std::vector<std::uint32_t> leaves = t.leaves();
  std::array<std::size_t, 11> per_depth{};
  std::size_t surface_leaves = 0;
  for(std::uint32_t c : leaves)
  {
    ++per_depth[t.cells[c].depth];
    surface_leaves += t.cells[c].touches_surface;
  }
  std::cout << "[graded] " << name << " depth " << depth << ": " << tris.size() << " faces, octree "
            << octree_time << " s, " << leaves.size() << " leaves (" << surface_leaves
            << " touching the surface; per depth";
  for(int d = 0; d <= depth; ++d)
    std::cout << " " << per_depth[d];
  const double n = double(std::size_t(1) << depth);
  std::cout << "), lattice " << timer.time() << " s: " << L.nodes.size() << " nodes, " << L.tets.size()
            << " tets (uniform: " << std::size_t((n + 1) * (n + 1) * (n + 1) + n * n * n) << " / "
            << std::size_t(12 * n * n * n) << ")" << std::endl;
  EXPECT_GT(per_depth[depth], 0u);
  // every leaf touching the surface is at min_depth or deeper
  for(std::uint32_t c : leaves)
    if(t.cells[c].touches_surface)
      EXPECT_GE(t.cells[c].depth, s.min_depth);
  expect_balanced(t);
  print_report(name, check_lattice(L, scan));
}

TEST(GradedLattice, DefaultSurface)
{
  for(int depth : {4, 5, 6})
    run_mesh("default surface", BCC_DEFAULT_SURFACE, depth, true);
}

TEST(GradedLattice, Bunny00Depth6) { run_mesh("bunny00", data_dir() + "/meshes/bunny00.off", 6, true); }

TEST(GradedLattice, Bunny00Depth7) { run_mesh("bunny00", data_dir() + "/meshes/bunny00.off", 7, false); }

// The subtrees refined in parallel and spliced give the cells, numbers included, of one depth-first pass, on
// one thread or two; so do the balance's parallel searches.
TEST(GradedLattice, ParallelRefinementIsTheDepthFirstOne)
{
  CGAL::Bbox_3 bbox;
  const std::vector<Triangle> tris = read_triangles(data_dir() + "/meshes/bunny00.off", bbox);
  ASSERT_FALSE(tris.empty());
  for(const bool uniform_surface : {false, true})
  {
    I::Octree_settings s;
    s.max_depth = 6;
    s.uniform_surface = uniform_surface;
    I::Bcc_octree depth_first, two_levels, one_level;
    I::with_threads(1, [&] { I::build_octree(tris, bbox, s, depth_first, 0); });
    I::with_threads(2, [&] { I::build_octree(tris, bbox, s, two_levels); });
    I::with_threads(2, [&] { I::build_octree(tris, bbox, s, one_level, 1); });
    EXPECT_GT(depth_first.cells.size(), std::size_t(10000));
    EXPECT_TRUE(same_cells(depth_first, two_levels)) << "uniform_surface " << uniform_surface;
    EXPECT_TRUE(same_cells(depth_first, one_level)) << "uniform_surface " << uniform_surface;
  }
}

// bunny00's octree at depth 6 (34,238 leaves): many blocks for the lattice's parallel passes
I::Bcc_octree bunny00_octree_at_depth_6()
{
  CGAL::Bbox_3 bbox;
  const std::vector<Triangle> tris = read_triangles(data_dir() + "/meshes/bunny00.off", bbox);
  EXPECT_FALSE(tris.empty());
  I::Octree_settings s;
  s.max_depth = 6;
  I::Bcc_octree tree;
  I::build_octree(tris, bbox, s, tree);
  return tree;
}

// The lattice's tetrahedra are emitted by blocks of leaves in parallel: nodes, tetrahedra and their order are those
// of one thread, on bunny00 (several rounds of blocks) and on random balanced trees (box faces with split edges).
TEST(GradedLattice, ParallelTetrahedraAreTheSerialOnes)
{
  std::vector<I::Bcc_octree> trees(1, bunny00_octree_at_depth_6());
  EXPECT_GT(trees[0].leaves().size(), std::size_t(3 * 16 * 256));
  std::mt19937 rng(777);
  for(int trial = 0; trial < 4; ++trial)
  {
    trees.push_back(random_tree(rng, 5, 40));
    I::balance_octree(trees.back());
  }
  for(std::size_t k = 0; k < trees.size(); ++k)
  {
    I::Graded_bcc_lattice one, two;
    I::with_threads(1, [&] { I::build_graded_bcc_lattice(trees[k], one); });
    I::with_threads(2, [&] { I::build_graded_bcc_lattice(trees[k], two); });
    EXPECT_GT(one.tets.size(), 0u);
    EXPECT_TRUE(one.int_nodes == two.int_nodes) << "tree " << k;
    EXPECT_TRUE(one.tets == two.tets) << "tree " << k;
    EXPECT_TRUE(one.tet_classes == two.tet_classes) << "tree " << k;
  }
}

// The nodes by their definition, one at a time: the leaves' corners in order of first occurrence (leaves in order,
// corners in bit order), then the leaves' centres, then the centres of the box faces with an edge whose midpoint is a
// corner (counted in `box_face_centres`).
std::vector<Int3> nodes_by_definition(const I::Bcc_octree& t, std::size_t& box_face_centres)
{
  std::vector<Int3> nodes;
  std::set<Int3> corners;
  const std::vector<std::uint32_t> leaves = t.leaves();
  for(const std::uint32_t c : leaves)
  {
    const std::int32_t s = std::int32_t(2 * t.cell_size(t.cells[c].depth));
    for(int o = 0; o < 8; ++o)
    {
      Int3 p;
      for(int i = 0; i < 3; ++i)
        p[std::size_t(i)] = std::int32_t(2 * t.cells[c].min[std::size_t(i)]) + (((o >> i) & 1) ? s : 0);
      if(corners.insert(p).second)
        nodes.push_back(p);
    }
  }
  for(const std::uint32_t c : leaves)
  {
    const std::int32_t h = std::int32_t(t.cell_size(t.cells[c].depth));
    nodes.push_back({std::int32_t(2 * t.cells[c].min[0]) + h, std::int32_t(2 * t.cells[c].min[1]) + h,
                     std::int32_t(2 * t.cells[c].min[2]) + h});
  }
  const std::int32_t box = std::int32_t(2 * t.finest_per_side());
  for(const std::uint32_t c : leaves)
    for(std::size_t axis = 0; axis < 3; ++axis)
      for(const int side : {0, 1})
      {
        const std::int32_t s = std::int32_t(2 * t.cell_size(t.cells[c].depth));
        Int3 centre = {std::int32_t(2 * t.cells[c].min[0]) + s / 2, std::int32_t(2 * t.cells[c].min[1]) + s / 2,
                       std::int32_t(2 * t.cells[c].min[2]) + s / 2};
        centre[axis] += side ? s / 2 : -s / 2;
        if(centre[axis] != 0 && centre[axis] != box)
          continue;
        bool split = false;
        for(const std::size_t u : {(axis + 1) % 3, (axis + 2) % 3})
          for(const int sign : {-1, 1})
          {
            Int3 m = centre;
            m[u] += sign * s / 2;
            split = split || corners.count(m) > 0;
          }
        if(split)
        {
          nodes.push_back(centre);
          ++box_face_centres;
        }
      }
  return nodes;
}

// The corners are numbered by blocks of leaves in parallel: the numbers are those of the definition, on bunny00
// (many blocks, a face-graded tree) and on random balanced trees (box faces with split edges), on one thread or two.
TEST(GradedLattice, NodesAreNumberedInOrderOfFirstOccurrence)
{
  std::vector<I::Bcc_octree> trees(1, bunny00_octree_at_depth_6());
  EXPECT_GT(trees[0].leaves().size(), std::size_t(8 * 1024));
  std::mt19937 rng(4242);
  for(int trial = 0; trial < 6; ++trial)
  {
    trees.push_back(random_tree(rng, 4 + trial % 2, 30 + 10 * trial));
    I::balance_octree(trees.back());
  }
  std::size_t box_face_centres = 0;
  for(std::size_t k = 0; k < trees.size(); ++k)
  {
    const std::vector<Int3> expected = nodes_by_definition(trees[k], box_face_centres);
    for(const int threads : {1, 2})
    {
      I::Graded_bcc_lattice lattice;
      I::with_threads(threads, [&] { I::build_graded_bcc_lattice(trees[k], lattice); });
      EXPECT_TRUE(lattice.int_nodes == expected) << "tree " << k << ", " << threads << " threads";
      ASSERT_EQ(lattice.nodes.size(), expected.size());
      const double step = lattice.cube_side / double(2 * lattice.cells_per_side);
      for(std::size_t v = 0; v < expected.size(); ++v)
        for(std::size_t i = 0; i < 3; ++i)
          ASSERT_EQ(lattice.nodes[v][i], lattice.origin[i] + double(expected[v][i]) * step) << "node " << v;
    }
  }
  EXPECT_GT(box_face_centres, 0u);
}

TEST(GradedLattice, UniformSurfaceOption)
{
  CGAL::Bbox_3 bbox;
  const std::vector<Triangle> tris = read_triangles(BCC_DEFAULT_SURFACE, bbox);
  ASSERT_FALSE(tris.empty());
  I::Octree_settings s;
  s.max_depth = 5;
  s.uniform_surface = true;
  I::Bcc_octree t;
  I::build_octree(tris, bbox, s, t);
  for(std::uint32_t c : t.leaves())
    if(t.cells[c].touches_surface)
      EXPECT_EQ(t.cells[c].depth, 5);
  // a very loose flatness threshold and no size rule: only min_depth drives the refinement
  s.uniform_surface = false;
  s.flatness = 10;
  s.face_size_rule = CGAL::BCC_mesh_3::Face_size_rule::NONE;
  s.min_depth = 3;
  I::build_octree(tris, bbox, s, t);
  // Depth 3 near the surface, except where it meets the cells on the cube's boundary: those are refined to
  // max_depth (the surface keeps the uniform margin there), and balancing propagates that over two
  // depth-3 cells at most.
  const std::int64_t n = t.finest_per_side(), reach = 2 * t.cell_size(3);
  std::size_t boundary_leaves_on_surface = 0;
  for(std::uint32_t c : t.leaves())
  {
    const I::Octree_cell& cell = t.cells[c];
    std::int64_t to_boundary = n;
    for(int i = 0; i < 3; ++i)
      to_boundary = (std::min)({to_boundary, std::int64_t(cell.min[i]),
                                n - std::int64_t(cell.min[i]) - std::int64_t(t.cell_size(cell.depth))});
    if(to_boundary == 0 && cell.touches_surface)
    {
      EXPECT_EQ(cell.depth, 5);
      ++boundary_leaves_on_surface;
    }
    if(to_boundary >= reach)
      EXPECT_LE(cell.depth, 3);
  }
  EXPECT_GT(boundary_leaves_on_surface, 0u); // the bbox extremes touch the margin cells
  expect_balanced(t);
}

// The regular octahedron |x| + |y| + |z| = 1: eight faces as large as the surface, sharp creases.
std::vector<Triangle> octahedron()
{
  std::vector<Triangle> tris;
  for(int sx : {-1, 1})
    for(int sy : {-1, 1})
      for(int sz : {-1, 1})
      {
        Triangle t = {{{double(sx), 0, 0}, {0, double(sy), 0}, {0, 0, double(sz)}}};
        if(sx * sy * sz < 0)
          std::swap(t[1], t[2]); // outward orientation
        tris.push_back(t);
      }
  return tris;
}

// The octree of the octahedron (whose bbox is [-1, 1]^3) with settings `s`.
void build_octahedron_octree(const I::Octree_settings& s, I::Bcc_octree& t)
{
  I::build_octree(octahedron(), CGAL::Bbox_3(-1, -1, -1, 1, 1, 1), s, t);
}

std::int32_t leaf_at(const I::Bcc_octree& t, const std::array<double, 3>& p)
{
  const double per_unit = double(t.finest_per_side()) / t.cube_side;
  return t.locate(std::int64_t((p[0] - t.origin[0]) * per_unit), std::int64_t((p[1] - t.origin[1]) * per_unit),
                  std::int64_t((p[2] - t.origin[2]) * per_unit));
}

// Every leaf of `coarse` is a union of leaves of `fine`.
void expect_refines(const I::Bcc_octree& fine, const I::Bcc_octree& coarse, const std::string& what)
{
  std::size_t bad = 0;
  for(std::uint32_t c : coarse.leaves())
  {
    const auto& cell = coarse.cells[c];
    if(fine.cells[fine.locate(cell.min[0], cell.min[1], cell.min[2])].depth < cell.depth)
      ++bad;
  }
  EXPECT_EQ(bad, 0u) << what;
}

// Paper section 3.1: the flatness test splits a cell only while it holds a whole input triangle, so the surface
// cells stop at the input's triangle size. On the octahedron a crease far from the vertices (which meet the cube's
// margin cells and go to max_depth) stays coarse; without that rule, or with the "face longer than the cell" rule,
// the crease goes to max_depth. The three trees are nested: STOP_AT_FACE_SIZE only adds a condition to the
// flatness test, SPLIT_LONG_FACES only adds a reason to split.
TEST(GradedLattice, FaceSizeRules)
{
  const std::array<double, 3> crease_midpoint = {0.5, 0.5, 0.}, face_centre = {1. / 3, 1. / 3, 1. / 3};
  using Rule = CGAL::BCC_mesh_3::Face_size_rule;
  I::Octree_settings s;
  s.max_depth = 6;
  s.flatness = 0.1;
  I::Bcc_octree holds, none, longer;
  s.face_size_rule = Rule::STOP_AT_FACE_SIZE;
  build_octahedron_octree(s, holds);
  s.face_size_rule = Rule::NONE;
  build_octahedron_octree(s, none);
  s.face_size_rule = Rule::SPLIT_LONG_FACES;
  build_octahedron_octree(s, longer);
  for(const I::Bcc_octree* t : {&holds, &none, &longer})
    expect_balanced(*t);

  EXPECT_LE(holds.cells[leaf_at(holds, crease_midpoint)].depth, 3);
  EXPECT_EQ(none.cells[leaf_at(none, crease_midpoint)].depth, 6);
  EXPECT_EQ(longer.cells[leaf_at(longer, crease_midpoint)].depth, 6);
  // a flat face's interior: coarse unless every cell smaller than the faces is split
  EXPECT_LE(none.cells[leaf_at(none, face_centre)].depth, 3);
  EXPECT_EQ(longer.cells[leaf_at(longer, face_centre)].depth, 6);
  expect_refines(none, holds, "NONE refines STOP_AT_FACE_SIZE");
  expect_refines(longer, none, "SPLIT_LONG_FACES refines NONE");
  EXPECT_LT(holds.cells.size(), none.cells.size());
  EXPECT_LT(none.cells.size(), longer.cells.size());
}

// Every leaf is no larger than the sizing field at its centre (or at max_depth), away from the surface too.
TEST(GradedLattice, SizingFieldBoundsEveryLeaf)
{
  I::Octree_settings s;
  s.max_depth = 6;
  I::Bcc_octree plain, sized;
  build_octahedron_octree(s, plain);
  // fine in the half x < 0, coarse (no constraint at this depth) elsewhere
  s.sizing_field = [](const CGAL::Epick::Point_3& p) { return p.x() < 0 ? 0.1 : 10.; };
  build_octahedron_octree(s, sized);
  expect_balanced(sized);
  expect_refines(sized, plain, "the sizing field only splits");
  std::size_t fine_interior_leaves = 0;
  const double finest = sized.cube_side / double(sized.finest_per_side());
  for(std::uint32_t c : sized.leaves())
  {
    const CGAL::Bbox_3 box = sized.cell_bbox(c);
    const double side = box.xmax() - box.xmin(), centre_x = (box.xmin() + box.xmax()) / 2;
    if(sized.cells[c].depth < s.max_depth)
      EXPECT_LE(side, centre_x < 0 ? 0.1 : 10.) << "leaf " << c;
    if(centre_x < 0 && !sized.cells[c].touches_surface && side <= 0.1 && side > finest)
      ++fine_interior_leaves;
  }
  EXPECT_GT(fine_interior_leaves, 0u);
  EXPECT_GT(sized.cells.size(), plain.cells.size());
}

TEST(GradedLattice, SizingFieldMustBePositiveAndFinite)
{
  I::Octree_settings s;
  s.max_depth = 4;
  I::Bcc_octree t;
  for(double bad : {0., -1., std::nan(""), HUGE_VAL})
  {
    s.sizing_field = [bad](const CGAL::Epick::Point_3&) { return bad; };
    EXPECT_THROW(build_octahedron_octree(s, t), std::invalid_argument) << bad;
  }
}

} // namespace
