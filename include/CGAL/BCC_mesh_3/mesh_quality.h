// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_MESH_QUALITY_H
#define CGAL_BCC_MESH_3_MESH_QUALITY_H

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/build_c3t3.h>
#include <CGAL/BCC_mesh_3/internal/coord3_operations.h>
#include <CGAL/BCC_mesh_3/internal/dihedral_angles.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>
#include <CGAL/BCC_mesh_3/internal/soup_boundary_faces.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Random.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>
#include <boost/unordered_map.hpp>
#include <boost/unordered_set.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {

/// \ingroup PkgBCCMesh3Ref
/// Summary of a set of angles in degrees: dihedral angles of tetrahedra or planar angles of triangles.
/// All members are 0 when nothing was measured.
struct Angle_statistics
{
  double min = 0;        ///< smallest angle (degrees); 0 also for a flat or inverted tetrahedron
  double max = 0;        ///< largest angle (degrees)
  double mean = 0;       ///< mean of all the angles (degrees)
  std::size_t count = 0; ///< number of elements measured: tetrahedra (6 angles each) or triangles (3 angles each)
  /// `histogram[k]` is the number of angles in [k, k+1) degrees; an angle of exactly 180 degrees falls
  /// into the last bin. The bins add up to 6 `count` (tetrahedra) or 3 `count` (triangles).
  std::array<std::size_t, 180> histogram{};
};

/// \ingroup PkgBCCMesh3Ref
/// Dihedral-angle summary of a set of tetrahedra (an `Angle_statistics` with 6 angles per tetrahedron,
/// in the edge order of `internal::dihedral_angles_deg()`).
using Dihedral_statistics = Angle_statistics;

/// \ingroup PkgBCCMesh3Ref
/// Summary of the normalized radius ratio 3 r / R of tetrahedra (r inradius, R circumradius):
/// 1 for the regular tetrahedron, sqrt(3) - 1 = 0.732 for a cube corner, 0 for a flat or inverted one.
struct Radius_ratio_statistics
{
  double min = 0;        ///< smallest radius ratio
  double mean = 0;       ///< mean radius ratio
  std::size_t count = 0; ///< number of tetrahedra measured
};

/// \ingroup PkgBCCMesh3Ref
/// Every quality figure that `quality_statistics()` computes in one pass over a mesh.
///
/// The tetrahedra measured are those with a subdomain index other than 0 (the cells in the complex). The
/// *boundary facets* are the facets between two cells with different subdomain indices, the hull of the
/// lattice box counting as index 0: the facets of the complex. A *boundary tetrahedron* is a measured
/// tetrahedron with at least one vertex on a boundary facet.
struct Quality_statistics
{
  Dihedral_statistics dihedral_angles;          ///< all measured tetrahedra
  Dihedral_statistics boundary_dihedral_angles; ///< boundary tetrahedra only
  Angle_statistics boundary_triangle_angles;    ///< the three angles of every boundary facet
  Radius_ratio_statistics radius_ratios;        ///< all measured tetrahedra
};

/// \ingroup PkgBCCMesh3Ref
/// Two-sided distances between the surface of a mesh and an input triangle mesh, each divided by the
/// length of the diagonal of the input's bounding box. "Max" is the approximate (one-sided) Hausdorff
/// distance as `Polygon_mesh_processing::approximate_Hausdorff_distance()` defines it: the largest
/// distance from a sample of one surface to the other surface. "Mean" is the mean of those distances over
/// the area-uniform random part of the sample.
struct Hausdorff_distances
{
  double mesh_to_input_max = 0;   ///< from samples of the mesh surface to the input, relative
  double mesh_to_input_mean = 0;  ///< mean of the same distances, relative
  double input_to_mesh_max = 0;   ///< from samples of the input to the mesh surface, relative
  double input_to_mesh_mean = 0;  ///< mean of the same distances, relative
  double input_bbox_diagonal = 0; ///< the length the distances are divided by
  std::size_t mesh_samples = 0;   ///< points sampled on the mesh surface (random points plus vertices)
  std::size_t input_samples = 0;  ///< points sampled on the input (random points plus vertices)

  /// returns the relative symmetric approximate Hausdorff distance, the larger of both maxima.
  double symmetric_max() const { return (std::max)(mesh_to_input_max, input_to_mesh_max); }
  /// returns the relative two-sided mean distance, the mean of both means.
  double symmetric_mean() const { return 0.5 * (mesh_to_input_mean + input_to_mesh_mean); }
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// signed volume (positive for a positively oriented tetrahedron), plain double
inline double signed_volume(const Coord3& p0, const Coord3& p1, const Coord3& p2, const Coord3& p3)
{
  return dot3(sub3(p1, p0), cross3(sub3(p2, p0), sub3(p3, p0))) / 6.;
}

// normalized radius ratio 3 r / R, 0 for a flat or inverted tetrahedron
inline double radius_ratio(const Coord3& p0, const Coord3& p1, const Coord3& p2, const Coord3& p3)
{
  const Coord3 a = sub3(p1, p0), b = sub3(p2, p0), c = sub3(p3, p0);
  const double six_v = dot3(a, cross3(b, c));
  if(!(six_v > 0))
    return 0;
  const double area = 0.5 * (norm3(cross3(a, b)) + norm3(cross3(b, c)) + norm3(cross3(c, a)) +
                             norm3(cross3(sub3(p2, p1), sub3(p3, p1))));
  const double r = 0.5 * six_v / area; // 3 V / A
  const Coord3 bc = cross3(b, c), ca = cross3(c, a), ab = cross3(a, b);
  const double la = dot3(a, a), lb = dot3(b, b), lc = dot3(c, c);
  const Coord3 o = {la * bc[0] + lb * ca[0] + lc * ab[0], la * bc[1] + lb * ca[1] + lc * ab[1],
                    la * bc[2] + lb * ca[2] + lc * ab[2]};
  const double R = norm3(o) / (2. * six_v);
  return 3. * r / R;
}

// the three angles (degrees) of triangle abc, at a, b and c
inline std::array<double, 3> triangle_angles_deg(const Coord3& a, const Coord3& b, const Coord3& c)
{
  auto angle = [](const Coord3& u, const Coord3& v) {
    return std::atan2(norm3(cross3(u, v)), dot3(u, v)) * (180. / 3.14159265358979323846);
  };
  return {angle(sub3(b, a), sub3(c, a)), angle(sub3(c, b), sub3(a, b)), angle(sub3(a, c), sub3(b, c))};
}

class Angle_accumulator
{
  Angle_statistics s_;
  double sum_ = 0;
  std::size_t n_ = 0;

public:
  void add_element() { ++s_.count; }
  void add(const double a)
  {
    if(n_ == 0)
      s_.min = s_.max = a;
    s_.min = (std::min)(s_.min, a);
    s_.max = (std::max)(s_.max, a);
    sum_ += a;
    ++n_;
    const int bin = (std::max)(0, (std::min)(179, int(std::floor(a))));
    ++s_.histogram[std::size_t(bin)];
  }
  Angle_statistics result() const
  {
    Angle_statistics s = s_;
    s.mean = (n_ == 0) ? 0. : sum_ / double(n_);
    return s;
  }
};

class Quality_accumulator
{
  Angle_accumulator all_, boundary_, triangles_;
  double rr_min_ = 0, rr_sum_ = 0;
  std::size_t rr_n_ = 0;

public:
  void add_tetrahedron(const Coord3& p0, const Coord3& p1, const Coord3& p2, const Coord3& p3,
                       const bool is_boundary)
  {
    const std::array<double, 6> a = dihedral_angles_deg(p0, p1, p2, p3);
    all_.add_element();
    for(double x : a)
      all_.add(x);
    if(is_boundary)
    {
      boundary_.add_element();
      for(double x : a)
        boundary_.add(x);
    }
    const double rr = radius_ratio(p0, p1, p2, p3);
    rr_min_ = (rr_n_ == 0) ? rr : (std::min)(rr_min_, rr);
    rr_sum_ += rr;
    ++rr_n_;
  }
  void add_triangle(const Coord3& a, const Coord3& b, const Coord3& c)
  {
    triangles_.add_element();
    for(double x : triangle_angles_deg(a, b, c))
      triangles_.add(x);
  }
  Quality_statistics result() const
  {
    Quality_statistics q;
    q.dihedral_angles = all_.result();
    q.boundary_dihedral_angles = boundary_.result();
    q.boundary_triangle_angles = triangles_.result();
    q.radius_ratios.min = rr_min_;
    q.radius_ratios.mean = (rr_n_ == 0) ? 0. : rr_sum_ / double(rr_n_);
    q.radius_ratios.count = rr_n_;
    return q;
  }
};

// `n` points uniformly distributed with respect to area on the triangles, drawn from one CGAL::Random
// seeded with `seed`. (PMP::sample_triangle_soup() seeds only the choice of the triangle: the point in
// it comes from CGAL's default generator, so its samples change from run to run.)
template <class Point>
std::vector<Point> area_uniform_samples(const std::vector<Point>& points,
                                        const std::vector<std::array<std::size_t, 3> >& triangles, const std::size_t n,
                                        const unsigned int seed)
{
  std::vector<double> cumulated_area;
  cumulated_area.reserve(triangles.size());
  double total = 0;
  for(const std::array<std::size_t, 3>& t : triangles)
  {
    const Coord3 a = to_coord3(points[t[0]]);
    total += 0.5 * norm3(cross3(sub3(to_coord3(points[t[1]]), a), sub3(to_coord3(points[t[2]]), a)));
    cumulated_area.push_back(total);
  }
  std::vector<Point> samples;
  if(!(total > 0))
    return samples;
  samples.reserve(n);
  CGAL::Random random(seed);
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t f = std::size_t(std::upper_bound(cumulated_area.begin(), cumulated_area.end() - 1,
                                                       random.get_double(0, total)) - cumulated_area.begin());
    double u = random.get_double(), v = random.get_double();
    if(u + v > 1)
    {
      u = 1 - u;
      v = 1 - v;
    }
    const Coord3 a = to_coord3(points[triangles[f][0]]), b = to_coord3(points[triangles[f][1]]),
                 c = to_coord3(points[triangles[f][2]]);
    const Coord3 p = add3(a, add3(scale3(u, sub3(b, a)), scale3(v, sub3(c, a))));
    samples.emplace_back(p[0], p[1], p[2]);
  }
  return samples;
}

template <class K>
Hausdorff_distances hausdorff_from_triangles(const std::vector<typename K::Point_3>& mesh_points,
                                             const std::vector<std::array<std::size_t, 3> >& mesh_triangles,
                                             const std::vector<typename K::Point_3>& input_points,
                                             const std::vector<std::array<std::size_t, 3> >& input_triangles,
                                             const std::size_t number_of_samples, const unsigned int seed)
{
  typedef typename K::Point_3 Point;
  typedef typename K::Triangle_3 Triangle;
  typedef typename std::vector<Triangle>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<K, Iterator> Primitive;
  typedef CGAL::AABB_traits<K, Primitive> Traits;
  typedef CGAL::AABB_tree<Traits> Tree;

  Hausdorff_distances h;
  if(mesh_triangles.empty() || input_triangles.empty())
    return h;

  CGAL::Bbox_3 bbox;
  for(const std::array<std::size_t, 3>& t : input_triangles)
    for(std::size_t v : t)
      bbox += input_points[v].bbox();
  h.input_bbox_diagonal = std::sqrt(CGAL::square(bbox.xmax() - bbox.xmin()) + CGAL::square(bbox.ymax() - bbox.ymin()) +
                                    CGAL::square(bbox.zmax() - bbox.zmin()));
  if(!(h.input_bbox_diagonal > 0))
    return h;

  // distances to `tree`, in parallel blocks (the tree only reads), in the order of `queries`
  auto distances = [](const std::vector<Point>& queries, const Tree& tree) {
    std::vector<double> d(queries.size());
    internal::parallel_for_blocks(queries.size(), [&](std::size_t first, std::size_t last) {
      for(std::size_t i = first; i < last; ++i)
        d[i] = std::sqrt(CGAL::to_double(tree.squared_distance(queries[i])));
    }, 256);
    return d;
  };
  // one direction: random samples of (points, triangles) and its vertices, distances to `tree`; the sum runs in
  // sample order, so the figures do not depend on the threads
  auto one_side = [&](const std::vector<Point>& points, const std::vector<std::array<std::size_t, 3> >& triangles,
                      const Tree& tree, double& max_d, double& mean_d, std::size_t& n_samples) {
    const std::vector<double> sample_d =
      distances(area_uniform_samples(points, triangles, number_of_samples, seed), tree);
    double sum = 0, mx = 0;
    for(const double d : sample_d)
    {
      sum += d;
      mx = (std::max)(mx, d);
    }
    mean_d = sample_d.empty() ? 0. : sum / double(sample_d.size());
    std::vector<char> seen(points.size(), 0);
    std::vector<Point> vertices;
    for(const std::array<std::size_t, 3>& t : triangles)
      for(std::size_t v : t)
        if(!seen[v])
        {
          seen[v] = 1;
          vertices.push_back(points[v]);
        }
    for(const double d : distances(vertices, tree))
      mx = (std::max)(mx, d);
    max_d = mx;
    n_samples = sample_d.size() + vertices.size();
  };

  auto make_triangles = [](const std::vector<Point>& points, const std::vector<std::array<std::size_t, 3> >& tris) {
    std::vector<Triangle> result;
    result.reserve(tris.size());
    for(const std::array<std::size_t, 3>& t : tris)
      if(!K().is_degenerate_3_object()(Triangle(points[t[0]], points[t[1]], points[t[2]])))
        result.push_back(Triangle(points[t[0]], points[t[1]], points[t[2]]));
    return result;
  };
  const std::vector<Triangle> mesh_tris = make_triangles(mesh_points, mesh_triangles);
  const std::vector<Triangle> input_tris = make_triangles(input_points, input_triangles);
  if(mesh_tris.empty() || input_tris.empty())
    return h;
  Tree mesh_tree(mesh_tris.begin(), mesh_tris.end());
  mesh_tree.accelerate_distance_queries();
  Tree input_tree(input_tris.begin(), input_tris.end());
  input_tree.accelerate_distance_queries();

  one_side(mesh_points, mesh_triangles, input_tree, h.mesh_to_input_max, h.mesh_to_input_mean, h.mesh_samples);
  one_side(input_points, input_triangles, mesh_tree, h.input_to_mesh_max, h.input_to_mesh_mean, h.input_samples);
  h.mesh_to_input_max /= h.input_bbox_diagonal;
  h.mesh_to_input_mean /= h.input_bbox_diagonal;
  h.input_to_mesh_max /= h.input_bbox_diagonal;
  h.input_to_mesh_mean /= h.input_bbox_diagonal;
  return h;
}

template <class TriangleMesh>
struct Triangle_mesh_kernel
{
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel type;
};

template <class K, class TriangleMesh>
void triangle_mesh_to_soup(const TriangleMesh& tm, std::vector<typename K::Point_3>& points,
                           std::vector<std::array<std::size_t, 3> >& triangles)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  const auto vpm = get(CGAL::vertex_point, tm);
  boost::unordered_map<vertex_descriptor, std::size_t> id;
  for(vertex_descriptor v : vertices(tm))
  {
    id.emplace(v, points.size());
    const auto& p = get(vpm, v);
    points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  for(face_descriptor f : faces(tm))
  {
    std::array<std::size_t, 3> t;
    int i = 0;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, tm), tm))
    {
      if(i < 3)
        t[std::size_t(i)] = id[v];
      ++i;
    }
    if(i == 3)
      triangles.push_back(t);
  }
}

} // namespace internal
/// \endcond

// ---------------------------------------------------------------------------------------------
// Tetrahedron soup
// ---------------------------------------------------------------------------------------------

/// \ingroup PkgBCCMesh3Ref
/// computes the dihedral angles, boundary triangle angles and radius ratios of the tetrahedra of `soup`
/// whose subdomain index is not 0 (see `Quality_statistics` for which elements count as boundary).
///
/// Geometry is evaluated in `double`; a flat or inverted tetrahedron counts with angles and radius ratio 0.
/// \pre `internal::is_valid_tetrahedron_soup(soup)` (`<CGAL/BCC_mesh_3/internal/validation.h>`). If
/// the faces of `soup` cannot be matched (a triangle shared by three tetrahedra, bad indices...), the
/// boundary figures stay empty.
template <class Point_3>
Quality_statistics quality_statistics(const Tetrahedron_soup<Point_3>& soup)
{
  const std::vector<internal::Face_id> boundary = internal::soup_boundary_faces(soup, false);
  std::vector<char> on_boundary(soup.points.size(), 0);
  internal::Quality_accumulator acc;
  for(internal::Face_id f : boundary)
  {
    const std::array<Soup_index, 4>& T = soup.tetrahedra[f / 4];
    const int k = int(f % 4);
    for(int i = 0; i < 3; ++i)
      on_boundary[T[internal::face_vertex(k, i)]] = 1;
    acc.add_triangle(internal::to_coord3(soup.points[T[internal::face_vertex(k, 0)]]),
                     internal::to_coord3(soup.points[T[internal::face_vertex(k, 1)]]),
                     internal::to_coord3(soup.points[T[internal::face_vertex(k, 2)]]));
  }
  for(std::size_t t = 0; t < soup.tetrahedra.size() && t < soup.subdomain_indices.size(); ++t)
  {
    if(soup.subdomain_indices[t] == 0)
      continue;
    const std::array<Soup_index, 4>& T = soup.tetrahedra[t];
    bool valid = true, is_boundary = false;
    for(std::size_t v : T)
    {
      valid = valid && v < soup.points.size();
      is_boundary = is_boundary || (valid && on_boundary[v]);
    }
    if(!valid)
      continue;
    acc.add_tetrahedron(internal::to_coord3(soup.points[T[0]]), internal::to_coord3(soup.points[T[1]]),
                        internal::to_coord3(soup.points[T[2]]), internal::to_coord3(soup.points[T[3]]), is_boundary);
  }
  return acc.result();
}

/// \ingroup PkgBCCMesh3Ref
/// returns the dihedral-angle statistics of the tetrahedra of `soup` whose subdomain index is not 0.
/// Cheaper than `quality_statistics()`: no boundary is extracted.
template <class Point_3>
Dihedral_statistics dihedral_statistics(const Tetrahedron_soup<Point_3>& soup)
{
  internal::Angle_accumulator acc;
  for(std::size_t t = 0; t < soup.tetrahedra.size() && t < soup.subdomain_indices.size(); ++t)
  {
    const std::array<Soup_index, 4>& T = soup.tetrahedra[t];
    if(soup.subdomain_indices[t] == 0 || (std::max)((std::max)(T[0], T[1]), (std::max)(T[2], T[3])) >= soup.points.size())
      continue;
    acc.add_element();
    for(double a : internal::dihedral_angles_deg(internal::to_coord3(soup.points[T[0]]), internal::to_coord3(soup.points[T[1]]),
                                                 internal::to_coord3(soup.points[T[2]]), internal::to_coord3(soup.points[T[3]])))
      acc.add(a);
  }
  return acc.result();
}

/// \ingroup PkgBCCMesh3Ref
/// returns the total signed volume (in `double`) of the tetrahedra of `soup` with subdomain index `index`.
template <class Point_3>
double volume(const Tetrahedron_soup<Point_3>& soup, const int index)
{
  double v = 0;
  for(std::size_t t = 0; t < soup.tetrahedra.size() && t < soup.subdomain_indices.size(); ++t)
  {
    const std::array<Soup_index, 4>& T = soup.tetrahedra[t];
    if(soup.subdomain_indices[t] != index || (std::max)((std::max)(T[0], T[1]), (std::max)(T[2], T[3])) >= soup.points.size())
      continue;
    v += internal::signed_volume(internal::to_coord3(soup.points[T[0]]), internal::to_coord3(soup.points[T[1]]),
                                 internal::to_coord3(soup.points[T[2]]), internal::to_coord3(soup.points[T[3]]));
  }
  return v;
}

/// \ingroup PkgBCCMesh3Ref
/// approximates the two-sided Hausdorff distance between the surface of the mesh `soup` and the
/// triangle mesh `input` (see `Hausdorff_distances`).
///
/// The mesh surface is the set of triangles between two tetrahedra with different subdomain indices, the
/// hull of the lattice box left out: the facets between index 1 and 0 for an interior mesh, between 2 and
/// 0 for an exterior mesh, between 1 and 2 when both are meshed. Each surface is sampled with
/// `number_of_samples` points uniformly at random with respect to area (a `CGAL::Random` seeded with
/// `seed`: the same surfaces give the same figures) plus its vertices, and each sample point is measured
/// against the other surface with an `AABB_tree`. This is what `approximate_Hausdorff_distance()` does
/// for one direction, run for both directions and also averaged. Slow compared to
/// `quality_statistics()`: 0.5-2 s for 10^5 samples per side against a 5k-face input and the
/// 25k-triangle surface of a 1M-tetrahedron mesh (one thread), where `quality_statistics()` takes 0.3 s.
///
/// \tparam TriangleMesh a model of `FaceListGraph` with an internal `vertex_point` property map whose
/// value type is a point of a \cgal Kernel, for example `Surface_mesh<K::Point_3>`.
/// \returns all zeros if either surface is empty.
template <class Point_3, class TriangleMesh>
Hausdorff_distances hausdorff_distances(const Tetrahedron_soup<Point_3>& soup, const TriangleMesh& input,
                                        const std::size_t number_of_samples = 100000,
                                        const unsigned int seed = 0)
{
  typedef typename internal::Triangle_mesh_kernel<TriangleMesh>::type K;
  std::vector<typename K::Point_3> input_points;
  std::vector<std::array<std::size_t, 3> > input_triangles;
  internal::triangle_mesh_to_soup<K>(input, input_points, input_triangles);
  return hausdorff_distances(soup, input_points, input_triangles, number_of_samples, seed);
}

/// \ingroup PkgBCCMesh3Ref
/// same as above, for an input given as a triangle soup: `input_triangles` index `input_points`, whose type
/// is a point of a \cgal Kernel.
template <class Point_3, class InputPoint>
Hausdorff_distances hausdorff_distances(const Tetrahedron_soup<Point_3>& soup, const std::vector<InputPoint>& input_points,
                                        const std::vector<std::array<std::size_t, 3> >& input_triangles,
                                        const std::size_t number_of_samples = 100000, const unsigned int seed = 0)
{
  typedef typename CGAL::Kernel_traits<InputPoint>::Kernel K;
  std::vector<typename K::Point_3> mesh_points;
  std::vector<std::array<std::size_t, 3> > mesh_triangles;
  mesh_points.reserve(soup.points.size());
  for(const Point_3& p : soup.points)
    mesh_points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  for(internal::Face_id f : internal::soup_boundary_faces(soup, true))
  {
    const std::array<Soup_index, 4>& T = soup.tetrahedra[f / 4];
    const int k = int(f % 4);
    mesh_triangles.push_back({T[internal::face_vertex(k, 0)], T[internal::face_vertex(k, 1)], T[internal::face_vertex(k, 2)]});
  }
  return internal::hausdorff_from_triangles<K>(mesh_points, mesh_triangles, input_points, input_triangles,
                                               number_of_samples, seed);
}

/// \ingroup PkgBCCMesh3Ref
/// Every figure the command-line report, the benchmarks and the tests give for a mesh against its input:
/// `quality_report()` computes them all, so that they all measure the same way.
struct Quality_report
{
  Quality_statistics quality;     ///< dihedral angles (all and boundary tetrahedra), boundary triangle angles, radius ratios
  double volume = 0;              ///< total volume of the tetrahedra with a nonzero subdomain index
  double input_volume = 0;        ///< volume enclosed by the input triangles (divergence theorem; 0 if not closed and oriented)
  Hausdorff_distances hausdorff;  ///< two-sided distances between the mesh surface and the input, relative to its bounding-box diagonal

  /// returns |`volume` - `input_volume`| / `input_volume` (0 if `input_volume` is 0).
  double relative_volume_error() const
  {
    return input_volume > 0 ? std::abs(volume - input_volume) / input_volume : 0.;
  }
};

/// \ingroup PkgBCCMesh3Ref
/// computes a `Quality_report` of `soup` against the input triangle soup (`input_triangles` index
/// `input_points`): `quality_statistics()`, the volumes and `hausdorff_distances()` with
/// `number_of_samples` and `seed`. For an exterior mesh (`Domain::OUTSIDE`) the volume compared with the
/// input is not meaningful.
template <class Point_3, class InputPoint>
Quality_report quality_report(const Tetrahedron_soup<Point_3>& soup, const std::vector<InputPoint>& input_points,
                              const std::vector<std::array<std::size_t, 3> >& input_triangles,
                              const std::size_t number_of_samples = 100000, const unsigned int seed = 0)
{
  Quality_report r;
  r.quality = quality_statistics(soup);
  for(const int index : {inside_subdomain_index, outside_subdomain_index})
    r.volume += volume(soup, index);
  const internal::Coord3 origin{0, 0, 0};
  for(const std::array<std::size_t, 3>& t : input_triangles)
    r.input_volume += internal::signed_volume(origin, internal::to_coord3(input_points[t[0]]),
                                              internal::to_coord3(input_points[t[1]]),
                                              internal::to_coord3(input_points[t[2]]));
  r.input_volume = (std::max)(0., r.input_volume);
  r.hausdorff = hausdorff_distances(soup, input_points, input_triangles, number_of_samples, seed);
  return r;
}

/// \ingroup PkgBCCMesh3Ref
/// same as above for an input triangle mesh (see `hausdorff_distances()` for the requirements on `TriangleMesh`).
template <class Point_3, class TriangleMesh>
Quality_report quality_report(const Tetrahedron_soup<Point_3>& soup, const TriangleMesh& input,
                              const std::size_t number_of_samples = 100000, const unsigned int seed = 0)
{
  typedef typename internal::Triangle_mesh_kernel<TriangleMesh>::type K;
  std::vector<typename K::Point_3> input_points;
  std::vector<std::array<std::size_t, 3> > input_triangles;
  internal::triangle_mesh_to_soup<K>(input, input_points, input_triangles);
  return quality_report(soup, input_points, input_triangles, number_of_samples, seed);
}

// ---------------------------------------------------------------------------------------------
// Mesh_complex_3_in_triangulation_3
// ---------------------------------------------------------------------------------------------

/// \ingroup PkgBCCMesh3Ref
/// computes the same figures as `quality_statistics(const Tetrahedron_soup<Point_3>&)` for the cells
/// in the complex of `c3t3`; boundary facets are the facets in the complex.
template <class Tr, class CornerIndex, class CurveIndex>
Quality_statistics quality_statistics(const Mesh_complex_3_in_triangulation_3<Tr, CornerIndex, CurveIndex>& c3t3)
{
  typedef typename Tr::Vertex_handle Vertex_handle;
  const Tr& tr = c3t3.triangulation();
  typename Tr::Geom_traits::Construct_point_3 cp = tr.geom_traits().construct_point_3_object();
  auto coord = [&](const Vertex_handle v) { return internal::to_coord3(cp(tr.point(v))); };

  internal::Quality_accumulator acc;
  boost::unordered_set<Vertex_handle> on_boundary;
  for(auto fit = c3t3.facets_in_complex_begin(); fit != c3t3.facets_in_complex_end(); ++fit)
  {
    const Vertex_handle a = fit->first->vertex((fit->second + 1) & 3), b = fit->first->vertex((fit->second + 2) & 3),
                        c = fit->first->vertex((fit->second + 3) & 3);
    on_boundary.insert(a);
    on_boundary.insert(b);
    on_boundary.insert(c);
    acc.add_triangle(coord(a), coord(b), coord(c));
  }
  for(auto cit = c3t3.cells_in_complex_begin(); cit != c3t3.cells_in_complex_end(); ++cit)
  {
    bool is_boundary = false;
    for(int i = 0; i < 4; ++i)
      is_boundary = is_boundary || on_boundary.count(cit->vertex(i)) != 0;
    acc.add_tetrahedron(coord(cit->vertex(0)), coord(cit->vertex(1)), coord(cit->vertex(2)), coord(cit->vertex(3)),
                        is_boundary);
  }
  return acc.result();
}

/// \ingroup PkgBCCMesh3Ref
/// returns the dihedral-angle statistics of the cells in the complex of `c3t3`.
template <class Tr, class CornerIndex, class CurveIndex>
Dihedral_statistics dihedral_statistics(const Mesh_complex_3_in_triangulation_3<Tr, CornerIndex, CurveIndex>& c3t3)
{
  const Tr& tr = c3t3.triangulation();
  typename Tr::Geom_traits::Construct_point_3 cp = tr.geom_traits().construct_point_3_object();
  internal::Angle_accumulator acc;
  for(auto cit = c3t3.cells_in_complex_begin(); cit != c3t3.cells_in_complex_end(); ++cit)
  {
    acc.add_element();
    for(double a : internal::dihedral_angles_deg(
          internal::to_coord3(cp(tr.point(cit, 0))), internal::to_coord3(cp(tr.point(cit, 1))),
          internal::to_coord3(cp(tr.point(cit, 2))), internal::to_coord3(cp(tr.point(cit, 3)))))
      acc.add(a);
  }
  return acc.result();
}

/// \ingroup PkgBCCMesh3Ref
/// returns the total signed volume (in `double`) of the finite cells of `c3t3` with subdomain index `index`
/// (`index` may be the default `Subdomain_index()`, for the finite cells not in the complex).
template <class Tr, class CornerIndex, class CurveIndex>
double volume(const Mesh_complex_3_in_triangulation_3<Tr, CornerIndex, CurveIndex>& c3t3,
              const typename Tr::Cell::Subdomain_index& index)
{
  const Tr& tr = c3t3.triangulation();
  typename Tr::Geom_traits::Construct_point_3 cp = tr.geom_traits().construct_point_3_object();
  double v = 0;
  for(typename Tr::Cell_handle c : tr.finite_cell_handles())
    if(c->subdomain_index() == index)
      v += internal::signed_volume(internal::to_coord3(cp(tr.point(c, 0))), internal::to_coord3(cp(tr.point(c, 1))),
                                   internal::to_coord3(cp(tr.point(c, 2))), internal::to_coord3(cp(tr.point(c, 3))));
  return v;
}

/// \ingroup PkgBCCMesh3Ref
/// approximates the two-sided Hausdorff distance between the surface of `c3t3` and the triangle mesh
/// `input`, as `hausdorff_distances(const Tetrahedron_soup<Point_3>&, const TriangleMesh&, std::size_t, unsigned int)`
/// does. The surface of `c3t3` is the set of its facets in the complex whose two cells are finite.
template <class Tr, class CornerIndex, class CurveIndex, class TriangleMesh>
Hausdorff_distances hausdorff_distances(const Mesh_complex_3_in_triangulation_3<Tr, CornerIndex, CurveIndex>& c3t3,
                                        const TriangleMesh& input, const std::size_t number_of_samples = 100000,
                                        const unsigned int seed = 0)
{
  typedef typename internal::Triangle_mesh_kernel<TriangleMesh>::type K;
  typedef typename Tr::Vertex_handle Vertex_handle;
  const Tr& tr = c3t3.triangulation();
  typename Tr::Geom_traits::Construct_point_3 cp = tr.geom_traits().construct_point_3_object();
  std::vector<typename K::Point_3> mesh_points, input_points;
  std::vector<std::array<std::size_t, 3> > mesh_triangles, input_triangles;
  boost::unordered_map<Vertex_handle, std::size_t> id;
  auto index_of = [&](const Vertex_handle v) {
    auto r = id.emplace(v, mesh_points.size());
    if(r.second)
    {
      const auto& p = cp(tr.point(v));
      mesh_points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    }
    return r.first->second;
  };
  for(auto fit = c3t3.facets_in_complex_begin(); fit != c3t3.facets_in_complex_end(); ++fit)
  {
    const auto mirror = tr.mirror_facet(*fit);
    if(tr.is_infinite(fit->first) || tr.is_infinite(mirror.first))
      continue;
    const int i = fit->second;
    mesh_triangles.push_back({index_of(fit->first->vertex((i + 1) & 3)), index_of(fit->first->vertex((i + 2) & 3)),
                              index_of(fit->first->vertex((i + 3) & 3))});
  }
  internal::triangle_mesh_to_soup<K>(input, input_points, input_triangles);
  return internal::hausdorff_from_triangles<K>(mesh_points, mesh_triangles, input_points, input_triangles,
                                               number_of_samples, seed);
}

} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_MESH_QUALITY_H
