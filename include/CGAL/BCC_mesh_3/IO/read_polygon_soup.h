// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_IO_READ_POLYGON_SOUP_H
#define CGAL_BCC_MESH_3_IO_READ_POLYGON_SOUP_H

// Strict readers for OFF, OBJ, STL and PLY polygon soups. They parse the files themselves instead of
// delegating to CGAL::IO, whose readers reserve what a header claims, pass NaN, out-of-range and
// negative indices through, or accept trailing garbage: here every count is checked against the size
// of the file before anything is allocated (memory stays proportional to the file), every number is
// parsed whole, and any defect ends in one Read_error naming the file and the problem.

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace IO {

/// \ingroup PkgBCCMesh3Ref
/// Thrown by `read_polygon_soup()`: `what()` is "<file>: <problem>", on one line.
class Read_error : public std::runtime_error
{
  std::string m_file, m_problem;

public:
  Read_error(const std::string& file, const std::string& problem)
    : std::runtime_error(file + ": " + problem), m_file(file), m_problem(problem) {}
  /// the file the error is about
  const std::string& file() const { return m_file; }
  /// what is wrong with it, without the file name
  const std::string& problem() const { return m_problem; }
};

/// \ingroup PkgBCCMesh3Ref
/// Largest coordinate magnitude accepted: products of three coordinate differences stay finite in double.
constexpr double max_coordinate_magnitude = 1e100;

namespace read_detail {

struct Failure
{
  std::string problem;
};

[[noreturn]] inline void fail(const std::string& problem) { throw Failure{problem}; }

// Where a problem is, "line <n>: " (or byte, or triangle) once written: the string is made for a message only, not
// for every line or value read.
struct Position
{
  std::size_t n;
  const char* unit = "line";
};
inline std::string where_text(const Position& p) { return std::string(p.unit) + " " + std::to_string(p.n) + ": "; }
inline std::string operator+(const Position& p, const std::string& s) { return where_text(p) + s; }
inline std::string operator+(const Position& p, const char* s) { return where_text(p) + s; }
inline std::string at_line(std::size_t line) { return where_text(Position{line}); }

inline std::string number_text(double x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

inline double checked_coordinate(double x, const Position& where)
{
  if(!std::isfinite(x))
    fail(where + "non-finite coordinate");
  if(std::abs(x) > max_coordinate_magnitude)
    fail(where + "coordinate " + number_text(x) + " larger than 1e100 in magnitude");
  return x;
}

inline double parse_coordinate(std::string_view token, const Position& where)
{
  double x = 0;
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, x);
  if(r.ec == std::errc::result_out_of_range)
    fail(where + "coordinate '" + std::string(token) + "' out of the range of double");
  if(r.ec != std::errc() || r.ptr != end)
    fail(where + "'" + std::string(token) + "' is not a number");
  return checked_coordinate(x, where);
}

// a whole token as a number of type T, else a failure naming `what`
template <class T>
T parse_whole(std::string_view token, const Position& where, const char* what)
{
  T n = 0;
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, n);
  if(r.ec != std::errc() || r.ptr != end)
    fail(where + "'" + std::string(token) + "' is not a valid " + what);
  return n;
}

inline std::uint64_t parse_count(std::string_view token, const Position& where, const char* what)
{
  return parse_whole<std::uint64_t>(token, where, what);
}

inline long long parse_integer(std::string_view token, const Position& where, const char* what)
{
  return parse_whole<long long>(token, where, what);
}

// The lines of a text that hold tokens, one after another (LF or CRLF ends), comments from '#' removed when
// `hash_comments`; each token of the current line is a view into the text (which must outlive the reader).
// Bytes that no text file holds (NUL and other control characters) are rejected. Read as a stream, a file's tokens
// never fill an array of their own: one for all of bunny00.off (415k tokens), grown by doubling, and the text's
// copies took reading it from 0.026 to 0.067 s, much of that in page faults.
class Text_lines
{
  std::string_view m_text;
  std::size_t m_pos = 0;
  std::size_t m_next_number;                // of the line that starts at m_pos
  std::size_t m_number = 0;                 // of the current line
  bool m_hash_comments;
  const char* m_format;
  std::vector<std::string_view> m_tokens;   // of the current line

public:
  Text_lines(std::string_view text, bool hash_comments, const char* format, std::size_t first_line_number = 1)
    : m_text(text), m_next_number(first_line_number), m_hash_comments(hash_comments), m_format(format) {}

  // Moves to the next line that holds a token; false, with no current line, at the end of the text.
  bool next()
  {
    m_tokens.clear();
    while(m_tokens.empty() && m_pos < m_text.size())
      read_line();
    return !m_tokens.empty();
  }

  // the number of the current line (comments and empty lines counted)
  std::size_t number() const { return m_number; }
  std::size_t size() const { return m_tokens.size(); }
  const std::string_view& operator[](std::size_t i) const { return m_tokens[i]; }
  const std::string_view* begin() const { return m_tokens.data(); }
  const std::string_view* end() const { return m_tokens.data() + m_tokens.size(); }

private:
  void read_line()
  {
    m_number = m_next_number++;
    std::size_t start = 0;
    bool in_token = false, in_comment = false;
    const auto end_token = [&](const std::size_t at) {
      if(in_token)
        m_tokens.emplace_back(m_text.data() + start, at - start);
      in_token = false;
    };
    for(; m_pos < m_text.size(); ++m_pos)
    {
      const unsigned char c = static_cast<unsigned char>(m_text[m_pos]);
      if(c == '\n')
        break;
      if(c < 0x20 && c != '\t' && c != '\r' && c != '\f' && c != '\v')
        fail(at_line(m_number) + "binary data (byte " + std::to_string(int(c)) + "): not a text " + m_format + " file");
      if(in_comment)
        continue;
      if(m_hash_comments && c == '#')
      {
        end_token(m_pos);
        in_comment = true;
      }
      else if(c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v')
        end_token(m_pos);
      else if(!in_token)
      {
        in_token = true;
        start = m_pos;
      }
    }
    end_token(m_pos);
    if(m_pos < m_text.size())
      ++m_pos; // past the '\n'
  }
};

template <class Point>
void add_point(const std::array<double, 3>& c, std::vector<Point>& points)
{
  points.emplace_back(c[0], c[1], c[2]);
}

// A count from a header may not exceed what the file could hold with `min_bytes` per item.
inline void check_count(std::uint64_t count, std::uint64_t min_bytes, std::uint64_t available, const char* what)
{
  if(count > available / min_bytes)
    fail("the header announces " + std::to_string(count) + " " + what + " but the file has only " +
         std::to_string(available) + " bytes left for them");
}

template <class Point>
void read_off(const std::string& text, std::vector<Point>& points, std::vector<std::vector<std::size_t> >& polygons)
{
  Text_lines t(text, true, "OFF");
  if(!t.next())
    fail("empty file");
  std::vector<std::string_view> header(t.begin(), t.end());
  const std::string keyword(header[0]);
  // OFF, with optional prefixes C (colours), N (normals), ST (texture), 4 (homogeneous) we do not support.
  std::string core = keyword;
  bool texture = false, colours = false, normals = false;
  if(core.compare(0, 2, "ST") == 0) { texture = true; core = core.substr(2); }
  if(!core.empty() && core[0] == 'C') { colours = true; core = core.substr(1); }
  if(!core.empty() && core[0] == 'N') { normals = true; core = core.substr(1); }
  if(core == "4OFF" || core == "nOFF")
    fail("'" + keyword + "' (homogeneous or n-dimensional OFF) is not supported");
  if(core != "OFF")
    fail(at_line(t.number()) + "wrong header '" + keyword + "' (expected OFF, COFF, NOFF, ...)");
  if(header.size() > 1 && header[1] == "BINARY")
    fail("binary OFF is not supported");
  header.erase(header.begin());
  if(header.empty())
  {
    if(!t.next())
      fail("truncated: no vertex, face and edge counts");
    header.assign(t.begin(), t.end());
  }
  const Position where{t.number()};
  if(header.size() < 2)
    fail(where + "expected the vertex, face and edge counts");
  const std::uint64_t nv = parse_count(header[0], where, "vertex count");
  const std::uint64_t nf = parse_count(header[1], where, "face count");
  // every vertex takes at least 6 bytes ("0 0 0\n"), every face 8 ("3 0 1 2\n")
  check_count(nv, 6, text.size(), "vertices");
  check_count(nf, 8, text.size(), "faces");
  const auto next_data_line = [&](const std::uint64_t read) {
    if(!t.next())
      fail("truncated: the header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
           " faces, the file has " + std::to_string(read) + " data lines");
  };
  const std::size_t first = points.size();
  points.reserve(first + nv);
  const std::size_t extra = (normals ? 3 : 0) + (texture ? 2 : 0);
  for(std::uint64_t i = 0; i < nv; ++i)
  {
    next_data_line(i);
    const Position w{t.number()};
    if(t.size() < 3 + extra)
      fail(w + "vertex " + std::to_string(i) + " has " + std::to_string(t.size()) + " numbers, expected at least " +
           std::to_string(3 + extra));
    if(!colours && t.size() > 3 + extra)
      fail(w + "vertex " + std::to_string(i) + " has " + std::to_string(t.size()) + " numbers, expected " +
           std::to_string(3 + extra));
    add_point<Point>({parse_coordinate(t[0], w), parse_coordinate(t[1], w), parse_coordinate(t[2], w)}, points);
    for(std::size_t k = 3; k < t.size(); ++k)
      parse_coordinate(t[k], w); // normals, texture coordinates and colours must be numbers too
  }
  polygons.reserve(polygons.size() + nf);
  for(std::uint64_t f = 0; f < nf; ++f)
  {
    next_data_line(nv + f);
    const Position w{t.number()};
    const std::uint64_t n = parse_count(t[0], w, "face size");
    if(n < 3)
      fail(w + "face " + std::to_string(f) + " has " + std::to_string(n) + " vertices (at least 3 needed)");
    if(n > t.size() - 1)
      fail(w + "face " + std::to_string(f) + " announces " + std::to_string(n) + " vertices but lists " +
           std::to_string(t.size() - 1));
    std::vector<std::size_t> poly;
    poly.reserve(std::size_t(n));
    for(std::uint64_t k = 1; k <= n; ++k)
    {
      const long long v = parse_integer(t[std::size_t(k)], w, "vertex index");
      if(v < 0 || std::uint64_t(v) >= nv)
        fail(w + "face " + std::to_string(f) + " uses vertex " + std::string(t[std::size_t(k)]) + " but there are " +
             std::to_string(nv) + " vertices");
      poly.push_back(first + std::size_t(v));
    }
    for(std::size_t k = std::size_t(n) + 1; k < t.size(); ++k)
      parse_coordinate(t[k], w); // a face colour
    polygons.push_back(std::move(poly));
  }
  if(t.next())
    fail(at_line(t.number()) + "unexpected data after the last face");
}

template <class Point>
void read_obj(const std::string& text, std::vector<Point>& points, std::vector<std::vector<std::size_t> >& polygons)
{
  Text_lines t(text, true, "OBJ");
  const std::size_t first = points.size();
  while(t.next())
  {
    const Position w{t.number()};
    if(t[0] == "v")
    {
      if(t.size() != 4 && t.size() != 5 && t.size() != 7)
        fail(w + "a vertex needs 3 coordinates (optionally w or an RGB colour)");
      add_point<Point>({parse_coordinate(t[1], w), parse_coordinate(t[2], w), parse_coordinate(t[3], w)}, points);
      for(std::size_t k = 4; k < t.size(); ++k)
        parse_coordinate(t[k], w);
    }
    else if(t[0] == "f")
    {
      if(t.size() < 4)
        fail(w + "a face needs at least 3 vertices");
      std::vector<std::size_t> poly;
      const long long count = static_cast<long long>(points.size() - first);
      for(std::size_t k = 1; k < t.size(); ++k)
      {
        // v, v/vt, v//vn or v/vt/vn: only v matters; negative v counts back from the last vertex read
        const std::string_view v = t[k].substr(0, t[k].find('/'));
        const long long i = parse_integer(v, w, "vertex index");
        const long long absolute = i < 0 ? count + i : i - 1;
        if(i == 0 || absolute < 0 || absolute >= count)
          fail(w + "face uses vertex " + std::string(v) + " but " + std::to_string(count) + " vertices are defined so far");
        poly.push_back(first + std::size_t(absolute));
      }
      polygons.push_back(std::move(poly));
    }
    else if(t[0] == "vt" || t[0] == "vn" || t[0] == "vp")
    {
      for(std::size_t k = 1; k < t.size(); ++k)
        parse_coordinate(t[k], w);
    }
    else if(t[0] != "o" && t[0] != "g" && t[0] != "s" && t[0] != "usemtl" && t[0] != "mtllib" && t[0] != "l" &&
            t[0] != "p")
      fail(w + "unknown OBJ statement '" + std::string(t[0]) + "'");
  }
  if(points.size() == first)
    fail("no vertices ('v' lines)");
}

inline std::uint32_t little_endian_u32(const unsigned char* b)
{
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

// STL has no shared vertices: equal coordinates become one point (exact comparison).
template <class Point>
struct Point_merger
{
  std::vector<Point>& points;
  std::map<std::array<double, 3>, std::size_t> index;

  std::size_t operator()(const std::array<double, 3>& c)
  {
    const auto it = index.emplace(c, points.size());
    if(it.second)
      add_point<Point>(c, points);
    return it.first->second;
  }
};

template <class Point>
void read_stl(const std::string& text, std::vector<Point>& points, std::vector<std::vector<std::size_t> >& polygons)
{
  if(text.empty())
    fail("empty file");
  Point_merger<Point> merge{points, {}};
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  // binary: an 80-byte header, a triangle count, 50 bytes per triangle; decided by the size alone, since
  // binary files may also start with "solid"
  if(text.size() >= 84)
  {
    const std::uint64_t n = little_endian_u32(bytes + 80);
    if(text.size() == 84 + 50 * n)
    {
      for(std::uint64_t t = 0; t < n; ++t)
      {
        std::vector<std::size_t> poly;
        for(int v = 0; v < 3; ++v)
        {
          std::array<double, 3> c;
          for(int k = 0; k < 3; ++k)
          {
            float x;
            std::memcpy(&x, bytes + 84 + 50 * t + 12 * (v + 1) + 4 * k, 4); // little-endian hosts only
            c[std::size_t(k)] = checked_coordinate(double(x), Position{std::size_t(t), "triangle"});
          }
          poly.push_back(merge(c));
        }
        polygons.push_back(std::move(poly));
      }
      return;
    }
  }
  if(text.compare(0, 5, "solid") != 0)
    fail("neither ASCII STL (no 'solid' at the start) nor binary STL (" + std::to_string(text.size()) +
         " bytes do not match 84 + 50 * the triangle count)");
  Text_lines t(text, false, "STL");
  t.next(); // solid [name]
  std::vector<std::size_t> poly;
  bool in_facet = false, ended = false;
  while(t.next())
  {
    const Position w{t.number()};
    if(ended)
      fail(w + "data after 'endsolid'");
    if(t[0] == "facet")
    {
      if(in_facet)
        fail(w + "'facet' inside a facet");
      in_facet = true;
      poly.clear();
    }
    else if(t[0] == "vertex")
    {
      if(!in_facet || t.size() != 4)
        fail(w + "a vertex needs 3 coordinates inside a facet");
      poly.push_back(merge({parse_coordinate(t[1], w), parse_coordinate(t[2], w), parse_coordinate(t[3], w)}));
    }
    else if(t[0] == "endfacet")
    {
      if(!in_facet || poly.size() < 3)
        fail(w + "a facet needs at least 3 vertices");
      polygons.push_back(poly);
      in_facet = false;
    }
    else if(t[0] == "endsolid")
      ended = true;
    else if(t[0] != "outer" && t[0] != "endloop")
      fail(w + "unknown STL keyword '" + std::string(t[0]) + "'");
  }
  if(!ended)
    fail("truncated: no 'endsolid'");
}

// PLY scalar types and their sizes.
inline int ply_type_size(std::string_view type)
{
  static const std::map<std::string, int, std::less<> > sizes = {
    {"char", 1}, {"uchar", 1}, {"int8", 1}, {"uint8", 1}, {"short", 2}, {"ushort", 2}, {"int16", 2}, {"uint16", 2},
    {"int", 4}, {"uint", 4}, {"int32", 4}, {"uint32", 4}, {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  if(it == sizes.end())
    fail("unknown PLY property type '" + std::string(type) + "'");
  return it->second;
}

struct Ply_property
{
  std::string name, type, count_type; // count_type non-empty for a list
};

struct Ply_element
{
  std::string name;
  std::uint64_t count;
  std::vector<Ply_property> properties;
};

// Reads one PLY scalar of `type`, from text tokens or from binary data.
class Ply_reader
{
  const std::string& m_text;
  std::size_t m_pos;  // binary: the next byte
  int m_format;       // 0 ascii, 1 little endian, 2 big endian
  Text_lines m_lines; // ascii: the data's lines
  std::size_t m_token = 0;
  Position m_where{0};

  std::string_view next_token()
  {
    while(m_token == m_lines.size())
    {
      if(!m_lines.next())
        fail("truncated: the data ends before all elements announced in the header");
      m_token = 0;
    }
    return m_lines[m_token++];
  }

public:
  // The data start at byte `pos` of `text`, on line `first_line_number`.
  Ply_reader(const std::string& text, std::size_t pos, int format, std::size_t first_line_number)
    : m_text(text), m_pos(pos), m_format(format),
      m_lines(std::string_view(text).substr(pos), false, "PLY", first_line_number) {}

  // where the last value read is
  Position where() const { return m_where; }

  double read(const std::string& type)
  {
    if(m_format == 0)
    {
      const std::string_view t = next_token();
      m_where = Position{m_lines.number()};
      return (type == "float" || type == "float32" || type == "double" || type == "float64")
               ? parse_coordinate(t, m_where) : double(parse_integer(t, m_where, "integer"));
    }
    m_where = Position{m_pos, "byte"};
    const int size = ply_type_size(type);
    if(m_pos + std::size_t(size) > m_text.size())
      fail("truncated: the binary data ends before all elements announced in the header");
    unsigned char b[8];
    for(int i = 0; i < size; ++i)
      b[i] = static_cast<unsigned char>(m_text[m_pos + std::size_t(m_format == 1 ? i : size - 1 - i)]);
    m_pos += std::size_t(size);
    // b is little-endian now; this host is assumed little-endian too
    if(type == "float" || type == "float32") { float x; std::memcpy(&x, b, 4); return double(x); }
    if(type == "double" || type == "float64") { double x; std::memcpy(&x, b, 8); return x; }
    const bool is_signed = type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" || type == "int32";
    std::uint64_t u = 0;
    for(int i = size - 1; i >= 0; --i)
      u = (u << 8) | b[i];
    if(is_signed && (u >> (8 * size - 1)) != 0)
      return double(static_cast<long long>(u) - (static_cast<long long>(1) << (8 * size)));
    return double(u);
  }

  void finish()
  {
    if(m_format == 0)
    {
      if(m_token != m_lines.size() || m_lines.next())
        fail(at_line(m_lines.number()) + "unexpected data after the last element");
    }
    else if(m_pos != m_text.size())
      fail("unexpected " + std::to_string(m_text.size() - m_pos) + " bytes after the last element");
  }
};

template <class Point>
void read_ply(const std::string& text, std::vector<Point>& points, std::vector<std::vector<std::size_t> >& polygons)
{
  if(text.empty())
    fail("empty file");
  const std::size_t header_end = text.find("end_header");
  if(text.compare(0, 3, "ply") != 0)
    fail("wrong header (no 'ply' at the start)");
  if(header_end == std::string::npos || header_end > 100000)
    fail("no 'end_header' in the first 100000 bytes");
  std::size_t data = text.find('\n', header_end);
  data = data == std::string::npos ? text.size() : data + 1;
  Text_lines t(std::string_view(text).substr(0, data), false, "PLY");
  t.next(); // ply
  int format = -1;
  std::vector<Ply_element> elements;
  while(t.next())
  {
    const Position w{t.number()};
    if(t[0] == "format")
    {
      if(t.size() != 3 || t[2] != "1.0")
        fail(w + "unsupported format line");
      format = t[1] == "ascii" ? 0 : t[1] == "binary_little_endian" ? 1 : t[1] == "binary_big_endian" ? 2 : -1;
      if(format < 0)
        fail(w + "unknown format '" + std::string(t[1]) + "'");
    }
    else if(t[0] == "element")
    {
      if(t.size() != 3)
        fail(w + "an element needs a name and a count");
      elements.push_back({std::string(t[1]), parse_count(t[2], w, "element count"), {}});
    }
    else if(t[0] == "property")
    {
      if(elements.empty())
        fail(w + "a property before any element");
      if(t.size() == 5 && t[1] == "list")
      {
        ply_type_size(t[2]);
        ply_type_size(t[3]);
        elements.back().properties.push_back({std::string(t[4]), std::string(t[3]), std::string(t[2])});
      }
      else if(t.size() == 3)
      {
        ply_type_size(t[1]);
        elements.back().properties.push_back({std::string(t[2]), std::string(t[1]), ""});
      }
      else
        fail(w + "malformed property line");
    }
    else if(t[0] != "comment" && t[0] != "obj_info" && t[0] != "end_header")
      fail(w + "unknown PLY header keyword '" + std::string(t[0]) + "'");
  }
  if(format < 0)
    fail("no format line in the header");
  // every item takes at least one byte (binary) or two (a digit and a separator)
  const std::uint64_t available = text.size() - data;
  for(const Ply_element& e : elements)
  {
    std::uint64_t bytes = 0;
    for(const Ply_property& p : e.properties)
      bytes += std::uint64_t(ply_type_size(p.count_type.empty() ? p.type : p.count_type));
    check_count(e.count, format == 0 ? 2 * (std::max<std::uint64_t>)(1, e.properties.size()) : (std::max<std::uint64_t>)(1, bytes),
                available, (e.name + " elements").c_str());
  }
  const std::size_t data_line = std::size_t(1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(data), '\n'));
  Ply_reader reader(text, data, format, data_line);
  const std::size_t first = points.size();
  std::uint64_t vertex_count = 0;
  bool has_faces = false;
  for(const Ply_element& e : elements)
  {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    if(is_vertex)
    {
      vertex_count = e.count;
      for(const char* c : {"x", "y", "z"})
      {
        bool found = false;
        for(const Ply_property& p : e.properties)
          found = found || (p.name == c && p.count_type.empty());
        if(!found)
          fail(std::string("the vertex element has no scalar property '") + c + "'");
      }
    }
    if(is_face)
    {
      has_faces = true;
      bool found = false;
      for(const Ply_property& p : e.properties)
        found = found || ((p.name == "vertex_indices" || p.name == "vertex_index") && !p.count_type.empty());
      if(!found)
        fail("the face element has no list property 'vertex_indices'");
    }
    for(std::uint64_t i = 0; i < e.count; ++i)
    {
      std::array<double, 3> c{0, 0, 0};
      for(const Ply_property& p : e.properties)
      {
        if(p.count_type.empty())
        {
          const double x = reader.read(p.type);
          if(is_vertex && (p.name == "x" || p.name == "y" || p.name == "z"))
            c[std::size_t(p.name[0] - 'x')] = checked_coordinate(x, reader.where());
          continue;
        }
        const double n = reader.read(p.count_type);
        const Position w = reader.where();
        if(!(n >= 0) || n > double(available))
          fail(w + "list length " + number_text(n) + " out of range");
        const bool indices = is_face && (p.name == "vertex_indices" || p.name == "vertex_index");
        if(indices && n < 3)
          fail(w + "face " + std::to_string(i) + " has " + number_text(n) + " vertices (at least 3 needed)");
        std::vector<std::size_t> poly;
        for(std::uint64_t k = 0; k < std::uint64_t(n); ++k)
        {
          const double v = reader.read(p.type);
          const Position wk = reader.where();
          if(indices)
          {
            if(!(v >= 0) || v >= double(vertex_count) || v != std::floor(v))
              fail(wk + "face " + std::to_string(i) + " uses vertex " + number_text(v) + " but there are " +
                   std::to_string(vertex_count) + " vertices");
            poly.push_back(first + std::size_t(v));
          }
        }
        if(indices)
          polygons.push_back(std::move(poly));
      }
      if(is_vertex)
        add_point<Point>(c, points);
    }
  }
  reader.finish();
  if(!has_faces)
    fail("no face element");
}

} // namespace read_detail

/// \ingroup PkgBCCMesh3Ref
/// \brief reads a polygon soup from an OFF (also COFF, NOFF, comments, CRLF), OBJ (v, f with v/vt/vn
/// entries, negative indices relative to the last vertex; vt, vn, o, g, s, usemtl, mtllib, l, p ignored),
/// STL (ASCII or binary; equal coordinates merged) or PLY (ASCII, binary little or big endian) file,
/// chosen by the file's extension (case-insensitive). The points and polygons read are appended.
///
/// Memory and time are proportional to the file's size: counts in a header are checked against it
/// before anything is allocated.
/// \tparam Point constructible from three `double`
/// \throws Read_error for a missing file, a directory, an unknown extension, and every malformed
/// content: empty, truncated, wrong header, counts larger than the data, indices out of range (or
/// negative in OFF and PLY), coordinates that are not finite or larger than `max_coordinate_magnitude`,
/// tokens that are not numbers, binary data in a text format, data after the end.
template <class Point>
void read_polygon_soup(const std::string& file, std::vector<Point>& points,
                       std::vector<std::vector<std::size_t> >& polygons)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if(!fs::exists(status))
    throw Read_error(file, "no such file");
  if(fs::is_directory(status))
    throw Read_error(file, "is a directory");
  std::string ext = fs::path(file).extension().string();
  for(char& c : ext)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  if(ext != ".off" && ext != ".obj" && ext != ".stl" && ext != ".ply")
    throw Read_error(file, "unknown input extension '" + ext + "' (expected .off, .obj, .stl or .ply)");
  std::ifstream in(file, std::ios::binary);
  if(!in)
    throw Read_error(file, std::string("cannot open: ") + std::strerror(errno));
  // read into a string of the file's size: a string stream grows by doubling, and its str() copies the text again
  std::string text;
  try
  {
    const std::uintmax_t size = fs::file_size(file, ec);
    if(!ec)
      text.reserve(std::size_t(size));
    char chunk[1 << 16];
    while(in.read(chunk, sizeof chunk) || in.gcount() > 0)
      text.append(chunk, std::size_t(in.gcount()));
  }
  catch(const std::bad_alloc&)
  {
    throw Read_error(file, "out of memory while reading");
  }
  if(in.bad())
    throw Read_error(file, "read error");
  if(text.empty())
    throw Read_error(file, "empty file");
  try
  {
    if(ext == ".off")
      read_detail::read_off(text, points, polygons);
    else if(ext == ".obj")
      read_detail::read_obj(text, points, polygons);
    else if(ext == ".stl")
      read_detail::read_stl(text, points, polygons);
    else
      read_detail::read_ply(text, points, polygons);
  }
  catch(const read_detail::Failure& f)
  {
    throw Read_error(file, f.problem);
  }
  catch(const std::bad_alloc&)
  {
    throw Read_error(file, "out of memory while reading");
  }
  if(polygons.empty())
    throw Read_error(file, "no polygons");
}

} // namespace IO
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_IO_READ_POLYGON_SOUP_H
