// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_IO_WRITE_ANGLE_HISTOGRAM_SVG_H
#define CGAL_BCC_MESH_3_IO_WRITE_ANGLE_HISTOGRAM_SVG_H

#include <CGAL/BCC_mesh_3/mesh_quality.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <locale>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace BCC_mesh_3 {
namespace IO {

/// \ingroup PkgBCCMesh3Ref
/// One histogram of `write_angle_histogram_svg()`: a series of angles (for example the dihedral angles of the
/// mesh of one mesher) and the label printed above it.
struct Angle_histogram_panel
{
  std::string label;                            ///< printed above the panel (plain text, escaped on output)
  CGAL::BCC_mesh_3::Angle_statistics statistics; ///< the angles: `histogram`, `min`, `max`, `count`
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Layout of one panel, in SVG user units (pixels): two units per one-degree bin.
constexpr double svg_bin_width = 2;
constexpr double svg_plot_width = 180 * svg_bin_width;
constexpr double svg_plot_height = 200;
constexpr double svg_margin_left = 60;
constexpr double svg_margin_right = 24;
constexpr double svg_margin_top = 56;   // panel label and the min/max numbers
constexpr double svg_margin_bottom = 48; // tick labels and the axis label
constexpr double svg_title_height = 32;
constexpr double svg_panel_width = svg_margin_left + svg_plot_width + svg_margin_right;
constexpr double svg_panel_height = svg_margin_top + svg_plot_height + svg_margin_bottom;

inline std::string svg_escape(const std::string& s)
{
  std::string r;
  for(char c : s)
  {
    switch(c)
    {
    case '&': r += "&amp;"; break;
    case '<': r += "&lt;"; break;
    case '>': r += "&gt;"; break;
    case '"': r += "&quot;"; break;
    case '\'': r += "&apos;"; break;
    default: r += c;
    }
  }
  return r;
}

// Coordinates are rounded to 1/100 unit (and written with 8 significant digits) to keep the file short and readable.
inline double svg_round(const double x) { return std::round(x * 100) / 100; }

// The smallest step of the form {1, 2, 5} * 10^k that covers [0, top] with at most `max_ticks` intervals.
inline double svg_tick_step(const double top, const int max_ticks)
{
  if(!(top > 0))
    return 1;
  double step = std::pow(10., std::floor(std::log10(top / max_ticks)));
  for(;;)
  {
    for(double f : {1., 2., 5.})
      if(f * step * max_ticks >= top)
        return f * step;
    step *= 10;
  }
}

inline void svg_write_panel(std::ostream& s, const Angle_histogram_panel& panel, const std::size_t index)
{
  const Angle_statistics& st = panel.statistics;
  std::size_t total = 0, largest = 0;
  for(std::size_t n : st.histogram)
  {
    total += n;
    largest = (std::max)(largest, n);
  }
  const double top_pct = (total == 0) ? 1. : 100. * double(largest) / double(total);
  const double step = svg_tick_step(top_pct, 5);
  const double y_max = step * std::ceil(top_pct / step - 1e-9);
  const double x0 = svg_margin_left, y0 = svg_margin_top + svg_plot_height; // plot origin (0 degrees, 0 %)
  const int y_ticks = int(std::lround(y_max / step));
  auto x_of = [&](const double deg) { return svg_round(x0 + deg * svg_bin_width); };
  auto y_of = [&](const double pct) { return svg_round(y0 - pct / y_max * svg_plot_height); };

  s << "<g class=\"panel\" id=\"panel-" << index << "\" transform=\"translate(" << double(index) * svg_panel_width
    << "," << svg_title_height << ")\">\n";
  s << "<text class=\"label\" x=\"" << x0 + svg_plot_width / 2 << "\" y=\"18\" text-anchor=\"middle\" "
    << "font-size=\"14\" font-weight=\"bold\">" << svg_escape(panel.label) << "</text>\n";
  s << "<text class=\"count\" x=\"" << x0 + svg_plot_width / 2 << "\" y=\"34\" text-anchor=\"middle\" "
    << "font-size=\"11\">" << total << " angles";
  if(st.count > 0)
    s << " of " << st.count << " elements";
  s << "</text>\n";

  // bars: one rectangle per non-empty one-degree bin; the tooltip holds the exact count
  s << "<g class=\"bars\" fill=\"#4a78b5\">\n";
  for(std::size_t k = 0; k < st.histogram.size(); ++k)
  {
    const std::size_t n = st.histogram[k];
    if(n == 0)
      continue;
    const double pct = 100. * double(n) / double(total);
    s << "<rect x=\"" << x_of(double(k)) << "\" y=\"" << y_of(pct) << "\" width=\"" << svg_bin_width
      << "\" height=\"" << y0 - y_of(pct) << "\"><title>" << k << "-" << k + 1 << " deg: " << n
      << "</title></rect>\n";
  }
  s << "</g>\n";

  // axes, ticks, grid and axis labels
  s << "<g class=\"axes\" stroke=\"#000\" stroke-width=\"1\" fill=\"none\">\n"
    << "<path d=\"M" << x0 << "," << svg_margin_top << " V" << y0 << " H" << x0 + svg_plot_width << "\"/>\n";
  for(int deg = 0; deg <= 180; deg += 30)
    s << "<path d=\"M" << x_of(deg) << "," << y0 << " v5\"/>\n";
  for(int i = 0; i <= y_ticks; ++i)
    s << "<path d=\"M" << x0 - 5 << "," << y_of(i * step) << " h5\"/>\n";
  s << "</g>\n";
  s << "<g class=\"tick-labels\" font-size=\"11\">\n";
  for(int deg = 0; deg <= 180; deg += 30)
    s << "<text x=\"" << x_of(deg) << "\" y=\"" << y0 + 18 << "\" text-anchor=\"middle\">" << deg << "</text>\n";
  for(int i = 0; i <= y_ticks; ++i)
    s << "<text x=\"" << x0 - 8 << "\" y=\"" << y_of(i * step) + 4 << "\" text-anchor=\"end\">" << i * step
      << "</text>\n";
  s << "</g>\n";
  s << "<text class=\"x-label\" x=\"" << x0 + svg_plot_width / 2 << "\" y=\"" << y0 + 38
    << "\" text-anchor=\"middle\" font-size=\"12\">angle (degrees), 1-degree bins</text>\n";
  s << "<text class=\"y-label\" transform=\"translate(16," << svg_margin_top + svg_plot_height / 2
    << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"12\">% of angles</text>\n";

  // smallest and largest angle: a dashed line at the exact value and the number above the plot
  if(total == 0)
  {
    s << "<text class=\"empty\" x=\"" << x0 + svg_plot_width / 2 << "\" y=\"" << svg_margin_top + svg_plot_height / 2
      << "\" text-anchor=\"middle\" font-size=\"13\">no angles</text>\n";
  }
  else
  {
    s.precision(2);
    s << std::fixed;
    s << "<g class=\"extremes\" font-size=\"11\" fill=\"#c0392b\">\n"
      << "<path class=\"min\" d=\"M" << x_of(st.min) << "," << svg_margin_top - 4 << " V" << y0
      << "\" stroke=\"#c0392b\" stroke-dasharray=\"4,3\"/>\n"
      << "<text class=\"min\" x=\"" << x_of(st.min) + 3 << "\" y=\"" << svg_margin_top - 6
      << "\" text-anchor=\"start\">min " << st.min << "&#176;</text>\n"
      << "<path class=\"max\" d=\"M" << x_of(st.max) << "," << svg_margin_top - 4 << " V" << y0
      << "\" stroke=\"#c0392b\" stroke-dasharray=\"4,3\"/>\n"
      << "<text class=\"max\" x=\"" << x_of(st.max) - 3 << "\" y=\"" << svg_margin_top - 6
      << "\" text-anchor=\"end\">max " << st.max << "&#176;</text>\n"
      << "</g>\n";
    s.unsetf(std::ios_base::floatfield);
    s.precision(8);
  }
  s << "</g>\n";
}

} // namespace internal
/// \endcond

/// \ingroup PkgBCCMesh3Ref
/// \brief writes the angle histograms of `panels` side by side, under `title`, to `os` as a standalone SVG image
/// (in the style of the dihedral-angle histograms of Wang and Yu, Fig. 14 and 18-26).
///
/// Each panel plots `statistics.histogram` (one-degree bins, see `Angle_statistics`): the x axis runs from 0 to
/// 180 degrees with a tick every 30 degrees, the y axis gives each bin's share of all the angles of the panel in
/// percent, so that meshes with different numbers of elements compare; every panel has its own y scale. The
/// panel's label and its number of angles (and of elements, `statistics.count`) are printed above it, and the
/// smallest and largest angle (`statistics.min`, `statistics.max`) are marked with a dashed vertical line and
/// their value in degrees. A panel without angles is drawn as empty axes reading "no angles" (for a mesher that
/// failed, say so in its label).
///
/// The output is plain hand-written SVG 1.1, one element per line: every panel is a `<g class="panel">`
/// holding one `<g class="bars">` with a `<rect>` per non-empty bin, whose `<title>` (a tooltip) holds the exact
/// count as `k-(k+1) deg: n`; the extremes are `<text class="min">` and `<text class="max">`. Labels are
/// XML-escaped; numbers are written in the classic locale.
///
/// \returns whether `os` is still good after writing.
inline bool write_angle_histogram_svg(std::ostream& os, const std::string& title,
                                      const std::vector<Angle_histogram_panel>& panels)
{
  const std::size_t n = (std::max)(std::size_t(1), panels.size());
  const double width = double(n) * internal::svg_panel_width;
  const double height = internal::svg_title_height + internal::svg_panel_height;
  std::ostringstream s; // composed apart so that the caller's stream formatting and locale play no part
  s.imbue(std::locale::classic());
  s.precision(8);
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\">\n"
    << "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" << width << "\" height=\"" << height
    << "\" fill=\"#fff\"/>\n"
    << "<text class=\"title\" x=\"" << width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"16\" "
    << "font-weight=\"bold\">" << internal::svg_escape(title) << "</text>\n";
  for(std::size_t i = 0; i < panels.size(); ++i)
    internal::svg_write_panel(s, panels[i], i);
  s << "</svg>\n";
  os << s.str();
  return bool(os);
}

} // namespace IO
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_IO_WRITE_ANGLE_HISTOGRAM_SVG_H
