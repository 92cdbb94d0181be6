// Writes side-by-side dihedral-angle histograms with CGAL::BCC_mesh_3::IO::write_angle_histogram_svg(), for the
// comparison driver (compare.py), which has the runners' histograms as JSON.
//
//   histogram_svg OUT.svg < panels.txt
//
// panels.txt: the title on the first line, then one panel per line, tab-separated: label, min, max, count (of
// tetrahedra), then the 180 bin counts separated by spaces. A panel with count 0 is drawn empty.

#include <CGAL/BCC_mesh_3/IO/write_angle_histogram_svg.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

bool parse_panel(const std::string& line, CGAL::BCC_mesh_3::IO::Angle_histogram_panel& panel)
{
  std::istringstream s(line);
  s.imbue(std::locale::classic());
  std::string min, max, count, bins;
  if(!std::getline(s, panel.label, '\t') || !std::getline(s, min, '\t') || !std::getline(s, max, '\t') ||
     !std::getline(s, count, '\t') || !std::getline(s, bins))
    return false;
  CGAL::BCC_mesh_3::Angle_statistics& st = panel.statistics;
  st.min = std::stod(min);
  st.max = std::stod(max);
  st.count = std::stoul(count);
  std::istringstream b(bins);
  for(std::size_t& n : st.histogram)
    if(!(b >> n))
      return false;
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2)
  {
    std::cerr << "usage: histogram_svg OUT.svg < panels.txt\n";
    return 2;
  }
  std::string title, line;
  std::getline(std::cin, title);
  std::vector<CGAL::BCC_mesh_3::IO::Angle_histogram_panel> panels;
  while(std::getline(std::cin, line))
  {
    if(line.empty())
      continue;
    panels.emplace_back();
    if(!parse_panel(line, panels.back()))
    {
      std::cerr << "histogram_svg: bad panel line: " << line.substr(0, 80) << "\n";
      return 1;
    }
  }
  std::ofstream os(argv[1]);
  if(!CGAL::BCC_mesh_3::IO::write_angle_histogram_svg(os, title, panels))
  {
    std::cerr << "histogram_svg: cannot write " << argv[1] << "\n";
    return 1;
  }
  return 0;
}
