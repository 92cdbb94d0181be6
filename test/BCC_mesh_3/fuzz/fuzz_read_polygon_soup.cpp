// libFuzzer target: the strict readers of BCC_mesh_3/IO/read_polygon_soup.h on arbitrary bytes.
// The first byte picks the format (OFF, OBJ, STL, PLY); the rest is the file's content. Any input must end
// in a soup whose indices are in range, or in the reader's error: never a crash, a sanitizer report, a
// hang or an allocation out of proportion to the input (libFuzzer's -rss_limit_mb and -timeout catch those).

#include <CGAL/BCC_mesh_3/IO/read_polygon_soup.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct Point
{
  double x, y, z;
  Point(double a, double b, double c) : x(a), y(b), z(c) {}
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0)
    return 0;
  namespace R = CGAL::BCC_mesh_3::IO::read_detail;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  try
  {
    switch(data[0] % 4)
    {
      case 0: R::read_off(text, points, polygons); break;
      case 1: R::read_obj(text, points, polygons); break;
      case 2: R::read_stl(text, points, polygons); break;
      default: R::read_ply(text, points, polygons); break;
    }
  }
  catch(const R::Failure&)
  {
    return 0;
  }
  for(const Point& p : points)
    if(!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      std::abort();
  for(const auto& poly : polygons)
  {
    if(poly.size() < 3)
      std::abort();
    for(std::size_t v : poly)
      if(v >= points.size())
        std::abort();
  }
  return 0;
}
