// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_CERTIFIED_BOUNDS_H
#define CGAL_BCC_MESH_3_INTERNAL_CERTIFIED_BOUNDS_H

// Minimum dihedral angles proved by `bcc_angle_bound --certify` (interval branch and bound over
// every lattice tetrahedron class, sign pattern and cut position) for the mesher's rules. The
// configurations allowed for a lambda are a subset of those for any smaller lambda, so the bound
// for a lambda is that of the largest tabulated lambda not above it.
// Regenerate with benchmark/BCC_mesh_3/Certificate/make_certified_bounds.sh.

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/BCC_mesher_3.h>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

struct Certified_bound
{
  double lambda;
  double inside_deg;         // proved, domain = inside
  double both_deg;           // proved, inside and outside parts
  double sampled_inside_deg; // attained by sampling, domain = inside
  double sampled_both_deg;   // attained by sampling, inside and outside parts
};

// BEGIN GENERATED TABLE
inline const Certified_bound* certified_bound_table(std::size_t& size)
{
  static const Certified_bound table[] = {
    {0.2, 0.0, 0.0, 8.930202, 8.930202},
  };
  size = sizeof(table) / sizeof(table[0]);
  return table;
}
// END GENERATED TABLE

inline const Certified_bound* bound_row(const Mesher_settings& s)
{
  std::size_t n = 0;
  const Certified_bound* table = certified_bound_table(n);
  const Certified_bound* row = nullptr;
  for(std::size_t i = 0; i < n; ++i)
    if(table[i].lambda <= s.lambda)
      row = &table[i];
  return row;
}

// Proved bound for the settings; 0 when lambda is below every tabulated value.
inline double certified_min_dihedral_deg(const Mesher_settings& s)
{
  const Certified_bound* row = bound_row(s);
  return row ? (s.domain == Domain::INSIDE ? row->inside_deg : row->both_deg) : 0.;
}

// The sampled minimum of the largest tabulated lambda not above the setting (0 if none): an upper
// limit on what can be proved, and a bound every mesh is checked against in the tests.
inline double sampled_min_dihedral_deg(const Mesher_settings& s)
{
  const Certified_bound* row = bound_row(s);
  return row ? (s.domain == Domain::INSIDE ? row->sampled_inside_deg : row->sampled_both_deg) : 0.;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_CERTIFIED_BOUNDS_H
