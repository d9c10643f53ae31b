// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// A bucket grid over the target region's chart triangles, shared by the two seam strategies of
// stitch.h (stitch_embed.h locates the loop points with it, stitch_remesh.h the loop segments),
// and the lift of chart points back onto the target through it.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_CHART_GRID_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_CHART_GRID_H

#include <CGAL/Poisson_mesh_merging/internal/stitch_chart_triangulation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// A bucket grid over the chart triangles of the target region (the first `n` triangles of `ct`
/// whose flag `in_region` is set), for locating points and segments.
class Chart_face_grid
{
public:
  Chart_face_grid(const Stitch_chart_triangulation& ct, std::size_t n)
  {
    std::size_t n_region = 0;
    for(std::size_t f = 0; f < n; ++f)
      if(ct.ts[f].in_region) {
        ++n_region;
        for(int x : ct.ts[f].v) {
          xmin = (std::min)(xmin, ct.vs[x].uv.x()); xmax = (std::max)(xmax, ct.vs[x].uv.x());
          ymin = (std::min)(ymin, ct.vs[x].uv.y()); ymax = (std::max)(ymax, ct.vs[x].uv.y());
        }
      }
    G = (std::max)(1, static_cast<int>(std::sqrt(static_cast<double>(n_region))));
    cw = (xmax - xmin) / G;
    ch = (ymax - ymin) / G;
    cells.resize(static_cast<std::size_t>(G) * G);
    for(std::size_t f = 0; f < n; ++f)
      if(ct.ts[f].in_region) {
        std::array<double, 4> b = box(ct, f);
        for(int j = cell(b[1], ymin, ch); j <= cell(b[3], ymin, ch); ++j)
          for(int i = cell(b[0], xmin, cw); i <= cell(b[2], xmin, cw); ++i)
            cells[static_cast<std::size_t>(j) * G + i].push_back(static_cast<int>(f));
      }
  }

  /// the triangles whose cells meet the box (a triangle may be reported more than once)
  template <typename F>
  void for_each_in_box(double x0, double y0, double x1, double y1, F f) const
  {
    if(x1 < xmin || x0 > xmax || y1 < ymin || y0 > ymax) return;
    for(int j = cell(y0, ymin, ch); j <= cell(y1, ymin, ch); ++j)
      for(int i = cell(x0, xmin, cw); i <= cell(x1, xmin, cw); ++i)
        for(int t : cells[static_cast<std::size_t>(j) * G + i]) f(t);
  }

  static std::array<double, 4> box(const Stitch_chart_triangulation& ct, std::size_t f)
  {
    std::array<double, 4> b = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for(int x : ct.ts[f].v) {
      b[0] = (std::min)(b[0], ct.vs[x].uv.x()); b[2] = (std::max)(b[2], ct.vs[x].uv.x());
      b[1] = (std::min)(b[1], ct.vs[x].uv.y()); b[3] = (std::max)(b[3], ct.vs[x].uv.y());
    }
    return b;
  }

private:
  int cell(double v, double lo, double w) const
  {
    if(!(w > 0)) return 0;
    return (std::max)(0, (std::min)(G - 1, static_cast<int>(std::floor((v - lo) / w))));
  }

  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
  double cw = 0, ch = 0;
  int G = 1;
  std::vector<std::vector<int> > cells;
};

/// The piecewise-linear image on the target of the chart point `c`, through the triangles `t`
/// of `grid` with `faces[t]` set: the barycentric coordinates in the triangle that contains `c`
/// best (its smallest coordinate is the largest), clamped to it; false if no such triangle is near.
inline bool lift_chart_point(const Stitch_chart_triangulation& ct, const Chart_face_grid& grid,
                             const std::vector<char>& faces, const Stitch_chart_triangulation::Point_2& c,
                             std::array<double, 3>& p)
{
  int best = -1;
  double best_min = -std::numeric_limits<double>::infinity();
  std::array<double, 3> best_b = {0, 0, 0};
  grid.for_each_in_box(c.x(), c.y(), c.x(), c.y(), [&](int t) {
    if(!faces[t]) return;
    const auto& v = ct.ts[t].v;
    const std::array<double, 3> b = barycentric_coordinates(c, ct.vs[v[0]].uv, ct.vs[v[1]].uv, ct.vs[v[2]].uv);
    const double m = (std::min)({b[0], b[1], b[2]});
    if(m > best_min) { best_min = m; best = t; best_b = b; }
  });
  if(best < 0) return false;
  for(double& b : best_b) b = (std::max)(0., b);
  const double s = best_b[0] + best_b[1] + best_b[2];
  const auto& v = ct.ts[best].v;
  for(int k = 0; k < 3; ++k)
    p[k] = (best_b[0] * ct.vs[v[0]].p[k] + best_b[1] * ct.vs[v[1]].p[k] + best_b[2] * ct.vs[v[2]].p[k]) / s;
  return true;
}

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_CHART_GRID_H
