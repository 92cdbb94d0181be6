// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_GRADING_MEASURES_H
#define CGAL_BCC_MESH_3_INTERNAL_GRADING_MEASURES_H

// How well the mesh follows the curvature of the input (issue 3): the mean boundary edge length of the
// mesh where the input is most curved against where it is flattest. Used by the adaptivity benchmark and
// its test.
// Curvature of an input face: the largest angle between its normal and its edge neighbours' normals. A
// boundary triangle of the mesh (between the inside and anything else, box hull excluded) takes the
// curvature of the input face nearest to its centroid; the triangles are sorted by it and the mean edge
// length of the most curved tenth is compared with that of the flattest tenth.

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/soup_boundary_faces.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

template <class TriangleMesh, class GeomTraits>
std::vector<double> face_curvatures(const TriangleMesh& m, const GeomTraits& gt)
{
  using Vector_3 = typename GeomTraits::Vector_3;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  std::vector<Vector_3> normal;
  std::vector<face_descriptor> all(faces(m).first, faces(m).second);
  normal.reserve(all.size());
  for(face_descriptor f : all)
    normal.push_back(Polygon_mesh_processing::compute_face_normal(f, m, parameters::geom_traits(gt)));
  const auto index = get(face_index, m);
  std::vector<double> curvature(all.size(), 0);
  for(std::size_t i = 0; i < all.size(); ++i)
    for(const auto h : halfedges_around_face(halfedge(all[i], m), m))
    {
      const face_descriptor g = face(opposite(h, m), m);
      if(g == boost::graph_traits<TriangleMesh>::null_face())
        continue;
      const double c = CGAL::to_double(normal[i] * normal[std::size_t(get(index, g))]);
      curvature[i] = (std::max)(curvature[i], std::acos((std::max)(-1., (std::min)(1., c))));
    }
  return curvature;
}

struct Curvature_grading
{
  double curved_mean_edge = 0; // mean boundary edge length on the most curved tenth
  double flat_mean_edge = 0;   // on the flattest tenth
  std::size_t boundary_triangles = 0;
  double ratio() const { return curved_mean_edge / flat_mean_edge; }
};

// `input` must have an internal face index (e.g. Surface_mesh).
template <class TriangleMesh, class GeomTraits>
Curvature_grading curvature_grading(const Tetrahedron_soup<typename GeomTraits::Point_3>& soup,
                                    const TriangleMesh& input, const GeomTraits& gt)
{
  using Point_3 = typename GeomTraits::Point_3;
  using Primitive = AABB_face_graph_triangle_primitive<TriangleMesh>;
  using Tree = AABB_tree<AABB_traits<GeomTraits, Primitive> >;
  Tree tree(faces(input).first, faces(input).second, input);
  tree.accelerate_distance_queries();
  const std::vector<double> curvature = face_curvatures(input, gt);
  const auto index = get(face_index, input);

  struct Sample { double curvature, mean_edge; };
  std::vector<Sample> samples;
  for(const Face_id f : soup_boundary_faces(soup, true))
  {
    const auto& tet = soup.tetrahedra[f / 4];
    Point_3 p[3];
    for(int i = 0; i < 3; ++i)
      p[i] = soup.points[tet[std::size_t(face_vertex(int(f % 4), i))]];
    const double edges = std::sqrt(CGAL::to_double(squared_distance(p[0], p[1]))) +
                         std::sqrt(CGAL::to_double(squared_distance(p[1], p[2]))) +
                         std::sqrt(CGAL::to_double(squared_distance(p[2], p[0])));
    const auto nearest = tree.closest_point_and_primitive(centroid(p[0], p[1], p[2])).second;
    samples.push_back({curvature[std::size_t(get(index, nearest))], edges / 3});
  }
  Curvature_grading r;
  r.boundary_triangles = samples.size();
  if(samples.empty())
    return r;
  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.curvature < b.curvature; });
  const std::size_t tenth = (std::max<std::size_t>)(1, samples.size() / 10);
  for(std::size_t i = 0; i < tenth; ++i)
  {
    r.flat_mean_edge += samples[i].mean_edge / double(tenth);
    r.curved_mean_edge += samples[samples.size() - 1 - i].mean_edge / double(tenth);
  }
  return r;
}

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_GRADING_MEASURES_H
