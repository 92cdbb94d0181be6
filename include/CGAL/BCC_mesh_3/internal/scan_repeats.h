// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_SCAN_REPEATS_H
#define CGAL_BCC_MESH_3_INTERNAL_SCAN_REPEATS_H

// Which of n items repeat an earlier one, by an open-addressing hash set of their indices: where sorting them would
// cost a comparison sort of all of them. For points, equal is as `==` has it on every coordinate, +0 and -0 alike,
// as CGAL's lexicographic comparisons (and std::sort with std::unique) have it.

#include <CGAL/BCC_mesh_3/internal/huge_pages.h>
#include <CGAL/BCC_mesh_3/internal/types.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// For i = 0, 1, ..., n - 1: `first(i)` if item i equals no earlier item (`equal(i, j)`, with `hash(i)` equal for
// equal items), else `repeat(i)`, which returns whether to go on. Returns false if a `repeat` stopped the scan.
template <class Hash, class Equal, class First, class Repeat>
bool scan_repeats(const std::size_t n, const Hash& hash, const Equal& equal, const First& first, const Repeat& repeat)
{
  std::size_t mask = 15;
  while(mask < 2 * n)
    mask = 2 * mask + 1;
  constexpr std::size_t empty = std::size_t(-1);
  std::vector<std::size_t> slots = vector_in_huge_pages<std::size_t>(mask + 1, empty);
  for(std::size_t i = 0; i < n; ++i)
  {
    std::size_t h = hash(i) & mask;
    while(slots[h] != empty && !equal(slots[h], i))
      h = (h + 1) & mask;
    if(slots[h] == empty)
    {
      slots[h] = i;
      first(i);
    }
    else if(!repeat(i))
      return false;
  }
  return true;
}

inline std::size_t coordinates_hash(const Coord3& p)
{
  std::uint64_t h = 0;
  for(const double x : p)
  {
    std::uint64_t bits = 0;
    if(x != 0) // both zeros hash as +0
      std::memcpy(&bits, &x, sizeof bits);
    h = (h ^ bits) * 0x9E3779B97F4A7C15ull;
    h ^= h >> 32; // the product carries only upward: the high bits must reach the slot's
  }
  return std::size_t(h);
}

// scan_repeats() of n points, point(c) a Coord3.
template <class Point, class First, class Repeat>
bool scan_repeated_coordinates(const std::size_t n, const Point& point, const First& first, const Repeat& repeat)
{
  return scan_repeats(
    n, [&point](const std::size_t c) { return coordinates_hash(point(c)); },
    [&point](const std::size_t a, const std::size_t b) { return point(a) == point(b); }, first, repeat);
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_SCAN_REPEATS_H
