// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

// What the three comparison runners (bcc_runner, tetgen_runner, mesh_3_runner) share, so that every mesher is
// read, timed and measured by the same code: the input loader, a stage timer, the peak memory, the metrics of a
// tetrahedron soup (through <CGAL/BCC_mesh_3/mesh_quality.h>) and the one JSON line each runner prints.

#ifndef BCC_MESH_3_BENCHMARK_COMPARISON_COMMON_H
#define BCC_MESH_3_BENCHMARK_COMPARISON_COMMON_H

#include <CGAL/BCC_mesh_3/IO/read_polygon_soup.h>
#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/polygon_soup_is_mesh.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <sys/resource.h>
#include <time.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace bcc_comparison {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::BCC_mesh_3::Tetrahedron_soup<Point> Soup;
using CGAL::BCC_mesh_3::Soup_index;
namespace PMP = CGAL::Polygon_mesh_processing;

// Wall-clock stage times in the order they ran, and the process CPU time they took in all (on a shared machine
// the CPU time of a one-thread run is the steadier figure).
class Stage_timer
{
  typedef std::chrono::steady_clock Clock;
  Clock::time_point start_ = Clock::now();
  double cpu_start_ = cpu_now();

  static double cpu_now()
  {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }

public:
  std::vector<std::pair<std::string, double> > stages;
  double cpu_s = 0;

  // records the time since the last call (or construction, or restart) as stage `name`
  void lap(const std::string& name)
  {
    const Clock::time_point now = Clock::now();
    const double cpu = cpu_now();
    stages.emplace_back(name, std::chrono::duration<double>(now - start_).count());
    cpu_s += cpu - cpu_start_;
    start_ = now;
    cpu_start_ = cpu;
  }
  void restart()
  {
    start_ = Clock::now();
    cpu_start_ = cpu_now();
  }
  // after fork(): the child's CPU clock starts again from zero
  void restart_cpu() { cpu_start_ = cpu_now(); }
};

// Peak resident set size of this process's address space so far: VmHWM in /proc/self/status (kB), or elsewhere
// getrusage's ru_maxrss. On Linux ru_maxrss keeps the high-water mark of the address space the process had before
// its exec: started by compare.py, a runner reported the Python parent's resident size as its own peak (elephant:
// 16.5 MB, where the run itself peaks at 13.7 MB).
inline double peak_rss_mb()
{
  std::ifstream status("/proc/self/status");
  for(std::string line; std::getline(status, line);)
    if(line.compare(0, 6, "VmHWM:") == 0)
      return std::stod(line.substr(6)) / 1024.;
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.;
}

// The input as every mesher gets it: the polygon soup of the file, repaired and oriented (the soup is what
// BCC_mesh_3 takes), and the triangle mesh built from it (what TetGen and Mesh_3 take).
struct Input
{
  std::string path;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  Mesh mesh;
  bool closed = false;
  double bbox_diagonal = 0;
  double volume = std::numeric_limits<double>::quiet_NaN(); // NaN for an open surface: no volume to compare to
};

// Reads `path`; returns false with `error` set if the file cannot be read or has no polygon-mesh form.
inline bool load_input(const std::string& path, Input& in, std::string& error)
{
  in.path = path;
  // the package's reader (the CLI's), for every runner: CGAL's stream-based one took bunny00 about 0.2 s longer
  try
  {
    CGAL::BCC_mesh_3::IO::read_polygon_soup(path, in.points, in.polygons);
  }
  catch(const CGAL::BCC_mesh_3::IO::Read_error& e)
  {
    error = e.what();
    return false;
  }
  if(in.polygons.empty())
  {
    error = "no polygons in " + path;
    return false;
  }
  // The library's soup path: the repair skipped where it changes nothing, the orientation where the repaired soup
  // is a polygon mesh (consistently oriented then: orienting it would cost bunny00 0.25 s, as much as its reading).
  bool repaired;
  if(!CGAL::BCC_mesh_3::internal::repair_polygon_soup_into_polygon_mesh(in.points, in.polygons, repaired))
    PMP::orient_polygon_soup(in.points, in.polygons);
  PMP::polygon_soup_to_polygon_mesh(in.points, in.polygons, in.mesh);
  if(!CGAL::is_triangle_mesh(in.mesh))
    PMP::triangulate_faces(in.mesh);
  if(num_faces(in.mesh) == 0)
  {
    error = "no faces after repairing " + path;
    return false;
  }
  const CGAL::Bbox_3 b = PMP::bbox(in.mesh);
  in.bbox_diagonal = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                               CGAL::square(b.zmax() - b.zmin()));
  in.closed = CGAL::is_closed(in.mesh);
  if(in.closed)
    in.volume = CGAL::to_double(PMP::volume(in.mesh));
  return true;
}

// Adds tetrahedron (a, b, c, d) to `soup` with subdomain index 1, positively oriented (TetGen's and
// Mesh_3's orientation conventions differ; the metrics count an inverted tetrahedron as flat).
inline void add_tetrahedron(Soup& soup, Soup_index a, Soup_index b, Soup_index c, Soup_index d)
{
  if(CGAL::orientation(soup.points[a], soup.points[b], soup.points[c], soup.points[d]) == CGAL::NEGATIVE)
    std::swap(c, d);
  soup.tetrahedra.push_back({a, b, c, d});
  soup.subdomain_indices.push_back(1);
}

// Everything measured on a mesh, all from <CGAL/BCC_mesh_3/mesh_quality.h> on the tetrahedra with a nonzero
// subdomain index.
struct Metrics
{
  std::size_t tets = 0, vertices = 0, tets_below_5deg = 0;
  CGAL::BCC_mesh_3::Dihedral_statistics dihedral;
  CGAL::BCC_mesh_3::Hausdorff_distances hausdorff;
  double volume = 0;
  bool measured = false; // false: only counts (the timing runs skip the costly part)
};

// The surface of the meshed domain: the faces of the tetrahedra with a nonzero index that are not shared with
// another such tetrahedron, as CGAL::BCC_mesh_3::hausdorff_distances() reads the surface of a soup.
inline std::vector<std::array<std::size_t, 3> > domain_surface(const Soup& domain)
{
  namespace BI = CGAL::BCC_mesh_3::internal;
  std::vector<std::array<std::size_t, 3> > triangles;
  for(BI::Face_id f : BI::soup_boundary_faces(domain, false))
  {
    const Soup::Tetrahedron& T = domain.tetrahedra[f / 4];
    const int k = int(f % 4);
    triangles.push_back({T[BI::face_vertex(k, 0)], T[BI::face_vertex(k, 1)], T[BI::face_vertex(k, 2)]});
  }
  return triangles;
}

// With `full`, also the angles, the Hausdorff distances (10^5 samples per side, seed 0) and the volume.
inline Metrics measure(const Soup& soup, const Input& in, const bool full)
{
  namespace BI = CGAL::BCC_mesh_3::internal;
  Metrics m;
  Soup domain; // the tetrahedra with a nonzero index only, so that the hull of a box-filling soup is no surface
  domain.points = soup.points;
  std::vector<char> used(soup.points.size(), 0);
  for(std::size_t t = 0; t < soup.tetrahedra.size(); ++t)
    if(soup.subdomain_indices[t] != 0)
    {
      domain.tetrahedra.push_back(soup.tetrahedra[t]);
      domain.subdomain_indices.push_back(soup.subdomain_indices[t]);
      for(std::size_t v : soup.tetrahedra[t])
        if(!used[v])
        {
          used[v] = 1;
          ++m.vertices;
        }
    }
  m.tets = domain.tetrahedra.size();
  if(!full)
    return m;
  m.measured = true;
  m.dihedral = CGAL::BCC_mesh_3::dihedral_statistics(domain);
  for(const Soup::Tetrahedron& T : domain.tetrahedra)
  {
    double smallest = 180;
    for(double a : BI::dihedral_angles_deg(BI::to_coord3(domain.points[T[0]]), BI::to_coord3(domain.points[T[1]]),
                                           BI::to_coord3(domain.points[T[2]]), BI::to_coord3(domain.points[T[3]])))
      smallest = (std::min)(smallest, a);
    m.tets_below_5deg += (smallest < 5);
  }
  for(int index : {CGAL::BCC_mesh_3::inside_subdomain_index, CGAL::BCC_mesh_3::outside_subdomain_index})
    m.volume += CGAL::BCC_mesh_3::volume(domain, index);
  std::vector<Point> input_points;
  std::vector<std::array<std::size_t, 3> > input_triangles;
  BI::triangle_mesh_to_soup<K>(in.mesh, input_points, input_triangles);
  m.hausdorff = BI::hausdorff_from_triangles<K>(domain.points, domain_surface(domain), input_points, input_triangles,
                                                100000, 0);
  return m;
}

inline std::string json_string(const std::string& s)
{
  std::string r = "\"";
  for(char c : s)
  {
    if(c == '"' || c == '\\')
      r += '\\', r += c;
    else if(c == '\n')
      r += "\\n";
    else if(static_cast<unsigned char>(c) < 0x20)
      r += ' ';
    else
      r += c;
  }
  return r + "\"";
}

inline std::string json_number(const double x)
{
  if(!std::isfinite(x))
    return "null";
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.precision(9);
  s << x;
  return s.str();
}

// The one line a runner prints: who, on what, with which settings, the outcome and the figures.
struct Report
{
  std::string mesher, settings, status = "ok", message;
  std::vector<std::pair<std::string, std::string> > extra; // (key, JSON value), mesher-specific
  Stage_timer timer;
  double peak_mb = 0;
  Metrics metrics;

  // marks the run failed with `why` (the peak memory is taken now)
  void fail(const std::string& why)
  {
    peak_mb = peak_rss_mb();
    status = "failed";
    message = why;
  }
  // prints the line and returns the runner's exit code
  int finish(const Input& in) const
  {
    print(in);
    return status == "ok" ? 0 : 1;
  }

  void print(const Input& in, std::ostream& os = std::cout) const
  {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s << "{\"mesher\":" << json_string(mesher) << ",\"input\":" << json_string(in.path)
      << ",\"settings\":" << json_string(settings) << ",\"status\":" << json_string(status)
      << ",\"message\":" << json_string(message) << ",\"input_closed\":" << (in.closed ? "true" : "false")
      << ",\"input_faces\":" << num_faces(in.mesh) << ",\"bbox_diagonal\":" << json_number(in.bbox_diagonal)
      << ",\"input_volume\":" << json_number(in.volume)
      << ",\"tets\":" << metrics.tets << ",\"vertices\":" << metrics.vertices;
    double total = 0;
    s << ",\"times_s\":{";
    for(std::size_t i = 0; i < timer.stages.size(); ++i)
    {
      s << (i ? "," : "") << json_string(timer.stages[i].first) << ":" << json_number(timer.stages[i].second);
      total += timer.stages[i].second;
    }
    s << "},\"total_s\":" << json_number(total) << ",\"cpu_s\":" << json_number(timer.cpu_s)
      << ",\"peak_rss_mb\":" << json_number(peak_mb);
    for(const std::pair<std::string, std::string>& kv : extra)
      s << "," << json_string(kv.first) << ":" << kv.second;
    if(metrics.measured)
    {
      const CGAL::BCC_mesh_3::Dihedral_statistics& d = metrics.dihedral;
      const CGAL::BCC_mesh_3::Hausdorff_distances& h = metrics.hausdorff;
      s << ",\"min_dihedral_deg\":" << json_number(d.min) << ",\"max_dihedral_deg\":" << json_number(d.max)
        << ",\"mean_dihedral_deg\":" << json_number(d.mean) << ",\"tets_below_5deg\":" << metrics.tets_below_5deg
        << ",\"hausdorff_mesh_to_input\":" << json_number(h.mesh_to_input_max)
        << ",\"hausdorff_input_to_mesh\":" << json_number(h.input_to_mesh_max)
        << ",\"hausdorff\":" << json_number(h.symmetric_max()) << ",\"volume\":" << json_number(metrics.volume)
        << ",\"volume_error\":" << json_number((metrics.volume - in.volume) / in.volume) << ",\"histogram\":[";
      for(std::size_t k = 0; k < d.histogram.size(); ++k)
        s << (k ? "," : "") << d.histogram[k];
      s << "]";
    }
    s << "}\n";
    os << s.str() << std::flush;
  }
};

// Command line shared by the runners: INPUT [--metrics] plus mesher-specific `--key value` options.
struct Arguments
{
  std::string input;
  bool metrics = false;
  std::vector<std::pair<std::string, std::string> > options;

  bool parse(int argc, char** argv, const std::vector<std::string>& flags)
  {
    for(int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if(a == "--metrics")
        metrics = true;
      else if(a.rfind("--", 0) == 0)
      {
        bool is_flag = false;
        for(const std::string& f : flags)
          is_flag = is_flag || f == a;
        if(is_flag)
          options.emplace_back(a, "");
        else if(i + 1 < argc)
          options.emplace_back(a, argv[++i]);
        else
          return false;
      }
      else if(input.empty())
        input = a;
      else
        return false;
    }
    return !input.empty();
  }
  std::string get(const std::string& key, const std::string& fallback) const
  {
    for(const std::pair<std::string, std::string>& kv : options)
      if(kv.first == key)
        return kv.second;
    return fallback;
  }
  bool has(const std::string& key) const
  {
    for(const std::pair<std::string, std::string>& kv : options)
      if(kv.first == key)
        return true;
    return false;
  }
};

// Loads the input and, on failure, prints a failed report; returns false then (the runner exits 1).
inline bool load_or_report(const Arguments& args, Input& in, Report& report)
{
  std::string error;
  report.timer.restart();
  if(!load_input(args.input, in, error))
  {
    report.fail(error);
    report.finish(in);
    return false;
  }
  report.timer.lap("read");
  return true;
}

// The `main` of a runner: parses the command line (`flags` are the options without a value), loads the input
// (stage "read") and returns `run(args, input, report)`, the exit code; 2 with `usage` for a bad command line.
template <class Run>
int runner_main(int argc, char** argv, const std::vector<std::string>& flags, const char* usage,
                const std::string& mesher, Run run)
{
  Arguments args;
  if(!args.parse(argc, argv, flags))
  {
    std::cerr << "usage: " << usage << "\n";
    return 2;
  }
  Input in;
  Report report;
  report.mesher = mesher;
  if(!load_or_report(args, in, report))
    return 1;
  return run(args, in, report);
}

} // namespace bcc_comparison

#endif // BCC_MESH_3_BENCHMARK_COMPARISON_COMMON_H
