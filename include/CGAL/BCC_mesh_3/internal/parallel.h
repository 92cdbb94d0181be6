// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_PARALLEL_H
#define CGAL_BCC_MESH_3_INTERNAL_PARALLEL_H

// The stages' parallel loops (TBB when CGAL_LINKED_WITH_TBB, one thread otherwise). Every loop body
// writes only the items of its own block, and whatever is gathered across blocks is sorted or merged in
// block order afterwards, so the output does not depend on the number of threads or on scheduling
// (doc/BCC_mesh_3/decisions.md, "Threads").

#include <CGAL/BCC_mesh_3/internal/huge_pages.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>
#endif

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// Below this many items a loop runs as one block: spawning costs more than it saves.
constexpr std::size_t parallel_grain = 4096;

// Runs f() with at most `threads` threads for the parallel loops inside it (0: all the machine has).
template <class F>
void with_threads(int threads, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::task_arena arena(threads <= 0 ? tbb::task_arena::automatic : threads);
  arena.execute(f);
#else
  (void)threads;
  f();
#endif
}

// The number of threads the parallel loops may use here (1 without TBB).
inline int available_threads()
{
#ifdef CGAL_LINKED_WITH_TBB
  return tbb::this_task_arena::max_concurrency();
#else
  return 1;
#endif
}

// f() and g(), side by side when there are threads for both.
template <class F, class G>
void parallel_invoke(const F& f, const G& g)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_invoke(f, g);
#else
  f();
  g();
#endif
}

// f(begin, end) over disjoint blocks of at least `grain` items (bar the last) covering [0, n).
template <class F>
void parallel_for_blocks(std::size_t n, const F& f, std::size_t grain = parallel_grain)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(n > grain)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
    return;
  }
#endif
  if(n > 0)
    f(std::size_t(0), n);
}

// The items block(begin, end, out) appends for the blocks of [0, n), concatenated in index order
// whatever the blocks were and whichever thread ran them.
template <class T, class Block>
std::vector<T> parallel_gather(std::size_t n, const Block& block)
{
  const std::size_t chunks = (n + parallel_grain - 1) / parallel_grain;
  std::vector<std::vector<T> > parts(chunks);
  parallel_for_blocks(chunks, [&](std::size_t first, std::size_t last) {
    for(std::size_t c = first; c < last; ++c)
      block(c * parallel_grain, (std::min)(n, (c + 1) * parallel_grain), parts[c]);
  }, 1);
  std::size_t total = 0;
  for(const auto& p : parts)
    total += p.size();
  std::vector<T> all;
  reserve_in_huge_pages(all, total);
  for(auto& p : parts)
    all.insert(all.end(), std::make_move_iterator(p.begin()), std::make_move_iterator(p.end()));
  return all;
}

// Whether pred(i) holds for every i in [0, n), evaluated in parallel blocks (each block stops at its first
// failure).
template <class Predicate>
bool all_of_parallel(const std::size_t n, const Predicate& pred)
{
  const std::size_t blocks = (n + parallel_grain - 1) / parallel_grain;
  std::vector<char> ok(blocks, 1);
  parallel_for_blocks(blocks, [&](std::size_t first, std::size_t last) {
    for(std::size_t b = first; b < last; ++b)
      for(std::size_t i = b * parallel_grain; i < (std::min)(n, (b + 1) * parallel_grain) && ok[b]; ++i)
        ok[b] = pred(i);
  }, 1);
  return std::find(ok.begin(), ok.end(), 0) == ok.end();
}

// Sorts values whose order is total (equal values are indistinguishable), so any sort gives the same bytes.
template <class T>
void parallel_sort(std::vector<T>& values)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_sort(values.begin(), values.end());
#else
  std::sort(values.begin(), values.end());
#endif
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_PARALLEL_H
