// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// bcc_adaptivity: what the octree grading does (issue 3, paper Fig. 13 and 15).
//
//   bcc_adaptivity MESH.off [--max-depth D] [--svg CUT.svg] [--axis x|y|z] [--at F]
//
// Meshes MESH (domain inside) in the three lattice modes (graded, uniform surface, no grading) and prints
// per mode: tets, lattice tets, octree leaves, min dihedral, the per-stage times and the ratio of the
// mean boundary edge length on the most curved tenth of the input surface to that on the flattest tenth.
// (internal/grading_measures.h, the measure the adaptivity test asserts on).
// --svg writes a cut view of the graded mesh: the tetrahedra crossing the plane axis = min + F * extent
// (default z at 0.5), as the polygons the plane cuts out of them.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>
#include <CGAL/BCC_mesh_3/internal/grading_measures.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::BCC_mesh_3::Tetrahedron_soup<K::Point_3> Soup;
namespace BCC = CGAL::BCC_mesh_3;
namespace BP = CGAL::BCC_mesh_3::parameters;

// The plane axis = level cuts a tetrahedron in a triangle or a quadrilateral: its corners, in order.
std::vector<std::array<double, 2> > cut_polygon(const std::array<K::Point_3, 4>& t, int axis, double level)
{
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::vector<std::array<double, 2> > pts;
  for(int i = 0; i < 4; ++i)
    for(int j = i + 1; j < 4; ++j)
    {
      const double a = t[i][axis] - level, b = t[j][axis] - level;
      if((a < 0) == (b < 0))
        continue;
      const double s = a / (a - b);
      pts.push_back({t[i][u] + s * (t[j][u] - t[i][u]), t[i][v] + s * (t[j][v] - t[i][v])});
    }
  if(pts.size() < 3)
    return {};
  double cx = 0, cy = 0;
  for(const auto& p : pts)
  {
    cx += p[0] / double(pts.size());
    cy += p[1] / double(pts.size());
  }
  std::sort(pts.begin(), pts.end(), [&](const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return std::atan2(a[1] - cy, a[0] - cx) < std::atan2(b[1] - cy, b[0] - cx);
  });
  return pts;
}

bool write_cut_view(const std::string& file, const Soup& soup, int axis, double fraction, const std::string& title)
{
  CGAL::Bbox_3 box;
  for(std::size_t t = 0; t < soup.tetrahedra.size(); ++t)
    if(soup.subdomain_indices[t] == BCC::inside_subdomain_index)
      for(std::size_t v : soup.tetrahedra[t])
        box += soup.points[v].bbox();
  const double level = box.min(axis) + fraction * (box.max(axis) - box.min(axis));
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double size = 800, margin = 20;
  const double scale = size / (std::max)(box.max(u) - box.min(u), box.max(v) - box.min(v));
  std::ofstream os(file);
  os << std::fixed << std::setprecision(2)
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size + 2 * margin << "\" height=\"" << size + 2 * margin + 30
     << "\" font-family=\"sans-serif\" font-size=\"14\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
     << "<text x=\"" << margin << "\" y=\"20\">" << title << ", cut at " << "xyz"[axis] << " = " << std::defaultfloat << std::setprecision(4) << level
     << std::fixed << std::setprecision(2) << "</text>\n"
     << "<g transform=\"translate(" << margin << " " << margin + 30 << ")\" fill=\"#cfe0f5\" stroke=\"#1f3f6f\""
     << " stroke-width=\"0.4\">\n";
  for(std::size_t t = 0; t < soup.tetrahedra.size(); ++t)
  {
    if(soup.subdomain_indices[t] != BCC::inside_subdomain_index)
      continue;
    std::array<K::Point_3, 4> corners;
    for(int i = 0; i < 4; ++i)
      corners[std::size_t(i)] = soup.points[soup.tetrahedra[t][std::size_t(i)]];
    const auto poly = cut_polygon(corners, axis, level);
    if(poly.empty())
      continue;
    os << "<polygon points=\"";
    for(const auto& p : poly)
      os << (p[0] - box.min(u)) * scale << "," << size - (p[1] - box.min(v)) * scale << " ";
    os << "\"/>\n";
  }
  os << "</g>\n</svg>\n";
  return bool(os);
}

} // namespace

// The CLI's names (bcc_mesh_3 --face-size-rule); false for any other.
bool parse_face_size_rule(const std::string& name, BCC::Face_size_rule& rule)
{
  using Rule = BCC::Face_size_rule;
  const std::pair<const char*, Rule> names[] = {
    {"none", Rule::NONE}, {"stop-at-face-size", Rule::STOP_AT_FACE_SIZE}, {"split-long-faces", Rule::SPLIT_LONG_FACES}};
  for(const auto& n : names)
    if(name == n.first)
    {
      rule = n.second;
      return true;
    }
  return false;
}

int main(int argc, char** argv)
{
  std::string input, svg;
  int depth = 7, axis = 2;
  double at = 0.5;
  BCC::Face_size_rule rule = BCC::Face_size_rule::NONE;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if(a == "--max-depth" && has_value) depth = std::atoi(argv[++i]);
    else if(a == "--svg" && has_value) svg = argv[++i];
    else if(a == "--at" && has_value) at = std::atof(argv[++i]);
    else if(a == "--face-size-rule" && has_value && parse_face_size_rule(argv[i + 1], rule)) ++i;
    else if(a == "--axis" && has_value)
    {
      const std::string x = argv[++i];
      axis = x == "x" ? 0 : (x == "y" ? 1 : 2);
    }
    else if(input.empty() && a[0] != '-') input = a;
    else
    {
      std::cerr << "usage: bcc_adaptivity MESH.off [--max-depth D] [--svg CUT.svg] [--axis x|y|z] [--at F] "
                   "[--face-size-rule none|stop-at-face-size|split-long-faces]\n";
      return 2;
    }
  }
  Mesh mesh;
  if(input.empty() || !CGAL::IO::read_polygon_mesh(input, mesh) || mesh.is_empty())
  {
    std::cerr << "bcc_adaptivity: error: " << input << ": cannot read a surface mesh\n";
    return 1;
  }
  struct Mode { const char* name; bool uniform_surface, grading; };
  const Mode modes[] = {{"graded", false, true}, {"uniform surface", true, true}, {"no grading", false, false}};
  std::cout << input << ", max depth " << depth << ", domain inside, one thread\n" << std::fixed;
  for(const Mode& m : modes)
  {
    BCC::Statistics stats;
    CGAL::Real_timer timer;
    timer.start();
    const Soup soup = BCC::make_tetrahedron_soup(
      mesh, BP::max_depth(depth).face_size_rule(rule).uniform_surface(m.uniform_surface).grading(m.grading)
              .statistics(&stats));
    timer.stop();
    const std::size_t tets = std::size_t(std::count(soup.subdomain_indices.begin(), soup.subdomain_indices.end(),
                                                    BCC::inside_subdomain_index));
    const BCC::internal::Curvature_grading r = BCC::internal::curvature_grading(soup, mesh, K());
    std::cout << std::setprecision(3) << m.name << ": " << tets << " tets, " << stats.lattice_tetrahedra
              << " lattice tets, " << stats.octree_leaves << " octree leaves, min dihedral "
              << BCC::dihedral_statistics(soup).min << " deg (bound " << stats.certified_min_dihedral_deg
              << "), extra snaps " << stats.angle_bound_snapped_nodes << " (farthest "
              << stats.max_angle_bound_snap_distance << " of an edge), boundary edge curved/flat "
              << r.curved_mean_edge << " / " << r.flat_mean_edge << " = " << r.ratio() << "\n  times (s):";
    for(const auto& t : stats.timings_s)
      std::cout << " " << t.first << " " << t.second;
    std::cout << ", total " << timer.time() << "\n";
    if(!svg.empty() && m.grading && !m.uniform_surface &&
       !write_cut_view(svg, soup, axis, at, input.substr(input.find_last_of('/') + 1) + ", graded, max depth " +
                                              std::to_string(depth)))
    {
      std::cerr << "bcc_adaptivity: error: " << svg << ": cannot write\n";
      return 1;
    }
  }
  return 0;
}
