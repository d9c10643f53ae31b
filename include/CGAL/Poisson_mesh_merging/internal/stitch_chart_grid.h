// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// A bucket grid over the target region's chart triangles, shared by the two seam strategies of
// stitch.h (stitch_embed.h locates the loop points with it, stitch_remesh.h the loop segments).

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

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_CHART_GRID_H
