// libFuzzer target: the whole pipeline on small inputs. The bytes are read as an OFF file by the strict
// reader; a soup of at most 64 points and 128 polygons is meshed at depth 3 with the automatic inside
// test. Every input must end in a valid tetrahedron soup or in std::invalid_argument (input the mesher
// rejects with a message): never a crash, a sanitizer report, an assertion or another exception.

#include <CGAL/BCC_mesh_3/IO/read_polygon_soup.h>
#include <CGAL/BCC_mesh_3/internal/validation.h>
#include <CGAL/make_bcc_mesh_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  namespace BCC = CGAL::BCC_mesh_3;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  try
  {
    BCC::IO::read_detail::read_off(text, points, polygons);
  }
  catch(const BCC::IO::read_detail::Failure&)
  {
    return 0;
  }
  if(points.size() > 64 || polygons.size() > 128 || polygons.empty())
    return 0;
  try
  {
    const auto soup = BCC::make_tetrahedron_soup(points, polygons, BCC::parameters::max_depth(3));
    std::string why;
    if(!BCC::internal::is_valid_tetrahedron_soup(soup, &why))
    {
      std::cerr << "invalid tetrahedron soup: " << why << std::endl;
      std::abort();
    }
  }
  catch(const std::invalid_argument&)
  {
  }
  return 0;
}
