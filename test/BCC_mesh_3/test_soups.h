// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_TEST_SOUPS_H
#define CGAL_BCC_MESH_3_TEST_SOUPS_H

// Small tetrahedron soups built by hand, for the tests that need a fill whose labels they choose.

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cstddef>
#include <functional>

namespace test_soups {

using Soup = CGAL::BCC_mesh_3::Tetrahedron_soup<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;

// Kuhn grid of nc^3 cubes of size 1 (6 tetrahedra each, the same split in every cube, so it conforms);
// `label` maps a tetrahedron centroid to its subdomain index.
inline Soup kuhn_grid(const int nc, const std::function<int(double, double, double)>& label)
{
  Soup s;
  const int np = nc + 1;
  auto id = [np](int i, int j, int k) { return std::size_t(i) + std::size_t(np) * (std::size_t(j) + std::size_t(np) * k); };
  for(int k = 0; k < np; ++k)
    for(int j = 0; j < np; ++j)
      for(int i = 0; i < np; ++i)
        s.points.emplace_back(i, j, k);
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(int k = 0; k < nc; ++k)
    for(int j = 0; j < nc; ++j)
      for(int i = 0; i < nc; ++i)
        for(const auto& perm : perms)
        {
          int o[3] = {i, j, k};
          Soup::Tetrahedron T;
          T[0] = id(o[0], o[1], o[2]);
          for(int step = 0; step < 3; ++step)
          {
            ++o[perm[step]];
            T[step + 1] = id(o[0], o[1], o[2]);
          }
          if(CGAL::orientation(s.points[T[0]], s.points[T[1]], s.points[T[2]], s.points[T[3]]) != CGAL::POSITIVE)
            std::swap(T[2], T[3]);
          double c[3] = {0, 0, 0};
          for(std::size_t v : T)
            for(int d = 0; d < 3; ++d)
              c[d] += s.points[v][d] / 4;
          s.tetrahedra.push_back(T);
          s.subdomain_indices.push_back(label(c[0], c[1], c[2]));
        }
  return s;
}

} // namespace test_soups

#endif // CGAL_BCC_MESH_3_TEST_SOUPS_H
