// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_TEST_MESHES_H
#define CGAL_BCC_MESH_3_TEST_MESHES_H

// Where the tests find the public meshes (scripts/setup.sh extracts libcgal-demo's data/meshes/*.off),
// and reading one as a surface mesh.

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace test_meshes {

// The folder holding meshes/*.off: $BCC_DATA_DIR, or the one CMake was configured with.
inline std::string data_dir()
{
  const char* env = std::getenv("BCC_DATA_DIR");
  return (env != nullptr && *env != '\0') ? std::string(env) : std::string(BCC_DEFAULT_DATA_DIR);
}

inline std::string public_mesh_path(const std::string& name) { return data_dir() + "/meshes/" + name + ".off"; }

// A missing or unreadable mesh is a test failure, never a reason to skip.
template <class Mesh>
Mesh read_mesh(const std::string& path)
{
  Mesh m;
  const bool ok = CGAL::IO::read_polygon_mesh(path, m);
  EXPECT_TRUE(ok) << "cannot read " << path;
  EXPECT_FALSE(m.is_empty()) << path;
  return m;
}

} // namespace test_meshes

#endif // CGAL_BCC_MESH_3_TEST_MESHES_H
