// Tests of the angle certificate (internal/angle_certificate.h) and of the certified bounds the mesher
// reports (internal/certified_bounds.h), against the stored full runs in doc/BCC_mesh_3/certificate/
// (25 samples per cut edge): the stencils alone on the uniform lattice (bcc_angle_bound_lambda_0.2.json)
// and the mesher's rules, extra snap included, on each lattice mode (bcc_angle_bound_<mode>_lambda_0.2.json):
//   (a) a 7-sample run (its grid is a subset of the 25-sample grid) has the same cases and, case by
//       case, minima at least the stored ones (and, with the extra snap, snaps no farther);
//   (b) the paper's reading at lambda = 0.2 gives the paper's 5.717 degrees;
//   (c) the 7-sample minima are at least the stored certified bounds;
//   (d) the stencils-alone bound is positive at lambda = 0.2, agrees with the stored run, is never
//       above the sampled minimum, and is non-decreasing in lambda; the mesher reports the enforced
//       bound of each mode, which every sampled configuration exceeds.

#include <CGAL/BCC_mesh_3/internal/angle_certificate.h>
#include <CGAL/BCC_mesh_3/internal/certified_bounds.h>

#include "stored_certificate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace C = CGAL::BCC_mesh_3::internal::certificate;
namespace I = CGAL::BCC_mesh_3::internal;
using CGAL::BCC_mesh_3::Domain;

using namespace stored_certificate;

std::string key_of(const std::string& tet_class, const std::string& signs) { return tet_class + " " + signs; }

C::Settings seven_sample_settings(I::Lattice_mode mode, double angle_bound)
{
  C::Settings st;
  st.lambda = 0.2;
  st.samples = 7;
  st.threads = 2;
  st.mode = mode;
  st.angle_bound = angle_bound;
  return st;
}

// The 7-sample run of the stencils alone on the uniform lattice, computed once.
const C::Report& seven_sample_run()
{
  static const C::Report report = C::run(seven_sample_settings(I::Lattice_mode::UNIFORM, 0));
  return report;
}

TEST(BCC_certificate, stored_run_header)
{
  Stored_run stored;
  std::string error;
  ASSERT_TRUE(read_certificate(stored, error)) << error;
  EXPECT_EQ(stored.lambda, 0.2);
  EXPECT_EQ(stored.samples, 25);
  // 81 patterns of the regular class, the 31 uncut ones of the box-boundary class
  EXPECT_EQ(stored.cases.size(), 112u);
  double min_inside = 180, min_both = 180;
  for(const Stored_case& c : stored.cases)
  {
    min_inside = (std::min)(min_inside, c.min_inside);
    min_both = (std::min)(min_both, c.min_both);
    EXPECT_LE(c.min_both, c.min_inside + 1e-6) << key_of(c.tet_class, c.signs);
    if(c.has_certified)
    {
      EXPECT_LE(c.certified_inside, c.min_inside + 1e-6) << key_of(c.tet_class, c.signs);
      EXPECT_LE(c.certified_both, c.min_both + 1e-6) << key_of(c.tet_class, c.signs);
      EXPECT_GT(c.certified_both, 0.) << key_of(c.tet_class, c.signs);
    }
  }
  EXPECT_NEAR(stored.min_inside, min_inside, 1e-6);
  EXPECT_NEAR(stored.min_both, min_both, 1e-6);
}

// (a) same cases, and the subset grid cannot find smaller minima.
TEST(BCC_certificate, seven_samples_agree_with_the_stored_run)
{
  Stored_run stored;
  std::string error;
  ASSERT_TRUE(read_certificate(stored, error)) << error;
  const C::Report& small = seven_sample_run();

  std::map<std::string, const Stored_case*> by_key;
  for(const Stored_case& c : stored.cases)
    EXPECT_TRUE(by_key.emplace(key_of(c.tet_class, c.signs), &c).second) << "duplicate " << key_of(c.tet_class, c.signs);
  std::set<std::string> small_keys;
  for(const C::Case_result& r : small.cases)
  {
    const std::string key = key_of(r.tet_class, C::pattern_string(r.signs));
    EXPECT_TRUE(small_keys.insert(key).second) << "duplicate " << key;
    const auto it = by_key.find(key);
    if(it == by_key.end())
    {
      ADD_FAILURE() << "case " << key << " of the 7-sample run is not in the stored run";
      continue;
    }
    EXPECT_GE(r.min_inside, it->second->min_inside - 1e-6) << key;
    EXPECT_GE(r.min_both, it->second->min_both - 1e-6) << key;
  }
  for(const auto& kv : by_key)
    EXPECT_TRUE(small_keys.count(kv.first)) << "case " << kv.first << " of the stored run is not in the 7-sample run";
  EXPECT_EQ(small.cases.size(), stored.cases.size());
  EXPECT_GE(small.min_inside, stored.min_inside - 1e-6);
  EXPECT_GE(small.min_both, stored.min_both - 1e-6);
  std::cout << "7 samples: min dihedral inside " << small.min_inside << ", both " << small.min_both
            << "; stored (25 samples): " << stored.min_inside << ", " << stored.min_both << "\n";
}

// (b) the paper's Fig. 12: 5.717038 degrees with n_s = 200 and lambda = 0.2.
TEST(BCC_certificate, paper_reading_gives_5_717_degrees)
{
  C::Settings st;
  st.lambda = 0.2;
  st.samples = 25;
  st.threads = 2;
  st.paper = true;
  const C::Report r = C::run(st);
  std::cout << "paper's reading, 25 samples: min dihedral " << r.min_inside << "\n";
  EXPECT_NEAR(r.min_inside, 5.717, 0.005);
  for(const C::Case_result& c : r.cases)
    EXPECT_LE(c.cut_edges, 3) << C::pattern_string(c.signs);
}

// (c) sampling never goes below what was proved.
TEST(BCC_certificate, seven_samples_are_above_the_certified_bounds)
{
  Stored_run stored;
  std::string error;
  ASSERT_TRUE(read_certificate(stored, error)) << error;
  // The stored run must be a certified one (`bcc_angle_bound --certify --json`): the mesher's
  // reported bound (certified_bounds.h) rests on it.
  ASSERT_TRUE(stored.has_certified) << certificate_path() << " has no certified_min_dihedral_deg";
  std::map<std::string, const Stored_case*> by_key;
  for(const Stored_case& c : stored.cases)
    by_key[key_of(c.tet_class, c.signs)] = &c;
  std::size_t checked = 0;
  for(const C::Case_result& r : seven_sample_run().cases)
  {
    const std::string key = key_of(r.tet_class, C::pattern_string(r.signs));
    const auto it = by_key.find(key);
    ASSERT_TRUE(it != by_key.end()) << key;
    ASSERT_TRUE(it->second->has_certified) << "case " << key << " has no certified bound";
    EXPECT_GE(r.min_inside, it->second->certified_inside - 1e-6) << key;
    EXPECT_GE(r.min_both, it->second->certified_both - 1e-6) << key;
    ++checked;
  }
  EXPECT_EQ(checked, stored.cases.size());
  EXPECT_GE(seven_sample_run().min_inside, stored.certified_inside - 1e-6);
  EXPECT_GE(seven_sample_run().min_both, stored.certified_both - 1e-6);
}

// (d) the bound the mesher reports.
TEST(BCC_certificate, certified_bounds_are_positive_and_monotone)
{
  I::Mesher_settings s;
  s.lambda = 0.2;
  for(Domain d : {Domain::INSIDE, Domain::BOTH, Domain::OUTSIDE})
  {
    s.domain = d;
    EXPECT_GT(I::stencils_certified_min_dihedral_deg(s), 0.) << "domain " << int(d);
  }
  for(Domain d : {Domain::INSIDE, Domain::BOTH})
  {
    s.domain = d;
    double previous = -1;
    for(int k = 0; k <= 70; ++k)
    {
      s.lambda = 0.1 + 0.005 * k; // 0.1 .. 0.45
      const double b = I::stencils_certified_min_dihedral_deg(s);
      EXPECT_GE(b, 0.) << "lambda " << s.lambda;
      EXPECT_GE(b, previous) << "lambda " << s.lambda << " domain " << int(d);
      // no proved bound can exceed what the enumeration attains
      EXPECT_LE(b, I::stencils_sampled_min_dihedral_deg(s) + 1e-9) << "lambda " << s.lambda << " domain " << int(d);
      previous = b;
    }
  }
  s.lambda = 0.2;
  s.domain = Domain::INSIDE;
  const double inside = I::stencils_certified_min_dihedral_deg(s);
  s.domain = Domain::BOTH;
  const double both = I::stencils_certified_min_dihedral_deg(s);
  // The table reflects the stored run at lambda = 0.2: at least what it proves, at most what it samples.
  Stored_run stored;
  std::string error;
  ASSERT_TRUE(read_certificate(stored, error)) << error;
  EXPECT_LE(inside, stored.min_inside + 1e-6);
  EXPECT_LE(both, stored.min_both + 1e-6);
  ASSERT_TRUE(stored.has_certified) << certificate_path() << " has no certified_min_dihedral_deg";
  EXPECT_GE(inside, stored.certified_inside - 1e-6);
  EXPECT_GE(both, stored.certified_both - 1e-6);
  std::cout << "certified_min_dihedral_deg at lambda 0.2: inside " << inside << ", both " << both << "\n";
}

// (d, continued) what the mesher reports: the enforced bound of the mode, or without the extra snap
// the stencils' proved bound on the uniform lattice and nothing on the graded ones.
TEST(BCC_certificate, reported_bound_is_the_enforced_one)
{
  I::Mesher_settings s;
  EXPECT_EQ(I::certified_min_dihedral_deg(s), 5.72); // graded, the paper's adaptive promise
  s.uniform_surface = true;
  EXPECT_EQ(I::certified_min_dihedral_deg(s), 10.);
  s.grading = false;
  EXPECT_EQ(I::certified_min_dihedral_deg(s), 10.);
  s.angle_bound_deg = 7.5;
  EXPECT_EQ(I::certified_min_dihedral_deg(s), 7.5);
  s.angle_bound_deg = 0;
  EXPECT_EQ(I::certified_min_dihedral_deg(s), I::stencils_certified_min_dihedral_deg(s));
  s.grading = true;
  EXPECT_EQ(I::certified_min_dihedral_deg(s), 0.);
}

// (a) and (d) for the mesher's rules: per lattice mode, a 7-sample run against the stored 25-sample run.
class Mode_certificate : public ::testing::TestWithParam<std::pair<I::Lattice_mode, std::string> > {};

TEST_P(Mode_certificate, seven_samples_agree_with_the_stored_run_and_exceed_the_bound)
{
  const I::Lattice_mode mode = GetParam().first;
  Stored_run stored;
  std::string error;
  ASSERT_TRUE(read_certificate(stored, error, "bcc_angle_bound_" + GetParam().second + "_lambda_0.2.json")) << error;
  const double bound = I::default_angle_bound_deg(mode);
  EXPECT_EQ(stored.angle_bound, bound);
  ASSERT_TRUE(stored.has_certified);
  EXPECT_EQ(stored.certified_inside, bound);
  EXPECT_EQ(stored.certified_both, bound);
  EXPECT_GT(stored.min_inside, bound);
  EXPECT_GT(stored.min_both, bound);
  // the proved bound is within 0.05 degrees of the attained minimum
  EXPECT_LT(stored.min_inside - bound, 0.05);

  const C::Report small = C::run(seven_sample_settings(mode, -1));
  std::map<std::string, const Stored_case*> by_key;
  for(const Stored_case& c : stored.cases)
    by_key[key_of(c.tet_class, c.signs)] = &c;
  ASSERT_EQ(small.cases.size(), stored.cases.size());
  for(const C::Case_result& r : small.cases)
  {
    const std::string key = key_of(r.tet_class, C::pattern_string(r.signs));
    const auto it = by_key.find(key);
    ASSERT_TRUE(it != by_key.end()) << key;
    EXPECT_GT(r.min_inside, bound) << key;
    EXPECT_GT(r.min_both, bound) << key;
    EXPECT_GE(r.min_inside, it->second->min_inside - 1e-6) << key;
    EXPECT_GE(r.min_both, it->second->min_both - 1e-6) << key;
    EXPECT_LE(r.snap_inside, it->second->snap_inside + 1e-6) << key;
    EXPECT_LE(r.snap_both, it->second->snap_both + 1e-6) << key;
  }
  std::cout << GetParam().second << ": 7 samples min " << small.min_inside << " / " << small.min_both
            << ", farthest extra snap " << small.snap_inside << " / " << small.snap_both << "; stored (25 samples) "
            << stored.min_inside << " / " << stored.min_both << ", snap " << stored.snap_inside << " / "
            << stored.snap_both << "\n";
}

INSTANTIATE_TEST_SUITE_P(BCC_certificate, Mode_certificate,
                         ::testing::Values(std::make_pair(I::Lattice_mode::GRADED, std::string("graded")),
                                           std::make_pair(I::Lattice_mode::UNIFORM_SURFACE, std::string("uniform-surface")),
                                           std::make_pair(I::Lattice_mode::UNIFORM, std::string("uniform"))),
                         [](const ::testing::TestParamInfo<std::pair<I::Lattice_mode, std::string> >& info) {
                           std::string name = info.param.second;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

} // namespace
