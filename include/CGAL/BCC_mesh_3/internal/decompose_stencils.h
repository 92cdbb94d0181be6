// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_DECOMPOSE_STENCILS_H
#define CGAL_BCC_MESH_3_INTERNAL_DECOMPOSE_STENCILS_H

// Stage 6b: every lattice tetrahedron becomes output tetrahedra. Uncut ones are kept whole; cut ones
// are replaced by the stencil for their sign pattern, the quad diagonal of each lattice face being
// decided by that face alone (so both tetrahedra sharing it agree), and the cones and the cut-quad
// triangulation inside the tetrahedron chosen for the largest minimum dihedral angle.

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/compute_cut_points.h>
#include <CGAL/BCC_mesh_3/internal/dihedral_angles.h>
#include <CGAL/BCC_mesh_3/internal/huge_pages.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>
#include <CGAL/BCC_mesh_3/internal/stencil_table.h>

#include <CGAL/assertions.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// A cut quad gets its Steiner point only when no diagonal keeps every piece of the tetrahedron at
// or above this minimum dihedral angle and the Steiner fan does better.
constexpr double steiner_threshold_deg = 10.;

// Angles (degrees) that differ by at most this are ties, won by the earlier candidate of the stencil table. The
// candidates of a tetrahedron are often congruent (mirror-image cones), so their computed angles differ only by
// rounding, and rounding changes with the input's scale and offset: without a tolerance, scaling the input by
// 1e-6 changed the decomposition of 1 or 2 of 16,543 tetrahedra. Scaling moves these angles by about 1e-13 degrees;
// an offset of 1e6 rounds the input at 1e-10 of the box, which by estimate moves them by about 1e-7 degrees at depth
// 6 (cells of 1/64 of the box): with a tie of 1e-9, 60 of elephant's 103,943 tetrahedra changed, with 1e-5 none.
// The certificate lowers its bounds by 4 times this (angle_certificate.h, stencil_lower_bounds).
constexpr double decomposition_tie_deg = 1e-5;

// Whether candidate angle `a` beats the best so far, `best`.
inline bool beats(double a, double best) { return a > best + decomposition_tie_deg; }

// The quad of a lattice face joins the base corner whose cut point lies nearer to the lone corner
// with the other cut point (paper Fig. 7). `first_vs_second` compares the positions of the cut points
// on edges (lone, base[0]) and (lone, base[1]), measured from the lone corner; a tie goes to the base
// corner with the smaller global id. Returns true when the diagonal is at base[1].
inline bool diagonal_at_second_base(Comparison_result first_vs_second, bool first_has_smaller_id)
{
  if(first_vs_second == EQUAL)
    return !first_has_smaller_id;
  return first_vs_second == LARGER;
}

struct Chosen_decomposition
{
  const stencil::Cone* inside = nullptr;
  const stencil::Cone* outside = nullptr;
  bool uses_steiner = false;
  double min_angle_inside = 0;  // degrees; 0 when some piece is flat or inverted
  double min_angle_outside = 0;
};

// The smallest dihedral angle of the cone's tetrahedra, to the bit, or any value at most `enough` once one is that
// small (the caller then has no use for the exact value). Each tetrahedron is measured capped at the smallest so far,
// which spares the atan2 of those whose angles all exceed it.
inline double cone_min_angle(const stencil::Cone& cone, const std::array<Coord3, 11>& pos, const double enough)
{
  double m = 180, cos_m = -1;
  for(const stencil::Local_tet& t : cone)
  {
    m = min_dihedral_angle_deg_capped(pos[t[0]], pos[t[1]], pos[t[2]], pos[t[3]], m, cos_m, &cos_m);
    if(m <= enough)
      break;
  }
  return m;
}

// The cone of `cones` with the largest smallest angle (`angle`), the earliest unless a later one beats it. A cone
// stops being measured once it is below the best so far by a tie: it could not beat it.
inline const stencil::Cone* best_cone(const std::vector<stencil::Cone>& cones, const std::array<Coord3, 11>& pos,
                                      double& angle)
{
  const stencil::Cone* best = nullptr;
  angle = -1;
  for(const stencil::Cone& c : cones)
  {
    const double a = cone_min_angle(c, pos, angle + decomposition_tie_deg);
    if(beats(a, angle))
    {
      angle = a;
      best = &c;
    }
  }
  return best;
}

// Picks the cut-quad triangulation and the cones of both sides. `pos` holds the corners and cut
// points; its Steiner slot is set here (centre of the cut quad) when a Steiner option exists.
inline Chosen_decomposition choose_decomposition(const stencil::Stencil& st, std::array<Coord3, 11>& pos)
{
  if(st.cut_polygon_size == 4)
  {
    Coord3 c{0, 0, 0};
    for(int i = 0; i < 4; ++i)
      for(int k = 0; k < 3; ++k)
        c[k] += pos[st.cut_polygon[i]][k] / 4;
    pos[stencil::steiner_vertex] = c;
  }
  Chosen_decomposition best_free, steiner;
  double best_free_score = -1, steiner_score = -1;
  for(const stencil::Cut_option& option : st.options)
  {
    Chosen_decomposition d;
    d.uses_steiner = option.uses_steiner;
    d.inside = best_cone(option.inside_cones, pos, d.min_angle_inside);
    // a Steiner-free option whose inside cannot beat the best so far loses whatever its outside
    const bool loses = !option.uses_steiner && !beats(d.min_angle_inside, best_free_score);
    d.outside = loses ? nullptr : best_cone(option.outside_cones, pos, d.min_angle_outside);
    const double score = (d.inside && d.outside) ? (std::min)(d.min_angle_inside, d.min_angle_outside) : -1;
    if(option.uses_steiner)
    {
      steiner = d;
      steiner_score = score;
    }
    else if(beats(score, best_free_score))
    {
      best_free = d;
      best_free_score = score;
    }
  }
  // Every cut pattern has an admissible cone on each side: a 1+3 prism's face diagonals follow a total
  // order and are never cyclic, and the Steiner fan's centre is admissible for both sides of a 2+2.
  if(best_free_score < steiner_threshold_deg && beats(steiner_score, best_free_score))
    return steiner;
  CGAL_assertion(best_free.inside != nullptr && best_free.outside != nullptr);
  return best_free;
}

// Face diagonal bits of a cut lattice tetrahedron. `compare(lone, b0, b1)` compares the positions,
// measured from corner `lone`, of the cut points on edges (lone, b0) and (lone, b1); `global_id(i)`
// orders the corners for ties. The mesher passes exact predicates, the certificate its samples.
template <class ComparePositions, class GlobalId>
unsigned face_diagonal_bits(const std::array<int, 4>& s, const ComparePositions& compare, const GlobalId& global_id)
{
  unsigned bits = 0;
  for(int face = 0; face < 4; ++face)
  {
    const stencil::Face_quad q = stencil::face_quad(s, face);
    if(q.exists && diagonal_at_second_base(compare(q.lone, q.base[0], q.base[1]),
                                           global_id(q.base[0]) < global_id(q.base[1])))
      bits |= 1u << face;
  }
  return bits;
}

inline int subdomain_of_side(bool inside, Domain domain)
{
  if(inside)
    return domain == Domain::OUTSIDE ? 0 : inside_subdomain_index;
  return domain == Domain::INSIDE ? 0 : outside_subdomain_index;
}

// Where a cut point lies: the lattice edge's inside end moved by the crossing parameter. The guard
// (snap_for_angle_bound.h) and the output use this one expression, so both see the same doubles.
template <class Lattice>
Coord3 cut_point_coordinates(const Lattice& lattice, const Cut_edge& c)
{
  const double t = c.t;
  const Coord3& p = lattice.nodes[c.inside];
  const Coord3& q = lattice.nodes[c.outside];
  return {p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])};
}

// One cut lattice tetrahedron with its corners, cut points (local ids 4-9), Steiner slot (10) and the
// decomposition the mesher takes for it.
struct Cut_tet
{
  static constexpr std::size_t no_cut = (std::numeric_limits<std::size_t>::max)();
  std::array<int, 4> signs;
  std::array<Coord3, 11> pos;
  std::array<std::size_t, 6> edge_cut; // index into Cut_points::edges, or no_cut
  const stencil::Stencil* stencil = nullptr;
  Chosen_decomposition decomposition;
};

// Decomposes lattice tetrahedron `tet`, whose sign pattern `s` is a cut pattern: face diagonals by the
// exact face-local rule, then choose_decomposition on the cut points' coordinates.
template <class Lattice>
void decompose_cut_tet(const Lattice& lattice, const std::array<Node_id, 4>& tet, const std::array<int, 4>& s,
                       const Cut_points& cuts, Cut_tet& ct)
{
  ct.signs = s;
  for(int i = 0; i < 4; ++i)
    ct.pos[i] = lattice.nodes[tet[i]];
  for(int e = 0; e < 6; ++e)
  {
    const int i = stencil::edge_ends[e][0], j = stencil::edge_ends[e][1];
    ct.edge_cut[e] = Cut_tet::no_cut;
    if(s[i] * s[j] < 0)
    {
      ct.edge_cut[e] = cuts.find(tet[i], tet[j]);
      ct.pos[4 + e] = cut_point_coordinates(lattice, cuts.edges[ct.edge_cut[e]]);
    }
  }
  const auto compare = [&](int lone, int b0, int b1) {
    const bool from_inside = s[lone] > 0;
    return compare_positions(cuts.edges[ct.edge_cut[stencil::cut_vertex(lone, b0) - 4]].crossing, from_inside,
                             cuts.edges[ct.edge_cut[stencil::cut_vertex(lone, b1) - 4]].crossing, from_inside);
  };
  const auto global_id = [&](int i) { return tet[i]; };
  ct.stencil = &stencil::find_stencil(s, face_diagonal_bits(s, compare, global_id));
  ct.decomposition = choose_decomposition(*ct.stencil, ct.pos);
}

template <class Lattice>
std::array<int, 4> tet_signs(const Lattice& lattice, std::size_t t, const std::vector<std::int8_t>& signs)
{
  const std::array<Node_id, 4>& tet = lattice.tets[t];
  return {signs[tet[0]], signs[tet[1]], signs[tet[2]], signs[tet[3]]};
}

// Whether every piece of a decomposition, on both sides, is certainly above `bound_deg`.
inline bool meets_angle_bound(const Chosen_decomposition& d, const std::array<Coord3, 11>& pos, double bound_deg)
{
  return certainly_above_angle(*d.inside, pos, bound_deg) && certainly_above_angle(*d.outside, pos, bound_deg);
}

// The decomposition of a cut lattice tetrahedron under the signs it was last decided with.
struct Decided_tet
{
  static constexpr std::uint32_t no_cut = (std::numeric_limits<std::uint32_t>::max)();
  std::uint32_t tet = 0;
  bool cut = false;         // whether its sign pattern was a cut pattern (the rest is void if not)
  bool meets_bound = true;  // meets_angle_bound for the bound it was decided with (true for bound 0)
  std::array<std::uint32_t, 6> edge_cut{}; // index into Cut_points::edges, or no_cut
  Chosen_decomposition decomposition;
  Coord3 steiner_point;
};

// Decides `d` (its tetrahedron set) on the current signs; `ct` is scratch space.
template <class Lattice>
void decide_cut_tet(const Lattice& lattice, const Cut_points& cuts, const std::vector<std::int8_t>& signs,
                    double bound_deg, Decided_tet& d, Cut_tet& ct)
{
  const std::array<int, 4> s = tet_signs(lattice, d.tet, signs);
  d.cut = stencil::is_cut_pattern(s);
  d.meets_bound = true;
  if(!d.cut)
    return;
  decompose_cut_tet(lattice, lattice.tets[d.tet], s, cuts, ct);
  for(int e = 0; e < 6; ++e)
    d.edge_cut[e] = ct.edge_cut[e] == Cut_tet::no_cut ? Decided_tet::no_cut : std::uint32_t(ct.edge_cut[e]);
  d.decomposition = ct.decomposition;
  d.steiner_point = ct.pos[stencil::steiner_vertex];
  d.meets_bound = bound_deg <= 0 || meets_angle_bound(ct.decomposition, ct.pos, bound_deg);
}

// One Decided_tet per lattice tetrahedron whose signs form a cut pattern, in tetrahedron order, all
// decided (in parallel) against `bound_deg` (0: no bound).
template <class Lattice>
std::vector<Decided_tet> decide_cut_tets(const Lattice& lattice, const Cut_points& cuts,
                                         const std::vector<std::int8_t>& signs, double bound_deg)
{
  std::vector<Decided_tet> decided = parallel_gather<Decided_tet>(
    lattice.tets.size(), [&](std::size_t first, std::size_t last, std::vector<Decided_tet>& out) {
      for(std::size_t t = first; t < last; ++t)
        if(stencil::is_cut_pattern(tet_signs(lattice, t, signs)))
        {
          out.emplace_back();
          out.back().tet = std::uint32_t(t);
        }
    });
  parallel_for_blocks(decided.size(), [&](std::size_t first, std::size_t last) {
    Cut_tet ct;
    for(std::size_t i = first; i < last; ++i)
      decide_cut_tet(lattice, cuts, signs, bound_deg, decided[i], ct);
  }, 256);
  return decided;
}

// The output of lattice tetrahedra [first, last), handed to `out`: out.tetrahedron(corners, subdomain) for every
// output tetrahedron and out.steiner_point(p) (which returns its vertex index) for every Steiner point, in
// lattice order. `d` points at the first entry of `decided` for a tetrahedron at or after `first`.
template <class Lattice, class Oracle, class Output>
void decompose_block(const Lattice& lattice, const std::vector<std::int8_t>& signs,
                     const std::vector<Soup_index>& cut_vertex, const Decided_tet* d, const Oracle& oracle,
                     Domain domain, std::size_t first, std::size_t last, Output& out)
{
  for(std::size_t ti = first; ti < last; ++ti)
  {
    const std::array<Node_id, 4>& tet = lattice.tets[ti];
    const std::array<int, 4> s = tet_signs(lattice, ti, signs);
    if(!stencil::is_cut_pattern(s))
    {
      bool inside = std::find(s.begin(), s.end(), 1) != s.end();
      if(!inside && std::find(s.begin(), s.end(), -1) == s.end())
      {
        // Every corner is on the surface: the centroid tells which side the tetrahedron is on.
        Coord3 c{0, 0, 0};
        for(int i = 0; i < 4; ++i)
          for(int k = 0; k < 3; ++k)
            c[k] += lattice.nodes[tet[i]][k] / 4;
        inside = oracle.sign(c) == POSITIVE;
      }
      out.tetrahedron({tet[0], tet[1], tet[2], tet[3]}, subdomain_of_side(inside, domain));
      continue;
    }

    while(d->tet < ti)
      ++d;
    CGAL_assertion(d->tet == ti && d->cut);
    std::array<Soup_index, 11> global;
    for(int i = 0; i < 4; ++i)
      global[i] = tet[i];
    for(int e = 0; e < 6; ++e)
      if(d->edge_cut[e] != Decided_tet::no_cut)
        global[4 + e] = cut_vertex[d->edge_cut[e]];
    if(d->decomposition.uses_steiner)
      global[stencil::steiner_vertex] = out.steiner_point(d->steiner_point);
    for(int side = 0; side < 2; ++side)
      for(const stencil::Local_tet& t : side == 0 ? *d->decomposition.inside : *d->decomposition.outside)
        out.tetrahedron({global[t[0]], global[t[1]], global[t[2]], global[t[3]]},
                        subdomain_of_side(side == 0, domain));
  }
}

// What decompose_block writes for the lattice tetrahedra [first, last), counted from `decided` alone: one
// tetrahedron for each that is not cut, the chosen cones' for each cut one. [d, decided_end): their entries.
struct Block_size
{
  std::size_t tetrahedra = 0;
  Soup_index steiner_points = 0;

  Block_size(const Decided_tet* d, const Decided_tet* decided_end, const std::size_t first, const std::size_t last)
    : tetrahedra(last - first)
  {
    for(; d != decided_end; ++d)
      if(d->cut)
      {
        tetrahedra += d->decomposition.inside->size() + d->decomposition.outside->size() - 1;
        steiner_points += Soup_index(d->decomposition.uses_steiner);
      }
  }
};

// decompose_block's output, written into `soup` from the block's offsets.
template <class Point_3>
struct Block_writer
{
  Tetrahedron_soup<Point_3>& soup;
  std::size_t next_tet;
  Soup_index next_point;
  void tetrahedron(const std::array<Soup_index, 4>& t, int subdomain)
  {
    soup.tetrahedra[next_tet] = t;
    soup.subdomain_indices[next_tet++] = subdomain;
  }
  Soup_index steiner_point(const Coord3& p)
  {
    soup.points[next_point] = Point_3(p[0], p[1], p[2]);
    return next_point++;
  }
};

// Writes the output soup: lattice nodes, then the surviving cut points, then Steiner points, and the tetrahedra
// in lattice order. `decided` (decide_cut_tets, after any snap re-decided what it changed) holds every
// tetrahedron still cut. The blocks of lattice tetrahedra are first counted from `decided`, then written at their
// offsets in parallel: the blocks are fixed, so the soup is the same whatever the threads. `cuts` is emptied once the cut
// points are written, before the tetrahedra, the largest array, are allocated (dino at depth 6: 5.1 MB freed).
template <class Lattice, class Oracle, class Point_3>
void decompose_stencils(const Lattice& lattice, const std::vector<std::int8_t>& signs,
                        Cut_points&& cuts, const std::vector<Decided_tet>& decided, const Oracle& oracle,
                        Domain domain, Tetrahedron_soup<Point_3>& soup, std::size_t& steiner_points)
{
  constexpr Soup_index no_vertex = (std::numeric_limits<Soup_index>::max)();
  // The surviving cut points, numbered after the lattice nodes in edge order. In parallel blocks, as the block sizes
  // below: the edges are large records, and reading them in one thread was about a tenth of the stage.
  const std::vector<std::size_t> surviving = parallel_gather<std::size_t>(
    cuts.edges.size(), [&](std::size_t first, std::size_t last, std::vector<std::size_t>& out) {
      for(std::size_t e = first; e < last; ++e)
        if(signs[cuts.edges[e].inside] > 0 && signs[cuts.edges[e].outside] < 0)
          out.push_back(e);
    });
  const std::size_t cut_points = surviving.size();
  std::vector<Soup_index> cut_vertex(cuts.edges.size(), no_vertex);
  parallel_for_blocks(cut_points, [&](std::size_t first, std::size_t last) {
    for(std::size_t k = first; k < last; ++k)
      cut_vertex[surviving[k]] = Soup_index(lattice.nodes.size() + k);
  });

  const std::size_t n = lattice.tets.size();
  const std::size_t blocks = (n + parallel_grain - 1) / parallel_grain;
  std::vector<const Decided_tet*> first_decided(blocks + 1, decided.data() + decided.size());
  const auto block_end = [n](std::size_t b) { return (std::min)(n, (b + 1) * parallel_grain); };
  parallel_for_blocks(blocks, [&](std::size_t first, std::size_t last) {
    for(std::size_t b = first; b < last; ++b)
      first_decided[b] = decided.data() + (std::lower_bound(decided.begin(), decided.end(), b * parallel_grain,
                                                            [](const Decided_tet& x, std::size_t t) { return x.tet < t; }) -
                                           decided.begin());
  }, 1);
  // the blocks' sizes at b + 1, then summed into offsets
  std::vector<std::size_t> tet_offset(blocks + 1, 0), point_offset(blocks + 1, 0);
  parallel_for_blocks(blocks, [&](std::size_t first, std::size_t last) {
    for(std::size_t b = first; b < last; ++b)
    {
      const Block_size size(first_decided[b], first_decided[b + 1], b * parallel_grain, block_end(b));
      tet_offset[b + 1] = size.tetrahedra;
      point_offset[b + 1] = size.steiner_points;
    }
  }, 1);
  point_offset[0] = lattice.nodes.size() + cut_points;
  std::partial_sum(tet_offset.begin(), tet_offset.end(), tet_offset.begin());
  std::partial_sum(point_offset.begin(), point_offset.end(), point_offset.begin());
  if(point_offset[blocks] > std::size_t(no_vertex))
    throw std::length_error("the mesh would have " + std::to_string(point_offset[blocks]) +
                            " vertices, more than the 2^32 - 1 a Tetrahedron_soup indexes");
  steiner_points = point_offset[blocks] - point_offset[0];
  reserve_in_huge_pages(soup.points, point_offset[blocks]);
  soup.points.resize(point_offset[blocks]);
  parallel_for_blocks(cut_points, [&](std::size_t first, std::size_t last) {
    for(std::size_t k = first; k < last; ++k)
    {
      const Coord3 p = cut_point_coordinates(lattice, cuts.edges[surviving[k]]);
      soup.points[lattice.nodes.size() + k] = Point_3(p[0], p[1], p[2]);
    }
  });
  cuts = Cut_points();

  parallel_for_blocks(lattice.nodes.size(), [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
      soup.points[v] = Point_3(lattice.nodes[v][0], lattice.nodes[v][1], lattice.nodes[v][2]);
  });
  // Zeroed in one thread (std::vector's resize): zeroing the three arrays side by side was 2-3 times slower in
  // some runs on two threads (bunny00 at depth 7; their first touch from two threads at once), and so was zeroing
  // these two while the other thread copied the nodes (0.109 and 0.115 s in 2 of 7 runs, against 0.024-0.034 s).
  reserve_in_huge_pages(soup.tetrahedra, tet_offset[blocks]);
  reserve_in_huge_pages(soup.subdomain_indices, tet_offset[blocks]);
  soup.tetrahedra.resize(tet_offset[blocks]);
  soup.subdomain_indices.resize(tet_offset[blocks]);
  parallel_for_blocks(blocks, [&](std::size_t first, std::size_t last) {
    for(std::size_t b = first; b < last; ++b)
    {
      Block_writer<Point_3> out{soup, tet_offset[b], Soup_index(point_offset[b])};
      decompose_block(lattice, signs, cut_vertex, first_decided[b], oracle, domain, b * parallel_grain, block_end(b),
                      out);
      CGAL_assertion(out.next_tet == tet_offset[b + 1] && out.next_point == point_offset[b + 1]);
    }
  }, 1);
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_DECOMPOSE_STENCILS_H
