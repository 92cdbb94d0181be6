// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_DIHEDRAL_ANGLES_H
#define CGAL_BCC_MESH_3_INTERNAL_DIHEDRAL_ANGLES_H

#include <CGAL/BCC_mesh_3/internal/types.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// The six dihedral angles (degrees) of the tetrahedron p0p1p2p3, one per edge in the order
// (01)(02)(03)(12)(13)(23). One routine serves the stencil choice, the certificate and the quality
// reports, so that all three measure the same number. Plain double: it ranks and reports shapes and
// never decides topology. A tetrahedron that is flat or inverted gets all angles 0 (its signed volume
// is not positive), so that "min angle > 0" means "valid".
// The two faces (named by their opposite corner) sharing each edge of tet_edge_ends.
constexpr int tet_edge_faces[6][2] = {{2, 3}, {1, 3}, {1, 2}, {0, 3}, {0, 2}, {0, 1}};
// Face k's normal as computed below, n_0 = e12 x e13, n_1 = e02 x e03, n_2 = e01 x e03, n_3 = e01 x e02, times this
// sign points the same way (inward or outward) for every face of a positively oriented tetrahedron.
constexpr double face_normal_sign[4] = {1., -1., 1., -1.};

template <class Coord3>
std::array<double, 6> dihedral_angles_deg(const Coord3& p0, const Coord3& p1,
                                          const Coord3& p2, const Coord3& p3)
{
  using V = std::array<double, 3>;
  auto sub = [](const Coord3& a, const Coord3& b) -> V {
    return {double(a[0]) - double(b[0]), double(a[1]) - double(b[1]), double(a[2]) - double(b[2])};
  };
  auto cross = [](const V& a, const V& b) -> V {
    return {a[1]*b[2] - a[2]*b[1], a[2]*b[0] - a[0]*b[2], a[0]*b[1] - a[1]*b[0]};
  };
  auto dot = [](const V& a, const V& b) { return a[0]*b[0] + a[1]*b[1] + a[2]*b[2]; };

  const V e01 = sub(p1, p0), e02 = sub(p2, p0), e03 = sub(p3, p0);
  const V e12 = sub(p2, p1), e13 = sub(p3, p1);
  std::array<double, 6> angles{};
  if(!(dot(cross(e01, e02), e03) > 0))
    return angles;

  // Outward-agnostic face normals n_i of the face opposite vertex i.
  const std::array<V, 4> n = {cross(e12, e13), cross(e02, e03), cross(e01, e03), cross(e01, e02)};
  // The interior angle between faces k and l is pi minus the angle between consistently signed normals.
  for(int e = 0; e < 6; ++e)
  {
    const int k = tet_edge_faces[e][0], l = tet_edge_faces[e][1];
    const V& a = n[k];
    const V& b = n[l];
    const double s = face_normal_sign[k] * face_normal_sign[l];
    const V c = cross(a, b);
    const double sin_part = std::sqrt(dot(c, c));
    const double cos_part = -s * dot(a, b);
    angles[e] = std::atan2(sin_part, cos_part) * (180. / 3.14159265358979323846);
  }
  return angles;
}

template <class Coord3>
double min_dihedral_angle_deg(const Coord3& p0, const Coord3& p1, const Coord3& p2, const Coord3& p3)
{
  const std::array<double, 6> a = dihedral_angles_deg(p0, p1, p2, p3);
  return *std::min_element(a.begin(), a.end());
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_DIHEDRAL_ANGLES_H
