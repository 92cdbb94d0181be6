// TetGen runner of the comparison benchmark (run_comparison.sh): meshes one input with Debian's libtet (TetGen
// 1.5) and prints one JSON line.
//
//   tetgen_runner INPUT [--switches S] [--max-volume V] [--metrics]
//
// Switches default to "pq1.414Y": a PLC (p), radius-edge bound 1.414 (q), the input surface kept as it is (Y:
// without it TetGen refines the surface of bunny00 to 939k tetrahedra in 33 s, 3.5x the count and 14x the time
// of Y); "z" (zero-based numbering) is always added, "a<V>" with --max-volume V (an absolute volume bound per
// tetrahedron, what the benchmark tunes). Not "Q" (quiet): it also silences the reason of a failure; TetGen's
// messages go to a temporary file instead. TetGen throws an error code where the program would exit;
// it is caught (or, when TetGen crashes while throwing, seen from a parent process) and reported with what TetGen
// printed, so that a self-intersecting input is a recorded failure.

#define TETLIBRARY
#include <tetgen.h>

#include "comparison_common.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace bcc_comparison;

// The last lines TetGen printed to the file `f` (where it says why it stopped), joined with " | ".
std::string printed_text(std::FILE* f)
{
  std::rewind(f);
  std::vector<std::string> lines(1);
  for(int c; (c = std::fgetc(f)) != EOF;)
  {
    if(c != '\n')
      lines.back() += char(c);
    else if(!lines.back().empty())
      lines.emplace_back();
  }
  if(lines.back().empty())
    lines.pop_back();
  std::string text;
  for(std::size_t i = lines.size() > 4 ? lines.size() - 4 : 0; i < lines.size(); ++i)
    text += (text.empty() ? "" : " | ") + lines[i];
  return text;
}

std::string error_meaning(const int code)
{
  static const std::map<int, std::string> meaning = {
    {1, "out of memory"},
    {2, "internal error"},
    {3, "a self-intersection was detected"},
    {4, "a very small input feature size was detected"},
    {5, "two very close input facets were detected"},
    {10, "an input error was detected"}};
  const auto it = meaning.find(code);
  return "TetGen error " + std::to_string(code) + (it == meaning.end() ? std::string() : ": " + it->second);
}

// The input surface as a TetGen PLC: one triangular facet per face (tetgenio frees the arrays with delete[]).
void to_tetgenio(const Mesh& mesh, tetgenio& io)
{
  io.firstnumber = 0;
  io.numberofpoints = int(num_vertices(mesh));
  io.pointlist = new REAL[3 * std::size_t(io.numberofpoints)];
  std::map<Mesh::Vertex_index, int> id;
  int n = 0;
  for(Mesh::Vertex_index v : vertices(mesh))
  {
    const Point& p = mesh.point(v);
    for(int i = 0; i < 3; ++i)
      io.pointlist[3 * n + i] = p[i];
    id[v] = n++;
  }
  io.numberoffacets = int(num_faces(mesh));
  io.facetlist = new tetgenio::facet[std::size_t(io.numberoffacets)];
  int f = 0;
  for(Mesh::Face_index face : faces(mesh))
  {
    tetgenio::facet& facet = io.facetlist[f++];
    facet.numberofpolygons = 1;
    facet.polygonlist = new tetgenio::polygon[1];
    facet.numberofholes = 0;
    facet.holelist = nullptr;
    tetgenio::polygon& polygon = facet.polygonlist[0];
    polygon.numberofvertices = 3;
    polygon.vertexlist = new int[3];
    int k = 0;
    for(Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(face), mesh))
      polygon.vertexlist[k++] = id[v];
  }
}

int run(const Arguments& args, const Input& in, Report& report)
{
  std::string switches = args.get("--switches", "pq1.414Y");
  if(args.has("--max-volume"))
    switches += "a" + args.get("--max-volume", "");
  switches += "z";
  report.settings = "tetrahedralize(\"" + switches + "\"), TetGen 1.5 (libtet)";

  tetgenio io, out;
  to_tetgenio(in.mesh, io);
  report.timer.lap("convert");

  // TetGen 1.5 frees its memory twice when it throws (a segmentation fault in ~memorypool on cow.off), so it
  // runs in a child process with its messages going unbuffered to a file; the parent reports a crash with them.
  std::FILE* messages = std::tmpfile();
  std::fflush(stdout);
  const pid_t child = messages ? fork() : -1;
  if(child > 0)
  {
    int status = 0;
    waitpid(child, &status, 0);
    if(WIFEXITED(status))
      return WEXITSTATUS(status);
    report.timer.lap("tetrahedralize");
    report.fail("TetGen crashed (signal " + std::to_string(WTERMSIG(status)) + ") after printing: " +
                printed_text(messages));
    rusage usage;
    getrusage(RUSAGE_CHILDREN, &usage);
    report.peak_mb = double(usage.ru_maxrss) / 1024.;
    return report.finish(in);
  }
  const int saved_stdout = dup(1);
  if(child == 0)
  {
    report.timer.restart_cpu();
    dup2(fileno(messages), 1);
    std::setvbuf(stdout, nullptr, _IONBF, 0);
  }
  try
  {
    std::vector<char> s(switches.begin(), switches.end());
    s.push_back('\0');
    tetrahedralize(s.data(), &io, &out);
    dup2(saved_stdout, 1);
  }
  catch(const int code)
  {
    dup2(saved_stdout, 1);
    report.timer.lap("tetrahedralize");
    const std::string printed = messages ? printed_text(messages) : std::string();
    report.fail(error_meaning(code) + (printed.empty() ? std::string() : " (TetGen printed: " + printed + ")"));
    return report.finish(in);
  }
  report.timer.lap("tetrahedralize");
  Soup soup;
  soup.points.reserve(std::size_t(out.numberofpoints));
  for(int i = 0; i < out.numberofpoints; ++i)
    soup.points.emplace_back(out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]);
  const int* t = out.tetrahedronlist;
  for(int i = 0; i < out.numberoftetrahedra; ++i, t += out.numberofcorners)
    add_tetrahedron(soup, Soup_index(t[0]), Soup_index(t[1]), Soup_index(t[2]), Soup_index(t[3]));
  report.timer.lap("extract");
  report.peak_mb = peak_rss_mb();
  report.metrics = measure(soup, in, args.metrics);
  return report.finish(in);
}

} // namespace

int main(int argc, char** argv)
{
  return runner_main(argc, argv, {}, "tetgen_runner INPUT [--switches S] [--max-volume V] [--metrics]",
                     "TetGen", run);
}
