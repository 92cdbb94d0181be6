// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_DEFAULT_C3T3_H
#define CGAL_BCC_MESH_3_DEFAULT_C3T3_H

#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_triangulation_3.h>

namespace CGAL {
namespace BCC_mesh_3 {

/// \ingroup PkgBCCMesh3Ref
/// The mesh complex type the package fills by default for a kernel `K`.
///
/// Its triangulation is a `Mesh_triangulation_3` (a regular triangulation of weighted points, all weights 0)
/// built combinatorially from the mesher's tetrahedra; its subdomain index type is `int` (the labels of
/// `Tetrahedron_soup::subdomain_indices`) and its surface patch index type is `std::pair<int,int>`, holding
/// (smaller, larger) subdomain index of the two cells that share a facet of the complex.
///
/// \warning The triangulation is not a Delaunay or regular triangulation of its points: do not pass it to
/// `refine_mesh_3()`, `perturb_mesh_3()` or `exude_mesh_3()`, which rely on that property, and do not use
/// `locate()` or insert points into it. Writers such as `CGAL::IO::output_to_medit()` and
/// `CGAL::IO::output_to_vtu()` work on it.
///
/// \tparam K a \cgal Kernel, such as `Exact_predicates_inexact_constructions_kernel`.
template <class K>
using Default_c3t3 =
  Mesh_complex_3_in_triangulation_3<typename Mesh_triangulation_3<Labeled_mesh_domain_3<K> >::type>;

} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_DEFAULT_C3T3_H
