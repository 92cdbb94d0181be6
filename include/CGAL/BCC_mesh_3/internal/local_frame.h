// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
// SPDX-License-Identifier: LGPL-3.0-or-later
// Author(s)     : BCC_mesh_3 developers

#ifndef CGAL_BCC_MESH_3_INTERNAL_LOCAL_FRAME_H
#define CGAL_BCC_MESH_3_INTERNAL_LOCAL_FRAME_H

// The mesher runs on the input translated near the origin, by a translation that is exact on every input
// coordinate: the input the predicates see is the user's, translated. Far from the origin (a part placed at
// 1e6) the lattice, the cut points and the smoothing then round at the size of the part, not at that of its
// position, and an input translated exactly gives the same mesh translated (doc/BCC_mesh_3/decisions.md,
// "The local frame").

#include <CGAL/BCC_mesh_3/Tetrahedron_soup.h>
#include <CGAL/BCC_mesh_3/internal/coord3_operations.h>
#include <CGAL/BCC_mesh_3/named_parameters.h>

#include <CGAL/Kernel_traits.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace BCC_mesh_3 {
namespace internal {

// a - b has no rounding error (Knuth's two-sum of a and -b, exact with round-to-nearest).
inline bool is_exact_difference(const double a, const double b)
{
  const double s = a - b;
  const double b_virtual = s - a;
  return (a - (s - b_virtual)) + (-b - b_virtual) == 0;
}

class Local_frame
{
public:
  // The origin, per axis: the centre of the box of `points` rounded to a multiple of the power of two at
  // least as large as the box's longest side, so 0 for any box that reaches across the origin, and
  // translating by an exact multiple of that power moves the origin by it. An axis on which some coordinate
  // would round keeps 0. `to_point` maps an element of `points` to a CGAL point.
  template <class Range, class ToPoint>
  Local_frame(const Range& points, const ToPoint& to_point)
  {
    Coord3 lo, hi;
    lo.fill(std::numeric_limits<double>::infinity());
    hi.fill(-std::numeric_limits<double>::infinity());
    for(const auto& p : points)
    {
      const Coord3 c = to_coord3(to_point(p));
      for(int k = 0; k < 3; ++k)
      {
        lo[k] = (std::min)(lo[k], c[k]);
        hi[k] = (std::max)(hi[k], c[k]);
      }
    }
    const double side = (std::max)({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    if(!(side > 0) || !std::isfinite(side))
      return; // no extent: the mesher rejects it in its own words
    const double grid = std::exp2(std::ceil(std::log2(side)));
    bool exact[3];
    for(int k = 0; k < 3; ++k)
    {
      m_origin[k] = grid * std::nearbyint((lo[k] / 2 + hi[k] / 2) / grid);
      exact[k] = true;
    }
    for(const auto& p : points)
    {
      const Coord3 c = to_coord3(to_point(p));
      for(int k = 0; k < 3; ++k)
        exact[k] = exact[k] && is_exact_difference(c[k], m_origin[k]);
    }
    for(int k = 0; k < 3; ++k)
      if(!exact[k])
        m_origin[k] = 0;
  }

  bool moves() const { return m_origin != Coord3{0, 0, 0}; }

  template <class Point_3>
  Point_3 to_local(const Point_3& p) const
  {
    return p - vector<Point_3>();
  }

  template <class Point_3>
  void to_input(Tetrahedron_soup<Point_3>& soup) const
  {
    if(!moves())
      return;
    const auto v = vector<Point_3>();
    for(Point_3& p : soup.points)
      p = p + v;
  }

  // The user's field, asked in input coordinates.
  Sizing_field to_local(const Sizing_field& field) const
  {
    if(!field || !moves())
      return field;
    const Epick::Vector_3 v = vector<Epick::Point_3>();
    return [field, v](const Epick::Point_3& p) { return field(p + v); };
  }

private:
  template <class Point_3>
  typename Kernel_traits<Point_3>::Kernel::Vector_3 vector() const
  {
    return {m_origin[0], m_origin[1], m_origin[2]};
  }

  Coord3 m_origin{0, 0, 0};
};

} // namespace internal
} // namespace BCC_mesh_3
} // namespace CGAL

#endif // CGAL_BCC_MESH_3_INTERNAL_LOCAL_FRAME_H
