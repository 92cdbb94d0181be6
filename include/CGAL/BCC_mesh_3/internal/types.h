// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_TYPES_H
#define CGAL_BCC_MESH_3_INTERNAL_TYPES_H

#include <array>
#include <cstdint>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// Lattice coordinates are plain doubles: every predicate on them is exact on these values.
using Coord3 = std::array<double, 3>;
using Node_id = std::uint32_t;

// The six edges of a tetrahedron (v0 v1 v2 v3), in the order every stage and the certificate use.
constexpr int tet_edge_ends[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_TYPES_H
