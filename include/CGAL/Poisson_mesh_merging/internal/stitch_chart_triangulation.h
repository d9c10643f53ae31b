// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// The working copy of the target used by `stitch_into_target()`: an index-based triangle list
// with a directed-edge map, every vertex carrying its chart point (only meaningful for vertices
// of the target region) and its 3D point. It supports the two refinements needed to embed a
// polyline exactly (split a face at an interior point, split an edge at a point on it) and the
// straight walk of a chart segment between two of its vertices, with snapping of vertices that
// lie within a tolerance of the segment. Written by hand: CGAL's triangulations would re-triangulate
// (Delaunay/constrained) instead of only refining the given triangulation, and PMP's corefinement
// works in 3D, while the cut has to be straight in the chart.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_CHART_TRIANGULATION_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_CHART_TRIANGULATION_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/internal/geometry.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// The loop, as embedded in the chart triangulation (after snapping to target vertices within
/// the tolerance), touches or crosses itself. A type of its own so that the embedding can retry
/// without snapping on exactly this failure; without snapping it is the loop's own defect.
struct Loop_not_simple : Invalid_input
{
  Loop_not_simple(const std::string& what, std::size_t index)
    : Invalid_input(Error_code::DEGENERATE_INPUT, what, index)
  {}
};

struct Stitch_vertex
{
  CGAL::Exact_predicates_inexact_constructions_kernel::Point_2 uv; // chart point
  std::array<double, 3> p;        // 3D point
  double radius = 0;              // local chart edge length: the snapping radius is snap_tolerance * radius
  long target_index = -1;         // index of the target vertex, -1 for a new vertex
  bool has_chart = false;         // the vertex belongs to a face of the target region
  bool reserved = false;          // a loop point: no other segment may pass through it
  bool on_chain = false;          // already a vertex of the embedded polyline
};

struct Stitch_triangle
{
  std::array<int, 3> v;
  bool alive = true;
  bool in_region = false;
  int origin = -1;                // index of the target face it comes from
};

class Stitch_chart_triangulation
{
public:
  using EPICK = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_2 = EPICK::Point_2;

  std::vector<Stitch_vertex> vs;
  std::vector<Stitch_triangle> ts;
  std::vector<int> vertex_triangle;          // one alive triangle incident to each vertex (-1: none)
  // per split target face: the triangles made from it (an unsplit target face `f` is triangle `f`)
  std::unordered_map<int, std::vector<int> > children;
  std::unordered_map<std::uint64_t, int> edge_triangle; // directed edge a->b -> triangle holding it
  std::unordered_set<std::uint64_t> chain_edges;         // undirected edges of the polyline
  std::unordered_set<std::uint64_t> target_edges;        // undirected (pieces of) edges of the target

  double snap_tolerance = 0;

  /// A flip (or a point move of the remeshed strip) must lower the largest angle cosine of its
  /// triangles by more than this: far above the rounding of a cosine (within [-1, 1]), far below
  /// any gain worth a change, so that the improvements never cycle.
  static constexpr double min_cosine_gain = 1e-12;
  /// The cap of one run of `improve_by_flips()`: each flip raises a smallest angle, so the run
  /// ends by itself; 100 flips per triangle is far more than seen and only guards a bug.
  std::size_t flip_budget() const { return 100 * ts.size() + 1000; }
  /// The cap of the walk along one loop segment: it meets each triangle, edge and vertex at most
  /// once, so more steps than 8 per triangle mean a walk in circles (a chart that is not one-to-one).
  std::size_t trace_step_budget() const { return 8 * ts.size() + 1000; }
  double segment_length = std::numeric_limits<double>::infinity(); // chart length of the traced loop segment
  std::size_t number_of_split_edges = 0, number_of_split_faces = 0;
  std::size_t number_of_vertices_passed_through = 0, number_of_tolerance_snaps = 0;

  static std::uint64_t key(int a, int b)
  {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  }
  static std::uint64_t ukey(int a, int b) { return a < b ? key(a, b) : key(b, a); }

  int add_vertex(const Stitch_vertex& v)
  {
    vs.push_back(v);
    vertex_triangle.push_back(-1);
    return static_cast<int>(vs.size()) - 1;
  }

  /// the alive triangles made from target face `f`
  template <typename F>
  void for_each_piece(int f, F fn) const
  {
    if(ts[f].alive) { fn(f); return; }
    auto it = children.find(f);
    if(it == children.end()) return;
    for(int t : it->second)
      if(ts[t].alive) fn(t);
  }

  /// returns -1 if the directed edge is already used (non-manifold input)
  int add_triangle(int a, int b, int c, bool in_region, int origin)
  {
    if(edge_triangle.count(key(a, b)) || edge_triangle.count(key(b, c)) || edge_triangle.count(key(c, a)))
      return -1;
    Stitch_triangle t;
    t.v = {a, b, c};
    t.in_region = in_region;
    t.origin = origin;
    ts.push_back(t);
    const int id = static_cast<int>(ts.size()) - 1;
    edge_triangle[key(a, b)] = id;
    edge_triangle[key(b, c)] = id;
    edge_triangle[key(c, a)] = id;
    for(int x : {a, b, c}) vertex_triangle[x] = id;
    if(origin >= 0 && id != origin) children[origin].push_back(id);
    return id;
  }

  void kill(int t)
  {
    Stitch_triangle& tr = ts[t];
    tr.alive = false;
    for(int i = 0; i < 3; ++i) edge_triangle.erase(key(tr.v[i], tr.v[(i + 1) % 3]));
  }

  int triangle_of(int a, int b) const
  {
    auto it = edge_triangle.find(key(a, b));
    return it == edge_triangle.end() ? -1 : it->second;
  }

  /// the vertex of triangle `t` after `a`
  int next_in(int t, int a) const
  {
    const auto& v = ts[t].v;
    for(int i = 0; i < 3; ++i)
      if(v[i] == a) return v[(i + 1) % 3];
    CGAL_assertion(false);
    return -1;
  }
  int third(int t, int a, int b) const
  {
    for(int x : ts[t].v)
      if(x != a && x != b) return x;
    return -1;
  }

  /// splits triangle `t` at the new vertex `p` (1 -> 3)
  void split_face(int t, int p)
  {
    const std::array<int, 3> v = ts[t].v;
    const bool r = ts[t].in_region;
    const int o = ts[t].origin;
    kill(t);
    add_triangle(v[0], v[1], p, r, o);
    add_triangle(v[1], v[2], p, r, o);
    add_triangle(v[2], v[0], p, r, o);
    ++number_of_split_faces;
  }

  /// splits the edge `ab` at the new vertex `p`, and the one or two triangles around it
  void split_edge(int a, int b, int p)
  {
    if(target_edges.erase(ukey(a, b))) {
      target_edges.insert(ukey(a, p));
      target_edges.insert(ukey(p, b));
    }
    for(int pass = 0; pass < 2; ++pass) {
      const int x = pass == 0 ? a : b, y = pass == 0 ? b : a;
      const int t = triangle_of(x, y);
      if(t < 0) continue;
      const int c = third(t, x, y);
      const bool r = ts[t].in_region;
      const int o = ts[t].origin;
      kill(t);
      add_triangle(x, p, c, r, o);
      add_triangle(p, y, c, r, o);
    }
    ++number_of_split_edges;
  }

  /// Improves the triangles made by the refinement: flips the new edges between two triangles of
  /// the same origin (the pieces of one target face, or two triangles of a remeshed strip, whose
  /// origin is -1), not pieces of target edges nor on the polyline, when that increases the
  /// smallest 3D angle of the two triangles (Lawson's flip algorithm with the max-min angle
  /// criterion). The pieces of a target face lie in its plane, so there the geometry is
  /// unchanged; in a strip the flip changes which chord joins the four points (all on the
  /// target). A flip is only done when the quadrilateral is strictly convex in the chart (exact
  /// predicates), so the chart triangulation stays valid. Returns the number of flips.
  std::size_t improve_by_flips(std::size_t max_flips)
  {
    std::vector<std::uint64_t> queue;
    std::unordered_set<std::uint64_t> queued;
    for(const auto& e : edge_triangle) {
      const int a = static_cast<int>(e.first >> 32), b = static_cast<int>(e.first & 0xffffffffu);
      if(a < b && !target_edges.count(ukey(a, b)) && !chain_edges.count(ukey(a, b)) && queued.insert(ukey(a, b)).second)
        queue.push_back(ukey(a, b));
    }
    std::size_t flips = 0;
    while(!queue.empty() && flips < max_flips) {
      const std::uint64_t k = queue.back();
      queue.pop_back();
      queued.erase(k);
      const int a = static_cast<int>(k >> 32), b = static_cast<int>(k & 0xffffffffu);
      if(target_edges.count(k) || chain_edges.count(k)) continue;
      const int t1 = triangle_of(a, b), t2 = triangle_of(b, a);
      if(t1 < 0 || t2 < 0 || ts[t1].origin != ts[t2].origin) continue;
      const int c = third(t1, a, b), d = third(t2, a, b);
      if(edge_triangle.count(key(c, d)) || edge_triangle.count(key(d, c))) continue;
      // (a kept face outside Ω1 split at a point of its edge on the border of Ω1 has a corner
      // without chart point: its pieces are left as they are)
      if(!vs[a].has_chart || !vs[b].has_chart || !vs[c].has_chart || !vs[d].has_chart) continue;
      if(orient(vs[a].uv, vs[d].uv, vs[c].uv) <= 0 || orient(vs[b].uv, vs[c].uv, vs[d].uv) <= 0) continue;
      const double before = (std::max)(largest_angle_cosine(vs[a].p, vs[b].p, vs[c].p), largest_angle_cosine(vs[b].p, vs[a].p, vs[d].p));
      const double after = (std::max)(largest_angle_cosine(vs[a].p, vs[d].p, vs[c].p), largest_angle_cosine(vs[b].p, vs[c].p, vs[d].p));
      if(!(after < before - min_cosine_gain)) continue;
      const bool r = ts[t1].in_region;
      const int o = ts[t1].origin;
      kill(t1);
      kill(t2);
      add_triangle(a, d, c, r, o);
      add_triangle(b, c, d, r, o);
      ++flips;
      for(auto e : {ukey(a, c), ukey(c, b), ukey(b, d), ukey(d, a)})
        if(!target_edges.count(e) && !chain_edges.count(e) && queued.insert(e).second) queue.push_back(e);
    }
    return flips;
  }

  /// the alive triangles around `u` (through the directed-edge map, so also on a border)
  std::vector<int> star(int u) const
  {
    std::vector<int> out;
    const int t0 = vertex_triangle[u];
    if(t0 < 0 || !ts[t0].alive) return out;
    int t = t0;
    do { // counterclockwise: (u, v, w) -> the triangle holding u -> w
      out.push_back(t);
      const int w = next_in(t, next_in(t, u));
      t = triangle_of(u, w);
    } while(t >= 0 && t != t0 && out.size() < 100000);
    if(t == t0) return out;
    t = t0;
    while(true) { // clockwise from t0: (u, v, w) -> the triangle holding v -> u
      const int v = next_in(t, u);
      t = triangle_of(v, u);
      if(t < 0 || t == t0 || out.size() >= 100000) break;
      out.push_back(t);
    }
    return out;
  }

  static int orient(const Point_2& a, const Point_2& b, const Point_2& c)
  {
    return static_cast<int>(EPICK::Orientation_2()(a, b, c));
  }

  /// the side of vertex `x` of the directed line `u -> b`: exact orientation, except that a vertex
  /// strictly between them within its snapping radius of the line counts as on it (0), unless it
  /// is already a vertex of the loop (a loop point or a vertex of an earlier segment). The radius
  /// is `snap_tolerance` times the shorter of the local target edge length and the segment length,
  /// so that snapping moves the seam by a small fraction of the edges of both meshes.
  int side(int u, int b, int x, bool& snapped) const
  {
    snapped = false;
    if(x == b || x == u) return 0;
    const Point_2 &pu = vs[u].uv, &pb = vs[b].uv, &px = vs[x].uv;
    const int o = orient(pu, pb, px);
    // never snap onto the loop itself: that would make the seam touch itself
    const double radius = snap_tolerance * (std::min)(vs[x].radius, segment_length);
    if(o == 0 || !(radius > 0) || vs[x].reserved || vs[x].on_chain) return o;
    const double l2 = CGAL::squared_distance(pu, pb);
    const double t = segment_parameter(px, pu, pb);
    const double d = std::abs(orientation_determinant(pu, pb, px)) / std::sqrt(l2);
    if(t > 0 && t < 1 && d < radius) {
      snapped = true;
      return 0;
    }
    return o;
  }
  /// position of `x` along `u -> b` (for choosing among forward candidates)
  double along(int u, int b, int x) const
  {
    const Point_2 &pu = vs[u].uv, &pb = vs[b].uv, &px = vs[x].uv;
    return (px.x() - pu.x()) * (pb.x() - pu.x()) + (px.y() - pu.y()) * (pb.y() - pu.y());
  }

  /// a new vertex on edge `vw` at parameter `l` from `v`
  Stitch_vertex interpolate(int v, int w, double l) const
  {
    Stitch_vertex x;
    const Stitch_vertex &a = vs[v], &b = vs[w];
    x.uv = Point_2(a.uv.x() + l * (b.uv.x() - a.uv.x()), a.uv.y() + l * (b.uv.y() - a.uv.y()));
    for(int i = 0; i < 3; ++i) x.p[i] = a.p[i] + l * (b.p[i] - a.p[i]);
    x.radius = std::sqrt(CGAL::squared_distance(a.uv, b.uv));
    x.has_chart = true;
    return x;
  }

  void add_chain_edge(int a, int b, std::vector<std::pair<int, int> >& chain)
  {
    chain_edges.insert(ukey(a, b));
    chain.emplace_back(a, b);
  }

  [[noreturn]] static void fail(Error_code c, const std::string& what, std::size_t i)
  {
    throw Invalid_input(c, what, i);
  }
  [[noreturn]] static void fail_not_simple(const std::string& what, std::size_t i)
  {
    throw Loop_not_simple(what, i);
  }

  /// Embeds the chart segment from vertex `a` to vertex `b` (both already in the triangulation)
  /// as a chain of edges, splitting the edges it crosses; appends the directed chain edges to
  /// `chain`. `segment` is the loop position for the error messages.
  void trace(int a, int b, std::size_t segment, std::vector<std::pair<int, int> >& chain)
  {
    const std::string where = "segment " + std::to_string(segment) + " of the loop in the target chart";
    segment_length = std::sqrt(CGAL::squared_distance(vs[a].uv, vs[b].uv));
    int u = a; // start of the current sub-segment (a vertex on the polyline)
    const std::size_t max_steps = trace_step_budget();
    std::size_t steps = 0;
    auto step_to_vertex = [&](int from, int x) {
      if(x != b && (vs[x].on_chain || vs[x].reserved))
        fail_not_simple(where + " touches the loop elsewhere (at a loop point or "
             "an earlier segment, possibly after snapping): the loop must be simple in the chart; "
             "use a smaller snap_tolerance or a simpler loop", segment);
      if(chain_edges.count(ukey(from, x)))
        fail_not_simple(where + " runs along an earlier segment", segment);
      add_chain_edge(from, x, chain);
      vs[x].on_chain = true;
    };
    while(u != b) {
      if(++steps > max_steps)
        fail(Error_code::PARAMETERIZATION_FAILED, "the walk along " + where +
             " does not terminate: the target chart is not one-to-one", segment);
      // 1. at vertex u: a forward neighbour on (or snapped to) the segment, else the wedge.
      int best = -1, wedge = -1;
      bool best_snapped = false;
      double best_along = std::numeric_limits<double>::infinity();
      for(int t : star(u)) {
        if(!ts[t].in_region) continue;
        const int v = next_in(t, u), w = next_in(t, v);
        bool sv_snap = false, sw_snap = false;
        const int sv = side(u, b, v, sv_snap), sw = side(u, b, w, sw_snap);
        if(sv == 0 && along(u, b, v) > 0) {
          const double al = v == b ? -1. : along(u, b, v);
          if(al < best_along) { best_along = al; best = v; best_snapped = sv_snap; }
        }
        if(sv == -1 && sw == 1) wedge = t;
      }
      if(best >= 0) {
        if(best != b) {
          ++number_of_vertices_passed_through;
          if(best_snapped) ++number_of_tolerance_snaps;
        }
        step_to_vertex(u, best);
        u = best;
        continue;
      }
      if(wedge < 0)
        fail(Error_code::OUTSIDE_TARGET_REGION, where + " leaves the target region Ω1 at a vertex: "
             "enlarge Ω1 or move the loop inside it", segment);
      // 2. crossing edges: current triangle (p, v, w) with side(v) = -1, side(w) = +1.
      int p = u, v = next_in(wedge, u), w = next_in(wedge, v);
      while(true) {
        if(++steps > max_steps)
          fail(Error_code::PARAMETERIZATION_FAILED, "the walk along " + where +
               " does not terminate: the target chart is not one-to-one", segment);
        if(chain_edges.count(ukey(v, w)))
          fail_not_simple(where + " crosses another segment: the loop must be "
               "simple in the target chart", segment);
        const int far = triangle_of(w, v);
        if(far < 0 || !ts[far].in_region)
          fail(Error_code::OUTSIDE_TARGET_REGION, where + " crosses the border of the target "
               "region Ω1: enlarge Ω1 or move the loop inside it", segment);
        const int r = third(far, w, v);
        const double ov = orientation_determinant(vs[u].uv, vs[b].uv, vs[v].uv),
                     ow = orientation_determinant(vs[u].uv, vs[b].uv, vs[w].uv);
        double l = ov / (ov - ow);
        if(!(l > 0)) l = 0;
        if(!(l < 1)) l = 1;
        const int x = add_vertex(interpolate(v, w, l));
        split_edge(v, w, x);
        add_chain_edge(p, x, chain);
        vs[x].on_chain = true;
        bool snapped = false;
        const int sr = side(u, b, r, snapped);
        if(sr == 0) {
          if(r != b) {
            ++number_of_vertices_passed_through;
            if(snapped) ++number_of_tolerance_snaps;
          }
          step_to_vertex(x, r);
          u = r;
          break;
        }
        p = x;
        if(sr == 1) w = r; // exit through (v, r)
        else v = r;        // exit through (r, w)
      }
    }
  }
};

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_CHART_TRIANGULATION_H
