// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_STENCIL_TABLE_H
#define CGAL_BCC_MESH_3_INTERNAL_STENCIL_TABLE_H

// Stage 6a: the cutting stencils (paper Fig. 5-8) as pure combinatorics. No geometry here, so that
// the angle certificate (benchmark/BCC_mesh_3/Certificate) enumerates exactly what the mesher uses.
//
// Local vertex ids of a cut lattice tetrahedron: 0-3 its corners (positively oriented), 4-9 the cut
// points on its edges (01)(02)(03)(12)(13)(23), 10 the centre of the cut quadrilateral (the only
// Steiner point, used by the 2+2 stencil when no diagonal of the cut quad serves both sides).
//
// A stencil is derived, for each sign pattern and each choice of lattice-face quad diagonals, by
// marching the pattern over the four faces, taking the cut polygon as the boundary of the inside
// face pieces, and coning each side's polyhedron from each admissible apex. An apex is admissible
// when no boundary triangle it does not touch lies on a lattice face with it (the cone tetrahedron
// would be flat and the face triangulation the neighbour sees would not be reproduced). Which of the
// admissible cones is taken, and which triangulation of the cut quad, is decided on geometry by
// decompose_stencils.h.

#include <CGAL/BCC_mesh_3/internal/types.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

namespace stencil {

using Local_id = std::uint8_t;
using Local_tet = std::array<Local_id, 4>;
using Local_triangle = std::array<Local_id, 3>;

constexpr int number_of_local_vertices = 11;
constexpr Local_id steiner_vertex = 10;
inline constexpr const auto& edge_ends = tet_edge_ends;
// Face k is opposite corner k, listed so that the tetrahedron's interior is on its positive side:
// (face, apex inside) is a positively oriented tetrahedron.
constexpr int inward_faces[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};

inline Local_id cut_vertex(int i, int j)
{
  if(i > j)
    std::swap(i, j);
  for(int e = 0; e < 6; ++e)
    if(edge_ends[e][0] == i && edge_ends[e][1] == j)
      return Local_id(4 + e);
  return 0;
}

// Lattice faces of the tetrahedron a local vertex lies on, as a bit mask.
inline unsigned face_mask(Local_id v)
{
  if(v < 4)
    return 0xFu & ~(1u << v);
  if(v < 10)
    return 0xFu & ~(1u << edge_ends[v - 4][0]) & ~(1u << edge_ends[v - 4][1]);
  return 0u;
}

// Sign pattern index of (s0, s1, s2, s3), each in {-1, 0, 1}.
inline int pattern_index(const std::array<int, 4>& s)
{
  return (s[0] + 1) + 3 * (s[1] + 1) + 9 * (s[2] + 1) + 27 * (s[3] + 1);
}

inline std::array<int, 4> pattern_signs(int index)
{
  std::array<int, 4> s;
  for(int i = 0; i < 4; ++i, index /= 3)
    s[i] = index % 3 - 1;
  return s;
}

// The quadrilateral a lattice face carries when its corners have signs (x, y, y) with x = -y != 0:
// the lone corner and the two base corners (in increasing local id).
struct Face_quad
{
  bool exists = false;
  int lone = -1;
  int base[2] = {-1, -1};
};

inline Face_quad face_quad(const std::array<int, 4>& s, int face)
{
  Face_quad q;
  const int* f = inward_faces[face];
  for(int i = 0; i < 3; ++i)
  {
    const int a = f[i], b = f[(i + 1) % 3], c = f[(i + 2) % 3];
    if(s[a] != 0 && s[b] == -s[a] && s[c] == -s[a])
    {
      q.exists = true;
      q.lone = a;
      q.base[0] = (std::min)(b, c);
      q.base[1] = (std::max)(b, c);
    }
  }
  return q;
}

// One full tetrahedralization of one side's polyhedron.
using Cone = std::vector<Local_tet>;

struct Cut_option
{
  bool uses_steiner = false;
  std::vector<Cone> inside_cones;  // admissible cones of the inside polyhedron
  std::vector<Cone> outside_cones; // admissible cones of the outside polyhedron
};

// What a cut tetrahedron becomes for one sign pattern and one choice of face diagonals.
struct Stencil
{
  int cut_polygon_size = 0;          // 3 or 4
  std::array<Local_id, 4> cut_polygon{}; // oriented with the inside on its positive side
  std::vector<Cut_option> options;   // Steiner-free options first
};

namespace detail {

using Polygon = std::vector<Local_id>;

// Splits the face polygons of one side into triangles; quads along the diagonal that `diagonal_bits`
// selects for that face: bit `face` clear joins base[0] to the cut point on edge (lone, base[1]),
// set joins base[1] to the cut point on edge (lone, base[0]).
inline void triangulate_face_polygon(const Polygon& poly, int face, const Face_quad& quad,
                                     unsigned diagonal_bits, std::vector<Local_triangle>& out)
{
  if(poly.size() == 3)
  {
    out.push_back({poly[0], poly[1], poly[2]});
    return;
  }
  const bool at_second = (diagonal_bits >> face) & 1u;
  const Local_id corner = Local_id(quad.base[at_second ? 1 : 0]);
  const std::size_t i = std::size_t(std::find(poly.begin(), poly.end(), corner) - poly.begin());
  const Local_id p0 = poly[i], p1 = poly[(i + 1) % 4], p2 = poly[(i + 2) % 4], p3 = poly[(i + 3) % 4];
  out.push_back({p0, p1, p2});
  out.push_back({p0, p2, p3});
}

inline bool contains(const Local_triangle& t, Local_id v)
{
  return t[0] == v || t[1] == v || t[2] == v;
}

inline std::vector<Cone> admissible_cones(const std::vector<Local_triangle>& boundary)
{
  std::vector<Local_id> vertices;
  for(const Local_triangle& t : boundary)
    vertices.insert(vertices.end(), t.begin(), t.end());
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());

  std::vector<Cone> cones;
  for(const Local_id apex : vertices)
  {
    Cone cone;
    bool admissible = true;
    for(const Local_triangle& t : boundary)
    {
      if(contains(t, apex))
        continue;
      if(face_mask(apex) & face_mask(t[0]) & face_mask(t[1]) & face_mask(t[2]))
      {
        admissible = false;
        break;
      }
      cone.push_back({t[0], t[1], t[2], apex});
    }
    if(admissible)
      cones.push_back(cone);
  }
  return cones;
}

inline Stencil make_stencil(const std::array<int, 4>& s, unsigned diagonal_bits)
{
  Stencil stencil;
  std::vector<Local_triangle> inside_faces, outside_faces;
  for(int face = 0; face < 4; ++face)
  {
    const int* f = inward_faces[face];
    Polygon in, out;
    for(int i = 0; i < 3; ++i)
    {
      const int v = f[i], w = f[(i + 1) % 3];
      if(s[v] >= 0) in.push_back(Local_id(v));
      if(s[v] <= 0) out.push_back(Local_id(v));
      if(s[v] * s[w] < 0)
      {
        in.push_back(cut_vertex(v, w));
        out.push_back(cut_vertex(v, w));
      }
    }
    const Face_quad quad = face_quad(s, face);
    if(in.size() >= 3) triangulate_face_polygon(in, face, quad, diagonal_bits, inside_faces);
    if(out.size() >= 3) triangulate_face_polygon(out, face, quad, diagonal_bits, outside_faces);
  }

  // The cut polygon closes the inside face pieces: it runs along their unmatched edges, reversed.
  std::map<Local_id, Local_id> next;
  std::map<std::pair<Local_id, Local_id>, int> directed;
  for(const Local_triangle& t : inside_faces)
    for(int i = 0; i < 3; ++i)
      ++directed[{t[i], t[(i + 1) % 3]}];
  for(const auto& e : directed)
    if(directed.find({e.first.second, e.first.first}) == directed.end())
      next[e.first.second] = e.first.first;
  Local_id v = next.begin()->first;
  for(std::size_t i = 0; i < next.size(); ++i, v = next[v])
    stencil.cut_polygon[i] = v;
  stencil.cut_polygon_size = int(next.size());

  const auto& w = stencil.cut_polygon;
  std::vector<std::vector<Local_triangle> > cut_triangulations;
  if(stencil.cut_polygon_size == 3)
    cut_triangulations.push_back({{w[0], w[1], w[2]}});
  else
  {
    cut_triangulations.push_back({{w[0], w[1], w[2]}, {w[0], w[2], w[3]}});
    cut_triangulations.push_back({{w[1], w[2], w[3]}, {w[1], w[3], w[0]}});
    std::vector<Local_triangle> fan;
    for(int i = 0; i < 4; ++i)
      fan.push_back({steiner_vertex, w[i], w[(i + 1) % 4]});
    cut_triangulations.push_back(fan);
  }

  for(const std::vector<Local_triangle>& cut : cut_triangulations)
  {
    Cut_option option;
    option.uses_steiner = (cut.size() == 4);
    std::vector<Local_triangle> in = inside_faces, out = outside_faces;
    in.insert(in.end(), cut.begin(), cut.end());
    for(const Local_triangle& t : cut)
      out.push_back({t[0], t[2], t[1]});
    option.inside_cones = admissible_cones(in);
    option.outside_cones = admissible_cones(out);
    stencil.options.push_back(option);
  }
  return stencil;
}

} // namespace detail

inline bool is_cut_pattern(const std::array<int, 4>& s)
{
  const bool has_plus = std::find(s.begin(), s.end(), 1) != s.end();
  const bool has_minus = std::find(s.begin(), s.end(), -1) != s.end();
  return has_plus && has_minus;
}

// All stencils, built once: index [pattern_index * 16 + diagonal bits]; empty for uncut patterns.
inline const std::vector<Stencil>& stencil_table()
{
  static const std::vector<Stencil> table = [] {
    std::vector<Stencil> t(81 * 16);
    for(int p = 0; p < 81; ++p)
    {
      const std::array<int, 4> s = pattern_signs(p);
      if(!is_cut_pattern(s))
        continue;
      for(unsigned bits = 0; bits < 16; ++bits)
        t[std::size_t(p) * 16 + bits] = detail::make_stencil(s, bits);
    }
    return t;
  }();
  return table;
}

inline const Stencil& find_stencil(const std::array<int, 4>& s, unsigned diagonal_bits)
{
  return stencil_table()[std::size_t(pattern_index(s)) * 16 + diagonal_bits];
}

} // namespace stencil
} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_STENCIL_TABLE_H
