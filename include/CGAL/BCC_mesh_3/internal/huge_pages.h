// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_HUGE_PAGES_H
#define CGAL_BCC_MESH_3_INTERNAL_HUGE_PAGES_H

// The large arrays the stages fill once ask Linux for transparent huge pages before their first touch: one fault
// per 2 MB instead of per 4 kB. Page faults were 12% of a bunny00 run at depth 7 (170,000 faults, perf), and on
// the virtual machines this runs on a fault costs more than zeroing its page (doc/BCC_mesh_3/decisions.md,
// "Huge pages"). Elsewhere, or where the system refuses, this is a plain reserve.

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// v.reserve(n), with the storage's whole 2 MB pages advised as huge pages.
template <class T, class Allocator>
void reserve_in_huge_pages(std::vector<T, Allocator>& v, const std::size_t n)
{
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge_page = std::uintptr_t(1) << 21;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(v.data()) + huge_page - 1) & ~(huge_page - 1);
  const std::uintptr_t end = reinterpret_cast<std::uintptr_t>(v.data() + v.capacity()) & ~(huge_page - 1);
  if(end > begin)
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // advice: a refusal changes nothing
#endif
}

// std::vector<T>(n, value), in huge pages.
template <class T>
std::vector<T> vector_in_huge_pages(const std::size_t n, const T& value = T())
{
  std::vector<T> v;
  reserve_in_huge_pages(v, n);
  v.assign(n, value);
  return v;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_HUGE_PAGES_H
