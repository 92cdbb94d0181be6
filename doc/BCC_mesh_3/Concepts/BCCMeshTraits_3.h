/*!
\ingroup PkgBCCMesh3Concepts
\cgalConcept

The concept `BCCMeshTraits_3` lists what `CGAL::make_bcc_mesh_3()` uses of its geometric traits (the named
parameter `geom_traits`). The traits serve the domain oracle of a triangle mesh: the AABB tree over the input
faces, the exact inside test (`CGAL::Side_of_triangle_mesh`) and the exact orientation tests that select the
triangles a lattice edge crosses. The lattice, the cut positions and the stencils work on double coordinates with
their own filtered exact predicates, so the coordinates of `Point_3` must convert exactly to `double`.

\cgalRefines `AABBGeomTraits`

\cgalHasModel `CGAL::Exact_predicates_inexact_constructions_kernel` (the default for Epick input points)
*/
class BCCMeshTraits_3
{
public:
  /// \name Types
  /// @{

  /// The number type, convertible exactly to `double` by `CGAL::to_double()`.
  typedef unspecified_type FT;
  /// The point type; `x()`, `y()`, `z()` return `FT`.
  typedef unspecified_type Point_3;
  /// Segments, for the AABB tree's intersection queries along lattice edges.
  typedef unspecified_type Segment_3;
  /// Triangles of the input.
  typedef unspecified_type Triangle_3;
  /// Rays, used by `CGAL::Side_of_triangle_mesh`.
  typedef unspecified_type Ray_3;

  /// Predicate object: `CGAL::Orientation operator()(Point_3 p, Point_3 q, Point_3 r, Point_3 s)`, the
  /// orientation of `s` with respect to the plane `pqr`, decided exactly.
  typedef unspecified_type Orientation_3;

  /// Predicate object: `bool operator()(Segment_3, Triangle_3)` and `bool operator()(Ray_3, Triangle_3)`,
  /// decided exactly.
  typedef unspecified_type Do_intersect_3;

  /// Construction object building a `Point_3` from three `FT`.
  typedef unspecified_type Construct_point_3;

  /// @}

  /// \name Operations
  /// @{
  Orientation_3 orientation_3_object() const;
  Do_intersect_3 do_intersect_3_object() const;
  Construct_point_3 construct_point_3_object() const;
  /// @}
};
