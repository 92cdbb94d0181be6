// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_BUILD_BCC_LATTICE_H
#define CGAL_BCC_MESH_3_INTERNAL_BUILD_BCC_LATTICE_H

#include <CGAL/BCC_mesh_3/internal/huge_pages.h>
#include <CGAL/BCC_mesh_3/internal/types.h>

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// Shape classes of lattice tetrahedra; the angle certificate enumerates exactly these.
enum class Lattice_tet_class : std::uint8_t {
  REGULAR,       // two face-adjacent cell centres and an edge of their shared face (60/90 degrees)
  BOX_BOUNDARY   // half of the pyramid from a cell centre to a face of the lattice box
};

// A positively oriented representative of each class, in doubled cell units (cell side 2): what
// the angle certificate enumerates. Every lattice tetrahedron of a class is congruent to it.
inline std::array<Coord3, 4> lattice_tet_class_shape(Lattice_tet_class c)
{
  if(c == Lattice_tet_class::REGULAR)
    return {Coord3{1, 1, 1}, Coord3{3, 1, 1}, Coord3{2, 0, 0}, Coord3{2, 2, 0}};
  return {Coord3{1, 1, 1}, Coord3{0, 0, 0}, Coord3{0, 2, 2}, Coord3{0, 2, 0}};
}

// The lattice: node coordinates and positively oriented tetrahedra that exactly fill the lattice box.
struct Bcc_lattice
{
  std::vector<Coord3> nodes;
  std::vector<std::array<Node_id, 4> > tets;
  std::vector<Lattice_tet_class> tet_classes;
  Coord3 origin{};
  double cube_side = 0;
  int cells_per_side = 0;
};

// Cube enclosing `bbox`, centred on it, with at least one lattice cell of margin on every side.
inline void place_lattice_cube(const Bbox_3& bbox, int cells_per_side, Bcc_lattice& lattice)
{
  const double extent = (std::max)({bbox.xmax() - bbox.xmin(), bbox.ymax() - bbox.ymin(),
                                    bbox.zmax() - bbox.zmin()});
  if(!(extent > 0) || !(extent < 1e300))
    throw std::invalid_argument("the input has no extent (all points coincide or are not finite)");
  const int n = cells_per_side;
  lattice.cells_per_side = n;
  lattice.cube_side = extent * n / (n - 2);
  const double centre[3] = {(bbox.xmin() + bbox.xmax()) / 2, (bbox.ymin() + bbox.ymax()) / 2,
                            (bbox.zmin() + bbox.zmax()) / 2};
  for(int i = 0; i < 3; ++i)
    lattice.origin[i] = centre[i] - lattice.cube_side / 2;
}

// Uniform BCC lattice with 2^depth cells along each side of the cube. Nodes are the cell corners
// followed by the cell centres. Every pair of face-adjacent cells gives four regular tetrahedra (the
// two centres and one edge of the shared face); a cell face on the box gives the two halves of the
// pyramid from the centre to that face, so that the tetrahedra fill the (convex) box, which the
// C3T3 needs.
inline void build_uniform_bcc_lattice(const Bbox_3& bbox, int depth, Bcc_lattice& lattice)
{
  if(depth < 2 || depth > 10)
    throw std::invalid_argument("max_depth must lie in [2, 10]");
  const int n = 1 << depth;
  place_lattice_cube(bbox, n, lattice);
  const double h = lattice.cube_side / n;
  const std::int64_t m = n + 1;
  const auto corner = [m](std::int64_t i, std::int64_t j, std::int64_t k) {
    return Node_id(i + m * (j + m * k));
  };
  const std::int64_t first_centre = m * m * m;
  const auto centre = [n, first_centre](std::int64_t i, std::int64_t j, std::int64_t k) {
    return Node_id(first_centre + i + n * (j + std::int64_t(n) * k));
  };

  const std::size_t node_count = std::size_t(first_centre + std::int64_t(n) * n * n);
  reserve_in_huge_pages(lattice.nodes, node_count);
  lattice.nodes.resize(node_count);
  for(std::int64_t k = 0; k <= n; ++k)
    for(std::int64_t j = 0; j <= n; ++j)
      for(std::int64_t i = 0; i <= n; ++i)
        lattice.nodes[corner(i, j, k)] = {lattice.origin[0] + double(i) * h,
                                          lattice.origin[1] + double(j) * h,
                                          lattice.origin[2] + double(k) * h};
  for(std::int64_t k = 0; k < n; ++k)
    for(std::int64_t j = 0; j < n; ++j)
      for(std::int64_t i = 0; i < n; ++i)
        lattice.nodes[centre(i, j, k)] = {lattice.origin[0] + (double(i) + 0.5) * h,
                                          lattice.origin[1] + (double(j) + 0.5) * h,
                                          lattice.origin[2] + (double(k) + 0.5) * h};

  // Offsets in doubled integer coordinates (corners even, centres odd) make orientation exact.
  using I3 = std::array<int, 3>;
  const auto orient = [](const I3& p, const I3& q, const I3& r, const I3& s) {
    const long long a[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    const long long b[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    const long long c[3] = {s[0] - p[0], s[1] - p[1], s[2] - p[2]};
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
  };

  const std::size_t interior_tets = std::size_t(3) * n * n * (n - 1) * 4;
  const std::size_t boundary_tets = std::size_t(6) * n * n * 2;
  lattice.tets.clear();
  reserve_in_huge_pages(lattice.tets, interior_tets + boundary_tets);
  lattice.tet_classes.clear();
  reserve_in_huge_pages(lattice.tet_classes, interior_tets + boundary_tets);

  for(int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    // The shared face of cell (i,j,k) and its +axis neighbour, in doubled coordinates relative
    // to the first cell's minimal corner: centres at 1 and 3 along axis, corners at 2.
    I3 c1{1, 1, 1}, c2{1, 1, 1};
    c2[axis] = 3;
    std::array<I3, 4> fc;
    for(int f = 0; f < 4; ++f)
    {
      fc[f][axis] = 2;
      fc[f][u] = (f == 1 || f == 2) ? 2 : 0;
      fc[f][v] = (f >= 2) ? 2 : 0;
    }
    for(int e = 0; e < 4; ++e)
    {
      const I3& a = fc[e];
      const I3& b = fc[(e + 1) % 4];
      const bool swap_ab = orient(c1, c2, a, b) < 0;
      const I3& fa = swap_ab ? b : a;
      const I3& fb = swap_ab ? a : b;
      for(std::int64_t k = 0; k < n; ++k)
        for(std::int64_t j = 0; j < n; ++j)
          for(std::int64_t i = 0; i < n; ++i)
          {
            std::int64_t cell[3] = {i, j, k};
            if(cell[axis] + 1 >= n)
              continue;
            std::int64_t next[3] = {i, j, k};
            ++next[axis];
            const auto corner_of = [&](const I3& d) {
              return corner(i + d[0] / 2, j + d[1] / 2, k + d[2] / 2);
            };
            lattice.tets.push_back({centre(cell[0], cell[1], cell[2]),
                                    centre(next[0], next[1], next[2]), corner_of(fa), corner_of(fb)});
            lattice.tet_classes.push_back(Lattice_tet_class::REGULAR);
          }
    }
    // Box faces normal to `axis`: the pyramid from the centre to the face, split along a diagonal.
    for(int side = 0; side < 2; ++side)
    {
      std::array<I3, 4> q;
      for(int f = 0; f < 4; ++f)
      {
        q[f][axis] = side ? 2 : 0;
        q[f][u] = (f == 1 || f == 2) ? 2 : 0;
        q[f][v] = (f >= 2) ? 2 : 0;
      }
      const std::array<std::array<int, 3>, 2> halves = {{{0, 1, 2}, {0, 2, 3}}};
      for(const auto& tri : halves)
      {
        I3 a = q[tri[0]], b = q[tri[1]], c = q[tri[2]];
        if(orient(c1, a, b, c) < 0)
          std::swap(b, c);
        for(std::int64_t s = 0; s < n; ++s)
          for(std::int64_t r = 0; r < n; ++r)
          {
            std::int64_t cell[3];
            cell[axis] = side ? n - 1 : 0;
            cell[u] = r;
            cell[v] = s;
            const auto corner_of = [&](const I3& d) {
              return corner(cell[0] + d[0] / 2, cell[1] + d[1] / 2, cell[2] + d[2] / 2);
            };
            lattice.tets.push_back({centre(cell[0], cell[1], cell[2]), corner_of(a), corner_of(b),
                                    corner_of(c)});
            lattice.tet_classes.push_back(Lattice_tet_class::BOX_BOUNDARY);
          }
      }
    }
  }
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_BUILD_BCC_LATTICE_H
