// BCC_mesh_3 runner of the comparison benchmark (run_comparison.sh): meshes one input and prints one JSON line.
//
//   bcc_runner INPUT [--max-depth D] [--lambda L] [--path soup|c3t3] [--metrics]
//
// --path soup (default): BCC_mesh_3::make_tetrahedron_soup(), the array output; c3t3: CGAL::make_bcc_mesh_3(), the
// Mesh_complex_3_in_triangulation_3. Both get the Surface_mesh the other runners get when it is closed, like them,
// and otherwise the repaired polygon soup (the overload meant for any input: it checks and orients it itself).
// Stage times are the library's Statistics::timings_s, after the shared "read", plus "other" for the rest of the
// call (input checks). --metrics adds the quality figures (comparison_common.h); the C3T3 path reports counts
// only, its tetrahedra being those of the soup path.

#include "comparison_common.h"

#include <CGAL/make_bcc_mesh_3.h>

#include <boost/unordered_set.hpp>

#include <algorithm>
#include <exception>
#include <string>

namespace {

using namespace bcc_comparison;

int run(const Arguments& args, const Input& in, Report& report)
{
  const int depth = std::stoi(args.get("--max-depth", "6"));
  const double lambda = std::stod(args.get("--lambda", "0.2"));
  const std::string path = args.get("--path", "soup");
  report.mesher += (path == "c3t3") ? " (C3T3)" : "";
  report.settings = "max_depth " + std::to_string(depth) + ", lambda " + json_number(lambda) +
                    ", domain inside, " + (path == "c3t3" ? "make_bcc_mesh_3" : "make_tetrahedron_soup") + " on the " +
                    (in.closed ? "Surface_mesh" : "polygon soup");
  CGAL::BCC_mesh_3::Statistics stats;
  const auto np = CGAL::BCC_mesh_3::parameters::max_depth(depth).lambda(lambda).statistics(&stats);
  try
  {
    if(path == "c3t3")
    {
      const auto c3t3 = in.closed ? CGAL::make_bcc_mesh_3(in.mesh, np) : CGAL::make_bcc_mesh_3(in.points, in.polygons, np);
      report.timer.lap("call");
      report.peak_mb = peak_rss_mb();
      report.metrics.tets = std::size_t(c3t3.number_of_cells_in_complex());
      boost::unordered_set<decltype(c3t3.cells_in_complex_begin()->vertex(0))> used;
      for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c)
        for(int i = 0; i < 4; ++i)
          used.insert(c->vertex(i));
      report.metrics.vertices = used.size();
    }
    else
    {
      const Soup soup = in.closed ? CGAL::BCC_mesh_3::make_tetrahedron_soup(in.mesh, np)
                                  : CGAL::BCC_mesh_3::make_tetrahedron_soup(in.points, in.polygons, np);
      report.timer.lap("call");
      report.peak_mb = peak_rss_mb();
      report.metrics = measure(soup, in, args.metrics);
    }
    const double call = report.timer.stages.back().second; // replaced by the library's stages
    report.timer.stages.pop_back();
    double staged = 0;
    for(const std::pair<std::string, double>& stage : stats.timings_s)
    {
      report.timer.stages.push_back(stage);
      staged += stage.second;
    }
    report.timer.stages.emplace_back("other", (std::max)(0., call - staged));
    report.extra.emplace_back("certified_min_dihedral_deg", json_number(stats.certified_min_dihedral_deg));
    report.extra.emplace_back("lattice_tetrahedra", std::to_string(stats.lattice_tetrahedra));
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
  return runner_main(argc, argv, {}, "bcc_runner INPUT [--max-depth D] [--lambda L] [--path soup|c3t3] [--metrics]",
                     "BCC_mesh_3", run);
}
