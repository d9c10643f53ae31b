// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The geometric bounds that every point given to the package must meet, checked where user data
// enters (mesh files, regions, corresponding points): finite coordinates of a magnitude at which
// the package's products of coordinates cannot overflow, and an extent that is neither zero nor
// lost in round-off. The bounds are documented in the manual (section "Valid input").

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_INPUT_CHECKS_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_INPUT_CHECKS_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/internal/geometry.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// The largest accepted absolute value of a coordinate: products of up to four coordinates
/// (squared areas, the entries of the normal equations) stay below 1e200, far from overflow.
constexpr double max_abs_coordinate = 1e50;
/// The smallest accepted extent (bounding-box diagonal) of a point set: its fourth power stays far
/// above the smallest normal double.
constexpr double min_extent = 1e-50;
/// The smallest accepted ratio of the extent of a point set to its largest absolute coordinate: a
/// shape smaller than that, far from the origin, keeps fewer than about 7 significant digits.
constexpr double min_relative_extent = 1e-9;

/// The accepted range of the ratio between the extent of the corresponding points and that of the
/// band (a similarity's scale): beyond it the band would be pasted a million times smaller or larger
constexpr double min_correspondence_scale = 1e-6;
constexpr double max_correspondence_scale = 1e6;

inline std::string number_to_string(double x)
{
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

/// returns an empty string if `x` is a finite coordinate within `max_abs_coordinate`, otherwise
/// what is wrong with it
inline std::string coordinate_defect(double x)
{
  if(std::isnan(x)) return "is not a number (NaN)";
  if(!std::isfinite(x)) return "is infinite";
  if(std::abs(x) > max_abs_coordinate)
    return "is " + number_to_string(x) + ", beyond the accepted magnitude " +
           number_to_string(max_abs_coordinate) + " (rescale the mesh)";
  return std::string();
}

/// Accumulates the bounding box of points and checks their extent against the bounds above.
class Extent_check
{
public:
  /// adds a point whose coordinates already passed `coordinate_defect()`
  void add(double x, double y, double z)
  {
    const double p[3] = {x, y, z};
    for(int i = 0; i < 3; ++i) {
      m_lo[i] = (std::min)(m_lo[i], p[i]);
      m_hi[i] = (std::max)(m_hi[i], p[i]);
    }
    ++m_count;
  }

  template <typename Point>
  void add_point(const Point& p)
  {
    const Vec3 c = to_vec3(p);
    add(c[0], c[1], c[2]);
  }

  double diagonal() const
  {
    if(m_count == 0) return 0.;
    double d = 0.;
    for(int i = 0; i < 3; ++i) d += (m_hi[i] - m_lo[i]) * (m_hi[i] - m_lo[i]);
    return std::sqrt(d);
  }

  double largest_abs_coordinate() const
  {
    double m = 0.;
    for(int i = 0; i < 3; ++i) m = (std::max)(m, (std::max)(std::abs(m_lo[i]), std::abs(m_hi[i])));
    return m;
  }

  /// returns an empty string if the extent is acceptable, otherwise what is wrong, about the points
  /// named by `what` (e.g. "the vertices of mesh 'a.off'")
  std::string defect(const std::string& what) const
  {
    const double d = diagonal();
    if(m_count == 0) return what + " are missing";
    if(d == 0.) return "all " + what + " coincide";
    if(d < min_extent)
      return "the bounding box of " + what + " has diagonal " + number_to_string(d) +
             ", below the accepted " + number_to_string(min_extent) + " (rescale the mesh)";
    const double m = largest_abs_coordinate();
    if(d < min_relative_extent * m)
      return "the bounding box of " + what + " has diagonal " + number_to_string(d) +
             " but lies " + number_to_string(m) +
             " from the origin: its coordinates keep too few significant digits (translate it "
             "near the origin)";
    return std::string();
  }

private:
  std::array<double, 3> m_lo = {{HUGE_VAL, HUGE_VAL, HUGE_VAL}};
  std::array<double, 3> m_hi = {{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  std::size_t m_count = 0;
};

/// Checks the points of `vertices` (a vertex range; `vpm` their point map): each coordinate
/// finite and within `max_abs_coordinate`, and their extent acceptable.
/// \throws Invalid_input with `code` and the vertex's index (`vertex_index(v)`) for a bad
///         coordinate, or `Error_code::DEGENERATE_INPUT` for a bad extent; `what` names the
///         points in the message (e.g. "the vertices of the region of interest").
template <typename VertexRange, typename VertexPointMap, typename VertexIndex>
void check_vertex_points(const VertexRange& vertices, const VertexPointMap& vpm,
                         const VertexIndex& vertex_index, const std::string& what,
                         Error_code code = Error_code::DEGENERATE_INPUT)
{
  Extent_check extent;
  for(const auto& v : vertices) {
    const Vec3 c = to_vec3(get(vpm, v));
    for(int i = 0; i < 3; ++i) {
      const std::string d = coordinate_defect(c[i]);
      if(!d.empty()) {
        const std::size_t id = static_cast<std::size_t>(vertex_index(v));
        throw Invalid_input(code, "vertex " + std::to_string(id) + " of " + what + ": its " +
                                    "xyz"[i] + " coordinate " + d,
                            id);
      }
    }
    extent.add(c[0], c[1], c[2]);
  }
  const std::string d = extent.defect(what);
  if(!d.empty()) throw Invalid_input(Error_code::DEGENERATE_INPUT, d);
}

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_INPUT_CHECKS_H
