// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
//
// $URL$
// $Id$
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_NAMED_PARAMETERS_H
#define CGAL_BCC_MESH_3_NAMED_PARAMETERS_H

// No <CGAL/license/BCC_mesh_3.h>: the package has none (style anchors, habit 1).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>

#include <functional>

/*
  How the options chain
  ---------------------
  CGAL 5.5.1 generates the members of `CGAL::Named_function_parameters<T, Tag, Base>` (one per
  option of CGAL, `vertex_point_map()`, `geom_traits()`, ...) by including
  <CGAL/STL_Extension/internal/parameters_interface.h> inside the struct. It has no extension hook,
  so `CGAL::parameters::vertex_point_map(vpm).lambda(0.2)` cannot compile.

  Instead of deriving a struct of our own from it (which makes some CGAL functions, e.g.
  `PMP::area(tm, np)`, pick the wrong overload, because an argument of a derived type matches
  `area(FaceRange, TriangleMesh, np = default)` better than `area(TriangleMesh, const NFP&)`), the
  option objects of this package ARE `CGAL::Named_function_parameters` specializations: every link
  of the chain has as its `Base` a `CGAL::BCC_mesh_3::internal_np::Chain<Previous>`, and we
  partially specialize `CGAL::Named_function_parameters<T, Tag, Chain<Previous>>` with all of CGAL's
  members (re-including CGAL's interface header, which has no include guard) plus ours, each
  returning the next `Chain` link. Hence
    - options chain in any order, CGAL's and ours mixed, as long as the chain starts with one of
      ours, with `CGAL::BCC_mesh_3::parameters::default_values()`, or with one of CGAL's options
      taken from `CGAL::BCC_mesh_3::parameters` (e.g. `CGAL::BCC_mesh_3::parameters::vertex_point_map`);
      `CGAL::BCC_mesh_3::parameters::extend(np)` turns an existing CGAL option object into one;
    - CGAL's `get_parameter`, `get_parameter_reference`, `choose_parameter`, `is_default_parameter`
      and `Lookup_named_param_def` read them unchanged: `Chain<P>::base` is `P::base`, so CGAL's
      recursion over `Base::base` walks the whole chain and ends at CGAL's own `default_values()`;
    - the objects can be passed to CGAL functions taking named parameters as they are;
      `internal::to_cgal_np()` still rebuilds the plain CGAL chain for any code that wants it.
  The partial specialization is legal and ODR-safe: it only matches types that name `Chain`, which
  is declared in this header right before it, so no translation unit can use such a type without
  having seen the specialization.

  This leans on two internals of CGAL 5.5.1 (checked against that version): the layout of
  `internal_np::Named_params_impl` / `Get_param` (recursion over `Base::base`) and the contents of
  the interface header (only `CGAL_add_named_parameter(X, Y, Z)` lines). Later CGAL versions add
  other macros to that list (`CGAL_add_named_parameter_with_compatibility`, `..._cref_only`, ...):
  an upgrade fails to compile here rather than silently misbehaving, and needs this file ported.
*/

namespace CGAL {
namespace BCC_mesh_3 {

/// \ingroup PkgBCCMesh3Ref
/// How the mesher decides on which side of the input surface a lattice node lies
/// (named parameter `inside_test`).
enum class Inside_test
{
  AUTOMATIC,                   ///< the mesher chooses from the input (see `make_bcc_mesh_3()`)
  EXACT_SIDE_OF_TRIANGLE_MESH, ///< `CGAL::Side_of_triangle_mesh`: exact, needs a closed triangle mesh
  WINDING_NUMBER               ///< generalized winding number: tolerates holes and self-intersections
};

/// \ingroup PkgBCCMesh3Ref
/// Whether the size of the input's triangles steers the octree beside the flatness test (named parameter
/// `face_size_rule`; paper, section 3.1: "triangle size of the input mesh and the flatness of the surface").
enum class Face_size_rule
{
  NONE,              ///< the flatness test alone: creases go to `max_depth`, flat parts stay coarse
  STOP_AT_FACE_SIZE, ///< the paper's rule: the flatness test splits a cell only while some input triangle lies
                     ///< wholly inside it, so the surface cells stop at the input's triangle size, creases too
  SPLIT_LONG_FACES   ///< a cell is also split while an input triangle in it is longer than the cell side:
                     ///< every surface cell finer than the input's triangles goes to `max_depth`
};

/// \ingroup PkgBCCMesh3Ref
/// A user sizing field (named parameter `sizing_field`): the largest octree cell side wanted at a point, in the
/// input's units. An octree cell, near the surface or not, is split while its side exceeds the field at its
/// centre, down to `max_depth`.
using Sizing_field = std::function<double(const CGAL::Epick::Point_3&)>;

namespace internal_np {

// CGAL's tags (`internal_np::vertex_point`, `internal_np::geom_traits`, ...) are reachable from
// here too, so that code inside namespace CGAL::BCC_mesh_3 can write `internal_np::X` for both
// kinds of option.
using namespace ::CGAL::internal_np;

// one enum type per option, with a single value (CGAL's scheme): `lambda_t` / `lambda`, ...
#define CGAL_BCC_MESH_3_add_named_parameter(X, Y, Z, V) \
  enum X { Y };
#include <CGAL/BCC_mesh_3/internal/parameters_interface.h>
#undef CGAL_BCC_MESH_3_add_named_parameter

// A link of an option chain of this package: the `Base` of every such
// `CGAL::Named_function_parameters`. It is the previous option object and forwards its `base`, which
// is what CGAL's `Get_param` / `get_parameter_impl` recurse on.
template <class Previous>
struct Chain
  : Previous
{
  typedef typename Previous::base base;

  Chain() {}
  explicit Chain(const Previous& p) : Previous(p) {}
};

// Every chain ends at CGAL's empty option object.
typedef ::CGAL::parameters::Default_named_parameters Chain_root;

template <class T, class Tag, class Previous>
using Chained = ::CGAL::Named_function_parameters<T, Tag, Chain<Previous> >;

} // namespace internal_np
} // namespace BCC_mesh_3

#ifndef DOXYGEN_RUNNING

// All option objects of this package: CGAL's type, with CGAL's members and ours.
template <typename T, typename Tag, typename Previous>
struct Named_function_parameters<T, Tag, BCC_mesh_3::internal_np::Chain<Previous> >
  : internal_np::Named_params_impl<T, Tag, BCC_mesh_3::internal_np::Chain<Previous> >
{
  typedef BCC_mesh_3::internal_np::Chain<Previous> Link;
  typedef internal_np::Named_params_impl<T, Tag, Link> base;
  typedef Named_function_parameters<T, Tag, Link> self;

  Named_function_parameters() : base(T(), Link()) {}
  Named_function_parameters(const T& value, const Link& b) : base(value, b) {}

  // CGAL's options, returning the next link of our chain
#define CGAL_add_named_parameter(X, Y, Z)                                                   \
  template <typename K>                                                                    \
  Named_function_parameters<K, internal_np::X, BCC_mesh_3::internal_np::Chain<self> >      \
  Z(const K& k) const                                                                      \
  {                                                                                        \
    typedef Named_function_parameters<K, internal_np::X,                                   \
                                      BCC_mesh_3::internal_np::Chain<self> > Params;       \
    return Params(k, BCC_mesh_3::internal_np::Chain<self>(*this));                         \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

  // ours, with their fixed value type
#define CGAL_BCC_MESH_3_add_named_parameter(X, Y, Z, V)                                     \
  Named_function_parameters<V, BCC_mesh_3::internal_np::X,                                 \
                            BCC_mesh_3::internal_np::Chain<self> >                         \
  Z(V value) const                                                                         \
  {                                                                                        \
    typedef Named_function_parameters<V, BCC_mesh_3::internal_np::X,                       \
                                      BCC_mesh_3::internal_np::Chain<self> > Params;       \
    return Params(value, BCC_mesh_3::internal_np::Chain<self>(*this));                     \
  }
#include <CGAL/BCC_mesh_3/internal/parameters_interface.h>
#undef CGAL_BCC_MESH_3_add_named_parameter
};

#endif // DOXYGEN_RUNNING

namespace BCC_mesh_3 {
namespace parameters {

// Readers, so that `parameters::get_parameter(np, internal_np::lambda)` and friends also work
// from inside namespace CGAL::BCC_mesh_3 (where `parameters` names this namespace).
using ::CGAL::parameters::get_parameter;
using ::CGAL::parameters::get_parameter_reference;
using ::CGAL::parameters::choose_parameter;
using ::CGAL::parameters::is_default_parameter;

#ifdef DOXYGEN_RUNNING

/// \ingroup PkgBCCMesh3Ref
/// The type of `default_values()`.
typedef unspecified_type Default_named_parameters;

/// \ingroup PkgBCCMesh3Ref
/// \brief returns an empty option object from which options of \cgal and of this package chain in
/// any order, e.g. `CGAL::BCC_mesh_3::parameters::default_values().vertex_point_map(vpm).lambda(0.25)`.
/// Unlike `CGAL::parameters::default_values()`, whose result has only \cgal's members.
Default_named_parameters default_values();

/// \ingroup PkgBCCMesh3Ref
/// \brief returns a copy of the \cgal named-parameter object `np` to which the options of this
/// package can be chained, e.g. `extend(CGAL::parameters::vertex_point_map(vpm)).lambda(0.25)`.
/// An option object of this package is returned unchanged.
template <class NamedParameters>
unspecified_type extend(const NamedParameters& np);

/// \ingroup PkgBCCMesh3Ref
/// \brief sets the snap threshold \f$\lambda\f$: a lattice node takes the surface's side (its sign
/// becomes zero) when the surface cuts one of its edges at relative position below \f$\lambda\f$
/// from it.
/// Type `double`, default `0.2`, valid range \f$(0, 0.5)\f$. The nearest double to the value
/// given is what the mesher compares with.
unspecified_type lambda(double value);

/// \ingroup PkgBCCMesh3Ref
/// \brief sets the depth of the octree and of the lattice: the longest side of the bounding cube is
/// cut into \f$2^{\mathrm{max\_depth}}\f$ lattice cells.
/// Type `int`, default `6`.
unspecified_type max_depth(int value);

/// \ingroup PkgBCCMesh3Ref
/// \brief sets the coarsest octree level allowed for a leaf that touches the surface.
/// Type `int`, default `2`; in \f$[0, \mathrm{max\_depth}]\f$.
unspecified_type min_depth(int value);

/// \ingroup PkgBCCMesh3Ref
/// \brief sets the threshold on the difference of the surface normals inside an octree cell above
/// which the cell is split (equation 1 of the paper).
/// Type `double`, default `0.1`.
unspecified_type flatness(double value);

/// \ingroup PkgBCCMesh3Ref
/// \brief if `true`, every octree leaf that touches the surface is at `max_depth`.
/// Type `bool`, default `false`.
unspecified_type uniform_surface(bool value);

/// \ingroup PkgBCCMesh3Ref
/// \brief selects whether the size of the input's triangles steers the octree beside the flatness test.
/// Type `CGAL::BCC_mesh_3::Face_size_rule`, default `CGAL::BCC_mesh_3::Face_size_rule::NONE`.
unspecified_type face_size_rule(CGAL::BCC_mesh_3::Face_size_rule value);

/// \ingroup PkgBCCMesh3Ref
/// \brief sets a sizing field: an octree cell is split while its side exceeds the field's value at its
/// centre, down to `max_depth`, whether it meets the surface or not.
/// Type `CGAL::BCC_mesh_3::Sizing_field` (any callable `double(const CGAL::Epick::Point_3&)`), default none.
/// The field must return positive finite sizes, and may be called concurrently when `threads` is not 1. Needs the
/// graded lattice (`grading(true)`).
unspecified_type sizing_field(CGAL::BCC_mesh_3::Sizing_field value);

/// \ingroup PkgBCCMesh3Ref
/// \brief if `false`, the lattice is uniform at `max_depth` everywhere (no grading away from the
/// surface).
/// Type `bool`, default `true`.
unspecified_type grading(bool value);

/// \ingroup PkgBCCMesh3Ref
/// \brief sets the angle bound (degrees) that every output tetrahedron's dihedral angles exceed: a cut
/// lattice tetrahedron whose pieces would not all exceed it gets extra snaps (its node nearest to a cut
/// point is moved onto the surface) until they do. Larger bounds cost surface fidelity.
/// Type `double`, default `5.72` for the graded lattice (the paper's adaptive-surface promise of
/// 5.71 degrees) and `10` with `uniform_surface(true)` or `grading(false)` (its uniform-boundary
/// promise); valid range \f$[0, 40]\f$, where `0` turns the extra snap off (the stencils alone: best
/// fidelity, with a proved bound only on the uniform lattice, see `Statistics::certified_min_dihedral_deg`).
unspecified_type angle_bound(double value);

/// \ingroup PkgBCCMesh3Ref
/// \brief selects which side of the surface is meshed.
/// Type `CGAL::BCC_mesh_3::Domain`, default `CGAL::BCC_mesh_3::Domain::INSIDE`.
unspecified_type domain(CGAL::BCC_mesh_3::Domain value);

/// \ingroup PkgBCCMesh3Ref
/// \brief if `true`, the vertices on the domain boundary are smoothed and projected toward the input
/// after the stencils are applied; a move is kept only if the smallest dihedral angle around the vertex
/// does not decrease and stays at or above the certified bound (doc/BCC_mesh_3/smoothing.md).
/// Type `bool`, default `true`.
unspecified_type smoothing(bool value);

/// \ingroup PkgBCCMesh3Ref
/// \brief sets the number of boundary smoothing iterations (0 is the same as `smoothing(false)`).
/// Type `int`, default `3`; must not be negative.
unspecified_type smoothing_iterations(int value);

/// \ingroup PkgBCCMesh3Ref
/// \brief sets the number of threads of the parallel stages (octree, lattice, signs, cut points, snap, stencils,
/// smoothing, the C3T3's face matching; the self-intersection check of `Inside_test::AUTOMATIC` runs beside the
/// oracle's construction); 0 uses every hardware thread. Needs TBB (`CGAL_LINKED_WITH_TBB`); without it one thread runs. The output is the
/// same, bit for bit, whatever the number. Type `int`, default `1`; must not be negative.
unspecified_type threads(int value);

/// \ingroup PkgBCCMesh3Ref
/// \brief sets where the mesher writes what it did (sizes, per-stage times, certified angle bound).
/// Type `CGAL::BCC_mesh_3::Statistics*`, default `nullptr` (nothing is written). The object
/// pointed to must outlive the call of the mesher.
unspecified_type statistics(CGAL::BCC_mesh_3::Statistics* value);

/// \ingroup PkgBCCMesh3Ref
/// \brief selects how the side of the surface on which a lattice node lies is decided.
/// Type `CGAL::BCC_mesh_3::Inside_test`, default `CGAL::BCC_mesh_3::Inside_test::AUTOMATIC`.
unspecified_type inside_test(CGAL::BCC_mesh_3::Inside_test value);

#else // DOXYGEN_RUNNING

typedef internal_np::Chained<bool, ::CGAL::internal_np::all_default_t, internal_np::Chain_root>
  Default_named_parameters;

inline Default_named_parameters default_values()
{
  return Default_named_parameters(bool(),
                                  internal_np::Chain<internal_np::Chain_root>(
                                    ::CGAL::parameters::default_values()));
}

// already one of ours: unchanged
template <typename T, typename Tag, typename Previous>
internal_np::Chained<T, Tag, Previous>
extend(const internal_np::Chained<T, Tag, Previous>& np)
{
  return np;
}

// a plain CGAL option object: becomes the end of one of our chains
template <typename T, typename Tag, typename Base>
internal_np::Chained<bool, ::CGAL::internal_np::all_default_t,
                     ::CGAL::Named_function_parameters<T, Tag, Base> >
extend(const ::CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  typedef ::CGAL::Named_function_parameters<T, Tag, Base> Previous;
  typedef internal_np::Chained<bool, ::CGAL::internal_np::all_default_t, Previous> Params;
  return Params(bool(), internal_np::Chain<Previous>(np));
}

// CGAL's options as free functions starting one of our chains
#define CGAL_add_named_parameter(X, Y, Z)                                                   \
  template <typename K>                                                                    \
  internal_np::Chained<K, ::CGAL::internal_np::X, internal_np::Chain_root>                 \
  Z(const K& k)                                                                            \
  {                                                                                        \
    typedef internal_np::Chained<K, ::CGAL::internal_np::X, internal_np::Chain_root> Params;\
    return Params(k, internal_np::Chain<internal_np::Chain_root>(                          \
                       ::CGAL::parameters::default_values()));                             \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

// ours
#define CGAL_BCC_MESH_3_add_named_parameter(X, Y, Z, V)                                     \
  inline internal_np::Chained<V, internal_np::X, internal_np::Chain_root>                  \
  Z(V value)                                                                               \
  {                                                                                        \
    typedef internal_np::Chained<V, internal_np::X, internal_np::Chain_root> Params;       \
    return Params(value, internal_np::Chain<internal_np::Chain_root>(                      \
                           ::CGAL::parameters::default_values()));                         \
  }
#include <CGAL/BCC_mesh_3/internal/parameters_interface.h>
#undef CGAL_BCC_MESH_3_add_named_parameter

#endif // DOXYGEN_RUNNING

} // namespace parameters

namespace internal {

// `To_cgal_np<NP>::type` is the plain CGAL option chain holding the same options as `NP` (an
// option object of this package or of CGAL); `To_cgal_np<NP>::convert(np)` builds it. The empty
// `all_default` links that `default_values()` and `extend()` insert are dropped, so that
// `to_cgal_np(parameters::default_values())` is `CGAL::parameters::default_values()`.
template <class NP>
struct To_cgal_np;

// a plain CGAL option object: itself
template <typename T, typename Tag, typename Base>
struct To_cgal_np< ::CGAL::Named_function_parameters<T, Tag, Base> >
{
  typedef ::CGAL::Named_function_parameters<T, Tag, Base> type;
  static const type& convert(const type& np) { return np; }
};

// a link of our chain: the same option on top of the converted rest
template <typename T, typename Tag, typename Previous>
struct To_cgal_np< internal_np::Chained<T, Tag, Previous> >
{
  typedef To_cgal_np<Previous> Rest;
  typedef ::CGAL::Named_function_parameters<T, Tag, typename Rest::type> type;

  static type convert(const internal_np::Chained<T, Tag, Previous>& np)
  {
    // `np.v` is a `std::reference_wrapper<const T>` when `T` is not copyable: it converts to `const T&`
    return type(np.v, Rest::convert(static_cast<const Previous&>(np)));
  }
};

// an empty link of our chain: dropped
template <typename T, typename Previous>
struct To_cgal_np< internal_np::Chained<T, ::CGAL::internal_np::all_default_t, Previous> >
{
  typedef To_cgal_np<Previous> Rest;
  typedef typename Rest::type type;

  static type convert(const internal_np::Chained<T, ::CGAL::internal_np::all_default_t, Previous>& np)
  {
    return Rest::convert(static_cast<const Previous&>(np));
  }
};

// Returns the plain CGAL option chain holding the same options as `np` (see `To_cgal_np`), for
// code that must see exactly CGAL's types. Options of this package stay in it; CGAL's functions
// ignore them.
template <typename T, typename Tag, typename Base>
typename To_cgal_np< ::CGAL::Named_function_parameters<T, Tag, Base> >::type
to_cgal_np(const ::CGAL::Named_function_parameters<T, Tag, Base>& np)
{
  return To_cgal_np< ::CGAL::Named_function_parameters<T, Tag, Base> >::convert(np);
}

} // namespace internal
} // namespace BCC_mesh_3

namespace parameters {

#ifndef DOXYGEN_RUNNING
// The options of this package are also reachable as `CGAL::parameters::lambda(...)`, ...: the same
// functions (using-declarations), so that using-directives for both namespaces do not make them
// ambiguous.
#define CGAL_BCC_MESH_3_add_named_parameter(X, Y, Z, V) \
  using ::CGAL::BCC_mesh_3::parameters::Z;
#include <CGAL/BCC_mesh_3/internal/parameters_interface.h>
#undef CGAL_BCC_MESH_3_add_named_parameter
#endif

} // namespace parameters
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_NAMED_PARAMETERS_H
