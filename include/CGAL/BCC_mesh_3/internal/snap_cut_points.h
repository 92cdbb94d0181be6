// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_SNAP_CUT_POINTS_H
#define CGAL_BCC_MESH_3_INTERNAL_SNAP_CUT_POINTS_H

// Stage 5 (paper section 2.2): a cut point strictly closer than lambda (relative to its edge) to an
// end sets that node's sign to 0. Every snap is decided from the signs before snapping, so the result
// does not depend on the order edges are visited; afterwards every edge still cut has both ends
// unsnapped and its cut point at relative position in [lambda, 1 - lambda] from either end.

#include <CGAL/BCC_mesh_3/internal/compute_cut_points.h>
#include <CGAL/BCC_mesh_3/internal/predicates.h>

#include <cstdint>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

inline std::size_t snap_cut_points(const Cut_points& cuts, double lambda, std::vector<std::int8_t>& signs)
{
  std::vector<Node_id> snapped;
  for(const Cut_edge& c : cuts.edges)
  {
    if(compare_position_to_lambda(c.crossing, true, lambda) == SMALLER)
      snapped.push_back(c.inside);
    if(compare_position_to_lambda(c.crossing, false, lambda) == SMALLER)
      snapped.push_back(c.outside);
  }
  std::size_t count = 0;
  for(const Node_id v : snapped)
    if(signs[v] != 0)
    {
      signs[v] = 0;
      ++count;
    }
  return count;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_SNAP_CUT_POINTS_H
