// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_BUILD_GRADED_BCC_LATTICE_H
#define CGAL_BCC_MESH_3_INTERNAL_BUILD_GRADED_BCC_LATTICE_H

// Stage 2 (graded): BCC nodes and positively oriented tetrahedra from the leaves of a balanced octree
// (build_octree.h), following section 2.1 and Fig. 3 of the paper.
//
// Integer frame. Node keys are integer coordinates in units of HALF a finest cell ("doubled"
// coordinates): leaf corners are even, and the centre of a leaf of size s (finest units) is its
// corner plus s, an integer. Nodes are deduplicated by these exact keys, and every orientation below is
// an exact integer determinant.
//
// Nodes: every leaf corner, every leaf centre, and the centre of each box face of a leaf that has a
// split edge (below). After face + edge 2:1 balancing, the midpoint of a leaf edge is a node exactly
// when a leaf half as large touches that edge (the midpoint is then one of its corners); no other point
// of a leaf edge, and no point inside a leaf face shared with a leaf at least as large, is a node.
// Such an edge is called split.
//
// Templates, one per leaf face F, with c the centre of the leaf L owning F (size 2h in doubled units):
//  (a) F shared with a leaf N of the same depth (0-depth disparity, Fig. 3a/b), emitted once from the
//      leaf below along the axis. For each edge ab of F: not split -> REGULAR tet (c, c_N, a, b);
//      split at m -> the two EDGE_MIDPOINT_HALF tets (c, c_N, a, m) and (c, c_N, m, b).
//  (b) F shared with four leaves one level deeper (1-depth disparity, Fig. 3c), emitted from the big
//      leaf L. The edges of F are split (their midpoints are corners of the small leaves) and the centre
//      g of F is a node. Each quarter face q (corner a of F, midpoints m1, m2 of the two edges of F at
//      a, centre g) is split along its diagonal a-g, the one through the centre of F: the eight
//      triangles of F are then congruent, and both pyramids on q are cut into congruent halves. Tets
//      (c, g, a, m1), (c, g, a, m2): LARGE_FACE_TRANSITION; (c_q, g, a, m1), (c_q, g, a, m2) with c_q the
//      centre of the small leaf on q: SMALL_FACE_TRANSITION. The other diagonal (m1-m2) would give the big
//      side a 35.26 degree dihedral angle; a-g gives 45 degrees.
//      The small leaf sees q as an unsplit face (its edges are not split, see build_octree.h), so its
//      other faces meet these triangles: the side triangles (c_q, edge of q) are those of its
//      neighbouring faces' templates, and the side triangles (c, g, m), (c, a, m) of the big pyramid
//      are those of L's other faces, whose edges on F are split.
//  (c) F on the box. No split edge: the pyramid (c, F) cut along the diagonal the uniform lattice uses
//      (BOX_BOUNDARY), so that without grading this reproduces build_uniform_bcc_lattice. Some edge
//      split: a node g at the centre of F and a fan: (c, g, a, b) per unsplit edge (BOX_BOUNDARY_QUARTER),
//      (c, g, a, m) and (c, g, m, b) per split edge (BOX_BOUNDARY_EIGHTH).
//  A face shared with a larger leaf is the small side of (b) and emits nothing of its own.
// Every triangle on a face of L is then shared by exactly the two tets on either side, every triangle
// from c to an edge of L is produced identically by the two faces of L at that edge (same split rule),
// and the tets of L tile L: the lattice is conforming and exactly fills the cube (checked by
// test_graded_lattice.cpp).
//
// Shapes: up to congruence and scale there are four: REGULAR (60-90 degrees), BOX_BOUNDARY =
// SMALL_FACE_TRANSITION (half square pyramid, 45-120), EDGE_MIDPOINT_HALF = BOX_BOUNDARY_QUARTER (45-90)
// and LARGE_FACE_TRANSITION = BOX_BOUNDARY_EIGHTH (45-90). The classes stay distinct because they arise
// in distinct situations; `graded_tet_class_shape` gives one positively oriented representative each.

#include <CGAL/BCC_mesh_3/internal/build_octree.h>
#include <CGAL/BCC_mesh_3/internal/huge_pages.h>
#include <CGAL/BCC_mesh_3/internal/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

enum class Graded_tet_class : std::uint8_t {
  REGULAR,               // two equal leaves' centres and an unsplit edge of their shared face
  EDGE_MIDPOINT_HALF,    // the same with a split edge: half of a REGULAR tet, cut through the midpoint
  LARGE_FACE_TRANSITION, // big leaf's centre and an eighth of its face shared with four smaller leaves
  SMALL_FACE_TRANSITION, // small leaf's centre and half of its face on a larger leaf
  BOX_BOUNDARY,          // half of the pyramid from a leaf centre to an unsplit box face
  BOX_BOUNDARY_QUARTER,  // leaf centre, box face centre, unsplit edge of that face
  BOX_BOUNDARY_EIGHTH    // leaf centre, box face centre, half of a split edge of that face
};

constexpr int number_of_graded_tet_classes = 7;

using Int3 = std::array<std::int32_t, 3>;

// A positively oriented representative of each class, in doubled units of the smaller leaf involved
// (that leaf has side 2; the big leaf of a transition has side 4). Every tet of the class is congruent
// to a scaled copy of it (scale a power of two). Congruent shapes: see the top of this file.
inline std::array<Coord3, 4> graded_tet_class_shape(Graded_tet_class c)
{
  switch(c)
  {
  case Graded_tet_class::REGULAR:
    return {Coord3{1, 1, 1}, Coord3{3, 1, 1}, Coord3{2, 0, 0}, Coord3{2, 2, 0}};
  case Graded_tet_class::EDGE_MIDPOINT_HALF: // leaves of side 4 (a split edge needs a leaf of side 2)
    return {Coord3{2, 2, 2}, Coord3{6, 2, 2}, Coord3{4, 0, 0}, Coord3{4, 2, 0}};
  case Graded_tet_class::LARGE_FACE_TRANSITION: // big leaf [0,4]^3, face x = 4
    return {Coord3{2, 2, 2}, Coord3{4, 2, 2}, Coord3{4, 0, 0}, Coord3{4, 2, 0}};
  case Graded_tet_class::SMALL_FACE_TRANSITION: // small leaf [4,6]x[0,2]^2
    return {Coord3{5, 1, 1}, Coord3{4, 2, 2}, Coord3{4, 2, 0}, Coord3{4, 0, 0}};
  case Graded_tet_class::BOX_BOUNDARY:
    return {Coord3{1, 1, 1}, Coord3{0, 0, 0}, Coord3{0, 2, 2}, Coord3{0, 2, 0}};
  case Graded_tet_class::BOX_BOUNDARY_QUARTER:
    return {Coord3{1, 1, 1}, Coord3{0, 1, 1}, Coord3{0, 2, 0}, Coord3{0, 0, 0}};
  case Graded_tet_class::BOX_BOUNDARY_EIGHTH: // leaf of side 4 on the face x = 0
  default:
    return {Coord3{2, 2, 2}, Coord3{0, 2, 2}, Coord3{0, 2, 0}, Coord3{0, 0, 0}};
  }
}

inline const char* graded_tet_class_name(Graded_tet_class c)
{
  static const char* names[number_of_graded_tet_classes] = {
      "REGULAR", "EDGE_MIDPOINT_HALF", "LARGE_FACE_TRANSITION", "SMALL_FACE_TRANSITION",
      "BOX_BOUNDARY", "BOX_BOUNDARY_QUARTER", "BOX_BOUNDARY_EIGHTH"};
  return names[int(c)];
}

// The graded lattice: the fields of Bcc_lattice, with its own class tags, plus the exact integer
// (doubled) coordinates of the nodes. nodes[i] = origin + int_nodes[i] * (cube_side / (2 * cells_per_side)).
struct Graded_bcc_lattice
{
  std::vector<Coord3> nodes;
  std::vector<Int3> int_nodes;
  std::vector<std::array<Node_id, 4> > tets;
  std::vector<Graded_tet_class> tet_classes;
  Coord3 origin{};
  double cube_side = 0;
  int cells_per_side = 0; // finest cells per side, 2^max_depth; int_nodes lie in [0, 2 * cells_per_side]
};

namespace graded_detail {

inline std::int64_t orient(const Int3& p, const Int3& q, const Int3& r, const Int3& s)
{
  const std::int64_t a[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
  const std::int64_t b[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
  const std::int64_t c[3] = {s[0] - p[0], s[1] - p[1], s[2] - p[2]};
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

inline Int3 mid(const Int3& a, const Int3& b)
{
  return {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2};
}

// The node of each lattice point, by the point's packed integer coordinates (keys below 2^63): open addressing with
// linear probing in a power-of-two table at most half full. The builder looks up four nodes per tetrahedron, and
// std::unordered_map's allocated entry per node and pointer chase per lookup were most of the stage's time.
class Node_index
{
  static constexpr std::uint64_t no_key = ~std::uint64_t(0);
  std::vector<std::uint64_t> m_keys;
  std::vector<Node_id> m_ids;
  std::size_t m_size = 0;
  int m_shift = 64;

  // Fibonacci hashing: the top bits of key times 2^64 / golden ratio
  std::size_t slot(const std::uint64_t key) const { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> m_shift); }
  std::size_t probe(const std::uint64_t key) const // the slot of key, or the empty slot where it would go
  {
    const std::size_t mask = m_keys.size() - 1;
    std::size_t i = slot(key);
    while(m_keys[i] != key && m_keys[i] != no_key)
      i = (i + 1) & mask;
    return i;
  }
  void rehash(const std::size_t capacity)
  {
    std::vector<std::uint64_t> keys(capacity, no_key);
    std::vector<Node_id> ids(capacity);
    m_shift = 64;
    for(std::size_t c = capacity; c > 1; c /= 2)
      --m_shift;
    keys.swap(m_keys);
    ids.swap(m_ids);
    for(std::size_t i = 0; i < keys.size(); ++i)
      if(keys[i] != no_key)
      {
        const std::size_t j = probe(keys[i]);
        m_keys[j] = keys[i];
        m_ids[j] = ids[i];
      }
  }

public:
  Node_index() { rehash(16); }
  void reserve(const std::size_t n)
  {
    std::size_t capacity = 16;
    while(capacity < 2 * n)
      capacity *= 2;
    if(capacity > m_keys.size())
      rehash(capacity);
  }
  // the node of key, inserted as `id` if it had none; and whether it was inserted
  std::pair<Node_id, bool> insert(const std::uint64_t key, const Node_id id)
  {
    if(2 * (m_size + 1) > m_keys.size())
      rehash(2 * m_keys.size());
    const std::size_t i = probe(key);
    if(m_keys[i] == key)
      return {m_ids[i], false};
    m_keys[i] = key;
    m_ids[i] = id;
    ++m_size;
    return {id, true};
  }
  // the node of key, or null
  const Node_id* find(const std::uint64_t key) const
  {
    const std::size_t i = probe(key);
    return m_keys[i] == key ? &m_ids[i] : nullptr;
  }
};

class Builder
{
public:
  Builder(const Bcc_octree& octree, Graded_bcc_lattice& lattice) : m_octree(octree), m_lattice(lattice) {}

  void run()
  {
    const Bcc_octree& t = m_octree;
    m_lattice = Graded_bcc_lattice();
    m_lattice.origin = t.origin;
    m_lattice.cube_side = t.cube_side;
    m_lattice.cells_per_side = int(t.finest_per_side());
    m_step = t.cube_side / double(2 * t.finest_per_side()); // exact: a power-of-two division

    const std::vector<std::uint32_t> leaves = t.leaves();
    m_index.reserve(leaves.size() * 3);
    reserve_in_huge_pages(m_lattice.int_nodes, leaves.size() * 3);
    reserve_in_huge_pages(m_lattice.nodes, leaves.size() * 3);
    for(std::uint32_t c : leaves) // corners first, then centres: the order of the uniform lattice
    {
      const Int3 p = corner(c);
      const std::int32_t s = size(c);
      for(int o = 0; o < 8; ++o)
        add_node({p[0] + ((o & 1) ? s : 0), p[1] + ((o & 2) ? s : 0), p[2] + ((o & 4) ? s : 0)});
    }
    for(std::uint32_t c : leaves)
      add_node(centre(c));

    reserve_in_huge_pages(m_lattice.tets, leaves.size() * 26);
    reserve_in_huge_pages(m_lattice.tet_classes, leaves.size() * 26);
    for(std::uint32_t c : leaves)
      for(int axis = 0; axis < 3; ++axis)
        for(int side = 0; side < 2; ++side)
          face(c, axis, side);
  }

private:
  Int3 corner(std::uint32_t c) const
  {
    const auto& m = m_octree.cells[c].min;
    return {std::int32_t(2 * m[0]), std::int32_t(2 * m[1]), std::int32_t(2 * m[2])};
  }
  std::int32_t size(std::uint32_t c) const { return std::int32_t(2 * m_octree.cell_size(m_octree.cells[c].depth)); }
  Int3 centre(std::uint32_t c) const
  {
    const Int3 p = corner(c);
    const std::int32_t h = size(c) / 2;
    return {p[0] + h, p[1] + h, p[2] + h};
  }

  static std::uint64_t key(const Int3& p)
  {
    return std::uint64_t(p[0]) | (std::uint64_t(p[1]) << 21) | (std::uint64_t(p[2]) << 42);
  }

  Node_id add_node(const Int3& p)
  {
    const auto ins = m_index.insert(key(p), Node_id(m_lattice.int_nodes.size()));
    if(ins.second)
    {
      m_lattice.int_nodes.push_back(p);
      m_lattice.nodes.push_back({m_lattice.origin[0] + double(p[0]) * m_step,
                                 m_lattice.origin[1] + double(p[1]) * m_step,
                                 m_lattice.origin[2] + double(p[2]) * m_step});
    }
    return ins.first;
  }
  bool has_node(const Int3& p) const { return m_index.find(key(p)) != nullptr; }
  Node_id node(const Int3& p) const
  {
    const Node_id* id = m_index.find(key(p));
    if(!id)
      throw std::logic_error("build_graded_bcc_lattice: missing node (is the octree balanced?)");
    return *id;
  }

  void emit(Int3 p, Int3 q, Int3 r, Int3 s, Graded_tet_class cls)
  {
    const std::int64_t o = orient(p, q, r, s);
    if(o == 0)
      throw std::logic_error("build_graded_bcc_lattice: flat tetrahedron");
    if(o < 0)
      std::swap(r, s);
    m_lattice.tets.push_back({node(p), node(q), node(r), node(s)});
    m_lattice.tet_classes.push_back(cls);
  }

  // One tetrahedron (p, q, a, b) per edge ab of the face with corners fc, or two through the edge's
  // midpoint when that midpoint is a node (the edge is split by a finer leaf around it).
  void emit_face_edges(const Int3& p, const Int3& q, const std::array<Int3, 4>& fc, Graded_tet_class whole,
                       Graded_tet_class half)
  {
    for(int e = 0; e < 4; ++e)
    {
      const Int3& a = fc[e];
      const Int3& b = fc[(e + 1) % 4];
      const Int3 m = mid(a, b);
      if(has_node(m))
      {
        emit(p, q, a, m, half);
        emit(p, q, m, b, half);
      }
      else
        emit(p, q, a, b, whole);
    }
  }

  // Leaf (finest-cell units) across the face of leaf c at doubled in-face point `in_face`.
  std::int32_t across(std::uint32_t c, int axis, int side, const Int3& in_face) const
  {
    std::int64_t p[3] = {in_face[0] / 2, in_face[1] / 2, in_face[2] / 2};
    const auto& m = m_octree.cells[c].min;
    p[axis] = side ? std::int64_t(m[axis]) + m_octree.cell_size(m_octree.cells[c].depth)
                   : std::int64_t(m[axis]) - 1;
    return m_octree.locate(p[0], p[1], p[2]);
  }

  void face(std::uint32_t c, int axis, int side)
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const Int3 p = corner(c);
    const std::int32_t s = size(c);
    std::array<Int3, 4> fc; // corners of the face, in cyclic order
    for(int f = 0; f < 4; ++f)
    {
      fc[f] = p;
      fc[f][axis] += side ? s : 0;
      fc[f][u] += (f == 1 || f == 2) ? s : 0;
      fc[f][v] += (f >= 2) ? s : 0;
    }
    const Int3 cc = centre(c);
    const std::int32_t n = across(c, axis, side, p); // the leaf across, at the face's minimal corner
    const int d = m_octree.cells[c].depth;

    if(n < 0) // (c) box face
    {
      bool any_split = false;
      for(int e = 0; e < 4; ++e)
        any_split = any_split || has_node(mid(fc[e], fc[(e + 1) % 4]));
      if(!any_split)
      {
        emit(cc, fc[0], fc[1], fc[2], Graded_tet_class::BOX_BOUNDARY);
        emit(cc, fc[0], fc[2], fc[3], Graded_tet_class::BOX_BOUNDARY);
        return;
      }
      const Int3 g = mid(fc[0], fc[2]);
      add_node(g);
      emit_face_edges(cc, g, fc, Graded_tet_class::BOX_BOUNDARY_QUARTER, Graded_tet_class::BOX_BOUNDARY_EIGHTH);
      return;
    }

    const int nd = m_octree.cells[n].depth;
    if(nd < d)
      return; // small side of a 1-depth-disparity face: emitted by the big leaf
    if(nd == d) // (a)
    {
      if(!side)
        return; // emitted by the other leaf
      emit_face_edges(cc, centre(std::uint32_t(n)), fc, Graded_tet_class::REGULAR,
                      Graded_tet_class::EDGE_MIDPOINT_HALF);
      return;
    }

    // (b) the region across is subdivided: four leaves one level deeper.
    const Int3 g = mid(fc[0], fc[2]);
    for(int k = 0; k < 4; ++k)
    {
      const Int3& a = fc[k];
      const Int3 m1 = mid(a, fc[(k + 1) % 4]);
      const Int3 m2 = mid(a, fc[(k + 3) % 4]);
      Int3 qmin; // minimal corner of the quarter face
      for(int i = 0; i < 3; ++i)
        qmin[i] = (std::min)(a[i], g[i]);
      const std::int32_t q = across(c, axis, side, qmin);
      if(q < 0 || m_octree.cells[q].depth != d + 1)
        throw std::logic_error("build_graded_bcc_lattice: the octree is not 2:1 balanced across faces");
      if(has_node(mid(a, m1)) || has_node(mid(a, m2)) || has_node(mid(g, m1)) || has_node(mid(g, m2)))
        throw std::logic_error("build_graded_bcc_lattice: the octree is not 2:1 balanced across edges");
      const Int3 cq = centre(std::uint32_t(q));
      emit(cc, g, a, m1, Graded_tet_class::LARGE_FACE_TRANSITION);
      emit(cc, g, a, m2, Graded_tet_class::LARGE_FACE_TRANSITION);
      emit(cq, g, a, m1, Graded_tet_class::SMALL_FACE_TRANSITION);
      emit(cq, g, a, m2, Graded_tet_class::SMALL_FACE_TRANSITION);
    }
  }

  const Bcc_octree& m_octree;
  Graded_bcc_lattice& m_lattice;
  Node_index m_index;
  double m_step = 0;
};

} // namespace graded_detail

// Stage 2 entry point: the graded lattice of the leaves of `octree`, which must be 2:1 balanced across
// faces and edges (balance_octree); throws std::logic_error otherwise.
inline void build_graded_bcc_lattice(const Bcc_octree& octree, Graded_bcc_lattice& lattice)
{
  if(octree.max_depth < 1 || octree.max_depth > 10 || octree.cells.empty())
    throw std::invalid_argument("build_graded_bcc_lattice: empty octree or max_depth outside [1, 10]");
  graded_detail::Builder(octree, lattice).run();
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_BUILD_GRADED_BCC_LATTICE_H
