// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_BUILD_OCTREE_H
#define CGAL_BCC_MESH_3_INTERNAL_BUILD_OCTREE_H

// Stage 1: the octree over the lattice cube (paper, sections 2.1 and 3.1, Fig. 9).
//
// * The cube is the one `place_lattice_cube` gives for 2^max_depth cells per side, so the graded and the
//   uniform lattice share their box and margin (one finest cell around the input bbox).
// * Linear storage: `Bcc_octree::cells` is an array; a cell's eight children are consecutive, child
//   `i + 2j + 4k` is the octant (i, j, k). Cells are addressed by their minimal corner in integer
//   units of the finest cell, so every geometric question on the tree is exact integer arithmetic.
// * Refinement, top-down. A cell is split while it overlaps the input surface (exact triangle-box
//   overlap, the predicate CGAL's AABB tree uses for `do_intersect(Bbox_3)`) and one of:
//     - its depth is below `min_depth` (the coarsest level allowed near the surface),
//     - `uniform_surface` is set,
//     - the flatness f = max_{i,j} |n_i - n_j| of eq. (1) over the unit normals of the overlapping
//       triangles exceeds `flatness`,
//     - the sizing field, if any, is smaller than the cell side at the cell's centre (this one also splits
//       cells away from the surface),
//     - `face_size_rule` (the input's triangle size, paper section 3.1) is SPLIT_LONG_FACES and an
//       overlapping triangle's longest edge is longer than the cell side,
//     - the cell touches the boundary of the cube: the surface then meets only finest cells there, as in
//       the uniform lattice, so no node on the cube's boundary is ever cut, snapped or moved (the
//       box-filling output keeps its convex hull, which the C3T3 needs),
//   up to `max_depth`. With `face_size_rule` STOP_AT_FACE_SIZE (the paper's rule; not the default, see
//   doc/BCC_mesh_3/decisions.md, "Face-size rule"), the flatness test splits a cell only while some
//   overlapping triangle lies wholly inside it, so the surface cells stop at the input's triangle size.
//   Cells that do not touch the surface stay leaves (unless the sizing field splits them), so the tree
//   coarsens inwards.
//   `grading == false` gives the full tree at `max_depth`.
//   Why no AABB tree: the candidates of a cell are the triangles that overlap its parent, so a child
//   is tested only against those (a bbox-bbox reject first, then the exact test
//   `CGAL::do_intersect(Epick::Triangle_3, Bbox_3)`, the one `AABB_tree::all_intersected_primitives(Bbox_3)`
//   calls at its leaves). Walking an AABB tree from the root for every cell calls the same predicate on
//   the same triangles and pays the traversal on top: on bunny00 (75k faces, one thread) a per-cell
//   `all_intersected_primitives` refinement took 0.15 s / 0.35 s at depth 6 / 7 without balancing and
//   without the size rule, this function 0.12 s / 0.22 s with both.
// * Balance (`balance_octree`): leaves that share a face OR an edge differ by at most one level. The
//   face condition is the paper's. The edge condition is what the lattice templates of
//   build_graded_bcc_lattice.h need: with it, an edge of a leaf has at most one lattice node in its
//   interior (its midpoint), and a face shared with a twice larger leaf has no split edge, so the
//   templates "edge midpoint" and "1-depth-disparity face" cover every case. Without it, a leaf of
//   size 4h could touch a leaf of size h along an edge, putting nodes at quarter points of the
//   larger leaf's edge. Corner-only contacts need nothing: a leaf corner is always a lattice node.

#include <CGAL/BCC_mesh_3/named_parameters.h>
#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/huge_pages.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>
#include <CGAL/BCC_mesh_3/internal/types.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Intersections_3/Bbox_3_Triangle_3.h>

#include <boost/range/irange.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// Options of stage 1; the defaults are the package's named-parameter defaults.
struct Octree_settings
{
  int max_depth = 6;            // paper default
  int min_depth = 2;            // coarsest level of a leaf that touches the surface
  double flatness = 0.1;        // threshold on eq. (1)
  bool uniform_surface = false; // every leaf touching the surface at max_depth
  bool grading = true;          // false: every leaf at max_depth (uniform lattice)
  Face_size_rule face_size_rule = Face_size_rule::NONE;
  Sizing_field sizing_field;    // empty: no size constraint
};

struct Octree_cell
{
  std::array<std::uint32_t, 3> min{}; // minimal corner, in finest-cell units
  std::int32_t first_child = -1;      // -1 for a leaf
  std::uint8_t depth = 0;
  bool touches_surface = false;       // overlaps an input triangle; exact for the cells of the refinement,
                                      // false on the leaves that balance_octree creates
};

// A linear octree over the cube [origin, origin + cube_side]^3, cut into 2^max_depth finest cells per side.
struct Bcc_octree
{
  Coord3 origin{};
  double cube_side = 0;
  int max_depth = 0;
  std::vector<Octree_cell> cells; // cells[0] is the root

  std::uint32_t finest_per_side() const { return std::uint32_t(1) << max_depth; }
  std::uint32_t cell_size(int depth) const { return std::uint32_t(1) << (max_depth - depth); }
  bool is_leaf(std::size_t c) const { return cells[c].first_child < 0; }

  // Leaf containing the finest cell (x, y, z); -1 when that cell is outside the cube.
  std::int32_t locate(std::int64_t x, std::int64_t y, std::int64_t z) const
  {
    const std::int64_t n = finest_per_side();
    if(x < 0 || y < 0 || z < 0 || x >= n || y >= n || z >= n)
      return -1;
    return descend(0, x, y, z, max_depth);
  }

  // From cell `c`, which contains the finest cell (x, y, z), down to the leaf containing it or to its cell of
  // depth `depth`, whichever comes first.
  std::int32_t descend(std::int32_t c, std::int64_t x, std::int64_t y, std::int64_t z, int depth) const
  {
    while(cells[c].first_child >= 0 && cells[c].depth < depth)
    {
      const int shift = max_depth - cells[c].depth - 1;
      const int octant = int((x >> shift) & 1) | (int((y >> shift) & 1) << 1) | (int((z >> shift) & 1) << 2);
      c = cells[c].first_child + octant;
    }
    return c;
  }

  // ancestors[k], for k < depth: the cell of depth k holding the finest cell `at` (max_depth <= 10)
  using Ancestors = std::array<std::int32_t, 11>;
  void fill_ancestors(const std::array<std::uint32_t, 3>& at, const int depth, Ancestors& ancestors) const
  {
    ancestors[0] = 0;
    for(int k = 1; k < depth; ++k)
      ancestors[std::size_t(k)] = descend(ancestors[std::size_t(k - 1)], at[0], at[1], at[2], k);
  }

  // The depth of the deepest cell holding both finest cells a and p: below the highest bit where they differ. A
  // neighbour's search starts at that ancestor rather than at the root: a face neighbour lies in the leaf's parent
  // for half the leaves, in its grandparent for a quarter more, and so on.
  int common_depth(const std::array<std::uint32_t, 3>& a, const std::array<std::int64_t, 3>& p) const
  {
    const std::uint64_t differ = std::uint64_t((p[0] ^ a[0]) | (p[1] ^ a[1]) | (p[2] ^ a[2]));
    int highest_bit = 0;
    while(differ >> (highest_bit + 1))
      ++highest_bit;
    return max_depth - highest_bit - 1;
  }

  // Splits leaf `c` into eight leaves; returns the index of the first child.
  std::int32_t split(std::size_t c)
  {
    if(!is_leaf(c) || cells[c].depth >= max_depth)
      throw std::logic_error("Bcc_octree::split: not a splittable leaf");
    const std::int32_t first = std::int32_t(cells.size());
    const Octree_cell parent = cells[c];
    const std::uint32_t half = cell_size(parent.depth + 1);
    for(int o = 0; o < 8; ++o)
    {
      Octree_cell child;
      child.depth = std::uint8_t(parent.depth + 1);
      child.min = {parent.min[0] + ((o & 1) ? half : 0), parent.min[1] + ((o & 2) ? half : 0),
                   parent.min[2] + ((o & 4) ? half : 0)};
      cells.push_back(child);
    }
    cells[c].first_child = first;
    return first;
  }

  std::vector<std::uint32_t> leaves() const
  {
    std::vector<std::uint32_t> result;
    for(std::size_t c = 0; c < cells.size(); ++c)
      if(is_leaf(c))
        result.push_back(std::uint32_t(c));
    return result;
  }

  Bbox_3 cell_bbox(std::size_t c) const
  {
    const double h = cube_side / double(finest_per_side()); // exact: a power-of-two division
    const double s = double(cell_size(cells[c].depth));
    const Octree_cell& cell = cells[c];
    return Bbox_3(origin[0] + double(cell.min[0]) * h, origin[1] + double(cell.min[1]) * h,
                  origin[2] + double(cell.min[2]) * h, origin[0] + (double(cell.min[0]) + s) * h,
                  origin[1] + (double(cell.min[1]) + s) * h, origin[2] + (double(cell.min[2]) + s) * h);
  }
};

// An octree made of the root only, over the lattice cube of `bbox` at `max_depth` (place_lattice_cube).
inline void init_octree(const Bbox_3& bbox, int max_depth, Bcc_octree& octree)
{
  if(max_depth < 2 || max_depth > 10)
    throw std::invalid_argument("max_depth must lie in [2, 10]");
  Bcc_lattice cube;
  place_lattice_cube(bbox, 1 << max_depth, cube);
  octree.origin = cube.origin;
  octree.cube_side = cube.cube_side;
  octree.max_depth = max_depth;
  octree.cells.assign(1, Octree_cell());
}

// 2:1 balance across faces and edges (see the top of this file). Only ever splits leaves.
inline void balance_octree(Bcc_octree& octree)
{
  // The 18 face and edge directions.
  std::vector<std::array<int, 3> > directions;
  for(int dz = -1; dz <= 1; ++dz)
    for(int dy = -1; dy <= 1; ++dy)
      for(int dx = -1; dx <= 1; ++dx)
      {
        const int nz = (dx != 0) + (dy != 0) + (dz != 0);
        if(nz == 1 || nz == 2)
          directions.push_back({dx, dy, dz});
      }

  // Deepest leaves first: a leaf can only force splits of coarser leaves, so processing by
  // decreasing depth settles most of the tree in one pass; the worklist catches the cascades.
  std::vector<std::vector<std::uint32_t> > by_depth(octree.max_depth + 1);
  for(std::uint32_t c : octree.leaves())
    by_depth[octree.cells[c].depth].push_back(c);
  // Splits forced in the pass of depth d create leaves of depth < d only, queued for the later passes; they
  // make cells finer, so a (leaf, direction) whose neighbour is fine enough when the pass starts stays so. The
  // pairs that are not are found in parallel and then handled in the serial order: the same splits, the same
  // cell numbers.
  // A neighbour's search starts at the deepest ancestor of the leaf that contains it (Bcc_octree::common_depth). The
  // serial pass starts at the too coarse leaf found, which still contains the neighbour if it was split since.
  struct Unbalanced
  {
    std::size_t pair;   // leaf position in its level * 18 + direction
    std::int32_t start; // the too coarse leaf containing the neighbour when the pass started
  };
  const std::size_t direction_count = directions.size();
  const std::int64_t n = octree.finest_per_side();
  for(int d = octree.max_depth; d >= 2; --d)
  {
    const std::vector<std::uint32_t>& level = by_depth[d];
    const std::int64_t s = octree.cell_size(d);
    const auto neighbour_point = [&](std::uint32_t c, const std::array<int, 3>& dir) {
      std::array<std::int64_t, 3> p;
      for(int a = 0; a < 3; ++a)
        p[a] = std::int64_t(octree.cells[c].min[a]) + (dir[a] < 0 ? -1 : (dir[a] > 0 ? s : 0));
      return p;
    };
    // The leaf of depth below d - 1 containing p, searched from `start`, or -1 if p's cell of depth d - 1 exists.
    const auto too_coarse = [&](std::int32_t start, const std::array<std::int64_t, 3>& p) {
      const std::int32_t c = octree.descend(start, p[0], p[1], p[2], d - 1);
      return octree.cells[c].depth + 1 < d ? c : -1;
    };
    // A too coarse leaf of depth d - 2 is fine enough for every neighbour once split: the pairs that would split it
    // again do nothing in the serial pass (half of them on bunny00 at depth 7), so the next pair of the same leaf is
    // not gathered and a leaf already split is passed over.
    const auto once_is_enough = [&](std::int32_t coarse) { return octree.cells[coarse].depth + 2 == d; };
    const std::vector<Unbalanced> unbalanced = parallel_gather<Unbalanced>(
      level.size(), [&](std::size_t first, std::size_t last, std::vector<Unbalanced>& out) {
        Bcc_octree::Ancestors ancestors;
        for(std::size_t i = first; i < last; ++i)
        {
          const Octree_cell& leaf = octree.cells[level[i]];
          if(leaf.first_child >= 0) // split after it was queued
            continue;
          octree.fill_ancestors(leaf.min, d, ancestors);
          std::int32_t last_coarse = -1;
          for(std::size_t j = 0; j < direction_count; ++j)
          {
            const std::array<std::int64_t, 3> p = neighbour_point(level[i], directions[j]);
            if((std::min)({p[0], p[1], p[2]}) < 0 || (std::max)({p[0], p[1], p[2]}) >= n)
              continue;
            const int common_depth = octree.common_depth(leaf.min, p);
            if(common_depth >= d - 1) // p is in the leaf's parent, split
              continue;
            const std::int32_t coarse = too_coarse(ancestors[std::size_t(common_depth)], p);
            if(coarse >= 0 && !(coarse == last_coarse && once_is_enough(coarse)))
              out.push_back({i * direction_count + j, coarse});
            last_coarse = coarse;
          }
        }
      });
    for(const Unbalanced& u : unbalanced)
    {
      if(once_is_enough(u.start) && !octree.is_leaf(std::size_t(u.start)))
        continue;
      const std::array<std::int64_t, 3> p =
        neighbour_point(level[u.pair / direction_count], directions[u.pair % direction_count]);
      for(std::int32_t c = too_coarse(u.start, p); c >= 0; c = too_coarse(c, p))
      {
        const std::int32_t first = octree.split(std::size_t(c));
        const int child_depth = octree.cells[first].depth;
        for(int o = 0; o < 8; ++o)
          by_depth[child_depth].push_back(std::uint32_t(first + o));
      }
    }
  }
}

namespace octree_detail {

struct Triangle_data
{
  Epick::Triangle_3 triangle;
  Bbox_3 bbox;
  std::array<double, 3> normal{}; // unit normal; zero for a degenerate triangle
  bool has_normal = false;
  double longest_edge2 = 0;
};

// The refinement's data of triangle t (indexable as t[0], t[1], t[2], each point as p[0], p[1], p[2]).
template <class Triangle>
Triangle_data triangle_data(const Triangle& t)
{
  Triangle_data d;
  // Start at the lexicographically smallest corner (a rotation keeps the orientation), so that the
  // rounded normal, hence the refinement, does not depend on where the input starts its faces.
  int first = 0;
  for(int i = 1; i < 3; ++i)
    if(std::lexicographical_compare(&t[i][0], &t[i][0] + 3, &t[first][0], &t[first][0] + 3))
      first = i;
  const auto& t0 = t[first];
  const auto& t1 = t[(first + 1) % 3];
  const auto& t2 = t[(first + 2) % 3];
  const Epick::Point_3 p(t0[0], t0[1], t0[2]), q(t1[0], t1[1], t1[2]), r(t2[0], t2[1], t2[2]);
  d.triangle = Epick::Triangle_3(p, q, r);
  d.bbox = p.bbox() + q.bbox() + r.bbox();
  const double u[3] = {q.x() - p.x(), q.y() - p.y(), q.z() - p.z()};
  const double v[3] = {r.x() - p.x(), r.y() - p.y(), r.z() - p.z()};
  const double w[3] = {r.x() - q.x(), r.y() - q.y(), r.z() - q.z()};
  const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if(len > 0 && std::isfinite(len))
  {
    d.normal = {n[0] / len, n[1] / len, n[2] / len};
    d.has_normal = true;
  }
  d.longest_edge2 = (std::max)({u[0] * u[0] + u[1] * u[1] + u[2] * u[2], v[0] * v[0] + v[1] * v[1] + v[2] * v[2],
                                w[0] * w[0] + w[1] * w[1] + w[2] * w[2]});
  return d;
}

inline bool lies_inside(const Bbox_3& inner, const Bbox_3& outer)
{
  return outer.xmin() <= inner.xmin() && inner.xmax() <= outer.xmax() && outer.ymin() <= inner.ymin() &&
         inner.ymax() <= outer.ymax() && outer.zmin() <= inner.zmin() && inner.zmax() <= outer.zmax();
}

// The size the user's field asks for at the centre of `box`; throws on a value that is not a positive number.
inline double field_size_at_centre(const Sizing_field& field, const Bbox_3& box)
{
  const Epick::Point_3 centre((box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2,
                              (box.zmin() + box.zmax()) / 2);
  const double h = field(centre);
  if(!(h > 0) || !std::isfinite(h))
    throw std::invalid_argument("sizing_field: the size at (" + std::to_string(centre.x()) + ", " +
                                std::to_string(centre.y()) + ", " + std::to_string(centre.z()) + ") is " +
                                std::to_string(h) + ", not a positive finite number");
  return h;
}

// f > threshold, with f = max_{i,j} |n_i - n_j| (eq. 1) over the triangles in `ids`.
inline bool is_not_flat(const std::vector<Triangle_data>& tris, const std::vector<std::uint32_t>& ids,
                        double threshold)
{
  const Triangle_data* ref = nullptr;
  const double t2 = threshold * threshold;
  const auto dist2 = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
  };
  bool all_close = true; // every normal within threshold/2 of the reference: then f <= threshold
  for(std::uint32_t id : ids)
  {
    const Triangle_data& t = tris[id];
    if(!t.has_normal)
      continue;
    if(ref == nullptr)
    {
      ref = &t;
      continue;
    }
    const double d2 = dist2(t.normal, ref->normal);
    if(d2 > t2)
      return true;
    if(d2 > t2 / 4)
      all_close = false;
  }
  if(all_close)
    return false;
  for(std::size_t i = 0; i < ids.size(); ++i)
  {
    if(!tris[ids[i]].has_normal)
      continue;
    for(std::size_t j = i + 1; j < ids.size(); ++j)
      if(tris[ids[j]].has_normal && dist2(tris[ids[i]].normal, tris[ids[j]].normal) > t2)
        return true;
  }
  return false;
}

// The top-down refinement's split rule (see the top of this file) and its depth-first pass.
struct Refinement
{
  const std::vector<Triangle_data>& tris;
  const Octree_settings& settings;
  double finest; // side of a finest cell

  bool touches_cube_boundary(const Bcc_octree& octree, std::size_t c) const
  {
    const Octree_cell& cell = octree.cells[c];
    const std::int64_t size = octree.cell_size(cell.depth), n = std::int64_t(octree.finest_per_side());
    for(int i = 0; i < 3; ++i)
      if(cell.min[i] == 0 || std::int64_t(cell.min[i]) + size == n)
        return true;
    return false;
  }

  // `ids`: the triangles overlapping cell c.
  bool should_split(const Bcc_octree& octree, std::size_t c, const std::vector<std::uint32_t>& ids) const
  {
    const int d = octree.cells[c].depth;
    if(d >= octree.max_depth)
      return false;
    const double side = finest * double(octree.cell_size(d));
    if(settings.sizing_field && field_size_at_centre(settings.sizing_field, octree.cell_bbox(c)) < side)
      return true;
    if(ids.empty())
      return false;
    if(d < settings.min_depth || settings.uniform_surface || touches_cube_boundary(octree, c))
      return true;
    if(settings.face_size_rule == Face_size_rule::SPLIT_LONG_FACES &&
       std::any_of(ids.begin(), ids.end(), [&](std::uint32_t id) { return tris[id].longest_edge2 > side * side; }))
      return true;
    if(settings.face_size_rule == Face_size_rule::STOP_AT_FACE_SIZE)
    {
      const Bbox_3 box = octree.cell_bbox(c);
      if(std::none_of(ids.begin(), ids.end(), [&](std::uint32_t id) { return lies_inside(tris[id].bbox, box); }))
        return false;
    }
    return is_not_flat(tris, ids, settings.flatness);
  }

  // The triangles among `ids` that overlap `box` (a bbox reject, then the exact test), into `out`.
  template <class Ids>
  void overlapping(const Bbox_3& box, const Ids& ids, std::vector<std::uint32_t>& out) const
  {
    out.clear();
    for(std::uint32_t id : ids)
      if(CGAL::do_overlap(tris[id].bbox, box) && CGAL::do_intersect(tris[id].triangle, box))
        out.push_back(id);
  }

  // Refines the subtree of `octree`'s cell 0, a leaf overlapping only triangles of `parent_ids` (its parent's,
  // or all for the root), as one depth-first pass would: the children of a split cell get the next eight cell
  // numbers, then each child's subtree in turn. The subtrees of the cells up to `parallel_levels` levels below
  // cell 0 are refined independently, in parallel, each in an octree of its own, and spliced in that order, so
  // the cells are numbered the same whatever the threads.
  template <class Ids>
  void refine(Bcc_octree& octree, const Ids& parent_ids, int parallel_levels) const
  {
    std::vector<std::uint32_t> ids;
    overlapping(octree.cell_bbox(0), parent_ids, ids);
    octree.cells[0].touches_surface = !ids.empty();
    if(!should_split(octree, 0, ids))
      return;
    octree.split(0);
    if(parallel_levels == 0)
    {
      refine_children_depth_first(octree, std::move(ids));
      return;
    }
    std::vector<Bcc_octree> subtrees(8, Bcc_octree{octree.origin, octree.cube_side, octree.max_depth, {}});
    parallel_for_blocks(8, [&](std::size_t first, std::size_t last) {
      for(std::size_t o = first; o < last; ++o)
      {
        subtrees[o].cells.assign(1, octree.cells[1 + o]);
        refine(subtrees[o], ids, parallel_levels - 1);
      }
    }, 1);
    splice(subtrees, octree);
  }

  // The depth-first pass below cell 0, just split; `ids`: the triangles overlapping cell 0.
  void refine_children_depth_first(Bcc_octree& octree, std::vector<std::uint32_t> ids) const
  {
    // candidates[d]: the triangles overlapping the current cell of depth d
    std::vector<std::vector<std::uint32_t> > candidates(std::size_t(octree.max_depth) + 1);
    candidates[octree.cells[0].depth] = std::move(ids);
    // explicit stack of (cell, next octant to visit)
    std::vector<std::pair<std::uint32_t, int> > stack;
    stack.emplace_back(0, 0);
    while(!stack.empty())
    {
      auto& top = stack.back();
      if(top.second == 8)
      {
        stack.pop_back();
        continue;
      }
      const std::uint32_t child = std::uint32_t(octree.cells[top.first].first_child + top.second);
      ++top.second;
      std::vector<std::uint32_t>& mine = candidates[octree.cells[child].depth];
      overlapping(octree.cell_bbox(child), candidates[octree.cells[child].depth - 1], mine);
      octree.cells[child].touches_surface = !mine.empty();
      if(should_split(octree, child, mine))
      {
        octree.split(child);
        stack.emplace_back(child, 0);
      }
    }
  }

  // Appends the cells of the subtrees of `octree`'s children 1-8 below them, in that order.
  static void splice(const std::vector<Bcc_octree>& subtrees, Bcc_octree& octree)
  {
    std::array<std::size_t, 9> end{}; // subtree o's cells but its root end at end[o + 1]
    end[0] = octree.cells.size();
    for(std::size_t o = 0; o < 8; ++o)
      end[o + 1] = end[o] + subtrees[o].cells.size() - 1;
    octree.cells.resize(end[8]);
    parallel_for_blocks(8, [&](std::size_t first, std::size_t last) {
      for(std::size_t o = first; o < last; ++o)
      {
        const std::int32_t base = std::int32_t(end[o]) - 1; // local cell k > 0 is cell base + k
        for(std::size_t k = 0; k < subtrees[o].cells.size(); ++k)
        {
          Octree_cell cell = subtrees[o].cells[k];
          if(cell.first_child >= 0)
            cell.first_child += base;
          octree.cells[k == 0 ? 1 + o : std::size_t(base) + k] = cell;
        }
      }
    }, 1);
  }
};

} // namespace octree_detail

// Stage 1 entry point. `triangles` is a random-access range of triangles, each indexable as t[0], t[1], t[2] giving
// points indexable as p[0], p[1], p[2] (e.g. std::array<std::array<double,3>,3>), so that any
// oracle can feed it. `bbox` is the input's bounding box. The result is balanced. The subtrees of the cells up to
// `parallel_levels` below the root are refined in parallel; the octree does not depend on it. Two levels, 64
// subtrees: with the root's 8 only, two threads refined 1.7x faster than one, 1.8x now (bunny00, depth 7).
template <class TriangleRange>
void build_octree(const TriangleRange& triangles, const Bbox_3& bbox, const Octree_settings& settings,
                  Bcc_octree& octree, int parallel_levels = 2)
{
  using namespace octree_detail;
  init_octree(bbox, settings.max_depth, octree);
  const int max_depth = settings.max_depth;

  if(!settings.grading)
  {
    // Full tree: breadth-first splitting of every leaf down to max_depth.
    std::size_t total = 0;
    for(int d = 0; d <= max_depth; ++d)
      total += std::size_t(1) << (3 * d);
    octree.cells.reserve(total);
    for(std::size_t c = 0; c < octree.cells.size(); ++c)
      if(octree.cells[c].depth < max_depth)
        octree.split(c);
    for(Octree_cell& cell : octree.cells)
      cell.touches_surface = true; // not computed: irrelevant without grading
    return;
  }

  std::vector<Triangle_data> tris;
  reserve_in_huge_pages(tris, triangles.size());
  tris.resize(triangles.size());
  parallel_for_blocks(tris.size(), [&](std::size_t first, std::size_t last) {
    for(std::size_t i = first; i < last; ++i)
      tris[i] = triangle_data(triangles[i]);
  });

  const Refinement refinement{tris, settings, octree.cube_side / double(octree.finest_per_side())};
  refinement.refine(octree, boost::irange(std::uint32_t(0), std::uint32_t(tris.size())), parallel_levels);

  balance_octree(octree);
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_BUILD_OCTREE_H
