// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// The first example: mesh the volume bounded by a closed surface and write it in Medit format.
// Usage: bcc_mesh_3_example [INPUT] [OUT.mesh]   (defaults: the bundled surface, out.mesh)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/File_medit.h>
#include <CGAL/make_bcc_mesh_3.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char* argv[])
{
  const std::string filename = (argc > 1) ? argv[1] : BCC_DEFAULT_SURFACE;
  Mesh sm;
  if(!CGAL::IO::read_polygon_mesh(filename, sm))
  {
    std::cerr << "Invalid input: " << filename << std::endl;
    return EXIT_FAILURE;
  }

  try
  {
    auto c3t3 = CGAL::make_bcc_mesh_3(sm);

    std::ofstream out((argc > 2) ? argv[2] : "out.mesh");
    CGAL::IO::output_to_medit(out, c3t3);
    std::cout << c3t3.number_of_cells_in_complex() << " tetrahedra written" << std::endl;
  }
  catch(const std::invalid_argument& e) // sm does not bound a volume (open, non-manifold, ...)
  {
    std::cerr << filename << ": " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
