// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_COORD3_OPERATIONS_H
#define CGAL_BCC_MESH_3_INTERNAL_COORD3_OPERATIONS_H

// Plain-double vector arithmetic on Coord3, for measuring (quality reports) and for the smoothing's
// candidate positions; nothing here decides topology.

#include <CGAL/BCC_mesh_3/internal/types.h>

#include <CGAL/number_utils.h>

#include <cmath>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

template <class Point_3>
Coord3 to_coord3(const Point_3& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

inline Coord3 sub3(const Coord3& a, const Coord3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Coord3 add3(const Coord3& a, const Coord3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Coord3 scale3(const double s, const Coord3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline Coord3 cross3(const Coord3& a, const Coord3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dot3(const Coord3& a, const Coord3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm3(const Coord3& a) { return std::sqrt(dot3(a, a)); }

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_COORD3_OPERATIONS_H
