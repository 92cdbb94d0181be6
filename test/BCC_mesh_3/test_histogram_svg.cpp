// Tests of the angle histogram writer (<CGAL/BCC_mesh_3/IO/write_angle_histogram_svg.h>):
//   (a) the SVG is well formed: one root, every tag closed in order, attribute quotes balanced;
//   (b) one panel group with one bar group per panel, bars within the plot, the tooltips' counts add up to the
//       histogram of each panel, min and max labelled with their value;
//   (c) labels are escaped, an empty panel reads "no angles", a failed stream gives false;
//   (d) a real mesh (default surface, depth 3): its dihedral histogram round-trips through the tooltips.

#include <CGAL/make_bcc_mesh_3.h>
#include <CGAL/BCC_mesh_3/IO/write_angle_histogram_svg.h>
#include <CGAL/BCC_mesh_3/mesh_quality.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <gtest/gtest.h>

#include <cstddef>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace BCC = CGAL::BCC_mesh_3;
typedef BCC::IO::Angle_histogram_panel Panel;

// Checks that tags nest properly (a tiny XML tokenizer: <?...?>, <!...>, <a ...>, </a>, <a .../>) and returns
// the number of root elements, or -1 on the first error.
int well_formed_roots(const std::string& svg)
{
  std::vector<std::string> open;
  int roots = 0;
  std::size_t i = 0;
  while((i = svg.find('<', i)) != std::string::npos)
  {
    const std::size_t end = svg.find('>', i);
    if(end == std::string::npos)
      return -1;
    const std::string tag = svg.substr(i + 1, end - i - 1);
    i = end + 1;
    if(tag.empty() || tag.find('<') != std::string::npos)
      return -1;
    if(tag[0] == '?' || tag[0] == '!')
      continue;
    std::size_t quotes = 0;
    for(char c : tag)
      quotes += (c == '"');
    if(quotes % 2 != 0)
      return -1;
    if(tag[0] == '/')
    {
      if(open.empty() || open.back() != tag.substr(1))
        return -1;
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if(open.empty())
      ++roots;
    if(tag.back() != '/')
      open.push_back(name);
  }
  return open.empty() ? roots : -1;
}

std::size_t count_of(const std::string& s, const std::string& what)
{
  std::size_t n = 0;
  for(std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1))
    ++n;
  return n;
}

// The text of panel `index`, from its opening tag to the next panel (or the end).
std::string panel_text(const std::string& svg, const std::size_t index)
{
  const std::size_t begin = svg.find("<g class=\"panel\" id=\"panel-" + std::to_string(index) + "\"");
  if(begin == std::string::npos)
    return std::string();
  const std::size_t next = svg.find("<g class=\"panel\"", begin + 1);
  return svg.substr(begin, next == std::string::npos ? std::string::npos : next - begin);
}

// Checks the bars of one panel against its histogram: one tooltip per non-empty bin, with its exact count.
void expect_bars_match(const std::string& panel, const BCC::Angle_statistics& st)
{
  EXPECT_EQ(count_of(panel, "<g class=\"bars\""), 1u);
  const std::regex bar("<rect x=\"([0-9.e+-]+)\" y=\"([0-9.e+-]+)\" width=\"[0-9.]+\" height=\"([0-9.e+-]+)\">"
                       "<title>([0-9]+)-([0-9]+) deg: ([0-9]+)</title></rect>");
  std::vector<std::size_t> seen(180, 0);
  std::size_t sum = 0, expected_sum = 0, bars = 0;
  for(auto it = std::sregex_iterator(panel.begin(), panel.end(), bar); it != std::sregex_iterator(); ++it)
  {
    const std::size_t k = std::stoul((*it)[4]);
    ASSERT_LT(k, 180u);
    EXPECT_EQ(std::stoul((*it)[5]), k + 1);
    const std::size_t n = std::stoul((*it)[6]);
    EXPECT_EQ(n, st.histogram[k]) << "bin " << k;
    seen[k] += n;
    sum += n;
    ++bars;
    const double x = std::stod((*it)[1]), y = std::stod((*it)[2]), h = std::stod((*it)[3]);
    EXPECT_GE(x, BCC::IO::internal::svg_margin_left);
    EXPECT_LE(x, BCC::IO::internal::svg_margin_left + BCC::IO::internal::svg_plot_width);
    EXPECT_GT(h, 0.);
    EXPECT_GE(y, BCC::IO::internal::svg_margin_top - 1e-9);
    EXPECT_NEAR(y + h, BCC::IO::internal::svg_margin_top + BCC::IO::internal::svg_plot_height, 1e-6);
  }
  std::size_t nonempty = 0;
  for(std::size_t k = 0; k < 180; ++k)
  {
    expected_sum += st.histogram[k];
    nonempty += (st.histogram[k] != 0);
    EXPECT_EQ(seen[k], st.histogram[k]) << "bin " << k;
  }
  EXPECT_EQ(bars, nonempty);
  EXPECT_EQ(sum, expected_sum);
  EXPECT_NE(panel.find(std::to_string(expected_sum) + " angles"), std::string::npos);
}

BCC::Angle_statistics synthetic(const double lo, const double hi, const std::size_t elements)
{
  BCC::Angle_statistics st;
  st.count = elements;
  st.min = lo;
  st.max = hi;
  for(std::size_t i = 0; i < 6 * elements; ++i)
  {
    const double a = lo + (hi - lo) * double((i * 7919) % 1000) / 999.;
    ++st.histogram[std::size_t(a >= 180 ? 179 : a)];
  }
  return st;
}

TEST(Histogram_svg, Panels_bars_extremes_and_wellformedness)
{
  const std::vector<Panel> panels = {{"BCC_mesh_3", synthetic(10.25, 160.5, 1000)},
                                     {"TetGen", synthetic(2.46, 175.0, 1500)},
                                     {"Mesh_3", synthetic(6.69, 168.3, 800)}};
  std::ostringstream os;
  ASSERT_TRUE(BCC::IO::write_angle_histogram_svg(os, "bunny00: dihedral angles", panels));
  const std::string svg = os.str();
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(well_formed_roots(svg), 1);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find(">bunny00: dihedral angles</text>"), std::string::npos);
  EXPECT_EQ(count_of(svg, "<g class=\"panel\""), panels.size());
  EXPECT_EQ(count_of(svg, "<g class=\"bars\""), panels.size());
  const char* min_text[] = {"min 10.25&#176;", "min 2.46&#176;", "min 6.69&#176;"};
  const char* max_text[] = {"max 160.50&#176;", "max 175.00&#176;", "max 168.30&#176;"};
  for(std::size_t i = 0; i < panels.size(); ++i)
  {
    SCOPED_TRACE(panels[i].label);
    const std::string p = panel_text(svg, i);
    ASSERT_FALSE(p.empty());
    EXPECT_NE(p.find(">" + panels[i].label + "</text>"), std::string::npos);
    EXPECT_NE(p.find(min_text[i]), std::string::npos);
    EXPECT_NE(p.find(max_text[i]), std::string::npos);
    EXPECT_NE(p.find("<path class=\"min\""), std::string::npos);
    EXPECT_NE(p.find("<path class=\"max\""), std::string::npos);
    EXPECT_NE(p.find("angle (degrees)"), std::string::npos);
    EXPECT_NE(p.find("% of angles"), std::string::npos);
    expect_bars_match(p, panels[i].statistics);
  }
}

TEST(Histogram_svg, Escaping_empty_panel_and_failed_stream)
{
  const std::vector<Panel> panels = {{"TetGen <failed> & \"gone\"", BCC::Angle_statistics()},
                                     {"ok", synthetic(30, 90, 10)}};
  std::ostringstream os;
  ASSERT_TRUE(BCC::IO::write_angle_histogram_svg(os, "a < b", panels));
  const std::string svg = os.str();
  EXPECT_EQ(well_formed_roots(svg), 1);
  EXPECT_NE(svg.find("TetGen &lt;failed&gt; &amp; &quot;gone&quot;"), std::string::npos);
  EXPECT_NE(svg.find(">a &lt; b</text>"), std::string::npos);
  const std::string empty = panel_text(svg, 0);
  EXPECT_NE(empty.find(">no angles</text>"), std::string::npos);
  EXPECT_EQ(empty.find("<rect x"), std::string::npos);
  EXPECT_EQ(empty.find("class=\"min\""), std::string::npos);
  expect_bars_match(panel_text(svg, 1), panels[1].statistics);

  std::ostringstream bad;
  bad.setstate(std::ios_base::badbit);
  EXPECT_FALSE(BCC::IO::write_angle_histogram_svg(bad, "x", panels));
}

TEST(Histogram_svg, Real_mesh_histogram)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point;
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  ASSERT_TRUE(CGAL::IO::read_polygon_soup(BCC_DEFAULT_SURFACE, points, polygons));
  const BCC::Tetrahedron_soup<Point> soup =
    BCC::make_tetrahedron_soup(points, polygons, CGAL::parameters::max_depth(3));
  const BCC::Dihedral_statistics st = BCC::dihedral_statistics(soup);
  ASSERT_GT(st.count, 0u);
  std::ostringstream os;
  os.imbue(std::locale::classic());
  ASSERT_TRUE(BCC::IO::write_angle_histogram_svg(os, "default surface", {{"BCC_mesh_3 depth 3", st}}));
  const std::string svg = os.str();
  EXPECT_EQ(well_formed_roots(svg), 1);
  const std::string p = panel_text(svg, 0);
  expect_bars_match(p, st);
  std::ostringstream min_label;
  min_label.precision(2);
  min_label << std::fixed << "min " << st.min << "&#176;";
  EXPECT_NE(p.find(min_label.str()), std::string::npos) << min_label.str();
  EXPECT_NE(p.find(std::to_string(st.count) + " elements"), std::string::npos);
}

} // namespace
