// Tests of the soup writers (<CGAL/BCC_mesh_3/IO/write_tetrahedron_soup.h>) on the default surface at depth 4:
//   (a) Medit: only the tetrahedra of the domain and the vertices they use, coordinates read back exactly, each
//       tetrahedron with its subdomain index as reference, boundary triangles once each, with the documented
//       patch labels and oriented out of the side with the smaller nonzero index; CGAL's read_MEDIT accepts it;
//   (b) VTU: header counts, appended block sizes and contents;
//   (c) an invalid soup is refused and nothing is written.

#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/BCC_mesh_3/IO/read_polygon_soup.h>
#include <CGAL/BCC_mesh_3/IO/write_tetrahedron_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/File_medit.h>
#include <CGAL/Mesh_3/tet_soup_to_c3t3.h> // defines read_MEDIT's build_triangulation_from_file
#include <CGAL/IO/polygon_soup_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::BCC_mesh_3::Tetrahedron_soup<Point> Soup;
namespace BCC = CGAL::BCC_mesh_3;
namespace BP = CGAL::parameters;

Soup default_soup(const BCC::Domain domain)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  EXPECT_TRUE(CGAL::IO::read_polygon_soup(BCC_DEFAULT_SURFACE, points, polygons));
  return BCC::make_tetrahedron_soup(points, polygons, BP::max_depth(4).domain(domain));
}

// What the writers must produce, computed the slow way.
struct Expected
{
  std::vector<std::size_t> vertices; // soup point of each written vertex, in order of first use
  std::vector<std::size_t> tets;     // soup tetrahedron of each written one
  std::map<std::array<std::size_t, 3>, std::vector<std::size_t> > faces; // sorted soup triple -> written tets
  std::size_t triangles = 0;
};

Expected expected(const Soup& soup)
{
  Expected e;
  std::vector<bool> seen(soup.points.size(), false);
  for(std::size_t t = 0; t < soup.tetrahedra.size(); ++t)
  {
    if(soup.subdomain_indices[t] == 0)
      continue;
    e.tets.push_back(t);
    for(std::size_t v : soup.tetrahedra[t])
      if(!seen[v])
      {
        seen[v] = true;
        e.vertices.push_back(v);
      }
    for(int k = 0; k < 4; ++k)
    {
      std::array<std::size_t, 3> f;
      for(int i = 0, j = 0; i < 4; ++i)
        if(i != k)
          f[j++] = soup.tetrahedra[t][i];
      std::sort(f.begin(), f.end());
      e.faces[f].push_back(t);
    }
  }
  for(const auto& f : e.faces)
    if(f.second.size() == 1 || soup.subdomain_indices[f.second[0]] != soup.subdomain_indices[f.second[1]])
      ++e.triangles;
  return e;
}

struct Medit_file
{
  std::vector<std::array<double, 3> > vertices;
  std::vector<std::array<long long, 4> > triangles; // 1-based vertices, ref
  std::vector<std::array<long long, 5> > tets;      // 1-based vertices, ref
  bool ended = false;
};

Medit_file parse_medit(const std::string& text)
{
  Medit_file m;
  std::istringstream is(text);
  std::string word;
  int version = 0, dimension = 0;
  is >> word >> version;
  EXPECT_EQ(word, "MeshVersionFormatted");
  EXPECT_EQ(version, 1);
  is >> word >> dimension;
  EXPECT_EQ(word, "Dimension");
  EXPECT_EQ(dimension, 3);
  std::size_t n = 0;
  while(is >> word)
  {
    if(word == "End")
    {
      m.ended = true;
      break;
    }
    is >> n;
    if(word == "Vertices")
    {
      m.vertices.resize(n);
      for(auto& v : m.vertices)
      {
        long long ref;
        is >> v[0] >> v[1] >> v[2] >> ref;
        EXPECT_EQ(ref, 0);
      }
    }
    else if(word == "Triangles")
    {
      m.triangles.resize(n);
      for(auto& t : m.triangles)
        is >> t[0] >> t[1] >> t[2] >> t[3];
    }
    else if(word == "Tetrahedra")
    {
      m.tets.resize(n);
      for(auto& t : m.tets)
        is >> t[0] >> t[1] >> t[2] >> t[3] >> t[4];
    }
    else
      ADD_FAILURE() << "unexpected section " << word;
    EXPECT_TRUE(bool(is)) << "section " << word << " is truncated";
  }
  return m;
}

void check_medit(const Soup& soup, const std::string& text)
{
  const Expected e = expected(soup);
  const Medit_file m = parse_medit(text);
  EXPECT_TRUE(m.ended);
  ASSERT_EQ(m.vertices.size(), e.vertices.size());
  ASSERT_EQ(m.tets.size(), e.tets.size());
  ASSERT_EQ(m.triangles.size(), e.triangles);
  for(std::size_t i = 0; i < e.vertices.size(); ++i)
  {
    const Point& p = soup.points[e.vertices[i]];
    ASSERT_EQ(m.vertices[i][0], p.x()) << "vertex " << i;
    ASSERT_EQ(m.vertices[i][1], p.y()) << "vertex " << i;
    ASSERT_EQ(m.vertices[i][2], p.z()) << "vertex " << i;
  }
  auto soup_vertex = [&](const long long v) { return e.vertices.at(std::size_t(v - 1)); };
  for(std::size_t i = 0; i < e.tets.size(); ++i)
  {
    const std::size_t t = e.tets[i];
    ASSERT_EQ(m.tets[i][4], soup.subdomain_indices[t]) << "tetrahedron " << i;
    for(int j = 0; j < 4; ++j)
      ASSERT_EQ(soup_vertex(m.tets[i][j]), soup.tetrahedra[t][j]) << "tetrahedron " << i;
  }
  std::map<std::array<std::size_t, 3>, int> written;
  for(const auto& tri : m.triangles)
  {
    std::array<std::size_t, 3> f = {soup_vertex(tri[0]), soup_vertex(tri[1]), soup_vertex(tri[2])};
    const std::array<std::size_t, 3> oriented = f;
    std::sort(f.begin(), f.end());
    ASSERT_EQ(++written[f], 1) << "triangle written twice";
    const auto it = e.faces.find(f);
    ASSERT_NE(it, e.faces.end()) << "triangle of no written tetrahedron";
    const std::vector<std::size_t>& ts = it->second;
    int a = soup.subdomain_indices[ts[0]], b = ts.size() == 1 ? 0 : soup.subdomain_indices[ts[1]];
    ASSERT_NE(a, b) << "triangle inside a subdomain";
    // written from the smaller nonzero index: its normal points out of that tetrahedron
    std::size_t from = ts[0];
    if(b != 0 && b < a)
      from = ts[1];
    if(a > b)
      std::swap(a, b);
    EXPECT_EQ(tri[3], b * (b - 1) / 2 + a + 1) << "patch label of (" << a << ", " << b << ")";
    std::size_t opposite = 0;
    for(std::size_t v : soup.tetrahedra[from])
      if(std::find(f.begin(), f.end(), v) == f.end())
        opposite = v;
    EXPECT_EQ(CGAL::orientation(soup.points[oriented[0]], soup.points[oriented[1]], soup.points[oriented[2]],
                                soup.points[opposite]),
              CGAL::NEGATIVE)
      << "triangle not oriented out of the side with the smaller index";
  }
}

// The appended raw blocks of a .vtu: (byte count, data) after '_', in the order of the offsets.
std::vector<std::string> vtu_blocks(const std::string& text, std::size_t& points, std::size_t& cells)
{
  std::smatch match;
  EXPECT_TRUE(std::regex_search(text, match, std::regex("NumberOfPoints=\"(\\d+)\" NumberOfCells=\"(\\d+)\"")));
  points = std::stoul(match[1]);
  cells = std::stoul(match[2]);
  const std::size_t header_end = text.find("<AppendedData encoding=\"raw\">");
  EXPECT_NE(header_end, std::string::npos);
  const std::string header = text.substr(0, header_end);
  EXPECT_NE(header.find("header_type=\"UInt64\""), std::string::npos);
  std::vector<std::uint64_t> offsets;
  const std::regex offset_re("offset=\"(\\d+)\"");
  for(auto it = std::sregex_iterator(header.begin(), header.end(), offset_re); it != std::sregex_iterator(); ++it)
    offsets.push_back(std::stoull((*it)[1]));
  std::vector<std::string> blocks;
  std::size_t pos = text.find('_', header_end);
  EXPECT_NE(pos, std::string::npos);
  const std::size_t start = ++pos;
  for(std::uint64_t offset : offsets)
  {
    EXPECT_EQ(pos - start, offset) << "offset in the header does not match the data";
    std::uint64_t bytes = 0;
    EXPECT_LE(pos + 8, text.size());
    std::memcpy(&bytes, text.data() + pos, 8);
    pos += 8;
    EXPECT_LE(pos + bytes, text.size());
    blocks.push_back(text.substr(pos, std::size_t(bytes)));
    pos += std::size_t(bytes);
  }
  EXPECT_EQ(text.substr(pos), "\n  </AppendedData>\n</VTKFile>\n");
  return blocks;
}

template <class T>
std::vector<T> values(const std::string& block)
{
  std::vector<T> v(block.size() / sizeof(T));
  EXPECT_EQ(block.size() % sizeof(T), 0u);
  if(!v.empty())
    std::memcpy(v.data(), block.data(), v.size() * sizeof(T));
  return v;
}

void check_vtu(const Soup& soup, const std::string& text)
{
  const Expected e = expected(soup);
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\"", 0), 0u);
  std::size_t points = 0, cells = 0;
  const std::vector<std::string> blocks = vtu_blocks(text, points, cells);
  ASSERT_EQ(points, e.vertices.size());
  ASSERT_EQ(cells, e.tets.size());
  ASSERT_EQ(blocks.size(), 5u); // Points, connectivity, offsets, types, MeshDomain
  EXPECT_NE(text.find("Name=\"MeshDomain\""), std::string::npos);
  const std::vector<double> xyz = values<double>(blocks[0]);
  const std::vector<std::int64_t> connectivity = values<std::int64_t>(blocks[1]), offsets = values<std::int64_t>(blocks[2]);
  const std::vector<std::uint8_t> types = values<std::uint8_t>(blocks[3]);
  const std::vector<std::int32_t> domains = values<std::int32_t>(blocks[4]);
  ASSERT_EQ(xyz.size(), 3 * points);
  ASSERT_EQ(connectivity.size(), 4 * cells);
  ASSERT_EQ(offsets.size(), cells);
  ASSERT_EQ(types.size(), cells);
  ASSERT_EQ(domains.size(), cells);
  for(std::size_t i = 0; i < points; ++i)
    ASSERT_EQ(xyz[3 * i + 2], soup.points[e.vertices[i]].z());
  for(std::size_t c = 0; c < cells; ++c)
  {
    ASSERT_EQ(offsets[c], std::int64_t(4 * (c + 1)));
    ASSERT_EQ(types[c], 10);
    ASSERT_EQ(domains[c], soup.subdomain_indices[e.tets[c]]);
    for(int j = 0; j < 4; ++j)
      ASSERT_EQ(e.vertices.at(std::size_t(connectivity[4 * c + j])), soup.tetrahedra[e.tets[c]][j]);
  }
}

} // namespace

TEST(Soup_io, medit_and_vtu_of_the_default_surface)
{
  for(BCC::Domain domain : {BCC::Domain::INSIDE, BCC::Domain::OUTSIDE, BCC::Domain::BOTH})
  {
    SCOPED_TRACE(domain == BCC::Domain::INSIDE ? "inside" : (domain == BCC::Domain::OUTSIDE ? "outside" : "both"));
    const Soup soup = default_soup(domain);
    ASSERT_FALSE(soup.tetrahedra.empty());
    std::ostringstream medit;
    ASSERT_TRUE(BCC::IO::write_medit(medit, soup));
    check_medit(soup, medit.str());
    std::ostringstream vtu(std::ios::out | std::ios::binary);
    ASSERT_TRUE(BCC::IO::write_vtu(vtu, soup));
    check_vtu(soup, vtu.str());
  }
}

TEST(Soup_io, cgal_reads_the_medit_file_back)
{
  const Soup soup = default_soup(BCC::Domain::BOTH);
  std::ostringstream medit;
  ASSERT_TRUE(BCC::IO::write_medit(medit, soup));
  const Expected e = expected(soup);
  // Default_c3t3's triangulation has std::pair<int, int> patch indices, which CGAL 5.5's reader cannot parse:
  // the same triangulation with int patch indices.
  typedef CGAL::Mesh_triangulation_3<CGAL::Labeled_mesh_domain_3<K, int, int> >::type Tr;
  Tr tr;
  std::istringstream is(medit.str());
  ASSERT_TRUE(CGAL::IO::read_MEDIT(is, tr));
  EXPECT_EQ(tr.number_of_vertices(), e.vertices.size());
  EXPECT_EQ(tr.number_of_finite_cells(), e.tets.size());
  std::map<int, std::size_t> read_counts, soup_counts;
  for(auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
    ++read_counts[int(c->subdomain_index())];
  for(std::size_t t : e.tets)
    ++soup_counts[soup.subdomain_indices[t]];
  EXPECT_EQ(read_counts, soup_counts);
}

TEST(Soup_io, invalid_soups_write_nothing)
{
  Soup soup = default_soup(BCC::Domain::INSIDE);
  Soup bad_index = soup, bad_sizes = soup, negative = soup;
  bad_index.tetrahedra.back()[0] = soup.points.size();
  bad_index.subdomain_indices.back() = 1;
  bad_sizes.subdomain_indices.pop_back();
  negative.subdomain_indices.front() = -1;
  for(const Soup* s : {&bad_index, &bad_sizes, &negative})
  {
    std::ostringstream medit, vtu;
    EXPECT_FALSE(BCC::IO::write_medit(medit, *s));
    EXPECT_FALSE(BCC::IO::write_vtu(vtu, *s));
    EXPECT_TRUE(medit.str().empty());
    EXPECT_TRUE(vtu.str().empty());
  }
}

// A triangle of three written tetrahedra (two on one side of it) has no boundary to write: the Medit writer, whose
// faces are filed under their smallest vertex, must see the three in one vertex's list.
TEST(Soup_io, a_triangle_of_three_tetrahedra_writes_nothing)
{
  Soup soup;
  soup.points = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(0, 0, -1), Point(0.2, 0.2, 1)};
  soup.tetrahedra = {{0, 1, 2, 3}, {0, 2, 1, 4}, {0, 1, 2, 5}};
  soup.subdomain_indices = {1, 1, 2};
  std::ostringstream medit;
  EXPECT_FALSE(BCC::IO::write_medit(medit, soup));
  EXPECT_TRUE(medit.str().empty());
  soup.tetrahedra.pop_back();
  soup.subdomain_indices.pop_back();
  std::ostringstream two;
  ASSERT_TRUE(BCC::IO::write_medit(two, soup));
  check_medit(soup, two.str());
}

// The readers' lines: tokens split at blanks (space, tab, CR, FF, VT), '#' comments dropped when asked, empty lines
// skipped but counted, and the tokens views into the text; control bytes fail with their line.
TEST(Soup_reader, text_lines_split_tokens_and_count_lines)
{
  namespace RD = BCC::IO::read_detail;
  const std::string text = "# header comment\r\nOFF\t# kind\r\n\r\n  4 4\f0 \v\n1.5e2 -0 x#y z\n#\nlast";
  const auto read_all = [&text](bool hash_comments, std::size_t first_line_number) {
    RD::Text_lines lines(text, hash_comments, "OFF", first_line_number);
    std::vector<std::pair<std::size_t, std::vector<std::string> > > read;
    while(lines.next())
    {
      read.push_back({lines.number(), {}});
      for(const std::string_view& token : lines)
      {
        EXPECT_TRUE(token.data() >= text.data() && token.data() + token.size() <= text.data() + text.size());
        read.back().second.emplace_back(token);
      }
      EXPECT_EQ(read.back().second.size(), lines.size());
    }
    EXPECT_FALSE(lines.next()) << "a line after the end";
    return read;
  };
  typedef std::vector<std::string> Tokens;
  EXPECT_EQ(read_all(true, 1), (std::vector<std::pair<std::size_t, Tokens> >{
                                 {2, {"OFF"}}, {4, {"4", "4", "0"}}, {5, {"1.5e2", "-0", "x"}}, {7, {"last"}}}));
  // '#' is a token character without comments; numbering may start elsewhere (PLY data after its header)
  const auto kept = read_all(false, 10);
  ASSERT_EQ(kept.size(), 6u);
  EXPECT_EQ(kept[0], (std::pair<std::size_t, Tokens>{10, {"#", "header", "comment"}}));
  EXPECT_EQ(kept[3], (std::pair<std::size_t, Tokens>{14, {"1.5e2", "-0", "x#y", "z"}}));
  EXPECT_EQ(kept[5], (std::pair<std::size_t, Tokens>{16, {"last"}}));
  try
  {
    RD::Text_lines lines("OFF\n1 2\x01\n", true, "OFF");
    while(lines.next())
      ;
    ADD_FAILURE() << "a control byte was accepted";
  }
  catch(const RD::Failure& f)
  {
    EXPECT_EQ(f.problem, "line 2: binary data (byte 1): not a text OFF file");
  }
}

// A number that does not parse names its line, found from the lines' numbers (comments and empty lines count).
// What read_detail's reader `read` says of `text`: its problem, or "read".
template <class Read>
std::string reading_problem(Read read, const std::string& text)
{
  namespace RD = BCC::IO::read_detail;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  try
  {
    read(text, points, polygons);
  }
  catch(const RD::Failure& f)
  {
    return f.problem;
  }
  return std::string("read");
}

TEST(Soup_reader, off_errors_name_the_line)
{
  const auto problem = [](const std::string& text) {
    return reading_problem(BCC::IO::read_detail::read_off<Point>, text);
  };
  const std::string head = "OFF\n# c\n4 1 0\n0 0 0\n\n1 0 0\n";
  EXPECT_EQ(problem(head + "0 1 q\n0 0 1\n3 0 1 2\n"), "line 7: 'q' is not a number");
  EXPECT_EQ(problem(head + "0 1 0\n0 0 1\n3 0 1 7\n"), "line 9: face 0 uses vertex 7 but there are 4 vertices");
  EXPECT_EQ(problem(head + "0 1 0\n0 0 1\n3 0 1 2 x\n"), "line 9: 'x' is not a number");
  EXPECT_EQ(problem(head + "0 1 1e300\n0 0 1\n3 0 1 2\n"), "line 7: coordinate 1e+300 larger than 1e100 in magnitude");
  EXPECT_EQ(problem(head + "0 1 0\n0 0 1\n3 0 1 2\n"), "read");
  EXPECT_EQ(problem(head + "0 1 0\n0 0 1\n3 0 1 2\n# end\n\n3 0 1 2\n"),
            "line 12: unexpected data after the last face");
  EXPECT_EQ(problem(head + "0 1 0\n# c\n"), "truncated: the header announces 4 vertices and 1 faces, the file has 3 "
                                             "data lines");
  EXPECT_EQ(problem(head + "0 1 0\n0 0 1\n"), "truncated: the header announces 4 vertices and 1 faces, the file has 4 "
                                               "data lines");
}

// A PLY value's problem names the line it is on (ASCII) or its first byte (binary), also where a value starts a line.
TEST(Soup_reader, ply_errors_name_the_value)
{
  const auto problem = [](const std::string& text) {
    return reading_problem(BCC::IO::read_detail::read_ply<Point>, text);
  };
  const std::string ascii = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_EQ(problem(ascii + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "read");
  EXPECT_EQ(problem(ascii + "0 0 0\n1e300 0 0\n0 1 0\n3 0 1 2\n"),
            "line 11: coordinate 1e+300 larger than 1e100 in magnitude");
  EXPECT_EQ(problem(ascii + "0 0 0\n1 0 0\n0 1 0\n3\n0 1 9\n"),
            "line 14: face 0 uses vertex 9 but there are 3 vertices");
  EXPECT_EQ(problem(ascii + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n"), "line 13: face 0 has 2 vertices (at least 3 needed)");
  EXPECT_EQ(problem(ascii + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n\n7\n"), "line 15: unexpected data after the last element");
  EXPECT_EQ(problem(ascii + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 7\n"), "line 13: unexpected data after the last element");
  EXPECT_EQ(problem(ascii + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n"),
            "truncated: the data ends before all elements announced in the header");
  // binary: three float vertices (12 bytes each) after the header, the second one's x infinite, then the face
  const std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n";
  std::string data(36 + 1 + 12, '\0');
  const float infinite = std::numeric_limits<float>::infinity();
  std::memcpy(&data[12], &infinite, 4);
  data[36] = 3;
  EXPECT_EQ(problem(binary + data), "byte " + std::to_string(binary.size() + 12) + ": non-finite coordinate");
}
