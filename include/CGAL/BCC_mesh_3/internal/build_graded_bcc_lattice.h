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
#include <CGAL/BCC_mesh_3/internal/packed_key_index.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>
#include <CGAL/BCC_mesh_3/internal/types.h>

#include <algorithm>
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
    m_index.reserve(leaves.size() * 2);
    reserve_in_huge_pages(m_lattice.int_nodes, leaves.size() * 3);
    add_corner_nodes(leaves);
    add_centre_nodes(leaves);
    add_box_face_centres(leaves);
    compute_node_coordinates();
    emit_tetrahedra(leaves);
  }

private:
  // The corners of blocks of leaves are deduplicated in parallel, each block in its own index, then each block's
  // distinct corners enter the lattice's index in block order: the nodes come in the order of their first occurrence
  // among the corners of the leaves in order, as one pass would number them, with a quarter of the serial insertions
  // (bunny00 at depth 7: 1.03 M corners, 247 k distinct in their blocks, 181 k nodes).
  static constexpr std::size_t leaves_per_corner_block = 1024;

  void add_corner_nodes(const std::vector<std::uint32_t>& leaves)
  {
    const std::size_t blocks = (leaves.size() + leaves_per_corner_block - 1) / leaves_per_corner_block;
    std::vector<std::vector<std::uint64_t> > distinct(blocks);
    parallel_for_blocks(blocks, [&](std::size_t first, std::size_t last) {
      Packed_key_index seen;
      seen.reserve(8 * leaves_per_corner_block);
      for(std::size_t b = first; b < last; ++b)
      {
        seen.clear();
        const std::size_t end = (std::min)(leaves.size(), (b + 1) * leaves_per_corner_block);
        for(std::size_t i = b * leaves_per_corner_block; i < end; ++i)
        {
          const Int3 p = corner(leaves[i]);
          const std::int32_t s = size(leaves[i]);
          for(int o = 0; o < 8; ++o)
          {
            const std::uint64_t k = key({p[0] + ((o & 1) ? s : 0), p[1] + ((o & 2) ? s : 0), p[2] + ((o & 4) ? s : 0)});
            if(seen.insert(k, 0).second)
              distinct[b].push_back(k);
          }
        }
      }
    }, 1);
    for(const std::vector<std::uint64_t>& block : distinct)
      for(const std::uint64_t k : block)
        add_node(k);
  }

  // Leaf centres are new nodes (a leaf's centre is inside it, every other node on a leaf's boundary): no index entry,
  // their numbers are kept by cell.
  void add_centre_nodes(const std::vector<std::uint32_t>& leaves)
  {
    const std::size_t first = m_lattice.int_nodes.size();
    m_centre_nodes.assign(m_octree.cells.size(), Node_id(-1));
    m_lattice.int_nodes.resize(first + leaves.size());
    parallel_for_blocks(leaves.size(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t i = begin; i < end; ++i)
      {
        m_centre_nodes[leaves[i]] = Node_id(first + i);
        m_lattice.int_nodes[first + i] = centre(leaves[i]);
      }
    });
  }

  void compute_node_coordinates()
  {
    reserve_in_huge_pages(m_lattice.nodes, m_lattice.int_nodes.size());
    m_lattice.nodes.resize(m_lattice.int_nodes.size());
    parallel_for_blocks(m_lattice.nodes.size(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t v = begin; v < end; ++v)
        for(int i = 0; i < 3; ++i)
          m_lattice.nodes[v][i] = m_lattice.origin[i] + double(m_lattice.int_nodes[v][i]) * m_step;
    });
  }

  // the tetrahedra of a run of leaves, in the order the leaves emit them
  struct Emitted
  {
    std::vector<std::array<Node_id, 4> > tets;
    std::vector<Graded_tet_class> classes;
  };

  // The tetrahedron pass goes in rounds of blocks of leaves, the blocks of a round in parallel, each into its own
  // arrays, which are then appended in order: the same tetrahedra in the same order as one pass. The arrays are
  // reused from round to round, since fresh memory costs a page fault per 4 kB (8,000 more faults on bunny00 at depth
  // 7 with arrays per block, which made the pass on one thread half as slow again).
  static constexpr std::size_t leaves_per_block = 256;
  static constexpr std::size_t blocks_per_round = 16;

  // The templates read the node index only (every node exists by then), so blocks of leaves emit independently.
  void emit_tetrahedra(const std::vector<std::uint32_t>& leaves)
  {
    reserve_in_huge_pages(m_lattice.tets, leaves.size() * 26);
    reserve_in_huge_pages(m_lattice.tet_classes, leaves.size() * 26);
    std::vector<Emitted> parts(blocks_per_round);
    for(std::size_t round = 0; round < leaves.size(); round += blocks_per_round * leaves_per_block)
    {
      parallel_for_blocks(blocks_per_round, [&](std::size_t first, std::size_t last) {
        for(std::size_t b = first; b < last; ++b)
        {
          parts[b].tets.clear();
          parts[b].classes.clear();
          const std::size_t begin = (std::min)(leaves.size(), round + b * leaves_per_block);
          const std::size_t end = (std::min)(leaves.size(), begin + leaves_per_block);
          Bcc_octree::Ancestors ancestors;
          for(std::size_t i = begin; i < end; ++i)
          {
            const Octree_cell& leaf = m_octree.cells[leaves[i]];
            m_octree.fill_ancestors(leaf.min, leaf.depth, ancestors);
            for(int axis = 0; axis < 3; ++axis)
              for(int side = 0; side < 2; ++side)
                face(leaves[i], axis, side, ancestors, parts[b]);
          }
        }
      }, 1);
      for(const Emitted& part : parts)
      {
        m_lattice.tets.insert(m_lattice.tets.end(), part.tets.begin(), part.tets.end());
        m_lattice.tet_classes.insert(m_lattice.tet_classes.end(), part.classes.begin(), part.classes.end());
      }
    }
  }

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

  static Int3 unpacked(const std::uint64_t k)
  {
    constexpr std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
    return {std::int32_t(k & mask), std::int32_t((k >> 21) & mask), std::int32_t(k >> 42)};
  }

  void add_node(const std::uint64_t k)
  {
    if(m_index.insert(k, Node_id(m_lattice.int_nodes.size())).second)
      m_lattice.int_nodes.push_back(unpacked(k));
  }
  bool has_node(const Int3& p) const { return m_index.find(key(p)) != nullptr; }
  Node_id node(const Int3& p) const
  {
    const Node_id* id = m_index.find(key(p));
    if(!id)
      throw std::logic_error("build_graded_bcc_lattice: missing node (is the octree balanced?)");
    return *id;
  }

  // a lattice point and its node, looked up once for all the tetrahedra of a face that use it
  struct Corner
  {
    Int3 p;
    Node_id id;
  };
  Corner corner_node(const Int3& p) const { return {p, node(p)}; }
  Corner centre_node(std::uint32_t c) const { return {centre(c), m_centre_nodes[c]}; }

  void emit(const Corner& p, const Corner& q, const Corner& r, const Corner& s, Graded_tet_class cls,
            Emitted& out) const
  {
    const std::int64_t o = orient(p.p, q.p, r.p, s.p);
    if(o == 0)
      throw std::logic_error("build_graded_bcc_lattice: flat tetrahedron");
    out.tets.push_back(o > 0 ? std::array<Node_id, 4>{p.id, q.id, r.id, s.id}
                             : std::array<Node_id, 4>{p.id, q.id, s.id, r.id});
    out.classes.push_back(cls);
  }

  // the corners of the face of leaf c on `side` of `axis`, in cyclic order
  std::array<Int3, 4> face_corners(std::uint32_t c, int axis, int side) const
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const Int3 p = corner(c);
    const std::int32_t s = size(c);
    std::array<Int3, 4> fc;
    for(int f = 0; f < 4; ++f)
    {
      fc[f] = p;
      fc[f][axis] += side ? s : 0;
      fc[f][u] += (f == 1 || f == 2) ? s : 0;
      fc[f][v] += (f >= 2) ? s : 0;
    }
    return fc;
  }

  // The node at the midpoint of each edge of the face (edge e joins corners e and e + 1), null where the edge is not
  // split.
  std::array<const Node_id*, 4> edge_midpoint_nodes(const std::array<Int3, 4>& fc) const
  {
    std::array<const Node_id*, 4> m;
    for(int e = 0; e < 4; ++e)
      m[std::size_t(e)] = m_index.find(key(mid(fc[std::size_t(e)], fc[std::size_t((e + 1) % 4)])));
    return m;
  }

  static bool any_split(const std::array<const Node_id*, 4>& midpoints)
  {
    return std::any_of(midpoints.begin(), midpoints.end(), [](const Node_id* m) { return m != nullptr; });
  }

  // One tetrahedron (p, q, a, b) per edge ab of the face with corners fc, or two through the edge's midpoint when that
  // midpoint is a node (the edge is split by a finer leaf around it).
  void emit_face_edges(const Corner& p, const Corner& q, const std::array<Corner, 4>& fc,
                       const std::array<const Node_id*, 4>& midpoints, Graded_tet_class whole, Graded_tet_class half,
                       Emitted& out) const
  {
    for(std::size_t e = 0; e < 4; ++e)
    {
      const Corner& a = fc[e];
      const Corner& b = fc[(e + 1) % 4];
      if(midpoints[e])
      {
        const Corner m{mid(a.p, b.p), *midpoints[e]};
        emit(p, q, a, m, half, out);
        emit(p, q, m, b, half, out);
      }
      else
        emit(p, q, a, b, whole, out);
    }
  }

  // Leaf across the face of leaf c at doubled in-face point `in_face`, searched from c's `ancestors`; -1 on the box.
  std::int32_t across(std::uint32_t c, int axis, int side, const Int3& in_face,
                      const Bcc_octree::Ancestors& ancestors) const
  {
    std::array<std::int64_t, 3> p = {in_face[0] / 2, in_face[1] / 2, in_face[2] / 2};
    const auto& m = m_octree.cells[c].min;
    p[axis] = side ? std::int64_t(m[axis]) + m_octree.cell_size(m_octree.cells[c].depth)
                   : std::int64_t(m[axis]) - 1;
    if(p[axis] < 0 || p[axis] >= std::int64_t(m_octree.finest_per_side()))
      return -1;
    return m_octree.descend(ancestors[std::size_t(m_octree.common_depth(m, p))], p[0], p[1], p[2],
                            m_octree.max_depth);
  }

  // The centres of the box faces with a split edge, which template (c) fans from: the only nodes that are neither leaf
  // corners nor leaf centres. No other face or edge holds such a point, so adding them before the templates changes
  // no split test of theirs. Found in parallel, numbered in leaf order.
  void add_box_face_centres(const std::vector<std::uint32_t>& leaves)
  {
    const std::vector<std::uint64_t> centres =
      parallel_gather<std::uint64_t>(leaves.size(), [&](std::size_t first, std::size_t last, std::vector<std::uint64_t>& out) {
        for(std::size_t i = first; i < last; ++i)
          for(int axis = 0; axis < 3; ++axis)
            for(int side = 0; side < 2; ++side)
            {
              const std::array<Int3, 4> fc = face_corners(leaves[i], axis, side);
              const bool on_box = fc[0][axis] == 0 || fc[0][axis] == 2 * m_lattice.cells_per_side;
              if(on_box && any_split(edge_midpoint_nodes(fc)))
                out.push_back(key(mid(fc[0], fc[2])));
            }
      });
    for(const std::uint64_t k : centres)
      add_node(k);
  }

  // The templates of the face of leaf c on `side` of `axis`; `ancestors`: c's (Bcc_octree::fill_ancestors).
  void face(std::uint32_t c, int axis, int side, const Bcc_octree::Ancestors& ancestors, Emitted& out) const
  {
    const std::array<Int3, 4> fc = face_corners(c, axis, side);
    const std::int32_t n = across(c, axis, side, fc[0], ancestors); // the leaf across, at the face's minimal corner
    const int d = m_octree.cells[c].depth;
    const int nd = n < 0 ? -1 : m_octree.cells[n].depth;
    if(nd >= 0 && (nd < d || (nd == d && !side)))
      return; // emitted by the leaf across: the big side of a 1-depth disparity, or the other of two equal leaves
    const Corner cc = centre_node(c);
    std::array<Corner, 4> fcn;
    for(std::size_t f = 0; f < 4; ++f)
      fcn[f] = corner_node(fc[f]);

    if(n < 0) // (c) box face
    {
      const std::array<const Node_id*, 4> midpoints = edge_midpoint_nodes(fc);
      if(!any_split(midpoints))
      {
        emit(cc, fcn[0], fcn[1], fcn[2], Graded_tet_class::BOX_BOUNDARY, out);
        emit(cc, fcn[0], fcn[2], fcn[3], Graded_tet_class::BOX_BOUNDARY, out);
        return;
      }
      emit_face_edges(cc, corner_node(mid(fc[0], fc[2])), fcn, midpoints, Graded_tet_class::BOX_BOUNDARY_QUARTER,
                      Graded_tet_class::BOX_BOUNDARY_EIGHTH, out);
      return;
    }
    if(nd == d) // (a)
    {
      emit_face_edges(cc, centre_node(std::uint32_t(n)), fcn, edge_midpoint_nodes(fc),
                      Graded_tet_class::REGULAR, Graded_tet_class::EDGE_MIDPOINT_HALF, out);
      return;
    }

    // (b) the region across is subdivided: four leaves one level deeper. Quarter k has corner k, the midpoints of
    // edges k and k - 1 (m1, m2) and the face's centre g.
    const Corner g = corner_node(mid(fc[0], fc[2]));
    std::array<Corner, 4> midpoint;
    for(std::size_t e = 0; e < 4; ++e)
      midpoint[e] = corner_node(mid(fc[e], fc[(e + 1) % 4]));
    for(std::size_t k = 0; k < 4; ++k)
    {
      const Corner& a = fcn[k];
      const Corner& m1 = midpoint[k];
      const Corner& m2 = midpoint[(k + 3) % 4];
      Int3 qmin; // minimal corner of the quarter face
      for(std::size_t i = 0; i < 3; ++i)
        qmin[i] = (std::min)(a.p[i], g.p[i]);
      const std::int32_t q = across(c, axis, side, qmin, ancestors);
      if(q < 0 || m_octree.cells[q].depth != d + 1)
        throw std::logic_error("build_graded_bcc_lattice: the octree is not 2:1 balanced across faces");
      if(has_node(mid(a.p, m1.p)) || has_node(mid(a.p, m2.p)) || has_node(mid(g.p, m1.p)) || has_node(mid(g.p, m2.p)))
        throw std::logic_error("build_graded_bcc_lattice: the octree is not 2:1 balanced across edges");
      const Corner cq = centre_node(std::uint32_t(q));
      emit(cc, g, a, m1, Graded_tet_class::LARGE_FACE_TRANSITION, out);
      emit(cc, g, a, m2, Graded_tet_class::LARGE_FACE_TRANSITION, out);
      emit(cq, g, a, m1, Graded_tet_class::SMALL_FACE_TRANSITION, out);
      emit(cq, g, a, m2, Graded_tet_class::SMALL_FACE_TRANSITION, out);
    }
  }

  const Bcc_octree& m_octree;
  Graded_bcc_lattice& m_lattice;
  Packed_key_index m_index; // the node of each lattice point but the leaf centres, by its packed integer coordinates
  std::vector<Node_id> m_centre_nodes; // the node at the centre of each leaf, by cell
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
