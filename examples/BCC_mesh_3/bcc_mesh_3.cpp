// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// bcc_mesh_3: the command-line tool of BCC_mesh_3.
//
//   bcc_mesh_3 [INPUT] [-o OUT] [--max-depth D] [--lambda L] [--domain inside|outside|both]
//              [--min-depth D] [--flatness F] [--face-size-rule none|stop-at-face-size|split-long-faces]
//              [--max-cell-size H] [--uniform-surface] [--no-grading] [--angle-bound DEG]
//              [--inside-test auto|exact|winding-number]
//              [--no-smooth] [--smooth-iterations N] [--threads N] [--report FILE.json] [--histogram FILE.svg]
//              [--quiet]
//
// Meshes INPUT (.off, .obj, .stl or .ply; the bundled default surface when omitted) with
// CGAL::BCC_mesh_3::make_tetrahedron_soup(), prints what it did and writes OUT (.mesh: Medit, .vtu: VTK, .msh: Gmsh
// 2.2, .node: TetGen .node plus .ele beside it; only the tetrahedra of the domain and the vertices they use), the
// JSON report (with the quality figures and Hausdorff distances of mesh_quality.h's quality_report()) and the SVG
// angle histograms. When stderr is a terminal, the stages are announced there as they start.
// Users script against the flags, the report keys and the error line
//   bcc_mesh_3: error: <file>: <problem>
// (exit 1 for input and processing errors, 2 for usage errors, followed by a usage line). A failed run leaves
// no output file: OUT and the report are written under temporary names in their directory and renamed at the end.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>
#include <CGAL/BCC_mesh_3/IO/write_angle_histogram_svg.h>
#include <CGAL/BCC_mesh_3/IO/write_tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/IO/read_polygon_soup.h>

#include <CGAL/Real_timer.h>
#include <CGAL/exceptions.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace BCC = CGAL::BCC_mesh_3;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef std::vector<std::vector<std::size_t> > Polygons;
typedef BCC::Tetrahedron_soup<K::Point_3> Soup;
typedef std::vector<std::pair<std::string, double> > Timings;

const char* const usage_line =
  "usage: bcc_mesh_3 [INPUT] [-o OUT] [--max-depth D] [--lambda L] [--domain inside|outside|both] "
  "[--min-depth D] [--flatness F] [--face-size-rule none|stop-at-face-size|split-long-faces] "
  "[--max-cell-size H] [--uniform-surface] [--no-grading] [--angle-bound DEG] "
  "[--inside-test auto|exact|winding-number] "
  "[--no-smooth] [--smooth-iterations N] [--threads N] [--report FILE.json] [--histogram FILE.svg] [--quiet]";

enum Exit_code { SUCCESS = 0, INPUT_ERROR = 1, USAGE_ERROR = 2 };

// A failure to report as "bcc_mesh_3: error: <subject>: <what>".
struct Cli_error : std::runtime_error
{
  std::string subject;
  Exit_code code;
  Cli_error(std::string subject, const std::string& problem, Exit_code code = INPUT_ERROR)
    : std::runtime_error(problem), subject(std::move(subject)), code(code) {}
};

int hardware_threads()
{
  return (std::max)(1, int(std::thread::hardware_concurrency()));
}

struct Options
{
  std::string input = BCC_DEFAULT_SURFACE;
  std::string output; // empty: mesh, write nothing
  std::string report; // empty: no report
  // The library's defaults, so that the report states what actually ran.
  int max_depth = BCC::internal::Mesher_settings().max_depth;
  double lambda = BCC::internal::Mesher_settings().lambda;
  BCC::Domain domain = BCC::internal::Mesher_settings().domain;
  int min_depth = BCC::internal::Mesher_settings().min_depth;
  double flatness = BCC::internal::Mesher_settings().flatness;
  bool uniform_surface = false;
  BCC::Face_size_rule face_size_rule = BCC::internal::Mesher_settings().face_size_rule;
  double max_cell_size = 0; // 0: no sizing field
  bool grading = true;
  double angle_bound = -1; // negative: the library's default for the lattice mode
  BCC::Inside_test inside_test = BCC::Inside_test::AUTOMATIC;
  bool smoothing = BCC::internal::Mesher_settings().smoothing;
  int smoothing_iterations = BCC::internal::Mesher_settings().smoothing_iterations;
  // The library's default is one thread (CGAL's sequential default); the tool takes the whole machine. The output
  // is the same for every count.
  int threads = hardware_threads();
  std::string histogram; // empty: no SVG
  bool quiet = false;
  bool help = false;
};

const char* domain_name(const BCC::Domain d)
{
  return d == BCC::Domain::INSIDE ? "inside" : (d == BCC::Domain::OUTSIDE ? "outside" : "both");
}

const std::pair<const char*, BCC::Face_size_rule> face_size_rule_names[] = {
  {"none", BCC::Face_size_rule::NONE},
  {"stop-at-face-size", BCC::Face_size_rule::STOP_AT_FACE_SIZE},
  {"split-long-faces", BCC::Face_size_rule::SPLIT_LONG_FACES}};

const char* face_size_rule_name(const BCC::Face_size_rule r)
{
  for(const auto& n : face_size_rule_names)
    if(n.second == r)
      return n.first;
  return "";
}

std::string lowercase_extension(const std::string& file)
{
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// Whole-string conversions: "4x", "" and "nan" are not numbers here.
bool parse_int(const std::string& s, int& value)
{
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, value);
  return r.ec == std::errc() && r.ptr == end;
}

bool parse_double(const std::string& s, double& value)
{
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, value);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(value);
}

// ------------------------------------------------------------------------------------------- arguments

// Reads one flag value into `o`; returns the problem, or "" if the value is fine.
std::string set_option(const std::string& flag, const std::string& value, Options& o)
{
  if(flag == "-o")
  {
    o.output = value;
    const std::string ext = lowercase_extension(value);
    return (ext == ".mesh" || ext == ".vtu" || ext == ".msh" || ext == ".node")
             ? "" : "-o: unknown output extension '" + ext + "' (expected .mesh, .vtu, .msh or .node)";
  }
  if(flag == "--report")
  {
    o.report = value;
    return value.empty() ? "--report: empty file name" : "";
  }
  if(flag == "--histogram")
  {
    o.histogram = value;
    return lowercase_extension(value) == ".svg" ? "" : "--histogram: '" + value + "' does not end in .svg";
  }
  if(flag == "--smooth-iterations")
    return (parse_int(value, o.smoothing_iterations) && o.smoothing_iterations >= 0)
             ? "" : "--smooth-iterations: '" + value + "' is not an integer >= 0";
  if(flag == "--threads")
  {
    if(!parse_int(value, o.threads) || o.threads < 0)
      return "--threads: '" + value + "' is not an integer >= 0 (0: every hardware thread)";
    if(o.threads == 0)
      o.threads = hardware_threads();
    return "";
  }
  if(flag == "--max-depth")
    return (parse_int(value, o.max_depth) && o.max_depth >= 2 && o.max_depth <= 10)
             ? "" : "--max-depth: '" + value + "' is not an integer in [2, 10]";
  if(flag == "--min-depth")
    return (parse_int(value, o.min_depth) && o.min_depth >= 0 && o.min_depth <= 10)
             ? "" : "--min-depth: '" + value + "' is not an integer in [0, 10]";
  if(flag == "--flatness")
    return (parse_double(value, o.flatness) && o.flatness >= 0)
             ? "" : "--flatness: '" + value + "' is not a number >= 0";
  if(flag == "--max-cell-size")
    return (parse_double(value, o.max_cell_size) && o.max_cell_size > 0)
             ? "" : "--max-cell-size: '" + value + "' is not a number > 0";
  if(flag == "--face-size-rule")
  {
    for(const auto& n : face_size_rule_names)
      if(value == n.first)
      {
        o.face_size_rule = n.second;
        return "";
      }
    return "--face-size-rule: '" + value + "' is not one of none, stop-at-face-size, split-long-faces";
  }
  if(flag == "--inside-test")
  {
    const std::pair<const char*, BCC::Inside_test> names[] = {{"auto", BCC::Inside_test::AUTOMATIC},
                                                              {"exact", BCC::Inside_test::EXACT_SIDE_OF_TRIANGLE_MESH},
                                                              {"winding-number", BCC::Inside_test::WINDING_NUMBER}};
    for(const auto& n : names)
      if(value == n.first)
      {
        o.inside_test = n.second;
        return "";
      }
    return "--inside-test: '" + value + "' is not one of auto, exact, winding-number";
  }
  if(flag == "--angle-bound")
    return (parse_double(value, o.angle_bound) && o.angle_bound >= 0 &&
            o.angle_bound <= BCC::internal::max_angle_bound_deg)
             ? "" : "--angle-bound: '" + value + "' is not a number of degrees in [0, 40]";
  if(flag == "--lambda")
    return (parse_double(value, o.lambda) && o.lambda > 0 && o.lambda < 0.5)
             ? "" : "--lambda: '" + value + "' is not a number in (0, 0.5)";
  // --domain
  for(BCC::Domain d : {BCC::Domain::INSIDE, BCC::Domain::OUTSIDE, BCC::Domain::BOTH})
    if(value == domain_name(d))
    {
      o.domain = d;
      return "";
    }
  return "--domain: '" + value + "' is not one of inside, outside, both";
}

// Throws a usage Cli_error on the first problem. The whole command line is read first so that the message can
// name the input file wherever it stands (the output file for a bad output extension).
Options parse_arguments(const std::vector<std::string>& args)
{
  Options o;
  std::string problem, subject;
  bool has_input = false;
  auto note = [&](const std::string& p, const std::string& s) {
    if(problem.empty() && !p.empty())
    {
      problem = p;
      subject = s;
    }
  };
  for(std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    if(a == "--quiet")
      o.quiet = true;
    else if(a == "--uniform-surface")
      o.uniform_surface = true;
    else if(a == "--no-grading")
      o.grading = false;
    else if(a == "--no-smooth")
      o.smoothing = false;
    else if(a == "-h" || a == "--help")
      o.help = true;
    else if(a == "-o" || a == "--report" || a == "--max-depth" || a == "--lambda" || a == "--domain" ||
            a == "--min-depth" || a == "--flatness" || a == "--angle-bound" || a == "--inside-test" ||
            a == "--smooth-iterations" || a == "--threads" || a == "--histogram" || a == "--face-size-rule" ||
            a == "--max-cell-size")
    {
      if(i + 1 == args.size())
        note(a + ": missing value", "");
      else
      {
        const std::string value = args[++i];
        note(set_option(a, value, o), a == "-o" ? value : "");
      }
    }
    else if(a.size() > 1 && a[0] == '-')
      note("unknown option '" + a + "'", "");
    else if(has_input)
      note("more than one input file ('" + a + "')", "");
    else
    {
      o.input = a;
      has_input = true;
    }
  }
  if(problem.empty() && o.min_depth > o.max_depth)
    note("--min-depth: " + std::to_string(o.min_depth) + " is larger than --max-depth " + std::to_string(o.max_depth), "");
  if(!problem.empty() && !o.help)
    throw Cli_error(subject.empty() ? o.input : subject, problem, USAGE_ERROR);
  return o;
}

// ------------------------------------------------------------------------------------------- input

struct Input
{
  std::vector<K::Point_3> points;
  Polygons polygons;
};

// Reads a polygon soup with the package's strict readers (BCC_mesh_3/IO/read_polygon_soup.h): every malformed
// file ends in a Read_error naming the problem, with memory proportional to the file.
Input read_input(const std::string& file)
{
  Input in;
  try
  {
    BCC::IO::read_polygon_soup(file, in.points, in.polygons);
  }
  catch(const BCC::IO::Read_error& e)
  {
    throw Cli_error(e.file(), e.problem());
  }
  return in;
}

// ------------------------------------------------------------------------------------------- output files

// A file written under a temporary name in its final directory, renamed into place by publish() and kept by keep().
// The destructor removes whatever is not kept (the temporary, or the published file when a later step failed), so
// that a failed run leaves nothing behind; an older file at the same path survives a failure before publish().
class Pending_file
{
  fs::path final_, temp_;
  std::ofstream os_;
  bool published_ = false, kept_ = false;

  static fs::path temporary_name(const fs::path& final_path)
  {
    std::random_device rd;
    for(;;)
    {
      std::ostringstream name;
      name << '.' << final_path.filename().string() << '.' << std::hex << rd() << ".tmp";
      const fs::path p = final_path.parent_path() / name.str();
      if(!fs::exists(p))
        return p;
    }
  }

public:
  const std::string name;

  explicit Pending_file(const std::string& path)
    : final_(path), temp_(temporary_name(final_)), name(path)
  {
    std::error_code ec;
    if(fs::is_directory(final_, ec))
      throw Cli_error(name, "is a directory");
    os_.open(temp_, std::ios::out | std::ios::binary); // binary: write_vtu appends raw data
    if(!os_)
      throw Cli_error(name, "cannot create a file in its directory: " + std::string(std::strerror(errno)));
  }
  Pending_file(const Pending_file&) = delete;
  Pending_file& operator=(const Pending_file&) = delete;
  ~Pending_file()
  {
    std::error_code ec;
    if(!kept_)
      fs::remove(published_ ? final_ : temp_, ec);
  }

  std::ostream& stream() { return os_; }

  // Flushes and closes; a full disk shows up here.
  void close()
  {
    os_.close();
    if(os_.fail())
      throw Cli_error(name, "write failed");
  }

  void publish()
  {
    std::error_code ec;
    fs::rename(temp_, final_, ec);
    if(ec)
      throw Cli_error(name, "cannot rename the finished file into place: " + ec.message());
    published_ = true;
  }

  void keep() { kept_ = true; }
};

// Only the tetrahedra with a nonzero subdomain index and the vertices they use are written. The tetrahedra keep
// their subdomain indices (1 inside, 2 outside); in a .mesh, each boundary triangle is written once, with a patch
// label for its pair of subdomain indices (see write_tetrahedron_soup.h).
// A .node output comes with its .ele file (`ele`, same path with extension .ele).
void write_mesh(const Soup& soup, Pending_file& out, Pending_file* ele)
{
  const std::string ext = lowercase_extension(out.name);
  const bool written = ext == ".vtu"    ? BCC::IO::write_vtu(out.stream(), soup)
                       : ext == ".msh"  ? BCC::IO::write_gmsh(out.stream(), soup)
                       : ext == ".node" ? BCC::IO::write_tetgen(out.stream(), ele->stream(), soup)
                                        : BCC::IO::write_medit(out.stream(), soup);
  if(!written)
    throw Cli_error(out.name, "write failed");
  out.close();
  if(ele)
    ele->close();
}

std::string ele_file_of(const std::string& node_file)
{
  return fs::path(node_file).replace_extension(".ele").string();
}

// ------------------------------------------------------------------------------------------- figures

struct Result
{
  std::string input;
  std::size_t input_points = 0, input_polygons = 0;
  BCC::Statistics stats;
  std::size_t vertices = 0, tets = 0;
  BCC::Dihedral_statistics dihedral;
  bool has_quality = false; // `quality` is computed only for the report and the histograms (Hausdorff takes seconds)
  BCC::Quality_report quality;
  Timings timings;
  double total_s = 0;
};

// The input polygons as triangles (fans), what the quality report measures against.
std::vector<std::array<std::size_t, 3> > input_triangles(const Polygons& polygons)
{
  std::vector<std::array<std::size_t, 3> > triangles;
  for(const auto& p : polygons)
    for(std::size_t i = 2; i < p.size(); ++i)
      triangles.push_back({p[0], p[i - 1], p[i]});
  return triangles;
}

// Announces a stage on stderr when it is a terminal (a long run shows where it is; logs stay clean).
void progress(const Options& o, const char* stage)
{
  static const bool terminal = isatty(STDERR_FILENO) != 0;
  if(terminal && !o.quiet)
    std::cerr << "bcc_mesh_3: " << stage << "..." << std::endl;
}

// The result counts only what is in the domain: the soup also holds the subdomain-0 tetrahedra that fill the
// lattice box, and their vertices. These are the counts of the written files.
std::size_t tets_in_domain(const Soup& soup)
{
  return soup.subdomain_indices.size() -
         std::size_t(std::count(soup.subdomain_indices.begin(), soup.subdomain_indices.end(), 0));
}

std::size_t vertices_in_domain(const Soup& soup)
{
  std::vector<char> used(soup.points.size(), 0);
  std::size_t n = 0;
  for(std::size_t t = 0; t < soup.tetrahedra.size() && t < soup.subdomain_indices.size(); ++t)
    if(soup.subdomain_indices[t] != 0)
      for(std::size_t v : soup.tetrahedra[t])
        if(v < used.size() && !used[v])
        {
          used[v] = 1;
          ++n;
        }
  return n;
}

// Shortest text that reads back as the same double; JSON has no NaN or infinity.
std::string json_number(const double x)
{
  if(!std::isfinite(x))
    return "null";
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof(buf), x).ptr);
}

std::string json_string(const std::string& s)
{
  std::ostringstream os;
  os << '"';
  for(unsigned char c : s)
  {
    if(c == '"' || c == '\\')
      os << '\\' << c;
    else if(c < 0x20)
      os << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
    else
      os << c;
  }
  os << '"';
  return os.str();
}

void write_histogram(const Result& r, const Options& o, Pending_file& svg)
{
  const std::string title = fs::path(r.input).filename().string() + ", max depth " + std::to_string(o.max_depth) +
                            ", lambda " + json_number(o.lambda) + ", domain " + domain_name(o.domain) +
                            (o.smoothing ? ", smoothed" : ", not smoothed");
  const BCC::Quality_statistics& q = r.quality.quality;
  const std::vector<BCC::IO::Angle_histogram_panel> panels = {
    {"dihedral angles, all tetrahedra", q.dihedral_angles},
    {"dihedral angles, boundary tetrahedra", q.boundary_dihedral_angles},
    {"boundary triangle angles", q.boundary_triangle_angles}};
  if(!BCC::IO::write_angle_histogram_svg(svg.stream(), title, panels))
    throw Cli_error(svg.name, "write failed");
  svg.close();
}

std::string json_histogram(const BCC::Angle_statistics& a)
{
  std::string s = "[";
  for(std::size_t k = 0; k < a.histogram.size(); ++k)
    s += (k ? "," : "") + std::to_string(a.histogram[k]);
  return s + "]";
}

// The figures of quality_report(): per angle set min/mean/max/count and the 1-degree histogram (bin k counts
// the angles in [k, k+1) degrees), radius ratios, volumes, Hausdorff distances relative to the input's bbox diagonal.
template <class Field>
void write_quality_fields(const BCC::Quality_report& q, const Field& field)
{
  auto angles = [&](const std::string& key, const BCC::Angle_statistics& a) {
    field((key + "_min_deg").c_str(), json_number(a.min));
    field((key + "_mean_deg").c_str(), json_number(a.mean));
    field((key + "_max_deg").c_str(), json_number(a.max));
    field((key + "_count").c_str(), std::to_string(a.count));
    field((key + "_histogram").c_str(), json_histogram(a));
  };
  angles("dihedral", q.quality.dihedral_angles);
  angles("boundary_dihedral", q.quality.boundary_dihedral_angles);
  angles("boundary_triangle_angle", q.quality.boundary_triangle_angles);
  field("radius_ratio_min", json_number(q.quality.radius_ratios.min));
  field("radius_ratio_mean", json_number(q.quality.radius_ratios.mean));
  field("volume", json_number(q.volume));
  field("input_volume", json_number(q.input_volume));
  field("relative_volume_error", json_number(q.relative_volume_error()));
  field("hausdorff_mesh_to_input_mean", json_number(q.hausdorff.mesh_to_input_mean));
  field("hausdorff_mesh_to_input_max", json_number(q.hausdorff.mesh_to_input_max));
  field("hausdorff_input_to_mesh_mean", json_number(q.hausdorff.input_to_mesh_mean));
  field("hausdorff_input_to_mesh_max", json_number(q.hausdorff.input_to_mesh_max));
  field("hausdorff_mean", json_number(q.hausdorff.symmetric_mean()));
  field("hausdorff_max", json_number(q.hausdorff.symmetric_max()));
  field("input_bbox_diagonal", json_number(q.hausdorff.input_bbox_diagonal));
}

void write_report(const Result& r, const Options& o, Pending_file& report)
{
  std::ostream& os = report.stream();
  auto field = [&](const char* key, const std::string& value) { os << "  " << json_string(key) << ": " << value << ",\n"; };
  os << "{\n";
  field("input", json_string(r.input));
  field("input_points", std::to_string(r.input_points));
  field("input_polygons", std::to_string(r.input_polygons));
  field("output", o.output.empty() ? "null" : json_string(o.output));
  field("lambda", json_number(o.lambda));
  field("max_depth", std::to_string(o.max_depth));
  field("domain", json_string(domain_name(o.domain)));
  field("min_depth", std::to_string(o.min_depth));
  field("flatness", json_number(o.flatness));
  field("face_size_rule", json_string(face_size_rule_name(o.face_size_rule)));
  field("max_cell_size", o.max_cell_size > 0 ? json_number(o.max_cell_size) : "null");
  field("uniform_surface", o.uniform_surface ? "true" : "false");
  field("grading", o.grading ? "true" : "false");
  field("angle_bound_deg", json_number(r.stats.certified_min_dihedral_deg));
  field("inside_test", json_string(r.stats.winding_number ? "winding-number" : "exact"));
  field("octree_leaves", std::to_string(r.stats.octree_leaves));
  field("lattice_nodes", std::to_string(r.stats.lattice_nodes));
  field("lattice_tets", std::to_string(r.stats.lattice_tetrahedra));
  field("cut_edges", std::to_string(r.stats.cut_edges));
  field("snapped_nodes", std::to_string(r.stats.snapped_nodes));
  field("angle_bound_snapped_nodes", std::to_string(r.stats.angle_bound_snapped_nodes));
  field("max_angle_bound_snap_distance", json_number(r.stats.max_angle_bound_snap_distance));
  field("steiner_points", std::to_string(r.stats.steiner_points));
  field("vertices", std::to_string(r.vertices));
  field("tets", std::to_string(r.tets));
  field("min_dihedral_deg", json_number(r.dihedral.min));
  field("max_dihedral_deg", json_number(r.dihedral.max));
  field("certified_min_dihedral_deg", json_number(r.stats.certified_min_dihedral_deg));
  field("smoothing", o.smoothing ? "true" : "false");
  field("smoothing_iterations", std::to_string(o.smoothing ? o.smoothing_iterations : 0));
  field("smoothing_moves", std::to_string(r.stats.smoothing_moves));
  field("threads", std::to_string(o.threads));
  if(r.has_quality)
    write_quality_fields(r.quality, field);
  os << "  \"timings_s\": {";
  for(std::size_t i = 0; i < r.timings.size(); ++i)
    os << (i ? ", " : "") << json_string(r.timings[i].first) << ": " << json_number(r.timings[i].second);
  os << "},\n  \"total_s\": " << json_number(r.total_s) << "\n}\n";
  report.close();
}

void print_summary(const Result& r, const Options& o)
{
  std::cout << std::fixed << std::setprecision(2)
            << "input            " << r.input << " (" << r.input_points << " points, " << r.input_polygons << " polygons)\n"
            << "settings         max depth " << o.max_depth << ", lambda " << json_number(o.lambda) << ", domain "
            << domain_name(o.domain) << ", "
            << (o.grading ? (o.uniform_surface ? "uniform surface" : "graded") : "no grading") << ", inside test "
            << (r.stats.winding_number ? "winding number" : "exact") << ", " << o.threads << " thread"
            << (o.threads == 1 ? "" : "s") << "\n"
            << "lattice          " << r.stats.lattice_nodes << " nodes, " << r.stats.lattice_tetrahedra << " tetrahedra\n"
            << "cut edges        " << r.stats.cut_edges << "\n"
            << "snapped nodes    " << r.stats.snapped_nodes << " (lambda), " << r.stats.angle_bound_snapped_nodes
            << " (angle bound, up to " << r.stats.max_angle_bound_snap_distance << " of an edge from the surface)\n"
            << "Steiner points   " << r.stats.steiner_points << "\n"
            << "result           " << r.vertices << " vertices, " << r.tets << " tetrahedra\n"
            << "dihedral angles  min " << r.dihedral.min << " deg (certified bound " << r.stats.certified_min_dihedral_deg << " deg), max "
            << r.dihedral.max << " deg\n"
            << "smoothing        " << (o.smoothing ? std::to_string(o.smoothing_iterations) + " iterations, " +
                                             std::to_string(r.stats.smoothing_moves) + " vertex moves"
                                           : std::string("off")) << "\n";
  if(r.has_quality)
    std::cout << std::setprecision(3) << "boundary         dihedral min " << r.quality.quality.boundary_dihedral_angles.min
              << " deg, triangle angles min " << r.quality.quality.boundary_triangle_angles.min << " deg\n"
              << std::setprecision(6) << "Hausdorff        mean " << r.quality.hausdorff.symmetric_mean() << ", max "
              << r.quality.hausdorff.symmetric_max() << " (of the input's bbox diagonal)\n";
  std::cout << std::setprecision(3) << "time (s)\n";
  for(const auto& t : r.timings)
    std::cout << "  " << std::left << std::setw(15) << t.first << std::right << t.second << "\n";
  std::cout << "  " << std::left << std::setw(15) << "total" << std::right << r.total_s << "\n";
  if(!o.output.empty())
    std::cout << "output           " << o.output
              << (lowercase_extension(o.output) == ".node" ? " and " + ele_file_of(o.output) : std::string()) << "\n";
  if(!o.report.empty())
    std::cout << "report           " << o.report << "\n";
  if(!o.histogram.empty())
    std::cout << "histograms       " << o.histogram << "\n";
}

// ------------------------------------------------------------------------------------------- run

double lap(CGAL::Real_timer& timer)
{
  const double t = timer.time();
  timer.reset();
  return t;
}

// `subject` names the file that the next error is about: the input until the mesh is written.
void run(const Options& o, std::string& subject)
{
  CGAL::Real_timer total, timer;
  total.start();
  timer.start();
  // Created first, so that an unwritable destination fails before the meshing.
  std::unique_ptr<Pending_file> out, ele, report, histogram;
  if(!o.output.empty())
    out = std::make_unique<Pending_file>(o.output);
  if(!o.output.empty() && lowercase_extension(o.output) == ".node")
    ele = std::make_unique<Pending_file>(ele_file_of(o.output));
  if(!o.report.empty())
    report = std::make_unique<Pending_file>(o.report);
  if(!o.histogram.empty())
    histogram = std::make_unique<Pending_file>(o.histogram);

  Result r;
  r.input = o.input;
  progress(o, "reading");
  const Input in = read_input(o.input);
  r.input_points = in.points.size();
  r.input_polygons = in.polygons.size();
  r.timings.emplace_back("read", lap(timer));

  progress(o, "meshing");
  BCC::Sizing_field sizing; // --max-cell-size: a constant field
  if(o.max_cell_size > 0)
    sizing = [h = o.max_cell_size](const K::Point_3&) { return h; };
  const Soup soup = BCC::make_tetrahedron_soup(
    in.points, in.polygons,
    CGAL::parameters::lambda(o.lambda).max_depth(o.max_depth).domain(o.domain).statistics(&r.stats)
      .min_depth(o.min_depth).flatness(o.flatness).uniform_surface(o.uniform_surface).grading(o.grading)
      .face_size_rule(o.face_size_rule).sizing_field(sizing).angle_bound(o.angle_bound).inside_test(o.inside_test)
      .smoothing(o.smoothing).smoothing_iterations(o.smoothing_iterations).threads(o.threads));
  // The library times its stages from the oracle on; what comes before (soup repair, orientation, conversion to a
  // Surface_mesh) is the rest of the call.
  double stages_s = 0;
  for(const auto& t : r.stats.timings_s)
    stages_s += t.second;
  r.timings.emplace_back("surface", (std::max)(0., lap(timer) - stages_s));
  r.timings.insert(r.timings.end(), r.stats.timings_s.begin(), r.stats.timings_s.end());

  r.tets = tets_in_domain(soup);
  r.vertices = vertices_in_domain(soup);
  r.dihedral = BCC::dihedral_statistics(soup);
  if(report || histogram)
  {
    progress(o, "measuring (quality, Hausdorff distances)");
    // the Hausdorff queries run in parallel, on the threads the mesher had
    BCC::internal::with_threads(o.threads, [&]() {
      r.quality = BCC::quality_report(soup, in.points, input_triangles(in.polygons));
    });
    r.has_quality = true;
  }
  r.timings.emplace_back("quality", lap(timer));

  if(out)
  {
    progress(o, "writing");
    subject = out->name;
    write_mesh(soup, *out, ele.get());
    r.timings.emplace_back("write", lap(timer));
  }
  if(histogram)
  {
    subject = histogram->name;
    write_histogram(r, o, *histogram);
  }
  r.total_s = total.time();
  if(report)
  {
    subject = report->name;
    write_report(r, o, *report);
  }
  // All files are complete: put them in place; if a later rename fails, the earlier ones are removed again.
  const std::vector<Pending_file*> files = {out.get(), ele.get(), report.get(), histogram.get()};
  for(Pending_file* f : files)
    if(f)
    {
      subject = f->name;
      f->publish();
    }
  for(Pending_file* f : files)
    if(f)
      f->keep();
  if(!o.quiet)
    print_summary(r, o);
}

// CGAL's messages span several lines; the error line must not.
std::string one_line(std::string s)
{
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::string describe(const CGAL::Failure_exception& e)
{
  return "CGAL " + e.library() + " failure: " + e.expression() + (e.message().empty() ? "" : " (" + e.message() + ")");
}

int report_error(const std::string& subject, const std::string& problem, const Exit_code code)
{
  std::cerr << "bcc_mesh_3: error: " << subject << ": " << one_line(problem) << std::endl;
  if(code == USAGE_ERROR)
    std::cerr << usage_line << std::endl;
  return code;
}

} // namespace

int main(int argc, char* argv[])
{
  std::string subject = BCC_DEFAULT_SURFACE;
  try
  {
    const Options o = parse_arguments(std::vector<std::string>(argv + 1, argv + argc));
    if(o.help)
    {
      std::cout << usage_line << std::endl;
      return SUCCESS;
    }
    subject = o.input;
    run(o, subject);
    return SUCCESS;
  }
  catch(const Cli_error& e)
  {
    return report_error(e.subject, e.what(), e.code);
  }
  catch(const CGAL::Failure_exception& e)
  {
    return report_error(subject, describe(e), INPUT_ERROR);
  }
  catch(const std::exception& e)
  {
    return report_error(subject, e.what(), INPUT_ERROR);
  }
  catch(...)
  {
    return report_error(subject, "unknown exception", INPUT_ERROR);
  }
}
