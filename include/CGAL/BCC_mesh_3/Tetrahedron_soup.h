// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_TETRAHEDRON_SOUP_H
#define CGAL_BCC_MESH_3_TETRAHEDRON_SOUP_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {

/// \ingroup PkgBCCMesh3Ref
/// Which side of the input surface is meshed (the paper's interior mesh, its Fig. 30 exterior mesh, or both).
enum class Domain { INSIDE, OUTSIDE, BOTH };

/// \ingroup PkgBCCMesh3Ref
/// Subdomain index of the tetrahedra enclosed by the input surface.
constexpr int inside_subdomain_index = 1;
/// \ingroup PkgBCCMesh3Ref
/// Subdomain index of the tetrahedra between the input surface and the lattice box.
constexpr int outside_subdomain_index = 2;

/// \ingroup PkgBCCMesh3Ref
/// Index of a point of a `Tetrahedron_soup`: 32 bits, like the lattice's node ids. The tetrahedra are the output's
/// largest array, and 32-bit indices halve it (doc/BCC_mesh_3/decisions.md, "32-bit soup indices"); a mesh with
/// 2^32 points or more is refused with `std::length_error`.
using Soup_index = std::uint32_t;

/// \ingroup PkgBCCMesh3Ref
/// The mesher's output as plain arrays, in \cgal's soup style. The tetrahedra fill the lattice box;
/// those outside the requested `Domain` carry subdomain index 0.
template <class Point_3>
struct Tetrahedron_soup
{
  /// four indices into `points`, positively oriented
  using Tetrahedron = std::array<Soup_index, 4>;

  /// vertex coordinates
  std::vector<Point_3> points;
  /// one `Tetrahedron` per tetrahedron
  std::vector<Tetrahedron> tetrahedra;
  /// one per tetrahedron: 0 (not in the domain), `inside_subdomain_index` or `outside_subdomain_index`
  std::vector<int> subdomain_indices;
};

/// \ingroup PkgBCCMesh3Ref
/// What the mesher did: sizes, per-stage wall times and the certified angle bound for its settings.
struct Statistics
{
  std::size_t input_faces = 0;        ///< faces (triangles) of the input surface
  std::size_t lattice_nodes = 0;      ///< BCC lattice nodes
  std::size_t lattice_tetrahedra = 0; ///< BCC lattice tetrahedra
  std::size_t cut_edges = 0;          ///< lattice edges crossed by the surface, before snapping
  std::size_t octree_leaves = 0;      ///< leaves of the octree (0 without grading: no octree is built)
  std::size_t snapped_nodes = 0;      ///< nodes whose sign the lambda snap set to zero
  /// nodes whose sign the extra snap for the angle bound set to zero
  std::size_t angle_bound_snapped_nodes = 0;
  /// largest distance, as a fraction of its lattice edge, from a node of the extra snap to the cut point
  /// that made it snap: how far from the surface a node treated as on it lies
  double max_angle_bound_snap_distance = 0;
  std::size_t steiner_points = 0;     ///< vertices added inside cut lattice tetrahedra
  /// accepted vertex moves of the boundary smoothing, summed over its iterations
  std::size_t smoothing_moves = 0;
  /// angle bound every output tetrahedron of the domain is proved to exceed: the enforced `angle_bound`,
  /// or with `angle_bound(0)` what the certificate proved for the stencils alone (0 if nothing)
  double certified_min_dihedral_deg = 0;
  std::vector<std::pair<std::string, double> > timings_s; ///< (stage, wall seconds) in pipeline order
  /// `true` if the node signs came from the generalized winding number, `false` if from the exact
  /// `Side_of_triangle_mesh` (see the named parameter `inside_test`)
  bool winding_number = false;
};

} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_TETRAHEDRON_SOUP_H
