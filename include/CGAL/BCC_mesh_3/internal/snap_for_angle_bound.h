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
// from the surface a node snapped here can lie. The work list is first-in first-out in tetrahedron
// order, so the result does not depend on anything but the input.

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/decompose_stencils.h>
#include <CGAL/BCC_mesh_3/internal/dihedral_angles.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// Whether every piece of a decomposition, on both sides, is certainly above `bound_deg`.
inline bool meets_angle_bound(const Chosen_decomposition& d, const std::array<Coord3, 11>& pos, double bound_deg)
{
  for(int side = 0; side < 2; ++side)
    for(const stencil::Local_tet& t : side == 0 ? *d.inside : *d.outside)
      if(!certainly_above_angle(pos[t[0]], pos[t[1]], pos[t[2]], pos[t[3]], bound_deg))
        return false;
  return true;
}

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

// Also fills `decided` with the last decomposition examined for every initially cut tetrahedron: for
// those still cut at the end it is the final one (a later snap at one of its nodes would have examined
// it again), which stage 6 then reuses.
template <class Lattice>
Angle_bound_snaps snap_for_angle_bound(const Lattice& lattice, const Cut_points& cuts, double bound_deg,
                                       std::vector<std::int8_t>& signs, std::vector<Decided_tet>& decided)
{
  // Cut tetrahedra around each node (compressed rows): only they can change when a node is snapped.
  std::vector<std::uint32_t> cut_tets;
  for(std::size_t t = 0; t < lattice.tets.size(); ++t)
    if(stencil::is_cut_pattern(tet_signs(lattice, t, signs)))
      cut_tets.push_back(std::uint32_t(t));
  // Work items and adjacency are slots: positions in cut_tets.
  std::vector<std::uint32_t> first(lattice.nodes.size() + 1, 0), around(cut_tets.size() * 4);
  for(std::uint32_t t : cut_tets)
    for(Node_id v : lattice.tets[t])
      ++first[v + 1];
  for(std::size_t v = 0; v < lattice.nodes.size(); ++v)
    first[v + 1] += first[v];
  std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
  for(std::uint32_t slot = 0; slot < cut_tets.size(); ++slot)
    for(Node_id v : lattice.tets[cut_tets[slot]])
      around[fill[v]++] = slot;

  Angle_bound_snaps result;
  decided.assign(cut_tets.size(), Decided_tet());
  std::deque<std::uint32_t> work;
  for(std::uint32_t slot = 0; slot < cut_tets.size(); ++slot)
  {
    work.push_back(slot);
    decided[slot].tet = cut_tets[slot];
  }
  std::vector<bool> queued(cut_tets.size(), true);
  Cut_tet ct;
  while(!work.empty())
  {
    const std::uint32_t slot = work.front();
    work.pop_front();
    queued[slot] = false;
    const std::uint32_t t = cut_tets[slot];
    const std::array<int, 4> s = tet_signs(lattice, t, signs);
    if(!stencil::is_cut_pattern(s))
      continue;
    const std::array<Node_id, 4>& tet = lattice.tets[t];
    decompose_cut_tet(lattice, tet, s, cuts, ct);
    decided[slot].decomposition = ct.decomposition;
    decided[slot].steiner_point = ct.pos[stencil::steiner_vertex];
    if(meets_angle_bound(ct.decomposition, ct.pos, bound_deg))
      continue;
    std::array<double, 6> positions{};
    for(int e = 0; e < 6; ++e)
      if(ct.edge_cut[e] != Cut_tet::no_cut)
        positions[e] = cuts.edges[ct.edge_cut[e]].crossing.t();
    const std::pair<int, double> snap = corner_to_snap(s, positions, [&](int i) { return tet[i]; });
    const Node_id v = tet[snap.first];
    signs[v] = 0;
    ++result.nodes;
    result.max_distance = (std::max)(result.max_distance, snap.second);
    for(std::uint32_t k = first[v]; k < first[v + 1]; ++k)
      if(!queued[around[k]])
      {
        queued[around[k]] = true;
        work.push_back(around[k]);
      }
  }
  return result;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_SNAP_FOR_ANGLE_BOUND_H
