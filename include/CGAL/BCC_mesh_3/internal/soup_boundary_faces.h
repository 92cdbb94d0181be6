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
#include <atomic>
#include <cstddef>
#include <cstdint>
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

// A face whose three vertices are all interface_vertices, keyed by its sorted vertices.
struct Interface_face
{
  std::uint32_t a, b, c; // a < b < c
  Face_id f;
  bool operator<(const Interface_face& o) const
  {
    return a != o.a ? a < o.a : b != o.b ? b < o.b : c != o.c ? c < o.c : f < o.f;
  }
  bool same_triangle(const Interface_face& o) const { return a == o.a && b == o.b && c == o.c; }
};

// The faces between two different subdomain indices away from the box hull, as in soup_boundary_faces. Such a face
// has only interface vertices, and so have few others: only those are listed, from every tetrahedron, and matched
// by sorting them, which costs far less than matching the whole soup. A triangle listed once is on the hull.
// Checks what Face_matching checks of these faces, and returns nothing on a failure. In the order of the faces'
// sorted vertex triples.
template <class Point_3>
std::vector<Face_id> interface_boundary_faces(const Tetrahedron_soup<Point_3>& soup)
{
  const std::vector<std::array<Soup_index, 4> >& tets = soup.tetrahedra;
  if(soup.subdomain_indices.size() != tets.size() || tets.size() >= (std::size_t(1) << 30) ||
     soup.points.size() >= std::size_t(no_face))
    return {};
  const std::vector<char> interface = interface_vertices(soup);
  std::atomic<bool> valid_indices{true};
  std::vector<Interface_face> faces = parallel_gather<Interface_face>(
    tets.size(), [&](std::size_t first, std::size_t last, std::vector<Interface_face>& out) {
      for(std::size_t t = first; t < last; ++t)
      {
        const std::array<Soup_index, 4>& T = tets[t];
        int filed = 0;
        for(int j = 0; j < 4; ++j)
        {
          if(T[j] >= interface.size() || std::count(T.begin(), T.begin() + j, T[j]) != 0)
          {
            valid_indices = false;
            return;
          }
          filed += interface[T[j]];
        }
        if(filed < 3)
          continue;
        for(int k = 0; k < 4; ++k)
        {
          std::array<std::uint32_t, 3> v;
          int n = 0;
          for(int j = 0; j < 4; ++j)
            if(j != k && interface[T[j]])
              v[n++] = std::uint32_t(T[j]);
          if(n < 3)
            continue;
          std::sort(v.begin(), v.end());
          out.push_back({v[0], v[1], v[2], Face_id(4 * t + k)});
        }
      }
    });
  if(!valid_indices)
    return {};
  parallel_sort(faces);
  std::vector<Face_id> result;
  const std::vector<int>& label = soup.subdomain_indices;
  for(std::size_t i = 0; i < faces.size();)
  {
    std::size_t j = i + 1;
    while(j < faces.size() && faces[j].same_triangle(faces[i]))
      ++j;
    if(j - i > 2)
      return {};
    if(j - i == 2)
    {
      const Face_id f = faces[i].f, g = faces[i + 1].f;
      if(Face_matching::opposite_vertex(tets, f) == Face_matching::opposite_vertex(tets, g) ||
         Face_matching::face_parity(tets, f, faces[i].a) == Face_matching::face_parity(tets, g, faces[i].a))
        return {};
      if(label[f / 4] != label[g / 4])
        result.push_back(label[f / 4] > label[g / 4] ? f : g);
    }
    i = j;
  }
  return result;
}

// Boundary facets of a soup, as (tetrahedron, face) ids 4t+k, taken from the tetrahedron with the
// larger label (so from a measured one), in increasing order. With `interior_only`, facets on the box hull are left
// out (interface_boundary_faces). Empty if the faces cannot be matched (an invalid soup).
template <class Point_3>
std::vector<Face_id> soup_boundary_faces(const Tetrahedron_soup<Point_3>& soup, const bool interior_only)
{
  std::vector<Face_id> result;
  if(soup.subdomain_indices.size() != soup.tetrahedra.size())
    return result;
  if(interior_only)
  {
    result = interface_boundary_faces(soup);
    std::sort(result.begin(), result.end());
    return result;
  }
  Face_matching matching;
  std::size_t bad_tet;
  if(matching.run(soup.points.size(), soup.tetrahedra, bad_tet) != Face_matching_error::NONE)
    return result;
  const std::vector<int>& label = soup.subdomain_indices;
  for(Face_id f = 0; f < matching.opposite.size(); ++f)
  {
    const Face_id g = matching.opposite[f];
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
