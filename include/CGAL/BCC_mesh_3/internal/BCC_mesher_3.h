// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_BCC_MESHER_3_H
#define CGAL_BCC_MESH_3_INTERNAL_BCC_MESHER_3_H

// The driver: owns the data and runs the stages in the order the data flows through them.
//   0  local_frame.h          (make_bcc_mesh_3.h) the input translated near the origin, exactly
//   1  build_octree.h         top-down octree over the lattice cube, refined near the surface, balanced
//   2  build_graded_bcc_lattice.h  graded BCC nodes and tetrahedra on the octree leaves, or
//      build_bcc_lattice.h    the uniform lattice (no grading: every leaf at max_depth, built directly)
//   3  compute_signs.h        sign of every node through the domain oracle
//   4  compute_cut_points.h   crossing on every lattice edge with ends + and -
//   5  snap_cut_points.h      lambda test per cut; snapped nodes get sign 0
//      snap_for_angle_bound.h extra snaps until every cut tetrahedron's pieces are above the angle bound
//   6  stencil_table.h        sign pattern -> stencil (combinatorics only)
//      decompose_stencils.h   every lattice tetrahedron -> output tetrahedra
//   7  build_c3t3.h           output tetrahedra -> C3T3 (called by make_bcc_mesh_3)

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/build_graded_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/build_octree.h>
#include <CGAL/BCC_mesh_3/internal/compute_cut_points.h>
#include <CGAL/BCC_mesh_3/internal/compute_signs.h>
#include <CGAL/BCC_mesh_3/internal/decompose_stencils.h>
#include <CGAL/BCC_mesh_3/internal/snap_cut_points.h>
#include <CGAL/BCC_mesh_3/internal/snap_for_angle_bound.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Real_timer.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// The lattice the settings give: which tetrahedron classes can be cut, hence which certificate applies.
enum class Lattice_mode { UNIFORM, UNIFORM_SURFACE, GRADED };

struct Mesher_settings
{
  double lambda = 0.2;
  int max_depth = 6;
  int min_depth = 2;
  double flatness = 0.1;
  bool uniform_surface = false;
  Face_size_rule face_size_rule = Face_size_rule::NONE;
  Sizing_field sizing_field;    // empty: none
  bool grading = true;
  Domain domain = Domain::INSIDE;
  double angle_bound_deg = -1; // negative: the default of the lattice mode
  bool smoothing = true;        // boundary smoothing after the stencils (smooth_boundary.h)
  int smoothing_iterations = 3;
  int threads = 1;              // for the parallel loops (parallel.h); 0: all the machine has

  Lattice_mode lattice_mode() const
  {
    return !grading ? Lattice_mode::UNIFORM
                    : (uniform_surface ? Lattice_mode::UNIFORM_SURFACE : Lattice_mode::GRADED);
  }
  Octree_settings octree_settings() const
  {
    Octree_settings o;
    o.max_depth = max_depth;
    o.min_depth = min_depth;
    o.flatness = flatness;
    o.uniform_surface = uniform_surface;
    o.face_size_rule = face_size_rule;
    o.sizing_field = sizing_field;
    o.grading = grading;
    return o;
  }
};

// The paper's promises: above 10 degrees with a uniform boundary, above 5.71 degrees (its 5.717) with an
// adaptive one. The extra snap makes them hold; see doc/BCC_mesh_3/certificate.md for their cost.
inline double default_angle_bound_deg(Lattice_mode mode)
{
  return mode == Lattice_mode::GRADED ? 5.72 : 10.;
}

inline double angle_bound_deg(const Mesher_settings& s)
{
  return s.angle_bound_deg < 0 ? default_angle_bound_deg(s.lattice_mode()) : s.angle_bound_deg;
}

// Largest angle bound accepted (0 turns the extra snap off): every lattice tetrahedron class has dihedral angles of at least 45
// degrees, so the extra snap can always reach it.
constexpr double max_angle_bound_deg = 40.;

template <class Oracle>
class BCC_mesher_3
{
  const Oracle& m_oracle;
  Mesher_settings m_settings;
  Statistics m_stats;
  Real_timer m_timer;

  Bcc_octree m_octree;
  Graded_bcc_lattice m_graded;
  Bcc_lattice m_uniform;
  const std::vector<Coord3>* m_nodes = nullptr;
  std::vector<std::int8_t> m_signs;
  Cut_points m_cuts;

  void start_stage() { m_timer.reset(); m_timer.start(); }
  void end_stage(const char* name)
  {
    m_timer.stop();
    m_stats.timings_s.emplace_back(name, m_timer.time());
  }

  // Stages 3 to 6, the same on either lattice.
  template <class Lattice, class Point_3>
  void run_stages(const Lattice& lattice, Tetrahedron_soup<Point_3>& soup)
  {
    m_nodes = &lattice.nodes;
    m_stats.lattice_nodes = lattice.nodes.size();
    m_stats.lattice_tetrahedra = lattice.tets.size();

    start_stage();
    compute_signs(lattice, m_oracle, m_signs);
    end_stage("signs");

    start_stage();
    compute_cut_points(lattice, m_signs, m_oracle, m_cuts);
    end_stage("cut_points");
    m_stats.cut_edges = m_cuts.edges.size();

    start_stage();
    m_stats.snapped_nodes = snap_cut_points(m_cuts, m_settings.lambda, m_signs);
    const double bound = angle_bound_deg(m_settings);
    std::vector<Decided_tet> decided = decide_cut_tets(lattice, m_cuts, m_signs, bound);
    if(bound > 0)
    {
      const Angle_bound_snaps extra = snap_for_angle_bound(lattice, m_cuts, bound, m_signs, decided);
      m_stats.angle_bound_snapped_nodes = extra.nodes;
      m_stats.max_angle_bound_snap_distance = extra.max_distance;
    }
    end_stage("snap");

    start_stage();
    decompose_stencils(lattice, m_signs, std::move(m_cuts), decided, m_oracle, m_settings.domain, soup,
                       m_stats.steiner_points);
    end_stage("stencils");
  }

public:
  BCC_mesher_3(const Oracle& oracle, const Mesher_settings& settings)
    : m_oracle(oracle), m_settings(settings)
  {
    if(!(settings.lambda > 0 && settings.lambda < 0.5))
      throw std::invalid_argument("lambda must lie in (0, 0.5)");
    if(settings.max_depth < 2 || settings.max_depth > 10)
      throw std::invalid_argument("max_depth must lie in [2, 10]");
    if(settings.min_depth < 0 || settings.min_depth > settings.max_depth)
      throw std::invalid_argument("min_depth must lie in [0, max_depth]");
    if(!(settings.flatness >= 0) || !(settings.flatness < 1e300))
      throw std::invalid_argument("flatness must be a finite number >= 0");
    const double bound = angle_bound_deg(settings);
    if(!(bound >= 0 && bound <= max_angle_bound_deg))
      throw std::invalid_argument("angle_bound must lie in [0, 40] degrees");
    if(settings.threads < 0)
      throw std::invalid_argument("threads must not be negative (0 uses every hardware thread)");
  }

  const Statistics& statistics() const { return m_stats; }
  const std::vector<Coord3>& lattice_nodes() const { return *m_nodes; }
  const std::vector<std::int8_t>& signs() const { return m_signs; }

  // `triangles`: the input surface as a random-access range of triangles (see build_octree), used by the octree only.
  template <class TriangleRange, class Point_3>
  void operator()(const Bbox_3& bbox, const TriangleRange& triangles, Tetrahedron_soup<Point_3>& soup)
  {
    if(m_settings.grading)
    {
      start_stage();
      build_octree(triangles, bbox, m_settings.octree_settings(), m_octree);
      end_stage("octree");
      m_stats.octree_leaves = m_octree.leaves().size();
      start_stage();
      build_graded_bcc_lattice(m_octree, m_graded);
      // what the later stages do not read is freed for them to reuse
      m_octree = Bcc_octree();
      std::vector<Int3>().swap(m_graded.int_nodes);
      end_stage("lattice");
      run_stages(m_graded, soup);
    }
    else
    {
      start_stage();
      build_uniform_bcc_lattice(bbox, m_settings.max_depth, m_uniform);
      end_stage("lattice");
      run_stages(m_uniform, soup);
    }
  }
};

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_BCC_MESHER_3_H
