// CGAL Mesh_3 runner of the comparison benchmark (run_comparison.sh): meshes one input and prints one JSON line.
// Its own executable: make_mesh_3 costs ~66 s and 3.8 GB to compile.
//
//   mesh_3_runner INPUT [--size R] [--no-optimise] [--metrics]
//
// Domain: Polyhedral_mesh_domain_with_features_3 over the Surface_mesh, detect_features() (dihedral angle 60
// degrees, and the border of an open surface), so that fandisk's sharp edges are kept. Criteria, with
// s = R times the input's bounding-box diagonal (R = 0.015 by default): edge_size s, facet_angle 25, facet_size s,
// facet_distance s/10, cell_radius_edge_ratio 3, cell_size s. Then perturb_mesh_3 and exude_mesh_3 with their
// defaults (no time limit), each timed apart; --no-optimise skips both (the benchmark's size search uses it, the
// optimisers hardly change the count). The mesh is the cells in the complex.

#include "comparison_common.h"

#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
// make_mesh_3.h first: with CGAL_LINKED_WITH_TBB (which CGAL::BCC_mesh_3 brings), CGAL 5.5's Slivers_exuder.h
// uses Mesh_3's work-sharing structures without including them, and only make_mesh_3.h pulls them in.
#include <CGAL/make_mesh_3.h>
#include <CGAL/exude_mesh_3.h>
#include <CGAL/perturb_mesh_3.h>

#include <boost/unordered_map.hpp>

#include <string>

namespace {

using namespace bcc_comparison;

typedef CGAL::Polyhedral_mesh_domain_with_features_3<K, Mesh> Domain;

// Meshes `in`, fills `report`.
void mesh(const Input& in, const double s, const bool optimise, const bool full, Report& report)
{
  typedef CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type Tr;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index> C3t3;
  typedef CGAL::Mesh_criteria_3<Tr> Criteria;
  namespace P = CGAL::parameters;

  Domain domain(in.mesh);
  domain.detect_features();
  report.timer.lap("domain");
  const Criteria criteria(P::edge_size = s, P::facet_angle = 25, P::facet_size = s, P::facet_distance = s / 10,
                          P::cell_radius_edge_ratio = 3, P::cell_size = s);
  C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, P::no_perturb(), P::no_exude());
  report.timer.lap("refine");
  if(optimise)
  {
    CGAL::perturb_mesh_3(c3t3, domain);
    report.timer.lap("perturb");
    CGAL::exude_mesh_3(c3t3);
    report.timer.lap("exude");
  }
  Soup soup;
  boost::unordered_map<Tr::Vertex_handle, Soup_index> id;
  const Tr& tr = c3t3.triangulation();
  auto index = [&](const Tr::Vertex_handle v) {
    const auto r = id.emplace(v, Soup_index(soup.points.size()));
    if(r.second)
      soup.points.push_back(tr.geom_traits().construct_point_3_object()(tr.point(v)));
    return r.first->second;
  };
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
  {
    const Soup_index a = index(c->vertex(0)), b = index(c->vertex(1)), d = index(c->vertex(2)), e = index(c->vertex(3));
    add_tetrahedron(soup, a, b, d, e);
  }
  report.timer.lap("extract");
  report.peak_mb = peak_rss_mb();
  report.metrics = measure(soup, in, full);
}

int run(const Arguments& args, const Input& in, Report& report)
{
  const double r = std::stod(args.get("--size", "0.015"));
  const bool optimise = !args.has("--no-optimise");
  const double s = r * in.bbox_diagonal;
  report.settings = "Polyhedral_mesh_domain_with_features_3 + detect_features(), size R = " + json_number(r) + " x bbox diagonal = " + json_number(s) +
                    " (edge_size, facet_size, cell_size; facet_distance R/10), facet_angle 25, "
                    "cell_radius_edge_ratio 3, " +
                    (optimise ? "perturb + exude" : "no optimisers");
  std::cerr << "mesh_3_runner settings: " << report.settings << "\n";
  try
  {
    mesh(in, s, optimise, args.metrics, report);
  }
  catch(const std::exception& e)
  {
    report.fail(e.what());
  }
  return report.finish(in);
}

} // namespace

int main(int argc, char** argv)
{
  return runner_main(argc, argv, {"--no-optimise"}, "mesh_3_runner INPUT [--size R] [--no-optimise] [--metrics]",
                     "CGAL Mesh_3", run);
}
