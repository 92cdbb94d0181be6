// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// The stored certificate run (doc/BCC_mesh_3/certificate/bcc_angle_bound_lambda_0.2.json), read by the
// stencil and certificate tests with a tiny ad-hoc reader (no JSON library).

#ifndef CGAL_BCC_MESH_3_TEST_STORED_CERTIFICATE_H
#define CGAL_BCC_MESH_3_TEST_STORED_CERTIFICATE_H

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace stored_certificate {

struct Stored_case
{
  std::string tet_class, signs;
  double min_inside = -1, min_both = -1;
  double certified_inside = -1, certified_both = -1;
  bool has_certified = false;
  double snap_inside = 0, snap_both = 0; // farthest extra snap (absent in stencils-alone runs: 0)
};

struct Stored_run
{
  double lambda = -1;
  int samples = -1;
  double min_inside = -1, min_both = -1;
  bool has_certified = false;
  double certified_inside = -1, certified_both = -1;
  double angle_bound = 0, snap_inside = 0, snap_both = 0;
  std::vector<Stored_case> cases;
};

// The stencils-alone run on the uniform lattice at lambda = 0.2 (what certified_bounds.h rests on).
constexpr const char* stencils_run = "bcc_angle_bound_lambda_0.2.json";

// A stored run in doc/BCC_mesh_3/certificate/; for the stencils-alone run the environment variable
// BCC_CERTIFICATE_JSON may point to another file (to check a fresh `bcc_angle_bound --certify --json`
// output before it replaces the stored one).
inline std::string certificate_path(const std::string& file = stencils_run)
{
  const char* env = std::getenv("BCC_CERTIFICATE_JSON");
  if(file == stencils_run && env != nullptr && *env != '\0')
    return env;
  // BCC_TEST_DATA_DIR is <repo>/test/BCC_mesh_3/data, which need not exist: strip it instead of using "..".
  std::string root = BCC_TEST_DATA_DIR;
  const std::string suffix = "/test/BCC_mesh_3/data";
  if(root.size() >= suffix.size() && root.compare(root.size() - suffix.size(), suffix.size(), suffix) == 0)
    root.erase(root.size() - suffix.size());
  else
    root += "/../../..";
  return root + "/doc/BCC_mesh_3/certificate/" + file;
}

inline bool json_field(const std::string& row, const std::string& key, std::string& value)
{
  const std::string pattern = "\"" + key + "\"";
  std::size_t p = row.find(pattern);
  if(p == std::string::npos)
    return false;
  p = row.find(':', p + pattern.size());
  if(p == std::string::npos)
    return false;
  ++p;
  while(p < row.size() && std::isspace((unsigned char)row[p]))
    ++p;
  if(p < row.size() && row[p] == '"')
  {
    const std::size_t q = row.find('"', p + 1);
    if(q == std::string::npos)
      return false;
    value = row.substr(p + 1, q - p - 1);
    return true;
  }
  std::size_t q = p;
  while(q < row.size() && (std::isdigit((unsigned char)row[q]) || row[q] == '-' || row[q] == '+' || row[q] == '.' ||
                           row[q] == 'e' || row[q] == 'E'))
    ++q;
  value = row.substr(p, q - p);
  return q > p;
}

inline bool json_number(const std::string& row, const std::string& key, double& x)
{
  std::string v;
  if(!json_field(row, key, v))
    return false;
  char* end = nullptr;
  x = std::strtod(v.c_str(), &end);
  return end != v.c_str();
}

inline bool read_certificate(Stored_run& run, std::string& error, const std::string& file = stencils_run)
{
  const std::string path = certificate_path(file);
  std::ifstream in(path);
  if(!in)
  {
    error = "cannot open " + path + " (the stored certificate run)";
    return false;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::size_t p = text.find("\"cases\"");
  if(p == std::string::npos)
  {
    error = "no \"cases\" in " + path;
    return false;
  }
  const std::string header = text.substr(0, p);
  double samples = -1;
  if(!json_number(header, "lambda", run.lambda) || !json_number(header, "samples", samples) ||
     !json_number(header, "min_dihedral_deg", run.min_inside) || !json_number(header, "min_dihedral_deg_both", run.min_both))
  {
    error = "the header of " + path + " lacks lambda, samples or the minima";
    return false;
  }
  run.samples = int(samples);
  run.has_certified = json_number(header, "certified_min_dihedral_deg", run.certified_inside) &&
                      json_number(header, "certified_min_dihedral_deg_both", run.certified_both);
  json_number(header, "angle_bound_deg", run.angle_bound);
  json_number(header, "max_snap_distance", run.snap_inside);
  json_number(header, "max_snap_distance_both", run.snap_both);
  p = text.find("\"class\"", p);
  while(p != std::string::npos)
  {
    const std::size_t next = text.find("\"class\"", p + 7);
    const std::string row = text.substr(p, next == std::string::npos ? std::string::npos : next - p);
    Stored_case c;
    if(!json_field(row, "class", c.tet_class) || !json_field(row, "signs", c.signs) ||
       !json_number(row, "min_dihedral_deg", c.min_inside) || !json_number(row, "min_dihedral_deg_both", c.min_both))
    {
      error = "malformed case row: " + row.substr(0, 200);
      return false;
    }
    c.has_certified = json_number(row, "certified_min_dihedral_deg", c.certified_inside) &&
                      json_number(row, "certified_min_dihedral_deg_both", c.certified_both);
    json_number(row, "max_snap_distance", c.snap_inside);
    json_number(row, "max_snap_distance_both", c.snap_both);
    run.cases.push_back(c);
    p = next;
  }
  if(run.cases.empty())
  {
    error = "no case rows in " + path;
    return false;
  }
  return true;
}

} // namespace stored_certificate

#endif // CGAL_BCC_MESH_3_TEST_STORED_CERTIFICATE_H
