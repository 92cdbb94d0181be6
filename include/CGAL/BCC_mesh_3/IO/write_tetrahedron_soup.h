// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_IO_WRITE_TETRAHEDRON_SOUP_H
#define CGAL_BCC_MESH_3_IO_WRITE_TETRAHEDRON_SOUP_H

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/adjacency.h>
#include <CGAL/BCC_mesh_3/internal/parallel.h>

#include <CGAL/config.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace IO {
namespace internal {

// Face k of a positively oriented tetrahedron (t0,t1,t2,t3) is the one opposite t_k; these vertex triples
// are oriented with their normal pointing out of the tetrahedron (same table as internal/build_c3t3.h).
constexpr int soup_outward_face[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

constexpr std::uint32_t unused_vertex = (std::numeric_limits<std::uint32_t>::max)();

// What both writers need: the tetrahedra with a nonzero subdomain index, renumbered over the vertices they use.
struct Written_soup
{
  std::vector<std::size_t> vertices;               // soup point index of each written vertex, in order of first use
  std::vector<std::array<std::uint32_t, 4> > tets; // written vertex numbers (0-based)
  std::vector<int> labels;                         // subdomain index of each written tetrahedron
};

// Fails (returns false) on a soup with mismatched sizes, out-of-range point indices, negative subdomain
// indices or more than 2^32 - 2 written vertices.
template <class Point_3>
bool collect_written_tetrahedra(const Tetrahedron_soup<Point_3>& soup, Written_soup& w)
{
  if(soup.subdomain_indices.size() != soup.tetrahedra.size())
    return false;
  std::vector<std::uint32_t> number(soup.points.size(), unused_vertex);
  for(std::size_t t = 0; t < soup.tetrahedra.size(); ++t)
  {
    const int label = soup.subdomain_indices[t];
    if(label == 0)
      continue;
    if(label < 0)
      return false;
    std::array<std::uint32_t, 4> T;
    for(int i = 0; i < 4; ++i)
    {
      const std::size_t v = soup.tetrahedra[t][i];
      if(v >= soup.points.size())
        return false;
      if(number[v] == unused_vertex)
      {
        if(w.vertices.size() >= std::size_t(unused_vertex) - 1)
          return false;
        number[v] = std::uint32_t(w.vertices.size());
        w.vertices.push_back(v);
      }
      T[i] = number[v];
    }
    w.tets.push_back(T);
    w.labels.push_back(label);
  }
  return true;
}

// Patch label of the interface between subdomain indices i and j (i != j, both >= 0; 0 stands for "not in the
// domain" and for the outside of the soup): with a < b the sorted pair, b * (b - 1) / 2 + a + 1, so that
// (0,1) -> 1, (0,2) -> 2, (1,2) -> 3, (0,3) -> 4...
inline long long patch_label(const int i, const int j)
{
  const long long a = (std::min)(i, j), b = (std::max)(i, j);
  return b * (b - 1) / 2 + a + 1;
}

struct Boundary_triangle
{
  std::array<std::uint32_t, 3> v; // written vertex numbers, oriented
  long long label;
};

// The triangles of the written tetrahedra whose other side has another subdomain index (or no written
// tetrahedron), each once, oriented with its normal pointing out of the side with the smaller nonzero index,
// in order of (tetrahedron, face) of that side. Found by sorting the four faces of every written tetrahedron by
// their sorted vertex triple: filed under their smallest vertex (rows of an Adjacency), then sorted and matched per
// vertex, in parallel, since one sort of all of them took most of the writing (bunny00 at depth 7). False if a
// triangle is shared by more than two written tetrahedra.
inline bool boundary_triangles(const Written_soup& w, std::vector<Boundary_triangle>& result)
{
  namespace bi = CGAL::BCC_mesh_3::internal;
  struct Record
  {
    std::uint32_t b, c; // the sorted vertex triple but its smallest vertex, the one it is filed under
    std::uint32_t face; // 4 * written tetrahedron + k
    bool operator<(const Record& o) const { return b != o.b ? b < o.b : c != o.c ? c < o.c : face < o.face; }
    bool same_triangle(const Record& o) const { return b == o.b && c == o.c; }
  };
  if(w.tets.size() > (std::numeric_limits<std::uint32_t>::max)() / 4)
    return false;
  const auto sorted_face = [&w](const std::size_t face) {
    const std::array<std::uint32_t, 4>& T = w.tets[face / 4];
    const int* o = soup_outward_face[face % 4];
    std::uint32_t x = T[o[0]], y = T[o[1]], z = T[o[2]];
    if(x > y) std::swap(x, y);
    if(y > z) std::swap(y, z);
    if(x > y) std::swap(x, y);
    return std::array<std::uint32_t, 3>{x, y, z};
  };
  const bi::Adjacency filed(w.vertices.size(), [&](auto&& add) {
    for(std::size_t f = 0; f < 4 * w.tets.size(); ++f)
      add(sorted_face(f)[0], f);
  });
  std::atomic<bool> manifold{true};
  // (face written from, label), collected then sorted by face for a deterministic, tetrahedron-ordered output
  std::vector<std::pair<std::uint32_t, long long> > faces = bi::parallel_gather<std::pair<std::uint32_t, long long> >(
    w.vertices.size(), [&](std::size_t first, std::size_t last, std::vector<std::pair<std::uint32_t, long long> >& out) {
      std::vector<Record> row;
      for(std::size_t v = first; v < last; ++v)
      {
        row.clear();
        for(const bi::Adjacency::Item* f = filed.begin(v); f != filed.end(v); ++f)
        {
          const std::array<std::uint32_t, 3> t = sorted_face(*f);
          row.push_back(Record{t[1], t[2], *f});
        }
        std::sort(row.begin(), row.end());
        for(std::size_t r = 0; r < row.size();)
        {
          std::size_t e = r + 1;
          while(e < row.size() && row[e].same_triangle(row[r]))
            ++e;
          if(e - r > 2)
          {
            manifold = false;
            return;
          }
          const std::uint32_t f = row[r].face;
          const int lf = w.labels[f / 4];
          if(e - r == 1)
            out.emplace_back(f, patch_label(lf, 0));
          else
          {
            const std::uint32_t g = row[r + 1].face;
            const int lg = w.labels[g / 4];
            if(lf != lg)
              out.emplace_back(lf < lg ? f : g, patch_label(lf, lg));
          }
          r = e;
        }
      }
    });
  if(!manifold)
    return false;
  std::sort(faces.begin(), faces.end());
  result.clear();
  result.reserve(faces.size());
  for(const auto& fl : faces)
  {
    const std::array<std::uint32_t, 4>& T = w.tets[fl.first / 4];
    const int* o = soup_outward_face[fl.first % 4];
    result.push_back(Boundary_triangle{{T[o[0]], T[o[1]], T[o[2]]}, fl.second});
  }
  return true;
}

// Text output through a buffer: std::to_chars instead of formatted stream insertion.
class Text_buffer
{
  std::ostream& os_;
  std::string buf_;

public:
  explicit Text_buffer(std::ostream& os) : os_(os) { buf_.reserve(1 << 20); }
  ~Text_buffer() { flush(); }
  void flush()
  {
    os_.write(buf_.data(), std::streamsize(buf_.size()));
    buf_.clear();
  }
  void maybe_flush()
  {
    if(buf_.size() > (1 << 20) - 256)
      flush();
  }
  Text_buffer& operator<<(const char* s)
  {
    buf_ += s;
    return *this;
  }
  Text_buffer& operator<<(const char c)
  {
    buf_ += c;
    return *this;
  }
  template <class Integer>
  Text_buffer& integer(const Integer x)
  {
    char tmp[24];
    buf_.append(tmp, std::to_chars(tmp, tmp + sizeof(tmp), x).ptr);
    return *this;
  }
  // 17 significant digits, as `std::setprecision(17)` (CGAL's Medit writer): to_chars prints what printf's
  // %.17g does, without its locale and buffering (3% of a run that writes bunny00 at depth 7)
  Text_buffer& real(const double x)
  {
    char tmp[32];
    buf_.append(tmp, std::to_chars(tmp, tmp + sizeof(tmp), x, std::chars_format::general, 17).ptr);
    return *this;
  }
};

// " <v_0 + 1> ... <v_{n-1} + 1>": written vertex numbers as 1-based indices
inline void write_numbers_from_1(Text_buffer& out, const std::uint32_t* v, const int n)
{
  for(int i = 0; i < n; ++i)
  {
    out << ' ';
    out.integer(std::uint64_t(v[i]) + 1);
  }
}

// "<i> <x> <y> <z>" per written vertex, i from 1 (Gmsh's $Nodes, TetGen's .node)
template <class Point_3>
void write_numbered_vertices(Text_buffer& out, const Tetrahedron_soup<Point_3>& soup, const Written_soup& w)
{
  for(std::size_t i = 0; i < w.vertices.size(); ++i)
  {
    const Point_3& p = soup.points[w.vertices[i]];
    out.integer(i + 1) << ' ';
    out.real(CGAL::to_double(p.x())) << ' ';
    out.real(CGAL::to_double(p.y())) << ' ';
    out.real(CGAL::to_double(p.z())) << '\n';
    out.maybe_flush();
  }
}

template <class T>
void write_raw_block(std::ostream& os, const std::vector<T>& data)
{
  const std::uint64_t bytes = std::uint64_t(data.size()) * sizeof(T);
  os.write(reinterpret_cast<const char*>(&bytes), sizeof(bytes));
  if(!data.empty())
    os.write(reinterpret_cast<const char*>(data.data()), std::streamsize(bytes));
}

} // namespace internal

/// \ingroup PkgBCCMesh3Ref
/// \brief writes the tetrahedra of `soup` whose subdomain index is not 0 to `os` in the Medit format (`.mesh`).
///
/// Only the vertices these tetrahedra use are written, numbered in order of first use (tetrahedra in soup
/// order, then their four vertices), with 17 significant digits and reference 0. The file holds, after
/// `MeshVersionFormatted 1` and `Dimension 3`:
/// - `Vertices`;
/// - `Triangles`: every face of a written tetrahedron whose other side is a tetrahedron of another subdomain
///   index, a tetrahedron of index 0 or nothing, written once, oriented with its normal pointing out of the side
///   with the smaller nonzero index (out of the domain for a face against index 0). Its reference is the patch
///   label of the pair of indices {i, j} (0 for the outside), b(b-1)/2 + a + 1 with a < b: (0,1) -> 1,
///   (0,2) -> 2, (1,2) -> 3. The triangles follow the order of the tetrahedra they are written from;
/// - `Tetrahedra`: the tetrahedra in soup order, as given (positively oriented), with their subdomain index as
///   reference;
/// - `End`.
///
/// \returns `false`, writing nothing, when `soup` is invalid (sizes of `tetrahedra` and `subdomain_indices`
/// differ, an index is out of range, a subdomain index is negative, a triangle is shared by more than two
/// written tetrahedra); otherwise whether `os` is still good after writing.
template <class Point_3>
bool write_medit(std::ostream& os, const Tetrahedron_soup<Point_3>& soup)
{
  internal::Written_soup w;
  std::vector<internal::Boundary_triangle> triangles;
  if(!internal::collect_written_tetrahedra(soup, w) || !internal::boundary_triangles(w, triangles))
    return false;
  internal::Text_buffer out(os);
  out << "MeshVersionFormatted 1\nDimension 3\nVertices\n";
  out.integer(w.vertices.size()) << '\n';
  for(std::size_t v : w.vertices)
  {
    const Point_3& p = soup.points[v];
    out.real(CGAL::to_double(p.x())) << ' ';
    out.real(CGAL::to_double(p.y())) << ' ';
    out.real(CGAL::to_double(p.z())) << " 0\n";
    out.maybe_flush();
  }
  out << "Triangles\n";
  out.integer(triangles.size()) << '\n';
  for(const internal::Boundary_triangle& t : triangles)
  {
    for(int i = 0; i < 3; ++i)
      out.integer(std::uint64_t(t.v[i]) + 1) << ' ';
    out.integer(t.label) << '\n';
    out.maybe_flush();
  }
  out << "Tetrahedra\n";
  out.integer(w.tets.size()) << '\n';
  for(std::size_t t = 0; t < w.tets.size(); ++t)
  {
    for(int i = 0; i < 4; ++i)
      out.integer(std::uint64_t(w.tets[t][i]) + 1) << ' ';
    out.integer(w.labels[t]) << '\n';
    out.maybe_flush();
  }
  out << "End\n";
  out.flush();
  return bool(os);
}

/// \ingroup PkgBCCMesh3Ref
/// \brief writes the tetrahedra of `soup` whose subdomain index is not 0 to `os` as a VTK XML unstructured grid
/// (`.vtu`), with binary data appended raw (`encoding="raw"`, `header_type="UInt64"`, host byte order).
///
/// Only the vertices these tetrahedra use are written (`Points`, Float64), numbered in order of first use as
/// in `write_medit()`; the cells are the tetrahedra in soup order (`connectivity` and `offsets` Int64, `types`
/// UInt8 = 10, `VTK_TETRA`), with the cell data array `MeshDomain` (Int32) holding their subdomain index (the
/// array name of \cgal's `output_to_vtu()`, which writes it as Float64). Open `os` in binary mode.
///
/// \returns `false`, writing nothing, when `soup` is invalid (see `write_medit()`); otherwise whether `os` is
/// still good after writing.
template <class Point_3>
bool write_vtu(std::ostream& os, const Tetrahedron_soup<Point_3>& soup)
{
  internal::Written_soup w;
  if(!internal::collect_written_tetrahedra(soup, w))
    return false;
  std::vector<double> coordinates;
  coordinates.reserve(3 * w.vertices.size());
  for(std::size_t v : w.vertices)
  {
    const Point_3& p = soup.points[v];
    coordinates.push_back(CGAL::to_double(p.x()));
    coordinates.push_back(CGAL::to_double(p.y()));
    coordinates.push_back(CGAL::to_double(p.z()));
  }
  std::vector<std::int64_t> connectivity, offsets;
  connectivity.reserve(4 * w.tets.size());
  offsets.reserve(w.tets.size());
  for(const auto& T : w.tets)
  {
    connectivity.insert(connectivity.end(), T.begin(), T.end());
    offsets.push_back(std::int64_t(connectivity.size()));
  }
  const std::vector<std::uint8_t> types(w.tets.size(), 10);
  std::vector<std::int32_t> domains(w.labels.begin(), w.labels.end());

  std::uint64_t offset = 0;
  auto array_tag = [&](const char* type, const char* name, const int components, const std::uint64_t bytes) {
    os << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
    if(components > 1)
      os << " NumberOfComponents=\"" << components << "\"";
    os << " format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += sizeof(std::uint64_t) + bytes;
  };
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\"";
#ifdef CGAL_LITTLE_ENDIAN
  os << " byte_order=\"LittleEndian\"";
#else
  os << " byte_order=\"BigEndian\"";
#endif
  os << " header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << w.vertices.size()
     << "\" NumberOfCells=\"" << w.tets.size() << "\">\n      <Points>\n";
  array_tag("Float64", "Points", 3, coordinates.size() * sizeof(double));
  os << "      </Points>\n      <Cells>\n";
  array_tag("Int64", "connectivity", 1, connectivity.size() * sizeof(std::int64_t));
  array_tag("Int64", "offsets", 1, offsets.size() * sizeof(std::int64_t));
  array_tag("UInt8", "types", 1, types.size());
  os << "      </Cells>\n      <CellData Scalars=\"MeshDomain\">\n";
  array_tag("Int32", "MeshDomain", 1, domains.size() * sizeof(std::int32_t));
  os << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  internal::write_raw_block(os, coordinates);
  internal::write_raw_block(os, connectivity);
  internal::write_raw_block(os, offsets);
  internal::write_raw_block(os, types);
  internal::write_raw_block(os, domains);
  os << "\n  </AppendedData>\n</VTKFile>\n";
  return bool(os);
}

/// \ingroup PkgBCCMesh3Ref
/// \brief writes the tetrahedra of `soup` whose subdomain index is not 0 to `os` in the Gmsh MSH 2.2 ASCII format
/// (`.msh`, read by gmsh and by meshio).
///
/// The same vertices, boundary triangles and tetrahedra as `write_medit()`, in the same order: `$Nodes`
/// numbered from 1 in order of first use; `$Elements` holds first the boundary triangles (element type 2),
/// then the tetrahedra (type 4, positively oriented as Gmsh expects), numbered from 1 in that order. Each
/// element carries two tags, physical and elementary, both the patch label (triangles, see `write_medit()`)
/// or the subdomain index (tetrahedra).
///
/// \returns `false`, writing nothing, when `soup` is invalid (see `write_medit()`); otherwise whether `os` is
/// still good after writing.
template <class Point_3>
bool write_gmsh(std::ostream& os, const Tetrahedron_soup<Point_3>& soup)
{
  internal::Written_soup w;
  std::vector<internal::Boundary_triangle> triangles;
  if(!internal::collect_written_tetrahedra(soup, w) || !internal::boundary_triangles(w, triangles))
    return false;
  internal::Text_buffer out(os);
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n";
  out.integer(w.vertices.size()) << '\n';
  internal::write_numbered_vertices(out, soup, w);
  out << "$EndNodes\n$Elements\n";
  out.integer(triangles.size() + w.tets.size()) << '\n';
  std::size_t id = 0;
  auto element = [&](const char* type_and_tag_count, const long long tag, const std::uint32_t* v, const int n) {
    out.integer(++id) << ' ' << type_and_tag_count << ' ';
    out.integer(tag) << ' ';
    out.integer(tag);
    internal::write_numbers_from_1(out, v, n);
    out << '\n';
    out.maybe_flush();
  };
  for(const internal::Boundary_triangle& t : triangles)
    element("2 2", t.label, t.v.data(), 3);
  for(std::size_t t = 0; t < w.tets.size(); ++t)
    element("4 2", w.labels[t], w.tets[t].data(), 4);
  out << "$EndElements\n";
  out.flush();
  return bool(os);
}

/// \ingroup PkgBCCMesh3Ref
/// \brief writes the tetrahedra of `soup` whose subdomain index is not 0 in TetGen's format: the vertices to
/// `node_os` (`.node`) and the tetrahedra to `ele_os` (`.ele`).
///
/// The `.node` file starts with `<vertices> 3 0 0` and lists `<index> <x> <y> <z>`; the `.ele` file starts with
/// `<tetrahedra> 4 1` and lists `<index> <v1> <v2> <v3> <v4> <subdomain index>` (the region attribute). Both
/// number from 1; vertices and tetrahedra are those of `write_medit()`, in the same order, the tetrahedra
/// positively oriented (the fourth corner on the positive side of the plane of the first three).
///
/// \returns `false`, writing nothing, when `soup` is invalid (see `write_medit()`); otherwise whether both
/// streams are still good after writing.
template <class Point_3>
bool write_tetgen(std::ostream& node_os, std::ostream& ele_os, const Tetrahedron_soup<Point_3>& soup)
{
  internal::Written_soup w;
  if(!internal::collect_written_tetrahedra(soup, w))
    return false;
  {
    internal::Text_buffer out(node_os);
    out.integer(w.vertices.size()) << " 3 0 0\n";
    internal::write_numbered_vertices(out, soup, w);
  }
  {
    internal::Text_buffer out(ele_os);
    out.integer(w.tets.size()) << " 4 1\n";
    for(std::size_t t = 0; t < w.tets.size(); ++t)
    {
      out.integer(t + 1);
      internal::write_numbers_from_1(out, w.tets[t].data(), 4);
      out << ' ';
      out.integer(w.labels[t]) << '\n';
      out.maybe_flush();
    }
  }
  return bool(node_os) && bool(ele_os);
}

} // namespace IO
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_IO_WRITE_TETRAHEDRON_SOUP_H
