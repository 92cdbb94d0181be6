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

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_TYPES_H
