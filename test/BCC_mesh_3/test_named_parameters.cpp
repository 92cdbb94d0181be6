// Tests of the named-parameter mechanism of BCC_mesh_3 (<CGAL/BCC_mesh_3/named_parameters.h>):
// round trips of every option, defaults, chaining in any order with CGAL's own options, conversion
// back to CGAL's plain type and use with a CGAL function (PMP::area), and chains started from
// CGAL::BCC_mesh_3::parameters::default_values().

#include <CGAL/BCC_mesh_3/named_parameters.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <type_traits>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Property_map<Mesh::Vertex_index, Point_3> Point_map;

namespace np_ = CGAL::BCC_mesh_3::internal_np;
using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::BCC_mesh_3::Domain;
using CGAL::BCC_mesh_3::Inside_test;
using CGAL::BCC_mesh_3::Statistics;

template <class NP, class Tag>
constexpr bool is_default(const NP&, Tag)
{
  return CGAL::parameters::is_default_parameter<NP, Tag>::value;
}

// The mesher reads every option like this; the defaults are the documented ones.
struct Read_options
{
  double lambda;
  int max_depth;
  int min_depth;
  double flatness;
  bool uniform_surface;
  bool grading;
  Domain domain;
  bool smoothing;
  int threads;
  Statistics* statistics;
  Inside_test inside_test;
  int iterations;

  template <class NP>
  explicit Read_options(const NP& np)
    : lambda(choose_parameter(get_parameter(np, np_::lambda), 0.2))
    , max_depth(choose_parameter(get_parameter(np, np_::max_depth), 6))
    , min_depth(choose_parameter(get_parameter(np, np_::min_depth), 2))
    , flatness(choose_parameter(get_parameter(np, np_::flatness), 0.1))
    , uniform_surface(choose_parameter(get_parameter(np, np_::uniform_surface), false))
    , grading(choose_parameter(get_parameter(np, np_::grading), true))
    , domain(choose_parameter(get_parameter(np, np_::domain), Domain::INSIDE))
    , smoothing(choose_parameter(get_parameter(np, np_::smoothing), true))
    , threads(choose_parameter(get_parameter(np, np_::threads), 1))
    , statistics(choose_parameter<Statistics*>(get_parameter(np, np_::statistics)))
    , inside_test(choose_parameter(get_parameter(np, np_::inside_test), Inside_test::AUTOMATIC))
    , iterations(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 3))
  {}
};

void expect_all_defaults(const Read_options& o)
{
  EXPECT_EQ(o.lambda, 0.2);
  EXPECT_EQ(o.max_depth, 6);
  EXPECT_EQ(o.min_depth, 2);
  EXPECT_EQ(o.flatness, 0.1);
  EXPECT_FALSE(o.uniform_surface);
  EXPECT_TRUE(o.grading);
  EXPECT_EQ(o.domain, Domain::INSIDE);
  EXPECT_TRUE(o.smoothing);
  EXPECT_EQ(o.threads, 1);
  EXPECT_EQ(o.statistics, nullptr);
  EXPECT_EQ(o.inside_test, Inside_test::AUTOMATIC);
  EXPECT_EQ(o.iterations, 3);
}

// A unit right triangle; "v:twice" holds the same points scaled by 2, so an area of 2 (not 0.5)
// proves that a vertex_point_map given as a named parameter reached the CGAL function.
struct Triangle_fixture
{
  Mesh mesh;
  Point_map twice;

  Triangle_fixture()
  {
    const Mesh::Vertex_index a = mesh.add_vertex(Point_3(0, 0, 0));
    const Mesh::Vertex_index b = mesh.add_vertex(Point_3(1, 0, 0));
    const Mesh::Vertex_index c = mesh.add_vertex(Point_3(0, 1, 0));
    mesh.add_face(a, b, c);
    twice = mesh.add_property_map<Mesh::Vertex_index, Point_3>("v:twice", Point_3(0, 0, 0)).first;
    for(Mesh::Vertex_index v : mesh.vertices())
    {
      const Point_3& p = mesh.point(v);
      put(twice, v, Point_3(2 * p.x(), 2 * p.y(), 2 * p.z()));
    }
  }
};

struct Non_copyable
{
  int value = 7;
  Non_copyable() = default;
  Non_copyable(const Non_copyable&) = delete;
  Non_copyable& operator=(const Non_copyable&) = delete;
};

} // namespace

// Code inside the package's namespace writes `parameters::` and `internal_np::` unqualified; both
// must reach our options and CGAL's.
namespace CGAL {
namespace BCC_mesh_3 {
namespace test_named_parameters {

template <class NP>
double read_lambda(const NP& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::lambda), 0.2);
}

template <class NP>
bool has_vertex_point_map(const NP&)
{
  return !parameters::is_default_parameter<NP, internal_np::vertex_point_t>::value;
}

template <class NP>
int read_iterations(const NP& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::number_of_iterations), 3);
}

} // namespace test_named_parameters
} // namespace BCC_mesh_3
} // namespace CGAL

// (1) every option round-trips, as a free function of both namespaces and as a member
TEST(BCCNamedParameters, EachOptionRoundTrips)
{
  Statistics stats;

  EXPECT_EQ(choose_parameter(get_parameter(CGAL::parameters::lambda(0.25), np_::lambda), 0.2), 0.25);
  EXPECT_EQ(choose_parameter(get_parameter(CGAL::parameters::max_depth(7), np_::max_depth), 6), 7);
  EXPECT_EQ(choose_parameter(get_parameter(CGAL::parameters::min_depth(3), np_::min_depth), 2), 3);
  EXPECT_EQ(choose_parameter(get_parameter(CGAL::parameters::flatness(0.05), np_::flatness), 0.1), 0.05);
  EXPECT_TRUE(choose_parameter(get_parameter(CGAL::parameters::uniform_surface(true), np_::uniform_surface), false));
  EXPECT_FALSE(choose_parameter(get_parameter(CGAL::parameters::grading(false), np_::grading), true));
  EXPECT_EQ(choose_parameter(get_parameter(CGAL::parameters::face_size_rule(CGAL::BCC_mesh_3::Face_size_rule::SPLIT_LONG_FACES),
                                           np_::face_size_rule),
                             CGAL::BCC_mesh_3::Face_size_rule::NONE),
            CGAL::BCC_mesh_3::Face_size_rule::SPLIT_LONG_FACES);
  // a lambda is stored as the Sizing_field it converts to
  const CGAL::BCC_mesh_3::Sizing_field field = choose_parameter(
    get_parameter(CGAL::parameters::sizing_field([](const CGAL::Epick::Point_3& p) { return p.x() + 2; }),
                  np_::sizing_field),
    CGAL::BCC_mesh_3::Sizing_field());
  ASSERT_TRUE(bool(field));
  EXPECT_EQ(field(CGAL::Epick::Point_3(1, 0, 0)), 3.);
  EXPECT_EQ(choose_parameter(get_parameter(CGAL::parameters::domain(Domain::BOTH), np_::domain), Domain::INSIDE),
            Domain::BOTH);
  EXPECT_FALSE(choose_parameter(get_parameter(CGAL::parameters::smoothing(false), np_::smoothing), true));
  EXPECT_EQ(choose_parameter(get_parameter(CGAL::parameters::threads(4), np_::threads), 1), 4);
  EXPECT_EQ(choose_parameter<Statistics*>(get_parameter(CGAL::parameters::statistics(&stats), np_::statistics)),
            &stats);
  EXPECT_EQ(choose_parameter(get_parameter(CGAL::parameters::inside_test(Inside_test::WINDING_NUMBER),
                                           np_::inside_test),
                             Inside_test::AUTOMATIC),
            Inside_test::WINDING_NUMBER);

  // the same functions in CGAL::BCC_mesh_3::parameters
  namespace bp = CGAL::BCC_mesh_3::parameters;
  const Read_options o(bp::lambda(0.3).max_depth(8).min_depth(4).flatness(0.2).uniform_surface(true)
                         .grading(false).domain(Domain::OUTSIDE).smoothing(false).threads(2)
                         .statistics(&stats).inside_test(Inside_test::EXACT_SIDE_OF_TRIANGLE_MESH)
                         .number_of_iterations(9));
  EXPECT_EQ(o.lambda, 0.3);
  EXPECT_EQ(o.max_depth, 8);
  EXPECT_EQ(o.min_depth, 4);
  EXPECT_EQ(o.flatness, 0.2);
  EXPECT_TRUE(o.uniform_surface);
  EXPECT_FALSE(o.grading);
  EXPECT_EQ(o.domain, Domain::OUTSIDE);
  EXPECT_FALSE(o.smoothing);
  EXPECT_EQ(o.threads, 2);
  EXPECT_EQ(o.statistics, &stats);
  EXPECT_EQ(o.inside_test, Inside_test::EXACT_SIDE_OF_TRIANGLE_MESH);
  EXPECT_EQ(o.iterations, 9);

  // `CGAL::parameters::lambda` is the very same function (a using-declaration), not an overload
  EXPECT_EQ(&CGAL::parameters::lambda, &CGAL::BCC_mesh_3::parameters::lambda);
  EXPECT_EQ(&CGAL::parameters::inside_test, &CGAL::BCC_mesh_3::parameters::inside_test);
}

TEST(BCCNamedParameters, ValuesAreStoredWithTheDocumentedType)
{
  // an int literal for a double option, nullptr for the pointer: stored as double / Statistics*
  const auto np = CGAL::parameters::lambda(1).statistics(nullptr).flatness(0);
  static_assert(std::is_same<decltype(get_parameter(np, np_::lambda)), double>::value, "lambda is a double");
  static_assert(std::is_same<decltype(get_parameter(np, np_::flatness)), double>::value, "flatness is a double");
  static_assert(std::is_same<decltype(get_parameter(np, np_::statistics)), Statistics*>::value,
                "statistics is a Statistics*");
  static_assert(std::is_same<decltype(get_parameter(np, np_::max_depth)), CGAL::internal_np::Param_not_found>::value,
                "max_depth was not given");
  EXPECT_EQ(choose_parameter(get_parameter(np, np_::lambda), 0.2), 1.0);
  EXPECT_EQ(choose_parameter(get_parameter(np, np_::flatness), 0.1), 0.0);
  EXPECT_EQ(choose_parameter<Statistics*>(get_parameter(np, np_::statistics)), nullptr);

  // the mesher writes through the pointer it reads
  Statistics stats;
  const auto with_stats = CGAL::parameters::threads(2).statistics(&stats);
  Statistics* out = choose_parameter<Statistics*>(get_parameter(with_stats, np_::statistics));
  ASSERT_NE(out, nullptr);
  out->lattice_nodes = 42;
  EXPECT_EQ(stats.lattice_nodes, 42u);
}

// (2) defaults are reported as default, for CGAL's plain type and for ours
TEST(BCCNamedParameters, DefaultsAreReportedAsDefault)
{
  const auto cgal_default = CGAL::parameters::default_values();
  const auto our_default = CGAL::BCC_mesh_3::parameters::default_values();

  EXPECT_TRUE(is_default(cgal_default, np_::lambda_t()));
  EXPECT_TRUE(is_default(our_default, np_::lambda_t()));
  EXPECT_TRUE(is_default(our_default, np_::max_depth_t()));
  EXPECT_TRUE(is_default(our_default, np_::min_depth_t()));
  EXPECT_TRUE(is_default(our_default, np_::flatness_t()));
  EXPECT_TRUE(is_default(our_default, np_::uniform_surface_t()));
  EXPECT_TRUE(is_default(our_default, np_::grading_t()));
  EXPECT_TRUE(is_default(our_default, np_::domain_t()));
  EXPECT_TRUE(is_default(our_default, np_::smoothing_t()));
  EXPECT_TRUE(is_default(our_default, np_::threads_t()));
  EXPECT_TRUE(is_default(our_default, np_::statistics_t()));
  EXPECT_TRUE(is_default(our_default, np_::inside_test_t()));
  EXPECT_TRUE(is_default(our_default, CGAL::internal_np::vertex_point_t()));
  EXPECT_TRUE(is_default(our_default, CGAL::internal_np::geom_traits_t()));

  expect_all_defaults(Read_options(cgal_default));
  expect_all_defaults(Read_options(our_default));

  // a CGAL-only chain: none of ours is set, CGAL's one is
  const auto cgal_only = CGAL::parameters::verbose(true);
  EXPECT_TRUE(is_default(cgal_only, np_::lambda_t()));
  EXPECT_FALSE(is_default(cgal_only, CGAL::internal_np::verbose_t()));
  expect_all_defaults(Read_options(cgal_only));

  // one option set: only that one is not default
  const auto one = CGAL::parameters::max_depth(5);
  EXPECT_FALSE(is_default(one, np_::max_depth_t()));
  EXPECT_TRUE(is_default(one, np_::lambda_t()));
  EXPECT_TRUE(is_default(one, np_::statistics_t()));
  EXPECT_TRUE(is_default(one, CGAL::internal_np::number_of_iterations_t()));
}

// (3) chains in several orders mixing CGAL's options with ours
TEST(BCCNamedParameters, ChainsInAnyOrderWithCGALOptions)
{
  Triangle_fixture f;
  Statistics stats;

  // the brief's first example
  const auto a = CGAL::parameters::lambda(0.25).max_depth(7).domain(Domain::BOTH).vertex_point_map(f.twice);
  EXPECT_EQ(choose_parameter(get_parameter(a, np_::lambda), 0.2), 0.25);
  EXPECT_EQ(choose_parameter(get_parameter(a, np_::max_depth), 6), 7);
  EXPECT_EQ(choose_parameter(get_parameter(a, np_::domain), Domain::INSIDE), Domain::BOTH);
  static_assert(std::is_same<decltype(get_parameter(a, CGAL::internal_np::vertex_point)), Point_map>::value,
                "vertex_point_map keeps its type");
  const Point_map vpm_a = get_parameter(a, CGAL::internal_np::vertex_point);
  EXPECT_EQ(get(vpm_a, *f.mesh.vertices().begin()), get(f.twice, *f.mesh.vertices().begin()));
  EXPECT_TRUE(is_default(a, np_::threads_t()));

  // the brief's second example: a CGAL option in the middle, ours on both sides
  const auto b = CGAL::parameters::max_depth(5).geom_traits(K()).lambda(0.3);
  EXPECT_EQ(choose_parameter(get_parameter(b, np_::max_depth), 6), 5);
  EXPECT_EQ(choose_parameter(get_parameter(b, np_::lambda), 0.2), 0.3);
  static_assert(std::is_same<decltype(get_parameter(b, CGAL::internal_np::geom_traits)), K>::value,
                "geom_traits keeps its type");
  EXPECT_FALSE(is_default(b, CGAL::internal_np::geom_traits_t()));
  EXPECT_TRUE(is_default(b, CGAL::internal_np::vertex_point_t()));

  // CGAL options first (from our namespace), then ours, then CGAL's again
  const auto c = CGAL::BCC_mesh_3::parameters::verbose(true)
                   .number_of_iterations(11)
                   .threads(3)
                   .vertex_point_map(f.twice)
                   .smoothing(false)
                   .geom_traits(K())
                   .statistics(&stats);
  EXPECT_TRUE(choose_parameter(get_parameter(c, CGAL::internal_np::verbose), false));
  EXPECT_EQ(choose_parameter(get_parameter(c, CGAL::internal_np::number_of_iterations), 3), 11);
  EXPECT_EQ(choose_parameter(get_parameter(c, np_::threads), 1), 3);
  EXPECT_FALSE(choose_parameter(get_parameter(c, np_::smoothing), true));
  EXPECT_EQ(choose_parameter<Statistics*>(get_parameter(c, np_::statistics)), &stats);
  EXPECT_FALSE(is_default(c, CGAL::internal_np::vertex_point_t()));
  EXPECT_FALSE(is_default(c, CGAL::internal_np::geom_traits_t()));
  EXPECT_TRUE(is_default(c, np_::lambda_t()));

  // every option of ours and four of CGAL's, interleaved
  const Read_options d(CGAL::parameters::inside_test(Inside_test::WINDING_NUMBER)
                         .verbose(false)
                         .grading(false)
                         .vertex_point_map(f.twice)
                         .uniform_surface(true)
                         .number_of_iterations(2)
                         .flatness(0.3)
                         .geom_traits(K())
                         .min_depth(1)
                         .lambda(0.4)
                         .domain(Domain::OUTSIDE)
                         .max_depth(9)
                         .smoothing(true)
                         .threads(8)
                         .statistics(&stats));
  EXPECT_EQ(d.inside_test, Inside_test::WINDING_NUMBER);
  EXPECT_FALSE(d.grading);
  EXPECT_TRUE(d.uniform_surface);
  EXPECT_EQ(d.iterations, 2);
  EXPECT_EQ(d.flatness, 0.3);
  EXPECT_EQ(d.min_depth, 1);
  EXPECT_EQ(d.lambda, 0.4);
  EXPECT_EQ(d.domain, Domain::OUTSIDE);
  EXPECT_EQ(d.max_depth, 9);
  EXPECT_TRUE(d.smoothing);
  EXPECT_EQ(d.threads, 8);
  EXPECT_EQ(d.statistics, &stats);

  // the first occurrence from the right wins when an option is given twice (CGAL's rule)
  const auto twice = CGAL::parameters::lambda(0.1).verbose(true).lambda(0.3);
  EXPECT_EQ(choose_parameter(get_parameter(twice, np_::lambda), 0.2), 0.3);
}

TEST(BCCNamedParameters, ReadableFromInsideThePackageNamespace)
{
  namespace t = CGAL::BCC_mesh_3::test_named_parameters;
  Triangle_fixture f;

  EXPECT_EQ(t::read_lambda(CGAL::parameters::default_values()), 0.2);
  EXPECT_EQ(t::read_lambda(CGAL::parameters::vertex_point_map(f.twice)), 0.2);
  EXPECT_EQ(t::read_lambda(CGAL::parameters::lambda(0.35).vertex_point_map(f.twice)), 0.35);
  EXPECT_FALSE(t::has_vertex_point_map(CGAL::parameters::lambda(0.35)));
  EXPECT_TRUE(t::has_vertex_point_map(CGAL::parameters::lambda(0.35).vertex_point_map(f.twice)));
  EXPECT_TRUE(t::has_vertex_point_map(CGAL::parameters::vertex_point_map(f.twice)));
  EXPECT_EQ(t::read_iterations(CGAL::parameters::smoothing(true).number_of_iterations(5)), 5);
  EXPECT_EQ(t::read_iterations(CGAL::parameters::number_of_iterations(6)), 6);
}

// (4) back to CGAL's plain type; CGAL functions taking named parameters
TEST(BCCNamedParameters, ConversionToCGALTypeKeepsCGALOptions)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using CGAL::BCC_mesh_3::internal::to_cgal_np;
  Triangle_fixture f;

  EXPECT_DOUBLE_EQ(CGAL::to_double(PMP::area(f.mesh)), 0.5);
  EXPECT_DOUBLE_EQ(CGAL::to_double(PMP::area(f.mesh, CGAL::parameters::vertex_point_map(f.twice))), 2.0);

  const auto np = CGAL::parameters::lambda(0.25).vertex_point_map(f.twice).max_depth(7).geom_traits(K());
  const auto plain = to_cgal_np(np);

  // the type is a chain of CGAL's primary template only
  typedef typename std::decay<decltype(plain)>::type Plain;
  typedef CGAL::Named_function_parameters<
    K, CGAL::internal_np::geom_traits_t,
    CGAL::Named_function_parameters<
      int, np_::max_depth_t,
      CGAL::Named_function_parameters<
        Point_map, CGAL::internal_np::vertex_point_t,
        CGAL::Named_function_parameters<
          double, np_::lambda_t,
          CGAL::parameters::Default_named_parameters> > > > Expected;
  static_assert(std::is_same<Plain, Expected>::value, "to_cgal_np gives CGAL's plain chain");

  // CGAL's options and ours survive the conversion
  static_assert(std::is_same<decltype(get_parameter(plain, CGAL::internal_np::vertex_point)), Point_map>::value,
                "vertex_point_map survives");
  EXPECT_FALSE(is_default(plain, CGAL::internal_np::geom_traits_t()));
  EXPECT_EQ(choose_parameter(get_parameter(plain, np_::lambda), 0.2), 0.25);
  EXPECT_EQ(choose_parameter(get_parameter(plain, np_::max_depth), 6), 7);

  // a CGAL function sees the vertex point map through the converted object ...
  EXPECT_DOUBLE_EQ(CGAL::to_double(PMP::area(f.mesh, plain)), 2.0);
  EXPECT_DOUBLE_EQ(CGAL::to_double(PMP::area(faces(f.mesh), f.mesh, plain)), 2.0);
  // ... and, since our objects are CGAL::Named_function_parameters themselves, also without it
  EXPECT_DOUBLE_EQ(CGAL::to_double(PMP::area(f.mesh, np)), 2.0);
  EXPECT_DOUBLE_EQ(CGAL::to_double(PMP::area(f.mesh, CGAL::parameters::threads(2))), 0.5);

  // the empty links of default_values()/extend() are dropped; plain CGAL objects are unchanged
  static_assert(std::is_same<decltype(to_cgal_np(CGAL::BCC_mesh_3::parameters::default_values())),
                             CGAL::parameters::Default_named_parameters>::value,
                "our default_values() converts to CGAL's");
  const auto cgal_vpm = CGAL::parameters::vertex_point_map(f.twice);
  typedef std::decay<decltype(cgal_vpm)>::type Cgal_vpm;
  static_assert(std::is_same<decltype(to_cgal_np(cgal_vpm)), Cgal_vpm>::value,
                "a plain CGAL object converts to itself");
  static_assert(std::is_same<decltype(to_cgal_np(CGAL::BCC_mesh_3::parameters::extend(cgal_vpm))),
                             Cgal_vpm>::value,
                "extend() then to_cgal_np() gives the original type back");

  // options CGAL stores by reference (non-copyable objects) still refer to the caller's object
  Non_copyable nc;
  const auto by_ref = CGAL::parameters::lambda(0.3).visitor(nc);
  const auto by_ref_plain = to_cgal_np(by_ref);
  EXPECT_EQ(&CGAL::parameters::get_parameter_reference(by_ref, CGAL::internal_np::visitor), &nc);
  EXPECT_EQ(&CGAL::parameters::get_parameter_reference(by_ref_plain, CGAL::internal_np::visitor), &nc);
  EXPECT_EQ(CGAL::parameters::get_parameter_reference(by_ref_plain, CGAL::internal_np::visitor).value, 7);
}

// (5) chains started from CGAL::BCC_mesh_3::parameters::default_values() (or from extend())
TEST(BCCNamedParameters, StartFromOurDefaultValues)
{
  namespace bp = CGAL::BCC_mesh_3::parameters;
  namespace PMP = CGAL::Polygon_mesh_processing;
  Triangle_fixture f;
  Statistics stats;

  const auto a = bp::default_values().vertex_point_map(f.twice).lambda(0.15).geom_traits(K()).statistics(&stats);
  EXPECT_EQ(choose_parameter(get_parameter(a, np_::lambda), 0.2), 0.15);
  EXPECT_EQ(choose_parameter<Statistics*>(get_parameter(a, np_::statistics)), &stats);
  EXPECT_FALSE(is_default(a, CGAL::internal_np::vertex_point_t()));
  EXPECT_FALSE(is_default(a, CGAL::internal_np::geom_traits_t()));
  EXPECT_TRUE(is_default(a, np_::max_depth_t()));
  EXPECT_DOUBLE_EQ(CGAL::to_double(PMP::area(f.mesh, a)), 2.0);

  // a CGAL option first, taken from our namespace
  const auto b = bp::vertex_point_map(f.twice).max_depth(4);
  EXPECT_EQ(choose_parameter(get_parameter(b, np_::max_depth), 6), 4);
  EXPECT_DOUBLE_EQ(CGAL::to_double(PMP::area(f.mesh, b)), 2.0);

  // an existing plain CGAL object, extended
  const auto cgal_np = CGAL::parameters::vertex_point_map(f.twice).number_of_iterations(4);
  const auto c = bp::extend(cgal_np).domain(Domain::BOTH).verbose(true);
  EXPECT_EQ(choose_parameter(get_parameter(c, np_::domain), Domain::INSIDE), Domain::BOTH);
  EXPECT_EQ(choose_parameter(get_parameter(c, CGAL::internal_np::number_of_iterations), 3), 4);
  EXPECT_TRUE(choose_parameter(get_parameter(c, CGAL::internal_np::verbose), false));
  EXPECT_DOUBLE_EQ(CGAL::to_double(PMP::area(f.mesh, c)), 2.0);

  // extend() of one of ours changes nothing
  const auto d = CGAL::parameters::lambda(0.45);
  static_assert(std::is_same<decltype(bp::extend(d)), std::decay<decltype(d)>::type>::value,
                "extend() leaves our objects alone");
  EXPECT_EQ(choose_parameter(get_parameter(bp::extend(d).threads(2), np_::lambda), 0.2), 0.45);
}
