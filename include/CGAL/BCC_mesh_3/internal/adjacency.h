// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_ADJACENCY_H
#define CGAL_BCC_MESH_3_INTERNAL_ADJACENCY_H

// Compressed rows (key -> items), the one incidence structure of the extra snap (cut tetrahedra around a
// node) and the smoothing (triangles and tetrahedra around a vertex).

#include <CGAL/BCC_mesh_3/internal/huge_pages.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// items of key k: items[offsets[k]] ... items[offsets[k + 1] - 1], in the order they were added
struct Adjacency
{
  std::vector<std::size_t> offsets, items;

  Adjacency() = default;
  // `pairs` (key, item) with key < number_of_keys
  Adjacency(const std::size_t number_of_keys, const std::vector<std::array<std::size_t, 2> >& pairs)
    : offsets(vector_in_huge_pages<std::size_t>(number_of_keys + 1, 0)),
      items(vector_in_huge_pages<std::size_t>(pairs.size()))
  {
    for(const auto& p : pairs)
      ++offsets[p[0] + 1];
    for(std::size_t k = 0; k < number_of_keys; ++k)
      offsets[k + 1] += offsets[k];
    std::vector<std::size_t> next = vector_in_huge_pages<std::size_t>(number_of_keys);
    std::copy(offsets.begin(), offsets.end() - 1, next.begin());
    for(const auto& p : pairs)
      items[next[p[0]]++] = p[1];
  }
  const std::size_t* begin(const std::size_t k) const { return items.data() + offsets[k]; }
  const std::size_t* end(const std::size_t k) const { return items.data() + offsets[k + 1]; }
};

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_ADJACENCY_H
