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
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// items of key k: items[offsets[k]] ... items[offsets[k + 1] - 1], in the order they were added
template <class Item_>
struct Rows
{
  using Item = Item_;
  std::vector<std::size_t> offsets;
  std::vector<Item> items;

  Rows() = default;
  // `for_each_pair(add)` calls add(key, item) for every pair, key < number_of_keys, the same pairs in the same order
  // each time: it runs twice, to count the rows and then to fill them, so that no list of the pairs is ever stored
  // (it was the smoothing's largest array: 16 bytes per tetrahedron around a boundary vertex).
  template <class ForEachPair>
  Rows(const std::size_t number_of_keys, const ForEachPair& for_each_pair)
    : offsets(vector_in_huge_pages<std::size_t>(number_of_keys + 1, 0))
  {
    for_each_pair([this](const std::size_t key, const auto&) { ++offsets[key + 1]; });
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    items = vector_in_huge_pages<Item>(offsets.back());
    // offsets[key] is the row's next free slot while filling, and ends at the next row's start
    for_each_pair([this](const std::size_t key, const auto& item) { items[offsets[key]++] = checked(item); });
    std::copy_backward(offsets.begin(), offsets.end() - 1, offsets.end());
    offsets[0] = 0;
  }
  const Item* begin(const std::size_t k) const { return items.data() + offsets[k]; }
  const Item* end(const std::size_t k) const { return items.data() + offsets[k + 1]; }

  // an index as an item, or an item as it is
  template <class T>
  static Item checked(const T& item)
  {
    if constexpr(std::is_integral<Item>::value)
    {
      if(std::size_t(item) > std::size_t((std::numeric_limits<Item>::max)()))
        throw std::length_error("more than 2^32 - 1 tetrahedra or triangles to index");
      return Item(item);
    }
    else
      return item;
  }
};

// 32 bits: the rows of indices are the smoothing's largest arrays (bunny00 at depth 7: 6.3 million items)
using Adjacency = Rows<std::uint32_t>;

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_ADJACENCY_H
