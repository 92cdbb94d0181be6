// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// bcc_angle_bound: the angle certificate. Enumerates every lattice tetrahedron class the lattice
// builder produces, every sign pattern and the cut positions on [lambda, 1 - lambda] of each cut
// edge, decomposes each configuration with the mesher's own stencil code, and reports the smallest
// dihedral angle of the inside part (domain = inside) and of both parts (domain = both).
// --certify adds a rigorous lower bound by interval branch and bound over the cut positions.
// See doc/BCC_mesh_3/certificate.md.

#include <CGAL/BCC_mesh_3/internal/angle_certificate.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

namespace C = CGAL::BCC_mesh_3::internal::certificate;

static int usage(const char* argv0)
{
  std::cerr << "usage: " << argv0
            << " [--lambda L] [--samples N] [--json] [--paper] [--certify] [--threads T] [--max-boxes B] [--svg FILE]"
               " [--lattice uniform|uniform-surface|graded] [--angle-bound DEG (0: no extra snap)]\n";
  return 2;
}

int main(int argc, char** argv)
{
  C::Settings settings;
  bool json = false;
  std::string svg;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if(a == "--lambda" && has_value) settings.lambda = std::atof(argv[++i]);
    else if(a == "--samples" && has_value) settings.samples = std::atoi(argv[++i]);
    else if(a == "--threads" && has_value) settings.threads = std::atoi(argv[++i]);
    else if(a == "--max-boxes" && has_value) settings.max_boxes_per_case = std::size_t(std::atoll(argv[++i]));
    else if(a == "--json") json = true;
    else if(a == "--svg" && has_value) svg = argv[++i];
    else if(a == "--paper") settings.paper = true;
    else if(a == "--angle-bound" && has_value) settings.angle_bound = std::atof(argv[++i]);
    else if(a == "--lattice" && has_value)
    {
      const std::string m = argv[++i];
      if(m == "uniform") settings.mode = CGAL::BCC_mesh_3::internal::Lattice_mode::UNIFORM;
      else if(m == "uniform-surface") settings.mode = CGAL::BCC_mesh_3::internal::Lattice_mode::UNIFORM_SURFACE;
      else if(m == "graded") settings.mode = CGAL::BCC_mesh_3::internal::Lattice_mode::GRADED;
      else return usage(argv[0]);
    }
    else if(a == "--certify") settings.certify = true;
    else return usage(argv[0]);
  }
  if(!(settings.lambda > 0 && settings.lambda <= 0.5) || settings.samples < 2 || settings.threads < 1 ||
     settings.max_boxes_per_case < 1 || settings.angle_bound > CGAL::BCC_mesh_3::internal::max_angle_bound_deg)
  {
    std::cerr << "bcc_angle_bound: --lambda must lie in (0, 0.5], --samples >= 2, --threads >= 1, --max-boxes >= 1, --angle-bound <= 40\n";
    return 2;
  }
  const C::Report report = C::run(settings);
  if(!svg.empty())
  {
    std::ofstream os(svg);
    C::write_svg(os, settings, report);
    if(!os)
    {
      std::cerr << "bcc_angle_bound: error: " << svg << ": cannot write\n";
      return 1;
    }
  }
  if(json)
    C::write_json(std::cout, settings, report);
  else
    C::write_text(std::cout, settings, report);
  return 0;
}
