// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// Writes the bundled default input of BCC_mesh_3, data/bcc_default_surface.off: a closed, outward-oriented,
// self-intersection-free triangle surface of genus 1 made by the project itself (no third-party model).
//
// The surface is a torus around the z axis, ring radius R = 1, whose tube radius varies around the ring,
//   r(theta, phi) = 0.25 + 0.12 cos(theta) + 0.05 exp(-(d(theta, theta_b)/0.30)^2 - (d(phi, phi_b)/0.45)^2),
// so it has a tunnel, a thick side (r = 0.37), a thin side (r = 0.13) and a local bump: curvature that varies
// over a factor of about three, which is what the feature-sensitive octree has to follow.
// Each ring of vertices lies in the half-plane of angle theta; the cross-section there is star-shaped around the
// tube centre and R - r > 0, so the exact surface is embedded; the discretisation is checked before writing.
//
// Usage: bcc_mesh_3_make_default_surface [OUT.off]   (default: bcc_default_surface.off)
// The committed file was produced by this program; the test bcc_mesh_3_default_surface_matches_committed checks
// that it still is.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3                                          Point_3;
typedef CGAL::Surface_mesh<Point_3>                         Mesh;
typedef Mesh::Vertex_index                                  Vertex_index;
namespace PMP = CGAL::Polygon_mesh_processing;

// Shape and resolution. 72 x 36 quads = 5,184 triangles, 2,592 vertices.
constexpr int    n_theta     = 72;   // vertex rings around the z axis
constexpr int    n_phi       = 36;   // vertices per ring (around the tube)
constexpr double ring_radius = 1.0;  // R
constexpr double tube_mean   = 0.25; // r = tube_mean + tube_wave cos(theta) + bump
constexpr double tube_wave   = 0.12;
constexpr double bump_height = 0.05;
constexpr double bump_theta  = 1.9;  // bump centre, away from the symmetry planes of the cos(theta) wave
constexpr double bump_phi    = 0.6;  // on the outer, upper side of the tube
constexpr double bump_width_theta = 0.30;
constexpr double bump_width_phi   = 0.45;

const double pi = std::acos(-1.0);

// Signed angular difference a - b folded into [-pi, pi).
double angle_difference(double a, double b)
{
  double d = std::fmod(a - b + pi, 2 * pi);
  if(d < 0)
    d += 2 * pi;
  return d - pi;
}

double tube_radius(double theta, double phi)
{
  const double dt = angle_difference(theta, bump_theta) / bump_width_theta;
  const double dp = angle_difference(phi, bump_phi) / bump_width_phi;
  return tube_mean + tube_wave * std::cos(theta) + bump_height * std::exp(-(dt * dt) - (dp * dp));
}

Mesh make_surface()
{
  Mesh mesh;
  std::vector<Vertex_index> v(n_theta * n_phi);
  auto id = [](int i, int j) { return ((i % n_theta) * n_phi) + (j % n_phi); };

  for(int i = 0; i < n_theta; ++i)
  {
    const double theta = 2 * pi * i / n_theta;
    for(int j = 0; j < n_phi; ++j)
    {
      const double phi = 2 * pi * j / n_phi;
      const double r = tube_radius(theta, phi);
      const double rho = ring_radius + r * std::cos(phi); // distance to the z axis
      v[id(i, j)] = mesh.add_vertex(Point_3(rho * std::cos(theta), rho * std::sin(theta), r * std::sin(phi)));
    }
  }

  // (d/dtheta) x (d/dphi) of the parametrisation points outward, so (i,j) -> (i+1,j) -> (i+1,j+1) is outward.
  // Alternate the quad diagonal like a checkerboard so that the triangulation has no global twist.
  for(int i = 0; i < n_theta; ++i)
    for(int j = 0; j < n_phi; ++j)
    {
      const Vertex_index a = v[id(i, j)], b = v[id(i + 1, j)], c = v[id(i + 1, j + 1)], d = v[id(i, j + 1)];
      if((i + j) % 2 == 0)
      {
        mesh.add_face(a, b, c);
        mesh.add_face(a, c, d);
      }
      else
      {
        mesh.add_face(a, b, d);
        mesh.add_face(b, c, d);
      }
    }
  return mesh;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string out = (argc > 1) ? argv[1] : "bcc_default_surface.off";

  const Mesh mesh = make_surface();

  if(!CGAL::is_valid_polygon_mesh(mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Error: the generated surface is not a valid triangle mesh." << std::endl;
    return EXIT_FAILURE;
  }
  if(!CGAL::is_closed(mesh))
  {
    std::cerr << "Error: the generated surface is not closed." << std::endl;
    return EXIT_FAILURE;
  }
  if(PMP::does_self_intersect(mesh))
  {
    std::cerr << "Error: the generated surface self-intersects." << std::endl;
    return EXIT_FAILURE;
  }
  if(!PMP::is_outward_oriented(mesh))
  {
    std::cerr << "Error: the generated surface is not outward oriented." << std::endl;
    return EXIT_FAILURE;
  }

  if(!CGAL::IO::write_polygon_mesh(out, mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "Error: cannot write " << out << std::endl;
    return EXIT_FAILURE;
  }

  std::cout << "Wrote " << out << ": " << num_vertices(mesh) << " vertices, " << num_faces(mesh)
            << " triangles (closed, outward oriented, no self-intersection)." << std::endl;
  return EXIT_SUCCESS;
}
