// Throughput of the node signs: the exact Side_of_triangle_mesh oracle against the winding number
// oracle, on the nodes of the uniform BCC lattice of a mesh (default bunny00, depth 7), one thread.
//
//   inside_test_throughput [MESH.off] [--depth D]
//
// Prints, for each oracle, the time to build it, the time for all node signs and the signs per
// second; the number of nodes on which the two disagree; and the cost of the automatic choice
// (is_closed + does_self_intersect), which a clean input pays before taking the exact path.

#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/oracles/Triangle_mesh_oracle.h>
#include <CGAL/BCC_mesh_3/internal/oracles/Winding_number_oracle.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace BI = CGAL::BCC_mesh_3::internal;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

template <class Oracle>
std::vector<std::int8_t> signs(const Oracle& oracle, const BI::Bcc_lattice& lattice, double& seconds)
{
  CGAL::Real_timer t;
  t.start();
  std::vector<std::int8_t> s(lattice.nodes.size());
  for(std::size_t i = 0; i < lattice.nodes.size(); ++i)
    s[i] = std::int8_t(oracle.sign(lattice.nodes[i]));
  seconds = t.time();
  return s;
}

int main(int argc, char* argv[])
{
  std::string file = std::string(BCC_DEFAULT_DATA_DIR) + "/meshes/bunny00.off";
  int depth = 7;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if(a == "--depth" && i + 1 < argc)
      depth = std::atoi(argv[++i]);
    else
      file = a;
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "inside_test_throughput: error: " << file << ": cannot read a triangle mesh\n";
    return 1;
  }
  BI::Bcc_lattice lattice;
  BI::build_uniform_bcc_lattice(CGAL::Polygon_mesh_processing::bbox(mesh), depth, lattice);
  std::cout << file << ": " << num_faces(mesh) << " triangles, depth " << depth << ", " << lattice.nodes.size()
            << " lattice nodes\n";

  CGAL::Real_timer t;
  t.start();
  const bool clean = CGAL::is_closed(mesh) && !CGAL::Polygon_mesh_processing::does_self_intersect(mesh);
  std::cout << "automatic choice (closed, no self-intersection: " << (clean ? "yes" : "no") << "): " << t.time()
            << " s\n";

  t.reset();
  const BI::Triangle_mesh_oracle<Mesh, K, Mesh::Property_map<Mesh::Vertex_index, K::Point_3> > exact(mesh, mesh.points(), K());
  const double exact_build = t.time();
  double exact_s;
  const std::vector<std::int8_t> exact_signs = signs(exact, lattice, exact_s);

  t.reset();
  std::vector<BI::Coord3> points;
  for(const auto v : vertices(mesh))
    points.push_back({mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
  std::vector<BI::Soup_triangle> triangles;
  for(const auto f : faces(mesh))
  {
    BI::Soup_triangle tri;
    int k = 0;
    for(const auto v : vertices_around_face(halfedge(f, mesh), mesh))
      tri[k++] = std::uint32_t(v);
    triangles.push_back(tri);
  }
  const BI::Winding_number_oracle wn(points, triangles);
  const double wn_build = t.time();
  double wn_s;
  const std::vector<std::int8_t> wn_signs = signs(wn, lattice, wn_s);

  std::size_t differ = 0;
  for(std::size_t i = 0; i < exact_signs.size(); ++i)
    differ += exact_signs[i] != wn_signs[i];
  const double n = double(lattice.nodes.size());
  std::cout << "exact (Side_of_triangle_mesh): build " << exact_build << " s, signs " << exact_s << " s, "
            << n / exact_s / 1e6 << " M signs/s\n"
            << "winding number:                build " << wn_build << " s, signs " << wn_s << " s, "
            << n / wn_s / 1e6 << " M signs/s\n"
            << "nodes whose signs differ: " << differ << "\n";
  return 0;
}
