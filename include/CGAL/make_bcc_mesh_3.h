// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_MAKE_BCC_MESH_3_H
#define CGAL_MAKE_BCC_MESH_3_H

#include <CGAL/BCC_mesh_3/Default_c3t3.h>
#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/named_parameters.h>
#include <CGAL/BCC_mesh_3/internal/BCC_mesher_3.h>
#include <CGAL/BCC_mesh_3/internal/build_c3t3.h>
#include <CGAL/BCC_mesh_3/internal/certified_bounds.h>
#include <CGAL/BCC_mesh_3/internal/local_frame.h>
#include <CGAL/BCC_mesh_3/internal/oracles/Triangle_mesh_oracle.h>
#include <CGAL/BCC_mesh_3/internal/polygon_soup_is_mesh.h>
#include <CGAL/BCC_mesh_3/internal/smooth_boundary.h>
#include <CGAL/BCC_mesh_3/internal/oracles/Winding_number_oracle.h>

#include <CGAL/Default.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_mesh_to_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

template <class T>
struct Is_named_parameters : std::false_type {};
template <class T, class Tag, class Base>
struct Is_named_parameters<Named_function_parameters<T, Tag, Base> > : std::true_type {};

template <class NamedParameters>
Mesher_settings mesher_settings(const NamedParameters& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Mesher_settings s;
  s.lambda = choose_parameter(get_parameter(np, internal_np::lambda), s.lambda);
  s.max_depth = choose_parameter(get_parameter(np, internal_np::max_depth), s.max_depth);
  s.min_depth = choose_parameter(get_parameter(np, internal_np::min_depth), s.min_depth);
  s.flatness = choose_parameter(get_parameter(np, internal_np::flatness), s.flatness);
  s.uniform_surface = choose_parameter(get_parameter(np, internal_np::uniform_surface), s.uniform_surface);
  s.face_size_rule = choose_parameter(get_parameter(np, internal_np::face_size_rule), s.face_size_rule);
  s.sizing_field = choose_parameter(get_parameter(np, internal_np::sizing_field), s.sizing_field);
  s.grading = choose_parameter(get_parameter(np, internal_np::grading), s.grading);
  s.angle_bound_deg = choose_parameter(get_parameter(np, internal_np::angle_bound), s.angle_bound_deg);
  s.domain = choose_parameter(get_parameter(np, internal_np::domain), s.domain);
  s.smoothing = choose_parameter(get_parameter(np, internal_np::smoothing), s.smoothing);
  s.smoothing_iterations = choose_parameter(get_parameter(np, internal_np::smoothing_iterations), s.smoothing_iterations);
  s.threads = choose_parameter(get_parameter(np, internal_np::threads), s.threads);
  if(s.smoothing_iterations < 0)
    throw std::invalid_argument("smoothing_iterations must not be negative");
  return s;
}

// The faces of a triangle mesh as coordinate triples, what the octree refines on.
template <class TriangleMesh, class VertexPointMap>
std::vector<std::array<Coord3, 3> > surface_triangles(const TriangleMesh& tm, VertexPointMap vpm)
{
  std::vector<std::array<Coord3, 3> > triangles;
  triangles.reserve(std::size_t(num_faces(tm)));
  for(const auto f : faces(tm))
  {
    std::array<Coord3, 3> t;
    int i = 0;
    for(const auto v : vertices_around_face(halfedge(f, tm), tm))
    {
      const auto& p = get(vpm, v);
      t[std::size_t(i++)] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    }
    triangles.push_back(t);
  }
  return triangles;
}

// Runs the mesher with `oracle` and fills `stats`; `oracle_s` is the time the oracle took to build. The oracle is
// destroyed once the lattice is decomposed: the smoothing sees the input as its triangles only, which it takes over.
template <class Oracle, class Point_3>
void run_mesher(std::optional<Oracle>& oracle, const Bbox_3& bbox, std::vector<std::array<Coord3, 3> > triangles,
                const Mesher_settings& settings, double oracle_s, Statistics* stats, Tetrahedron_soup<Point_3>& soup)
{
  const std::size_t input_faces = triangles.size();
  Statistics mesher_stats;
  {
    // the lattice, its signs and cut points die here, before the smoothing, which then reuses their memory
    BCC_mesher_3<Oracle> mesher(*oracle, settings);
    mesher(bbox, triangles, soup);
    mesher_stats = mesher.statistics();
  }
  oracle.reset();
  Real_timer smoothing_timer;
  std::size_t moves = 0;
  smoothing_timer.start();
  if(settings.smoothing)
    moves = smooth_boundary(soup, std::move(triangles), settings.smoothing_iterations,
                            certified_min_dihedral_deg(settings));
  smoothing_timer.stop();
  if(stats)
  {
    *stats = mesher_stats;
    stats->input_faces = input_faces;
    stats->timings_s.insert(stats->timings_s.begin(), {"oracle", oracle_s});
    if(settings.smoothing)
      stats->timings_s.emplace_back("smooth", smoothing_timer.time());
    stats->smoothing_moves = moves;
    stats->certified_min_dihedral_deg = certified_min_dihedral_deg(settings);
  }
}

// Meshes the solid of an oriented polygon soup's generalized winding number (see
// Winding_number_oracle.h); rejects a soup that encloses no volume.
template <class InputPoint, class Point_3>
void mesh_by_winding_number(const std::vector<InputPoint>& points, const std::vector<std::vector<std::size_t> >& polygons,
                            const Mesher_settings& settings, Statistics* stats, Tetrahedron_soup<Point_3>& soup)
{
  Real_timer timer;
  timer.start();
  std::vector<Coord3> coords;
  coords.reserve(points.size());
  for(const InputPoint& p : points)
    coords.push_back(to_coord3(p));
  std::optional<Winding_number_oracle> oracle;
  oracle.emplace(coords, prepare_winding_number_soup(coords, polygons));
  timer.stop();
  Bbox_3 bbox;
  std::vector<std::array<Coord3, 3> > triangles;
  for(const Soup_triangle& t : oracle->triangles())
  {
    triangles.push_back({coords[t[0]], coords[t[1]], coords[t[2]]});
    for(const Coord3& c : triangles.back())
      bbox += Bbox_3(c[0], c[1], c[2], c[0], c[1], c[2]);
  }
  run_mesher(oracle, bbox, std::move(triangles), settings, timer.time(), stats, soup);
  const int inside_index = settings.domain == Domain::OUTSIDE ? 0 : inside_subdomain_index;
  if(std::find(soup.subdomain_indices.begin(), soup.subdomain_indices.end(), inside_index) ==
     soup.subdomain_indices.end())
    throw std::invalid_argument("the input surface encloses no volume (no lattice node has a winding number "
                                "above 1/2: a flat or open patch?)");
  if(stats)
    stats->winding_number = true;
}

// Runs the pipeline on a triangle mesh (faces that are not triangles are triangulated first);
// throws std::invalid_argument on input it cannot mesh. With Inside_test::AUTOMATIC, a mesh that is
// closed and free of self-intersections takes the exact Side_of_triangle_mesh path, any other the
// winding number's.
template <class TriangleMesh, class VertexPointMap, class GeomTraits, class Point_3>
void mesh_triangle_mesh(const TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt,
                        const Mesher_settings& settings, Inside_test inside_test, Statistics* stats,
                        Tetrahedron_soup<Point_3>& soup)
{
  if(faces(tm).first == faces(tm).second)
    throw std::invalid_argument("the input surface has no faces");
  const auto np = parameters::vertex_point_map(vpm).geom_traits(gt);
  const auto mesh_faces_by_winding_number = [&]() {
    std::vector<typename GeomTraits::Point_3> points;
    std::vector<std::vector<std::size_t> > polygons;
    Polygon_mesh_processing::polygon_mesh_to_polygon_soup(tm, points, polygons, np);
    mesh_by_winding_number(points, polygons, settings, stats, soup);
  };
  if(!CGAL::is_triangle_mesh(tm))
  {
    Surface_mesh<typename GeomTraits::Point_3> triangulated;
    copy_face_graph(tm, triangulated, parameters::vertex_point_map(vpm));
    // triangulate_faces gives up on some degenerate or self-intersecting polygons; only the winding
    // number, which fans them, can take those
    if(Polygon_mesh_processing::triangulate_faces(triangulated, parameters::geom_traits(gt)))
      mesh_triangle_mesh(triangulated, triangulated.points(), gt, settings, inside_test, stats, soup);
    else if(inside_test == Inside_test::EXACT_SIDE_OF_TRIANGLE_MESH)
      throw std::invalid_argument("a face of the input surface cannot be triangulated (a degenerate or "
                                  "self-intersecting polygon)");
    else
      mesh_faces_by_winding_number();
    return;
  }
  Real_timer timer;
  timer.start();
  if(inside_test == Inside_test::WINDING_NUMBER || (inside_test == Inside_test::AUTOMATIC && !CGAL::is_closed(tm)))
  {
    mesh_faces_by_winding_number();
    return;
  }
  if(!CGAL::is_closed(tm))
    throw std::invalid_argument("the input surface is not closed (it has border edges)");

  using Oracle = Triangle_mesh_oracle<TriangleMesh, GeomTraits, VertexPointMap>;
  std::optional<Oracle> oracle;
  bool self_intersects = false;
  const auto check = [&]() { self_intersects = Polygon_mesh_processing::does_self_intersect(tm, np); };
  const auto build_oracle = [&]() { oracle.emplace(tm, vpm, gt); };
  // The exact test needs a surface free of self-intersections. Checking it and building the oracle's tree are
  // independent (bunny00: 0.10 and 0.045 s), so with a second thread the tree is built beside the check, and
  // thrown away for a surface that self-intersects.
  if(inside_test == Inside_test::AUTOMATIC && available_threads() > 1)
    parallel_invoke(check, build_oracle);
  else if(inside_test == Inside_test::AUTOMATIC)
    check();
  if(self_intersects)
  {
    mesh_faces_by_winding_number();
    return;
  }
  if(!oracle)
    build_oracle();
  timer.stop();
  run_mesher(oracle, Polygon_mesh_processing::bbox(tm, np), surface_triangles(tm, vpm), settings, timer.time(), stats,
             soup);
}

template <class NamedParameters>
Statistics* statistics_of(const NamedParameters& np)
{
  return parameters::choose_parameter<Statistics*>(parameters::get_parameter(np, internal_np::statistics));
}

template <class NamedParameters>
Inside_test inside_test_of(const NamedParameters& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::inside_test), Inside_test::AUTOMATIC);
}

template <class NamedParameters>
Mesher_settings mesher_settings(const NamedParameters& np, const Local_frame& frame)
{
  Mesher_settings s = mesher_settings(np);
  s.sizing_field = frame.to_local(s.sizing_field);
  return s;
}

// The mesh is made in the input's local frame (local_frame.h); a mesh that the frame moves is copied.
template <class TriangleMesh, class NamedParameters, class Point_3>
void mesh_triangle_mesh(const TriangleMesh& tm, const NamedParameters& np, Tetrahedron_soup<Point_3>& soup)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  const auto vpm =
    choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  const Local_frame frame(vertices(tm), [&vpm](const auto v) { return get(vpm, v); });
  if(!frame.moves())
  {
    mesh_triangle_mesh(tm, vpm, gt, mesher_settings(np), inside_test_of(np), statistics_of(np), soup);
    return;
  }
  Surface_mesh<typename GT::Point_3> local;
  copy_face_graph(tm, local, parameters::vertex_point_map(vpm));
  for(const auto v : vertices(local))
    local.point(v) = frame.to_local(local.point(v));
  mesh_triangle_mesh(local, local.points(), gt, mesher_settings(np, frame), inside_test_of(np), statistics_of(np),
                     soup);
  frame.to_input(soup);
}

// A polygon soup is repaired (where that changes something) and oriented with CGAL's soup functions; if it then
// is a polygon mesh it goes the way of a mesh (mesh_triangle_mesh), otherwise (non-manifold, not orientable) the
// winding number's, unless Inside_test::EXACT_SIDE_OF_TRIANGLE_MESH is forced. A soup that is a polygon mesh
// once repaired is consistently oriented already: orienting it would change nothing and cost as much as
// the check. The mesh is made in the repaired soup's local frame (local_frame.h).
template <class PointRange, class PolygonRange, class NamedParameters, class Point_3>
void mesh_polygon_soup(const PointRange& points, const PolygonRange& polygons, const NamedParameters& np,
                       Tetrahedron_soup<Point_3>& soup)
{
  using Input_point = typename std::iterator_traits<typename PointRange::const_iterator>::value_type;
  std::vector<Input_point> pts(points.begin(), points.end());
  std::vector<std::vector<std::size_t> > polys;
  polys.reserve(polygons.size());
  for(const auto& p : polygons)
    polys.emplace_back(p.begin(), p.end());
  bool repaired;
  const bool repaired_is_mesh = repair_polygon_soup_into_polygon_mesh(pts, polys, repaired);
  if(polys.empty())
    throw std::invalid_argument("the input surface has no valid faces");
  const Local_frame frame(pts, [](const Input_point& p) -> const Input_point& { return p; });
  for(Input_point& p : pts)
    p = frame.to_local(p);
  const Mesher_settings settings = mesher_settings(np, frame);
  if(!repaired_is_mesh &&
     (!Polygon_mesh_processing::orient_polygon_soup(pts, polys) || !is_polygon_soup_a_polygon_mesh(polys)))
  {
    if(inside_test_of(np) == Inside_test::EXACT_SIDE_OF_TRIANGLE_MESH)
      throw std::invalid_argument("the input surface is not a closed, orientable 2-manifold");
    mesh_by_winding_number(pts, polys, settings, statistics_of(np), soup);
  }
  else
  {
    using Mesh = Surface_mesh<Input_point>;
    using GT = typename GetGeomTraits<Mesh, NamedParameters>::type;
    Mesh sm;
    Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, sm);
    // the mesh holds them now: freed, their pages serve the pipeline (bunny00: 75k small vectors, 7 MB)
    std::vector<Input_point>().swap(pts);
    std::vector<std::vector<std::size_t> >().swap(polys);
    const GT gt = parameters::choose_parameter<GT>(parameters::get_parameter(np, internal_np::geom_traits));
    mesh_triangle_mesh(sm, sm.points(), gt, settings, inside_test_of(np), statistics_of(np), soup);
  }
  frame.to_input(soup);
}

// The C3T3 of the mesher's soup, built on as many threads as the mesher was given (`threads`).
template <class C3T3, class Point_3, class NamedParameters>
C3T3 soup_to_c3t3(const Tetrahedron_soup<Point_3>& soup, const NamedParameters& np)
{
  Real_timer timer;
  timer.start();
  C3T3 c3t3;
  bool built = false;
  // the mesher's tetrahedra fill the lattice box, a ball: the TDS self-check is left to the tests
  with_threads(mesher_settings(np).threads, [&]() { built = build_c3t3(soup, c3t3, false); });
  if(!built)
    throw std::runtime_error("BCC_mesh_3: the tetrahedra do not form a valid triangulation (please report)");
  if(Statistics* stats = statistics_of(np))
    stats->timings_s.emplace_back("c3t3", timer.time());
  return c3t3;
}

} // namespace internal

/// \ingroup PkgBCCMesh3Ref
/// \brief meshes the volume bounded by `tm` with tetrahedra and returns them as arrays.
///
/// Same as `CGAL::make_bcc_mesh_3()`, without building a C3T3: the fastest path when only the
/// tetrahedra (or a file) are needed.
/// \tparam TriangleMesh model of `FaceListGraph`; closed.
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters", see `make_bcc_mesh_3()`.
/// \throws std::invalid_argument when the input has no faces, is not closed, has no extent,
/// or an option is out of range.
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
auto make_tetrahedron_soup(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
  -> Tetrahedron_soup<typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3>
{
  Tetrahedron_soup<typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Point_3> soup;
  internal::with_threads(internal::mesher_settings(np).threads,
                         [&]() { internal::mesh_triangle_mesh(tm, np, soup); });
  return soup;
}

/// \ingroup PkgBCCMesh3Ref
/// \brief meshes the volume bounded by a polygon soup with tetrahedra and returns them as arrays.
/// \tparam PointRange a model of `Range` of points
/// \tparam PolygonRange a model of `Range` of ranges of indices into `points`
/// \throws std::invalid_argument when the soup does not bound a volume (see `make_bcc_mesh_3()`).
template <class PointRange, class PolygonRange, class NamedParameters = parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<!internal::Is_named_parameters<PolygonRange>::value, int> = 0
#endif
          >
auto make_tetrahedron_soup(const PointRange& points, const PolygonRange& polygons,
                           const NamedParameters& np = parameters::default_values())
  -> Tetrahedron_soup<typename std::iterator_traits<typename PointRange::const_iterator>::value_type>
{
  Tetrahedron_soup<typename std::iterator_traits<typename PointRange::const_iterator>::value_type> soup;
  internal::with_threads(internal::mesher_settings(np).threads,
                         [&]() { internal::mesh_polygon_soup(points, polygons, np, soup); });
  return soup;
}

} // namespace BCC_mesh_3

/// \ingroup PkgBCCMesh3Ref
/// \brief generates a tetrahedral mesh of guaranteed quality of the volume bounded by `tm`
/// (Wang and Yu's feature-sensitive BCC method).
///
/// The triangulation of the result fills the lattice box: the cells inside the surface are in the
/// complex with subdomain index 1 (`BCC_mesh_3::inside_subdomain_index`), the cells between the
/// surface and the box have subdomain index 0, or 2 (`BCC_mesh_3::outside_subdomain_index`, in the
/// complex) when `domain` asks for the exterior. Facets between different subdomain indices are in
/// the complex. Every cell is positively oriented and its smallest dihedral angle is at least the
/// bound that `bcc_angle_bound --certify` proves for the settings (reported in `statistics`).
/// Do not pass the result to `refine_mesh_3()`, the perturber or the exuder: the triangulation is
/// not a regular (weighted Delaunay) triangulation.
///
/// \tparam C3T3 a `Mesh_complex_3_in_triangulation_3`; default `BCC_mesh_3::Default_c3t3<K>`,
///         with `K` the kernel of the input points.
/// \tparam TriangleMesh model of `FaceListGraph`. It must be closed; faces that are not triangles
///         are triangulated first.
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
///
/// \param tm the input surface
/// \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{lambda}
///     \cgalParamDescription{snap threshold: a cut point closer than `lambda` times its edge's length to
///       a lattice node snaps to it (the node's sign becomes 0)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.2}
///     \cgalParamExtra{must lie in (0, 0.5); compared exactly as the double it is. Larger values give
///       larger angle bounds and a bumpier boundary.}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_depth}
///     \cgalParamDescription{depth of the lattice: 2^`max_depth` cells along the longest side of the
///       bounding cube (which has one cell of margin around the input)}
///     \cgalParamType{`int`}
///     \cgalParamDefault{6}
///     \cgalParamExtra{must lie in [2, 10]}
///   \cgalParamNEnd
///   \cgalParamNBegin{min_depth}
///     \cgalParamDescription{coarsest octree level allowed for a cell that meets the surface}
///     \cgalParamType{`int`}
///     \cgalParamDefault{2}
///     \cgalParamExtra{must lie in [0, `max_depth`]}
///   \cgalParamNEnd
///   \cgalParamNBegin{flatness}
///     \cgalParamDescription{an octree cell meeting the surface is split while the largest difference of the
///       normals of the input faces in it (paper eq. 1) exceeds this}
///     \cgalParamType{`double`}
///     \cgalParamDefault{0.1}
///     \cgalParamExtra{must be finite and >= 0; 0 refines every surface cell to `max_depth`}
///   \cgalParamNEnd
///   \cgalParamNBegin{uniform_surface}
///     \cgalParamDescription{if `true`, every octree leaf meeting the surface is at `max_depth` (the paper's
///       uniform boundary mode); the interior still coarsens}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_size_rule}
///     \cgalParamDescription{whether the size of the input's triangles steers the octree: `NONE` leaves the
///       flatness test alone; `STOP_AT_FACE_SIZE` (the paper's rule) lets it split a surface cell only while an
///       input triangle lies wholly inside it; `SPLIT_LONG_FACES` also splits a cell while an input triangle in
///       it is longer than its side}
///     \cgalParamType{`CGAL::BCC_mesh_3::Face_size_rule`}
///     \cgalParamDefault{`Face_size_rule::NONE`}
///   \cgalParamNEnd
///   \cgalParamNBegin{sizing_field}
///     \cgalParamDescription{largest cell side wanted at a point (input units): any octree cell whose side exceeds
///       the field at its centre is split, down to `max_depth`, near the surface or not}
///     \cgalParamType{`CGAL::BCC_mesh_3::Sizing_field`, any callable `double(const CGAL::Epick::Point_3&)`}
///     \cgalParamDefault{none}
///     \cgalParamExtra{must return positive finite sizes (else `std::invalid_argument`); ignored when
///       `grading` is `false`; called concurrently when `threads` is not 1}
///   \cgalParamNEnd
///   \cgalParamNBegin{grading}
///     \cgalParamDescription{if `false`, the uniform BCC lattice of depth `max_depth` is used, with no octree}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{angle_bound}
///     \cgalParamDescription{smallest dihedral angle (degrees) enforced on every output tetrahedron by the
///       extra snap (doc/BCC_mesh_3/certificate.md); 0 turns the extra snap off}
///     \cgalParamType{`double`}
///     \cgalParamDefault{5.72 on the graded lattice, 10 with `uniform_surface` or without grading}
///     \cgalParamExtra{must lie in [0, 40]; larger bounds snap more nodes, farther from the surface}
///   \cgalParamNEnd
///   \cgalParamNBegin{inside_test}
///     \cgalParamDescription{how lattice nodes are classified: exactly by `CGAL::Side_of_triangle_mesh`, or by
///       the generalized winding number}
///     \cgalParamType{`CGAL::BCC_mesh_3::Inside_test`}
///     \cgalParamDefault{`CGAL::BCC_mesh_3::Inside_test::AUTOMATIC`: exact for closed surfaces free of
///       self-intersections, the winding number otherwise}
///   \cgalParamNEnd
///   \cgalParamNBegin{threads}
///     \cgalParamDescription{number of threads of the parallel stages (the input's check for a polygon mesh,
///       octree, signs, cut points, stencils, smoothing, most of the C3T3's construction)}
///     \cgalParamType{`int`}
///     \cgalParamDefault{1}
///     \cgalParamExtra{0 uses every hardware thread; without TBB (`CGAL_LINKED_WITH_TBB`) one thread runs.
///       The output is the same whatever the number.}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing}
///     \cgalParamDescription{whether the domain boundary is smoothed and projected toward the input after the
///       stencils; every vertex move keeps the smallest dihedral angle around the vertex from decreasing and at
///       or above the certified bound}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_iterations}
///     \cgalParamDescription{number of boundary smoothing iterations}
///     \cgalParamType{`int`}
///     \cgalParamDefault{3}
///     \cgalParamExtra{must not be negative}
///   \cgalParamNEnd
///   \cgalParamNBegin{domain}
///     \cgalParamDescription{which side of the surface is meshed: `Domain::INSIDE`, `Domain::OUTSIDE`
///       (between the surface and the box, as the paper's Fig. 30) or `Domain::BOTH`}
///     \cgalParamType{`CGAL::BCC_mesh_3::Domain`}
///     \cgalParamDefault{`Domain::INSIDE`}
///   \cgalParamNEnd
///   \cgalParamNBegin{statistics}
///     \cgalParamDescription{where to write sizes, per-stage times and the certified angle bound}
///     \cgalParamType{`CGAL::BCC_mesh_3::Statistics*`}
///     \cgalParamDefault{`nullptr`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a class model of `BCCMeshTraits_3`}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument when the input has no faces, is not closed, has no extent, or an
///         option is out of range; the message names the problem.
template <class C3T3 = Default, class TriangleMesh,
          class NamedParameters = parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
C3T3
#else
typename Default::Get<C3T3, BCC_mesh_3::Default_c3t3<typename Kernel_traits<
  typename boost::property_traits<typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type>::value_type>::Kernel> >::type
#endif
make_bcc_mesh_3(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  using K = typename Kernel_traits<typename boost::property_traits<
    typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type>::value_type>::Kernel;
  using Result = typename Default::Get<C3T3, BCC_mesh_3::Default_c3t3<K> >::type;
  const auto soup = BCC_mesh_3::make_tetrahedron_soup(tm, np);
  return BCC_mesh_3::internal::soup_to_c3t3<Result>(soup, np);
}

/// \ingroup PkgBCCMesh3Ref
/// \brief same as above for a polygon soup (points and polygons of indices into `points`). The soup
/// is repaired and oriented with \cgal's polygon soup functions and must then form a closed
/// 2-manifold.
template <class C3T3 = Default, class PointRange, class PolygonRange,
          class NamedParameters = parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<!BCC_mesh_3::internal::Is_named_parameters<PolygonRange>::value, int> = 0
#endif
          >
#ifdef DOXYGEN_RUNNING
C3T3
#else
typename Default::Get<C3T3, BCC_mesh_3::Default_c3t3<typename Kernel_traits<
  typename std::iterator_traits<typename PointRange::const_iterator>::value_type>::Kernel> >::type
#endif
make_bcc_mesh_3(const PointRange& points, const PolygonRange& polygons,
                const NamedParameters& np = parameters::default_values())
{
  using K = typename Kernel_traits<typename std::iterator_traits<typename PointRange::const_iterator>::value_type>::Kernel;
  using Result = typename Default::Get<C3T3, BCC_mesh_3::Default_c3t3<K> >::type;
  const auto soup = BCC_mesh_3::make_tetrahedron_soup(points, polygons, np);
  return BCC_mesh_3::internal::soup_to_c3t3<Result>(soup, np);
}

} // namespace CGAL

#endif // CGAL_MAKE_BCC_MESH_3_H
