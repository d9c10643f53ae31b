// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// The target side of the seam for `Seam_triangulation::EMBEDDED` (stitch.h): the loop's chart
// polyline is embedded exactly in the chart triangulation of the target region (its points
// inserted, snapped to nearby vertices and edges, its segments traced through the triangulation),
// the new edges inside split target faces are flipped for better angles, and the faces on the
// region's side of the loop are removed. The other seam strategy, `remesh_seam_strip()`, is in
// stitch_remesh.h; both remove faces from the chart triangulation and mark the target vertices
// they remove in the same way.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_EMBED_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_EMBED_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_chart_grid.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_chart_triangulation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// What `Seam_embedder::run()` did, for `Stitch_result` (its `embedded` counts).
struct Embed_counts
{
  std::size_t loop_points_on_target_vertices = 0, loop_points_on_target_edges = 0, snapped_points = 0;
  std::size_t flips = 0, removed_faces = 0;
  double snap_tolerance_used = 0;
};

/// Embeds the loop `cpt` (chart points, counterclockwise, simple) exactly in `ct` (the unrefined
/// chart triangulation of the target, located through `grid`); see stitch_into_target(). On return
/// of `run()`, `loop_cv[i]` is the vertex of loop point `i`, `chains[i]` the directed edges of loop
/// segment `i`; the triangles of `ct` on the region's side are removed (dead), and
/// `removed_vertex[x]` (one entry per target vertex) is set for the target vertices they used.
template <typename UserIndex>
class Seam_embedder
{
  using CT = Stitch_chart_triangulation;
  using Point_2 = CT::Point_2;
  using Error = Error_code;

public:
  Seam_embedder(CT& ct, const Chart_face_grid& grid, const std::vector<std::array<double, 2> >& cpt,
                UserIndex user_index, std::vector<int>& loop_cv,
                std::vector<std::vector<std::pair<int, int> > >& chains)
    : ct(ct), grid(grid), cpt(cpt), n(cpt.size()), user_index(user_index), loop_cv(loop_cv), chains(chains) {}

  /// steps 1 to 4 with the snap tolerance `tol`
  Embed_counts run(const double tol, std::vector<char>& removed_vertex)
  {
    const CT ct0 = ct; // the unrefined copy, for a retry without snapping

    // Steps 1 and 2 embed the loop; if snapping makes it touch itself (a loop that comes within the
    // tolerance of itself), they are redone without snapping.
    counts.snap_tolerance_used = tol;
    try {
      embed(tol);
    } catch(const Loop_not_simple&) { // snapping made the loop touch itself: embed it exactly
      if(!(tol > 0)) throw;
      ct = ct0;
      counts = Embed_counts();
      for(auto& ch : chains) ch.clear();
      counts.snap_tolerance_used = 0;
      embed(0.);
    }

    // ---- 3. better triangles inside the split target faces (same surface) ----
    counts.flips = ct.improve_by_flips(ct.flip_budget());

    // ---- 4. remove the faces on the left of the chain ----
    remove_faces_left_of_loop(removed_vertex);
    return counts;
  }

private:
  /// where a loop point goes in the triangle that contains it
  struct Place
  {
    int at_vertex = -1, on_edge = -1; // on_edge j: edge v[j] v[j+1]
    double edge_param = 0;
    bool snapped = false;
  };

  void embed(const double tol_used)
  {
    ct.snap_tolerance = tol_used;
    // ---- 1. insert the loop points ----
    for(std::size_t i = 0; i < n; ++i) insert_loop_point(i, tol_used);

    // ---- 2. trace the segments ----
    ct.vs[loop_cv[0]].on_chain = true;
    for(std::size_t i = 0; i < n; ++i) ct.trace(loop_cv[i], loop_cv[(i + 1) % n], user_index(i), chains[i]);
  }

  void insert_loop_point(const std::size_t i, const double tol_used)
  {
    const Point_2 c(cpt[i][0], cpt[i][1]);
    // the loop's own local length: snapping moves the point by a fraction of it at most
    const double loop_len = (std::min)(std::hypot(cpt[(i + 1) % n][0] - c.x(), cpt[(i + 1) % n][1] - c.y()),
                                       std::hypot(cpt[(i + n - 1) % n][0] - c.x(), cpt[(i + n - 1) % n][1] - c.y()));
    std::array<int, 3> o = {0, 0, 0};
    const int found = locate(c, o);
    if(found < 0)
      throw Invalid_input(Error::OUTSIDE_TARGET_REGION, "loop chart point " + std::to_string(user_index(i)) +
                          " is outside the chart of the target region Ω1", user_index(i));
    const Place pl = place(ct.ts[found].v, o, c, loop_len, tol_used);
    const int cv = add_loop_point(found, pl, c);
    if(pl.snapped) ++counts.snapped_points;
    if(ct.vs[cv].reserved)
      throw Loop_not_simple("loop chart point " + std::to_string(user_index(i)) +
                            " coincides with an earlier loop point: the seam would be degenerate",
                            user_index(i));
    ct.vs[cv].reserved = true;
    loop_cv[i] = cv;
  }

  /// the first triangle of `ct` (closed) that contains `c`, with the orientations of `c` against
  /// its edges in `o`; -1 if none
  int locate(const Point_2& c, std::array<int, 3>& o) const
  {
    int found = -1;
    grid.for_each_in_box(c.x(), c.y(), c.x(), c.y(), [&](int fi) {
      ct.for_each_piece(fi, [&](int t) {
        if(found >= 0) return;
        const auto& v = ct.ts[t].v;
        std::array<int, 3> ot;
        bool inside = true;
        for(int j = 0; j < 3 && inside; ++j) {
          ot[j] = CT::orient(ct.vs[v[j]].uv, ct.vs[v[(j + 1) % 3]].uv, c);
          inside = ot[j] >= 0;
        }
        if(inside) { found = t; o = ot; }
      });
    });
    return found;
  }

  /// at a vertex of `v`, on an edge, or inside (exactly or by snapping)
  Place place(const std::array<int, 3>& v, const std::array<int, 3>& o, const Point_2& c,
              const double loop_len, const double tol_used) const
  {
    Place pl;
    for(int j = 0; j < 3; ++j)
      if(o[j] == 0 && o[(j + 2) % 3] == 0) pl.at_vertex = v[j];
    if(pl.at_vertex < 0) {
      double best = std::numeric_limits<double>::infinity();
      for(int j = 0; j < 3; ++j) {
        const double d = std::sqrt(CGAL::squared_distance(ct.vs[v[j]].uv, c));
        // a vertex that is already a loop point is not snapped to (the seam would be degenerate):
        // the point is then located exactly, close to it
        if(d < tol_used * (std::min)(ct.vs[v[j]].radius, loop_len) && d < best && !ct.vs[v[j]].reserved) { best = d; pl.at_vertex = v[j]; pl.snapped = true; }
      }
    }
    if(pl.at_vertex < 0) {
      for(int j = 0; j < 3; ++j)
        if(o[j] == 0) pl.on_edge = j;
      double best = std::numeric_limits<double>::infinity();
      for(int j = 0; j < 3; ++j) {
        const Point_2 &a = ct.vs[v[j]].uv, &b = ct.vs[v[(j + 1) % 3]].uv;
        const double l2 = CGAL::squared_distance(a, b);
        const double t = segment_parameter(c, a, b);
        if(pl.on_edge == j) { pl.edge_param = (std::max)(0., (std::min)(1., t)); break; }
        if(pl.on_edge >= 0) continue;
        const double d = std::abs(orientation_determinant(a, b, c)) / std::sqrt(l2);
        if(t > 0 && t < 1 && d < tol_used * (std::min)(std::sqrt(l2), loop_len) && d < best) {
          best = d; pl.on_edge = j; pl.edge_param = t; pl.snapped = true;
        }
      }
    }
    return pl;
  }

  /// the chart vertex of a loop point placed at `pl` in triangle `found`: an existing vertex, a
  /// split edge or a split triangle
  int add_loop_point(const int found, const Place& pl, const Point_2& c)
  {
    const std::array<int, 3> v = ct.ts[found].v;
    int cv;
    if(pl.at_vertex >= 0) {
      cv = pl.at_vertex;
      ++counts.loop_points_on_target_vertices;
    } else if(pl.on_edge >= 0) {
      const int a = v[pl.on_edge], b = v[(pl.on_edge + 1) % 3];
      Stitch_vertex x = ct.interpolate(a, b, pl.edge_param);
      if(!pl.snapped) x.uv = c; // exactly on the edge: keep the exact chart point
      cv = ct.add_vertex(x);
      ct.split_edge(a, b, cv);
      ++counts.loop_points_on_target_edges;
    } else {
      Stitch_vertex x;
      x.uv = c;
      x.has_chart = true;
      // barycentric coordinates in the (sub)triangle: the piecewise-linear image of c
      const std::array<double, 3> w = barycentric_coordinates(c, ct.vs[v[0]].uv, ct.vs[v[1]].uv, ct.vs[v[2]].uv);
      double lmin = std::numeric_limits<double>::infinity();
      for(int j = 0; j < 3; ++j) {
        x.p[j] = w[0] * ct.vs[v[0]].p[j] + w[1] * ct.vs[v[1]].p[j] + w[2] * ct.vs[v[2]].p[j];
        lmin = (std::min)(lmin, std::sqrt(CGAL::squared_distance(ct.vs[v[j]].uv, ct.vs[v[(j + 1) % 3]].uv)));
      }
      x.radius = lmin;
      cv = ct.add_vertex(x);
      ct.split_face(found, cv);
    }
    return cv;
  }

  /// step 4: a flood fill from the triangles on the left of the chains, bounded by them
  void remove_faces_left_of_loop(std::vector<char>& removed_vertex)
  {
    std::vector<char> removed(ct.ts.size(), 0);
    std::vector<int> stack;
    for(const auto& ch : chains)
      for(const auto& e : ch) {
        const int t = ct.triangle_of(e.first, e.second);
        if(t < 0 || !ct.ts[t].in_region)
          throw Invalid_input(Error::OUTSIDE_TARGET_REGION, "the loop runs along the border of the target "
                              "region Ω1 with Ω1 on its right: the part to remove is not inside Ω1");
        if(!removed[t]) { removed[t] = 1; stack.push_back(t); }
      }
    while(!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for(int j = 0; j < 3; ++j) {
        const int a = ct.ts[t].v[j], b = ct.ts[t].v[(j + 1) % 3];
        if(ct.chain_edges.count(CT::ukey(a, b))) continue;
        const int g = ct.triangle_of(b, a);
        if(g < 0 || removed[g]) continue;
        if(!ct.ts[g].in_region)
          throw Invalid_input(Error::OUTSIDE_TARGET_REGION, "the part of the target enclosed by the loop "
                              "is not inside the target region Ω1 (target face #" +
                              std::to_string(ct.ts[g].origin) + " would be removed): enlarge Ω1",
                              static_cast<std::size_t>(ct.ts[g].origin));
        removed[g] = 1;
        stack.push_back(g);
      }
    }
    for(const auto& ch : chains)
      for(const auto& e : ch) {
        const int t = ct.triangle_of(e.second, e.first);
        if(t >= 0 && removed[t])
          throw Internal_error("the embedded loop does not separate the target region Ω1 (both sides "
                               "of a seam edge would be removed)");
      }
    for(std::size_t t = 0; t < removed.size(); ++t) {
      if(!removed[t]) continue;
      for(int x : ct.ts[t].v)
        if(static_cast<std::size_t>(x) < removed_vertex.size()) removed_vertex[x] = 1;
      ct.kill(static_cast<int>(t));
      ++counts.removed_faces;
    }
  }

  CT& ct;
  const Chart_face_grid& grid;
  const std::vector<std::array<double, 2> >& cpt;
  const std::size_t n;
  UserIndex user_index;
  std::vector<int>& loop_cv;
  std::vector<std::vector<std::pair<int, int> > >& chains;
  Embed_counts counts;
};

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_EMBED_H
