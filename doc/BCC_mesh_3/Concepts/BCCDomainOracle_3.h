/*!
\ingroup PkgBCCMesh3Concepts
\cgalConcept

The concept `BCCDomainOracle_3` is the only way the BCC mesher looks at its input, in the spirit of
`MeshDomain_3`: it answers on which side of the surface a point lies and where a lattice edge crosses it.
A closed triangle mesh, a polygon soup (through a winding number), an implicit function or a labelled image can
each be a model without any change to the lattice, the snapping or the stencils.

Both answers feed exact decisions: the sign decides the lattice topology, and the crossing parameter is compared
with `lambda` and with other crossings. A model therefore returns the sign of the point exactly as given (double
coordinates), and describes a crossing by a plane through three double points, so that the mesher can decide every
comparison exactly (see `CGAL::BCC_mesh_3::internal::Crossing_parameter`: the position on the edge from `p` to `q`
is `|orient(plane, p)| / (|orient(plane, p)| + |orient(plane, q)|)`).

With the named parameter `threads` other than 1, `sign()`, `crossing()` and `crossings()` are called from several
threads at once: a model must allow concurrent calls of these const functions (build caches before the first query),
and each answer must depend on its arguments only, so that the mesh does not depend on the number of threads.

\cgalHasModel `CGAL::BCC_mesh_3::internal::Triangle_mesh_oracle` (closed triangle meshes, exact)
\cgalHasModel `CGAL::BCC_mesh_3::internal::Winding_number_oracle` (any triangle soup: generalized winding number)
*/
class BCCDomainOracle_3
{
public:
  /// Three double coordinates.
  typedef std::array<double, 3> Coord3;

  /// returns `CGAL::POSITIVE` if `p` is inside the domain, `CGAL::NEGATIVE` if it is outside and
  /// `CGAL::ZERO` if it lies on the boundary surface.
  CGAL::Sign sign(const Coord3& p) const;

  /// returns the crossing of the segment from `p` to `q` with the boundary surface.
  /// If the surface crosses the segment several times, the crossing nearest to `p` is returned.
  /// \pre `sign(p) == CGAL::POSITIVE` and `sign(q) == CGAL::NEGATIVE`.
  CGAL::BCC_mesh_3::internal::Crossing_parameter crossing(const Coord3& p, const Coord3& q) const;

  /// resizes `out` to `segments.size()` and writes in `out[i]` what `crossing(segments[i][0], segments[i][1])`
  /// returns. The mesher asks for its cut points this way, a block of lattice edges at a time, ordered by node so
  /// that nearby edges follow each other: a model may share work among them (the triangle mesh model asks its AABB
  /// tree once for a run of nearby edges instead of once per edge), but each answer must be the same as alone.
  /// \pre `sign(segments[i][0]) == CGAL::POSITIVE` and `sign(segments[i][1]) == CGAL::NEGATIVE` for every `i`.
  void crossings(const std::vector<std::array<Coord3, 2> >& segments,
                 std::vector<CGAL::BCC_mesh_3::internal::Crossing_parameter>& out) const;
};
