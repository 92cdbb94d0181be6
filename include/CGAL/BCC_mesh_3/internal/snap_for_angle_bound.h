// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_SNAP_FOR_ANGLE_BOUND_H
#define CGAL_BCC_MESH_3_INTERNAL_SNAP_FOR_ANGLE_BOUND_H

// Stage 5b: the extra snap that makes the angle bound true for every output tetrahedron.
// After the lambda snap, each cut lattice tetrahedron is decomposed exactly as stage 6 will do it;
// when a piece, inside or outside, is not certainly above the bound (interval test on the very doubles
// the output will hold), the node nearest to one of its cut points gets sign 0 and the tetrahedra
// around that node are examined again. Both sides are held to the bound whatever the domain, so that
// the inside part does not depend on the domain asked for (and the certificate finds the same
// fidelity cost for the inside alone as for both sides). Snapping only
// sets signs to 0, so the signs stay consistent, cut points only disappear and the loop ends: at
// worst a lattice tetrahedron loses all its cut points and is kept whole (its angles are at least 45
// degrees). The cost is surface fidelity: the certificate (angle_certificate.h) enumerates how far
// from the surface a node snapped here can lie.
// The work goes in rounds: the tetrahedra of a round are decided in parallel on the signs the round
// starts with; then, in tetrahedron order, each one that missed the bound is decided again on the
// current signs (an earlier snap of the round may have changed it) and, if it still misses, snaps a
// node; the cut tetrahedra around snapped nodes make the next round. The result depends on the input
// only, not on the number of threads.

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/adjacency.h>
#include <CGAL/BCC_mesh_3/internal/decompose_stencils.h>
#include <CGAL/BCC_mesh_3/internal/dihedral_angles.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// The corner to snap in a cut tetrahedron that misses the bound: over its cut edges, the end nearest
// to the cut point (`t[e]` is the position from the edge's inside end); ties go to the smaller global
// id. Also returns that distance as a fraction of the edge (the fidelity cost of the snap).
template <class GlobalId>
std::pair<int, double> corner_to_snap(const std::array<int, 4>& s, const std::array<double, 6>& t,
                                      const GlobalId& global_id)
{
  int best = -1;
  double best_distance = 2;
  for(int e = 0; e < 6; ++e)
  {
    int i = stencil::edge_ends[e][0], j = stencil::edge_ends[e][1];
    if(s[i] * s[j] >= 0)
      continue;
    if(s[i] < 0)
      std::swap(i, j); // i inside
    const std::pair<int, double> ends[2] = {{i, t[e]}, {j, 1 - t[e]}};
    for(const auto& end : ends)
      if(end.second < best_distance || (end.second == best_distance && global_id(end.first) < global_id(best)))
      {
        best = end.first;
        best_distance = end.second;
      }
  }
  return {best, best_distance};
}

struct Angle_bound_snaps
{
  std::size_t nodes = 0;    // nodes snapped by this stage
  double max_distance = 0;  // largest distance (fraction of the edge) of such a node to its cut point
};

// `decided`: decide_cut_tets(lattice, cuts, signs, bound_deg). Afterwards every tetrahedron still cut
// has its entry decided on the final signs and meeting the bound.
template <class Lattice>
Angle_bound_snaps snap_for_angle_bound(const Lattice& lattice, const Cut_points& cuts, double bound_deg,
                                       std::vector<std::int8_t>& signs, std::vector<Decided_tet>& decided)
{
  Angle_bound_snaps result;
  std::vector<std::uint32_t> failing;
  for(std::uint32_t slot = 0; slot < decided.size(); ++slot)
    if(!decided[slot].meets_bound)
      failing.push_back(slot);
  if(failing.empty())
    return result;

  // Cut tetrahedra (slots of `decided`) around each node: only they can change when a node is snapped.
  const Adjacency around(lattice.nodes.size(), [&](auto&& add) {
    for(std::uint32_t slot = 0; slot < decided.size(); ++slot)
      for(Node_id v : lattice.tets[decided[slot].tet])
        add(v, slot);
  });

  std::vector<bool> queued(decided.size(), false);
  Cut_tet ct;
  while(!failing.empty())
  {
    std::vector<std::uint32_t> next;
    for(const std::uint32_t slot : failing)
    {
      Decided_tet& d = decided[slot];
      decide_cut_tet(lattice, cuts, signs, bound_deg, d, ct);
      if(d.meets_bound)
        continue;
      const std::array<Node_id, 4>& tet = lattice.tets[d.tet];
      std::array<double, 6> positions{};
      for(int e = 0; e < 6; ++e)
        if(d.edge_cut[e] != Decided_tet::no_cut)
          positions[e] = cuts.edges[d.edge_cut[e]].t;
      const std::pair<int, double> snap =
        corner_to_snap(tet_signs(lattice, d.tet, signs), positions, [&](int i) { return tet[i]; });
      const Node_id v = tet[snap.first];
      signs[v] = 0;
      ++result.nodes;
      result.max_distance = (std::max)(result.max_distance, snap.second);
      for(const Adjacency::Item* k = around.begin(v); k != around.end(v); ++k)
        if(!queued[*k])
        {
          queued[*k] = true;
          next.push_back(std::uint32_t(*k));
        }
    }
    std::sort(next.begin(), next.end());
    for(const std::uint32_t slot : next)
      queued[slot] = false;
    failing = parallel_gather<std::uint32_t>(
      next.size(), [&](std::size_t first, std::size_t last, std::vector<std::uint32_t>& out) {
        Cut_tet scratch;
        for(std::size_t i = first; i < last; ++i)
        {
          decide_cut_tet(lattice, cuts, signs, bound_deg, decided[next[i]], scratch);
          if(!decided[next[i]].meets_bound)
            out.push_back(next[i]);
        }
      });
  }
  return result;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_SNAP_FOR_ANGLE_BOUND_H
