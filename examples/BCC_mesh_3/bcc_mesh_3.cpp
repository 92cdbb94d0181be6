// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers
//
// bcc_mesh_3: the command-line tool of BCC_mesh_3.
//
//   bcc_mesh_3 [INPUT] [-o OUT] [--max-depth D] [--lambda L] [--domain inside|outside|both]
//              [--report FILE.json] [--quiet] [--inside-test auto|exact|winding-number]
//
// Meshes INPUT (.off, .obj, .stl or .ply; the bundled default surface when omitted) with
// CGAL::BCC_mesh_3::make_tetrahedron_soup(), prints what it did and writes OUT (.mesh: Medit, .vtu: VTK; only the
// tetrahedra of the domain and the vertices they use) and the JSON report.
// Users script against the flags, the report keys and the error line
//   bcc_mesh_3: error: <file>: <problem>
// (exit 1 for input and processing errors, 2 for usage errors, followed by a usage line). A failed run leaves
// no output file: OUT and the report are written under temporary names in their directory and renamed at the end.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>
#include <CGAL/BCC_mesh_3/IO/write_tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/IO/read_polygon_soup.h>

#include <CGAL/Real_timer.h>
#include <CGAL/exceptions.h>

#include <algorithm>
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
  "[--report FILE.json] [--quiet] [--inside-test auto|exact|winding-number]";

enum Exit_code { SUCCESS = 0, INPUT_ERROR = 1, USAGE_ERROR = 2 };

// A failure to report as "bcc_mesh_3: error: <subject>: <what>".
struct Cli_error : std::runtime_error
{
  std::string subject;
  Exit_code code;
  Cli_error(std::string subject, const std::string& problem, Exit_code code = INPUT_ERROR)
    : std::runtime_error(problem), subject(std::move(subject)), code(code) {}
};

struct Options
{
  std::string input = BCC_DEFAULT_SURFACE;
  std::string output; // empty: mesh, write nothing
  std::string report; // empty: no report
  // The library's defaults, so that the report states what actually ran.
  int max_depth = BCC::internal::Mesher_settings().max_depth;
  double lambda = BCC::internal::Mesher_settings().lambda;
  BCC::Domain domain = BCC::internal::Mesher_settings().domain;
  BCC::Inside_test inside_test = BCC::Inside_test::AUTOMATIC;
  bool quiet = false;
  bool help = false;
};

const char* domain_name(const BCC::Domain d)
{
  return d == BCC::Domain::INSIDE ? "inside" : (d == BCC::Domain::OUTSIDE ? "outside" : "both");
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
    return (ext == ".mesh" || ext == ".vtu") ? "" : "-o: unknown output extension '" + ext + "' (expected .mesh or .vtu)";
  }
  if(flag == "--report")
  {
    o.report = value;
    return value.empty() ? "--report: empty file name" : "";
  }
  if(flag == "--max-depth")
    return (parse_int(value, o.max_depth) && o.max_depth >= 2 && o.max_depth <= 10)
             ? "" : "--max-depth: '" + value + "' is not an integer in [2, 10]";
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
    else if(a == "-h" || a == "--help")
      o.help = true;
    else if(a == "-o" || a == "--report" || a == "--max-depth" || a == "--lambda" || a == "--domain" ||
            a == "--inside-test")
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
void write_mesh(const Soup& soup, Pending_file& out)
{
  const bool written = lowercase_extension(out.name) == ".vtu" ? BCC::IO::write_vtu(out.stream(), soup)
                                                               : BCC::IO::write_medit(out.stream(), soup);
  if(!written)
    throw Cli_error(out.name, "write failed");
  out.close();
}

// ------------------------------------------------------------------------------------------- figures

struct Result
{
  std::string input;
  std::size_t input_points = 0, input_polygons = 0;
  BCC::Statistics stats;
  std::size_t vertices = 0, tets = 0;
  BCC::Dihedral_statistics dihedral;
  Timings timings;
  double total_s = 0;
};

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
  field("inside_test", json_string(r.stats.winding_number ? "winding-number" : "exact"));
  field("lattice_nodes", std::to_string(r.stats.lattice_nodes));
  field("lattice_tets", std::to_string(r.stats.lattice_tetrahedra));
  field("cut_edges", std::to_string(r.stats.cut_edges));
  field("snapped_nodes", std::to_string(r.stats.snapped_nodes));
  field("steiner_points", std::to_string(r.stats.steiner_points));
  field("vertices", std::to_string(r.vertices));
  field("tets", std::to_string(r.tets));
  field("min_dihedral_deg", json_number(r.dihedral.min));
  field("max_dihedral_deg", json_number(r.dihedral.max));
  field("certified_min_dihedral_deg", json_number(r.stats.certified_min_dihedral_deg));
  field("sampled_min_dihedral_deg", json_number(r.stats.sampled_min_dihedral_deg));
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
            << domain_name(o.domain) << ", inside test " << (r.stats.winding_number ? "winding number" : "exact") << "\n"
            << "lattice          " << r.stats.lattice_nodes << " nodes, " << r.stats.lattice_tetrahedra << " tetrahedra\n"
            << "cut edges        " << r.stats.cut_edges << "\n"
            << "snapped nodes    " << r.stats.snapped_nodes << "\n"
            << "Steiner points   " << r.stats.steiner_points << "\n"
            << "result           " << r.vertices << " vertices, " << r.tets << " tetrahedra\n"
            << "dihedral angles  min " << r.dihedral.min << " deg (certified bound " << r.stats.certified_min_dihedral_deg
            << " deg, certificate's sampled minimum " << r.stats.sampled_min_dihedral_deg << " deg), max "
            << r.dihedral.max << " deg\n"
            << "time (s)\n" << std::setprecision(3);
  for(const auto& t : r.timings)
    std::cout << "  " << std::left << std::setw(15) << t.first << std::right << t.second << "\n";
  std::cout << "  " << std::left << std::setw(15) << "total" << std::right << r.total_s << "\n";
  if(!o.output.empty())
    std::cout << "output           " << o.output << "\n";
  if(!o.report.empty())
    std::cout << "report           " << o.report << "\n";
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
  std::unique_ptr<Pending_file> out, report;
  if(!o.output.empty())
    out = std::make_unique<Pending_file>(o.output);
  if(!o.report.empty())
    report = std::make_unique<Pending_file>(o.report);

  Result r;
  r.input = o.input;
  const Input in = read_input(o.input);
  r.input_points = in.points.size();
  r.input_polygons = in.polygons.size();
  r.timings.emplace_back("read", lap(timer));

  const Soup soup = BCC::make_tetrahedron_soup(
    in.points, in.polygons,
    CGAL::parameters::lambda(o.lambda).max_depth(o.max_depth).domain(o.domain).statistics(&r.stats)
      .inside_test(o.inside_test));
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
  r.timings.emplace_back("quality", lap(timer));

  if(out)
  {
    subject = out->name;
    write_mesh(soup, *out);
    r.timings.emplace_back("write", lap(timer));
  }
  r.total_s = total.time();
  if(report)
  {
    subject = report->name;
    write_report(r, o, *report);
  }
  // Both files are complete: put them in place; if the second rename fails, the first is removed again.
  for(Pending_file* f : {out.get(), report.get()})
    if(f)
    {
      subject = f->name;
      f->publish();
    }
  for(Pending_file* f : {out.get(), report.get()})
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
