// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_BCC_MESHER_3_H
#define CGAL_BCC_MESH_3_INTERNAL_BCC_MESHER_3_H

// The driver: owns the data and runs the stages in the order the data flows through them.
//   2  build_bcc_lattice.h    BCC nodes and tetrahedra filling the lattice cube
//   3  compute_signs.h        sign of every node through the domain oracle
//   4  compute_cut_points.h   crossing on every lattice edge with ends + and -
//   5  snap_cut_points.h      lambda test per cut; snapped nodes get sign 0
//   6  stencil_table.h        sign pattern -> stencil (combinatorics only)
//      decompose_stencils.h   every lattice tetrahedron -> output tetrahedra
//   7  build_c3t3.h           output tetrahedra -> C3T3 (called by make_bcc_mesh_3)
// (Stage 1, the octree, comes with the graded lattice.)

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/build_bcc_lattice.h>
#include <CGAL/BCC_mesh_3/internal/compute_cut_points.h>
#include <CGAL/BCC_mesh_3/internal/compute_signs.h>
#include <CGAL/BCC_mesh_3/internal/decompose_stencils.h>
#include <CGAL/BCC_mesh_3/internal/snap_cut_points.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Real_timer.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

struct Mesher_settings
{
  double lambda = 0.2;
  int max_depth = 6;
  Domain domain = Domain::INSIDE;
};

template <class Oracle>
class BCC_mesher_3
{
  const Oracle& m_oracle;
  Mesher_settings m_settings;
  Statistics m_stats;
  Real_timer m_timer;

  Bcc_lattice m_lattice;
  std::vector<std::int8_t> m_signs;
  Cut_points m_cuts;

  void start_stage() { m_timer.reset(); m_timer.start(); }
  void end_stage(const char* name)
  {
    m_timer.stop();
    m_stats.timings_s.emplace_back(name, m_timer.time());
  }

public:
  BCC_mesher_3(const Oracle& oracle, const Mesher_settings& settings)
    : m_oracle(oracle), m_settings(settings)
  {
    if(!(settings.lambda > 0 && settings.lambda < 0.5))
      throw std::invalid_argument("lambda must lie in (0, 0.5)");
  }

  const Statistics& statistics() const { return m_stats; }
  const Bcc_lattice& lattice() const { return m_lattice; }
  const std::vector<std::int8_t>& signs() const { return m_signs; }

  template <class Point_3>
  void operator()(const Bbox_3& bbox, Tetrahedron_soup<Point_3>& soup)
  {
    start_stage();
    build_uniform_bcc_lattice(bbox, m_settings.max_depth, m_lattice);
    end_stage("lattice");
    m_stats.lattice_nodes = m_lattice.nodes.size();
    m_stats.lattice_tetrahedra = m_lattice.tets.size();

    start_stage();
    compute_signs(m_lattice, m_oracle, m_signs);
    end_stage("signs");

    start_stage();
    compute_cut_points(m_lattice, m_signs, m_oracle, m_cuts);
    end_stage("cut_points");
    m_stats.cut_edges = m_cuts.edges.size();

    start_stage();
    m_stats.snapped_nodes = snap_cut_points(m_cuts, m_settings.lambda, m_signs);
    end_stage("snap");

    start_stage();
    decompose_stencils(m_lattice, m_signs, m_cuts, m_oracle, m_settings.domain, soup, m_stats.steiner_points);
    end_stage("stencils");
  }
};

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_BCC_MESHER_3_H
