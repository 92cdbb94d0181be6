// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_SOUP_BOUNDARY_FACES_H
#define CGAL_BCC_MESH_3_INTERNAL_SOUP_BOUNDARY_FACES_H

// The faces of a tetrahedron soup between different subdomain indices, what the quality report
// measures and what the boundary smoothing moves, and the box the soup fills.

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/build_c3t3.h>

#include <CGAL/Kernel_traits.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// The lowest and highest coordinates, exact, of the points the tetrahedra use: the box a valid soup fills
// (is_valid_tetrahedron_soup). Precondition: at least one tetrahedron.
template <class Point_3>
std::array<std::array<typename Kernel_traits<Point_3>::Kernel::FT, 3>, 2> fill_box(const Tetrahedron_soup<Point_3>& soup)
{
  const Point_3& first = soup.points[soup.tetrahedra.front()[0]];
  std::array<std::array<typename Kernel_traits<Point_3>::Kernel::FT, 3>, 2> box{{{first[0], first[1], first[2]},
                                                                                 {first[0], first[1], first[2]}}};
  for(const auto& T : soup.tetrahedra)
    for(const std::size_t v : T)
      for(int i = 0; i < 3; ++i)
      {
        box[0][i] = (std::min)(box[0][i], soup.points[v][i]);
        box[1][i] = (std::max)(box[1][i], soup.points[v][i]);
      }
  return box;
}

// The vertices of tetrahedra of two or more subdomain indices: those of the faces between two subdomains.
template <class Point_3>
std::vector<char> interface_vertices(const Tetrahedron_soup<Point_3>& soup)
{
  std::vector<int> first(soup.points.size(), -1); // the label of the first tetrahedron seen at each vertex
  std::vector<char> result(soup.points.size(), 0);
  for(std::size_t t = 0; t < soup.tetrahedra.size(); ++t)
    for(const std::size_t v : soup.tetrahedra[t])
      if(v < first.size())
      {
        if(first[v] < 0)
          first[v] = soup.subdomain_indices[t];
        else if(first[v] != soup.subdomain_indices[t])
          result[v] = 1;
      }
  return result;
}

// Boundary facets of a soup, as (tetrahedron, face) ids 4t+k, taken from the tetrahedron with the
// larger label (so from a measured one). With `interior_only`, facets on the box hull are left out, and only the
// faces whose vertices are all interface_vertices are matched, which is most of the speed of the boundary
// smoothing's set-up. Empty if the faces cannot be matched (an invalid soup).
template <class Point_3>
std::vector<Face_id> soup_boundary_faces(const Tetrahedron_soup<Point_3>& soup, const bool interior_only)
{
  std::vector<Face_id> result;
  if(soup.subdomain_indices.size() != soup.tetrahedra.size())
    return result;
  const std::vector<char> interface = interior_only ? interface_vertices(soup) : std::vector<char>();
  Face_matching matching;
  std::size_t bad_tet;
  if(matching.run(soup.points.size(), soup.tetrahedra, bad_tet, interior_only ? &interface : nullptr) !=
     Face_matching_error::NONE)
    return result;
  const std::vector<int>& label = soup.subdomain_indices;
  for(Face_id f = 0; f < matching.opposite.size(); ++f)
  {
    const Face_id g = matching.opposite[f];
    if(g == no_face && interior_only)
      continue;
    const int a = label[f / 4];
    const int b = (g == no_face) ? 0 : label[g / 4];
    if(a > b)
      result.push_back(f);
  }
  return result;
}

inline int face_vertex(const int k, const int i) { return outward_face_vertices[k][i]; }

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_SOUP_BOUNDARY_FACES_H
