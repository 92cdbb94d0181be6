// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_PACKED_KEY_INDEX_H
#define CGAL_BCC_MESH_3_INTERNAL_PACKED_KEY_INDEX_H

// A 32-bit value for each of a set of 64-bit keys below 2^63 (integer coordinates packed into one word): open
// addressing with linear probing in a power-of-two table at most half full. The graded lattice looks up four nodes
// per tetrahedron in one, and std::unordered_map's allocated entry per node and pointer chase per lookup were most
// of that stage's time; the smoothing finds the columns of its grid of vertex groups in another.

#include <CGAL/BCC_mesh_3/internal/huge_pages.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// keys below 2^63 -> 32-bit values
class Packed_key_index
{
  static constexpr std::uint64_t no_key = ~std::uint64_t(0);
  std::vector<std::uint64_t> m_keys;
  std::vector<std::uint32_t> m_ids;
  std::size_t m_size = 0;
  int m_shift = 64;

  // Fibonacci hashing: the top bits of key times 2^64 / golden ratio
  std::size_t slot(const std::uint64_t key) const { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> m_shift); }
  std::size_t probe(const std::uint64_t key) const // the slot of key, or the empty slot where it would go
  {
    const std::size_t mask = m_keys.size() - 1;
    std::size_t i = slot(key);
    while(m_keys[i] != key && m_keys[i] != no_key)
      i = (i + 1) & mask;
    return i;
  }
  void rehash(const std::size_t capacity)
  {
    std::vector<std::uint64_t> keys = vector_in_huge_pages(capacity, no_key);
    std::vector<std::uint32_t> ids = vector_in_huge_pages<std::uint32_t>(capacity);
    m_shift = 64;
    for(std::size_t c = capacity; c > 1; c /= 2)
      --m_shift;
    keys.swap(m_keys);
    ids.swap(m_ids);
    for(std::size_t i = 0; i < keys.size(); ++i)
      if(keys[i] != no_key)
      {
        const std::size_t j = probe(keys[i]);
        m_keys[j] = keys[i];
        m_ids[j] = ids[i];
      }
  }

public:
  Packed_key_index() { rehash(16); }
  void reserve(const std::size_t n)
  {
    std::size_t capacity = 16;
    while(capacity < 2 * n)
      capacity *= 2;
    if(capacity > m_keys.size())
      rehash(capacity);
  }
  // the value of key, inserted as `id` if it had none; and whether it was inserted
  std::pair<std::uint32_t, bool> insert(const std::uint64_t key, const std::uint32_t id)
  {
    if(2 * (m_size + 1) > m_keys.size())
      rehash(2 * m_keys.size());
    const std::size_t i = probe(key);
    if(m_keys[i] == key)
      return {m_ids[i], false};
    m_keys[i] = key;
    m_ids[i] = id;
    ++m_size;
    return {id, true};
  }
  // empties the index, keeping its table
  void clear()
  {
    std::fill(m_keys.begin(), m_keys.end(), no_key);
    m_size = 0;
  }
  // the value of key, or null
  const std::uint32_t* find(const std::uint64_t key) const
  {
    const std::size_t i = probe(key);
    return m_keys[i] == key ? &m_ids[i] : nullptr;
  }
};

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_PACKED_KEY_INDEX_H
