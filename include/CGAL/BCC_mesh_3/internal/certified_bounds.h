// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_CERTIFIED_BOUNDS_H
#define CGAL_BCC_MESH_3_INTERNAL_CERTIFIED_BOUNDS_H

// The angle bound the mesher can promise for its settings. With the extra snap (angle_bound > 0, the
// default) it is the bound itself: snap_for_angle_bound.h proves it per tetrahedron. Without it
// (angle_bound = 0: the stencils alone, best surface fidelity) it is what `bcc_angle_bound --lattice uniform
// --angle-bound 0 --certify` proved by interval branch and bound over every sign pattern and cut position of
// the uniform lattice, tabulated below; nothing is proved for the graded lattices without the extra snap. The
// configurations allowed for a lambda are a subset of those for any smaller lambda, so a bound
// proved for a lambda holds for every larger one.
// Regenerate with benchmark/BCC_mesh_3/Certificate/make_certified_bounds.sh.

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/BCC_mesher_3.h>

#include <algorithm>
#include <cstddef>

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
    {0.1, 0.000000, 0.000000, 4.755431, 4.755431},
    {0.15, 0.000000, 0.000000, 6.989922, 6.989922},
    {0.2, 3.054901, 3.075456, 8.930202, 8.930202},
    {0.25, 0.000000, 0.000000, 10.001515, 10.001515},
    {0.3, 0.600624, 1.231551, 10.000485, 10.000485},
    {0.35, 2.261701, 2.576082, 10.000313, 10.000313},
    {0.4, 3.952522, 8.988814, 10.000420, 10.000420},
    {0.45, 7.437912, 9.999960, 10.001369, 10.001369},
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

// Proved bound of the stencils alone on the uniform lattice: a bound proved for a smaller lambda holds
// for a larger one (its configurations are a subset), so the best proved bound among tabulated lambdas
// not above the setting; 0 when lambda is below every tabulated value.
inline double stencils_certified_min_dihedral_deg(const Mesher_settings& s)
{
  std::size_t n = 0;
  const Certified_bound* table = certified_bound_table(n);
  double bound = 0;
  for(std::size_t i = 0; i < n; ++i)
    if(table[i].lambda <= s.lambda)
    {
      // The inside part is part of both parts: the both-sides bound holds for it too.
      const double row = s.domain == Domain::INSIDE ? (std::max)(table[i].inside_deg, table[i].both_deg)
                                                    : table[i].both_deg;
      bound = (std::max)(bound, row);
    }
  return bound;
}

// The stencils' sampled minimum on the uniform lattice at the largest tabulated lambda not above the
// setting (0 if none): what the enumeration attains there, so no proved bound for it can exceed it.
inline double stencils_sampled_min_dihedral_deg(const Mesher_settings& s)
{
  const Certified_bound* row = bound_row(s);
  return row ? (s.domain == Domain::INSIDE ? row->sampled_inside_deg : row->sampled_both_deg) : 0.;
}

// What Statistics::certified_min_dihedral_deg reports.
inline double certified_min_dihedral_deg(const Mesher_settings& s)
{
  const double bound = angle_bound_deg(s);
  if(bound > 0)
    return bound;
  return s.lattice_mode() == Lattice_mode::UNIFORM ? stencils_certified_min_dihedral_deg(s) : 0.;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_CERTIFIED_BOUNDS_H
