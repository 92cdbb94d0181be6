// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_COMPUTE_SIGNS_H
#define CGAL_BCC_MESH_3_INTERNAL_COMPUTE_SIGNS_H

// Stage 3: the sign of every lattice node, +1 inside, -1 outside, 0 on the surface, as the domain
// oracle decides it (exactly, for the triangle mesh oracle).

#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

template <class Lattice, class Oracle>
void compute_signs(const Lattice& lattice, const Oracle& oracle, std::vector<std::int8_t>& signs)
{
  signs.resize(lattice.nodes.size());
  parallel_for_blocks(lattice.nodes.size(), [&](std::size_t first, std::size_t last) {
    for(std::size_t i = first; i < last; ++i)
      signs[i] = std::int8_t(oracle.sign(lattice.nodes[i]));
  });
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_COMPUTE_SIGNS_H
