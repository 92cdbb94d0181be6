// Copyright (c) 2026 BCC_mesh_3 developers.
// This file is part of BCC_mesh_3, a CGAL-style package.
//
// $URL$
// $Id$
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Author(s)     : BCC_mesh_3 developers

// The named parameters of BCC_mesh_3, one line per option. Deliberately no include guard:
// <CGAL/BCC_mesh_3/named_parameters.h> includes this list several times, each time with another
// definition of the macro (tag enums, members of the option chain, free functions, re-exports into
// CGAL::parameters), exactly as CGAL does with <CGAL/STL_Extension/internal/parameters_interface.h>.
//
//   CGAL_BCC_MESH_3_add_named_parameter(tag type, tag value, function name, value type)
//
// Unlike CGAL's three-argument lines, ours carry the value type: the options are stored with that
// type whatever the caller passes (`lambda(1)` stores the double 1.0, `statistics(nullptr)` a
// `Statistics*`), so that the mesher's `choose_parameter(..., default)` always sees one type.
// The value type is passed by value (a scalar, or `Sizing_field`) and must be spelt without commas.
// The defaults are applied by the mesher; they are listed here for reference and documented in
// named_parameters.h.

//                                  tag type            tag value        function         value type                        default
CGAL_BCC_MESH_3_add_named_parameter(lambda_t,           lambda,          lambda,          double)                           // 0.2
CGAL_BCC_MESH_3_add_named_parameter(max_depth_t,        max_depth,       max_depth,       int)                              // 6
CGAL_BCC_MESH_3_add_named_parameter(min_depth_t,        min_depth,       min_depth,       int)                              // 2
CGAL_BCC_MESH_3_add_named_parameter(flatness_t,         flatness,        flatness,        double)                           // 0.1
CGAL_BCC_MESH_3_add_named_parameter(uniform_surface_t,  uniform_surface, uniform_surface, bool)                             // false
CGAL_BCC_MESH_3_add_named_parameter(face_size_rule_t,   face_size_rule,  face_size_rule,  ::CGAL::BCC_mesh_3::Face_size_rule) // NONE
CGAL_BCC_MESH_3_add_named_parameter(sizing_field_t,     sizing_field,    sizing_field,    ::CGAL::BCC_mesh_3::Sizing_field) // none
CGAL_BCC_MESH_3_add_named_parameter(grading_t,          grading,         grading,         bool)                             // true
CGAL_BCC_MESH_3_add_named_parameter(angle_bound_t,      angle_bound,     angle_bound,     double)                           // 5.72 graded, 10 uniform
CGAL_BCC_MESH_3_add_named_parameter(domain_t,           domain,          domain,          ::CGAL::BCC_mesh_3::Domain)       // INSIDE
CGAL_BCC_MESH_3_add_named_parameter(smoothing_t,        smoothing,       smoothing,       bool)                             // true
CGAL_BCC_MESH_3_add_named_parameter(smoothing_iterations_t, smoothing_iterations, smoothing_iterations, int)               // 3
CGAL_BCC_MESH_3_add_named_parameter(threads_t,          threads,         threads,         int)                              // 1
CGAL_BCC_MESH_3_add_named_parameter(statistics_t,       statistics,      statistics,      ::CGAL::BCC_mesh_3::Statistics*)  // nullptr
CGAL_BCC_MESH_3_add_named_parameter(inside_test_t,      inside_test,     inside_test,     ::CGAL::BCC_mesh_3::Inside_test)  // AUTOMATIC
