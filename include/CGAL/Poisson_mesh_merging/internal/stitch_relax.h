// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The relaxations of the seam (stitch.h): the region's side, and the 3D angles of the remeshed
// strip on the target's side (`Strip_relaxer`, step 8 of stitch_remesh.h).
//
// The region's side. The deformation pins the loop at its target points
// and the region's faces next to it follow: where the target points of two loop vertices are
// closer together than their source edge (a wrinkled band pasted on a smooth target: the chart
// shortens the wrinkles), the region vertex between them lands almost on the loop segment and its
// face becomes a cap (170-179 degrees). Two local passes repair that, on the merged polygon soup,
// without moving the seam, the target side or the constrained (feature) vertices, and only where
// a region triangle at the seam has an angle below `angle_bound`:
// 1. tangential relaxation of the free region vertices of the faces at the seam: the vertex moves
//    in its tangent plane towards the mean, over its faces, of the apex that would make each face
//    similar to its source triangle on its current opposite edge (a full step, else halved up to
//    three times); a move is kept only if it increases the smallest angle of the vertex's faces,
//    does not increase their largest distortion `σ1/σ2` against their source triangles, and turns
//    none of their normals by more than 90 degrees (so it never fattens a triangle that was thin
//    in the source: that would be distortion, not repair);
// 2. edge flips between two region faces at the seam or around its free vertices, where the flip
//    increases the pair's smallest angle, creates no existing edge and keeps both new normals
//    within 60 degrees of the pair's mean normal (the vertices do not move, so the distortion
//    measured on the source triangles does not change).
// Written here because CGAL 5.5's `PMP::tangential_relaxation()` needs a built mesh (with an
// inexact kernel) and aims at the neighbours' centroid (its `allow_move_functor` can only veto a
// move), and its `remove_almost_degenerate_faces()` (experimental) also collapses needle edges,
// which would remove source vertices.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_RELAX_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_RELAX_H

#include <CGAL/Poisson_mesh_merging/internal/geometry.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_chart_grid.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_chart_triangulation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

struct Seam_relaxation_counts
{
  std::vector<std::size_t> moved_vertices; ///< the points moved (indices into `pos`)
  std::size_t flips = 0;
};

/// The two passes of `relax_region_seam()` on the merged polygon soup, see the file comment:
/// `find_free_vertices()`, then `relax_vertices()` and `flip_edges()`.
class Region_seam_relaxer
{
public:
  using V3 = std::array<double, 3>;
  using Triangle = std::array<std::size_t, 3>;

  Region_seam_relaxer(std::vector<V3>& pos, std::vector<Triangle>& polygons, const std::size_t first_region,
                      const std::vector<char>& seam, const std::vector<char>& fixed,
                      const std::vector<std::array<V3, 3> >& shape, const std::vector<char>& has_shape,
                      const double angle_bound)
    : pos(pos), polygons(polygons), first_region(first_region), seam(seam), fixed(fixed), shape(shape),
      has_shape(has_shape), angle_bound(angle_bound), movable(pos.size(), 0)
  {}

  /// the region faces at the seam without a fixed vertex, and their free vertices; false if
  /// there is no such face
  bool find_free_vertices()
  {
    bool any_ring_face = false;
    for(std::size_t f = first_region; f < polygons.size(); ++f) {
      const auto& t = polygons[f];
      if(fixed[t[0]] || fixed[t[1]] || fixed[t[2]] || !(seam[t[0]] || seam[t[1]] || seam[t[2]])) continue;
      any_ring_face = true;
      for(std::size_t x : t)
        if(!seam[x]) movable[x] = 1;
    }
    if(!any_ring_face) return false;
    for(std::size_t f = first_region; f < polygons.size(); ++f)
      for(std::size_t x : polygons[f])
        if(movable[x]) star[x].push_back(f);
    for(const auto& kv : star) free_vertices.push_back(kv.first);
    std::sort(free_vertices.begin(), free_vertices.end()); // a deterministic order
    return true;
  }

  /// 1. tangential relaxation of the free vertices, up to 10 passes; the moved ones into `counts`
  void relax_vertices(Seam_relaxation_counts& counts)
  {
    std::vector<char> moved(pos.size(), 0);
    for(int pass = 0; pass < 10; ++pass) {
      bool any = false;
      for(std::size_t x : free_vertices)
        if(relax_vertex(x)) { any = true; moved[x] = 1; }
      if(!any) break;
    }
    for(std::size_t x : free_vertices)
      if(moved[x]) counts.moved_vertices.push_back(x);
  }

  /// 2. flips between two region faces of the ring or around its free vertices, counted in `counts`
  void flip_edges(Seam_relaxation_counts& counts)
  {
    const std::vector<std::size_t> faces = flippable_faces();
    index_edges(faces);
    // each flip increases the pair's smallest angle; the cap only guards against cycling
    const std::size_t max_flips = 10 * faces.size();
    for(bool changed = true; changed && counts.flips < max_flips;) {
      changed = false;
      for(std::size_t f : faces) {
        for(int j = 0; j < 3; ++j) {
          if(!flip(f, j)) continue;
          ++counts.flips;
          changed = true;
          break; // polygons[f] changed: look at its new edges in the next sweep
        }
      }
    }
  }

private:
  // a move or flip counts only if it raises the smallest angle by more than this fraction: far
  // above the rounding of an angle, so that rounding never makes a pair of flips cycle
  static constexpr double min_relative_gain = 1e-9;

  V3 normal(const Triangle& f) const { return cross(sub(pos[f[1]], pos[f[0]]), sub(pos[f[2]], pos[f[0]])); }
  double angle(const Triangle& f) const { return smallest_angle(pos[f[0]], pos[f[1]], pos[f[2]]); }
  double distortion(std::size_t f) const // of a region face with a source shape
  {
    const auto& t = polygons[f];
    return conformal_distortion(shape[f - first_region], {pos[t[0]], pos[t[1]], pos[t[2]]});
  }

  // moves free vertex x in its tangent plane towards its goal (a full step, else halved up to
  // three times) if that increases its faces' smallest angle below `angle_bound`, does not
  // increase their largest distortion and folds none of them; true if it moved
  bool relax_vertex(std::size_t x)
  {
    const std::vector<std::size_t>& faces = star.at(x);
    V3 n = {0, 0, 0};
    double before = 4., worst_before = 0.;
    std::vector<V3> old_normals;
    for(std::size_t f : faces) {
      before = (std::min)(before, angle(polygons[f]));
      if(has_shape[f - first_region]) worst_before = (std::max)(worst_before, distortion(f));
      old_normals.push_back(normal(polygons[f]));
      for(int j = 0; j < 3; ++j) n[j] += old_normals.back()[j];
    }
    const double ln = std::sqrt(dot(n, n));
    if(!(before < angle_bound) || !(ln > 0.)) return false;
    for(int j = 0; j < 3; ++j) n[j] /= ln;
    const V3 d = tangential_move(x, faces, n);
    const V3 p = pos[x];
    bool kept = false;
    for(double step = 1.; step > 0.1 && !kept; step *= 0.5) {
      pos[x] = V3{p[0] + step * d[0], p[1] + step * d[1], p[2] + step * d[2]};
      double after = 4., worst_after = 0.;
      bool folds = false;
      for(std::size_t i = 0; i < faces.size(); ++i) {
        after = (std::min)(after, angle(polygons[faces[i]]));
        if(has_shape[faces[i] - first_region]) worst_after = (std::max)(worst_after, distortion(faces[i]));
        if(!(dot(normal(polygons[faces[i]]), old_normals[i]) > 0.)) folds = true;
      }
      kept = !folds && after > before * (1. + min_relative_gain) && worst_after <= worst_before;
    }
    if(!kept) pos[x] = p;
    return kept;
  }

  // the move of free vertex x (faces `faces`, unit normal `n`) to its goal, in its tangent plane:
  // the mean over its faces of the apex that makes each face similar to its source triangle on
  // its current opposite edge (the centroid of the neighbours if no face has a source triangle)
  V3 tangential_move(std::size_t x, const std::vector<std::size_t>& faces, const V3& n) const
  {
    V3 goal = {0, 0, 0}, centroid = {0, 0, 0};
    std::size_t n_goal = 0, n_centroid = 0;
    for(std::size_t f : faces) {
      const auto& t = polygons[f];
      const int i = t[0] == x ? 0 : t[1] == x ? 1 : 2;
      const V3 &y = pos[t[(i + 1) % 3]], &z = pos[t[(i + 2) % 3]];
      for(int j = 0; j < 3; ++j) centroid[j] += y[j] + z[j];
      n_centroid += 2;
      if(!has_shape[f - first_region]) continue;
      const auto& S = shape[f - first_region];
      const V3 e = sub(S[(i + 2) % 3], S[(i + 1) % 3]), h = sub(S[i], S[(i + 1) % 3]);
      const V3 ns = cross(e, cross(h, e)); // in the source plane, across e towards the apex
      const double le2 = dot(e, e), lns = std::sqrt(dot(ns, ns));
      if(!(le2 > 0.) || !(lns > 0.)) continue;
      const double alpha = dot(h, e) / le2, beta = dot(h, ns) / (lns * std::sqrt(le2)); // in units of |e|
      const V3 et = sub(z, y), across = cross(n, et);
      for(int j = 0; j < 3; ++j) goal[j] += y[j] + alpha * et[j] + beta * across[j];
      ++n_goal;
    }
    V3 d;
    for(int j = 0; j < 3; ++j) d[j] = (n_goal ? goal[j] / double(n_goal) : centroid[j] / double(n_centroid)) - pos[x][j];
    const double dn = dot(d, n);
    for(int j = 0; j < 3; ++j) d[j] -= dn * n[j];
    return d;
  }

  // the region faces without a fixed vertex at the seam or around a free vertex
  std::vector<std::size_t> flippable_faces()
  {
    flippable.assign(polygons.size(), 0);
    std::vector<std::size_t> faces;
    for(std::size_t f = first_region; f < polygons.size(); ++f) {
      const auto& t = polygons[f];
      if(fixed[t[0]] || fixed[t[1]] || fixed[t[2]]) continue;
      for(std::size_t x : t)
        if(seam[x] || movable[x]) flippable[f] = 1;
      if(flippable[f]) faces.push_back(f);
    }
    return faces;
  }

  static std::pair<std::size_t, std::size_t> key(std::size_t a, std::size_t b)
  {
    return std::make_pair((std::min)(a, b), (std::max)(a, b));
  }
  struct Pair_hash
  {
    std::size_t operator()(const std::pair<std::size_t, std::size_t>& e) const
    {
      return std::hash<std::uint64_t>()(static_cast<std::uint64_t>(e.first) * 0x9E3779B97F4A7C15ull ^ e.second);
    }
  };

  // the edges of the soup at the flippable faces' vertices (a flip's new edge joins two of them),
  // and the flippable face of each directed edge
  void index_edges(const std::vector<std::size_t>& faces)
  {
    std::vector<char> near(pos.size(), 0);
    for(std::size_t f : faces)
      for(std::size_t x : polygons[f]) near[x] = 1;
    for(std::size_t f = 0; f < polygons.size(); ++f) {
      const auto& t = polygons[f];
      if(!(near[t[0]] || near[t[1]] || near[t[2]])) continue;
      for(int j = 0; j < 3; ++j) {
        edges.insert(key(t[j], t[(j + 1) % 3]));
        if(flippable[f]) face_of[{t[j], t[(j + 1) % 3]}] = f;
      }
    }
  }

  // flips edge j of flippable face f with the flippable face across it if that increases the
  // pair's smallest angle below `angle_bound`, creates no existing edge and keeps both new normals
  // within 60 degrees of the pair's mean normal; true if flipped
  bool flip(std::size_t f, int j)
  {
    const std::size_t a = polygons[f][j], b = polygons[f][(j + 1) % 3], c = polygons[f][(j + 2) % 3];
    const auto it = face_of.find({b, a});
    if(it == face_of.end()) return false;
    const std::size_t g = it->second;
    std::size_t d = polygons[g][0];
    for(std::size_t y : polygons[g])
      if(y != a && y != b) d = y;
    const double old_angle = (std::min)(angle(polygons[f]), angle(polygons[g]));
    if(!(old_angle < angle_bound) || c == d || edges.count(key(c, d))) return false;
    const Triangle nf = {a, d, c}, ng = {b, c, d};
    if(!((std::min)(angle(nf), angle(ng)) > old_angle * (1. + min_relative_gain))) return false;
    V3 mean = normal(polygons[f]);
    const V3 ngl = normal(polygons[g]);
    for(int i = 0; i < 3; ++i) mean[i] += ngl[i];
    const V3 n1 = normal(nf), n2 = normal(ng);
    const double lm = std::sqrt(dot(mean, mean));
    if(!(dot(n1, mean) >= 0.5 * lm * std::sqrt(dot(n1, n1))) ||
       !(dot(n2, mean) >= 0.5 * lm * std::sqrt(dot(n2, n2))))
      return false;
    for(int i = 0; i < 3; ++i) {
      face_of.erase({polygons[f][i], polygons[f][(i + 1) % 3]});
      face_of.erase({polygons[g][i], polygons[g][(i + 1) % 3]});
    }
    edges.erase(key(a, b));
    edges.insert(key(c, d));
    polygons[f] = nf;
    polygons[g] = ng;
    for(int i = 0; i < 3; ++i) {
      face_of[{nf[i], nf[(i + 1) % 3]}] = f;
      face_of[{ng[i], ng[(i + 1) % 3]}] = g;
    }
    return true;
  }

  std::vector<V3>& pos;
  std::vector<Triangle>& polygons;
  const std::size_t first_region;
  const std::vector<char>& seam;
  const std::vector<char>& fixed;
  const std::vector<std::array<V3, 3> >& shape;
  const std::vector<char>& has_shape;
  const double angle_bound;
  std::vector<char> movable; // the free vertices of the region faces at the seam
  std::unordered_map<std::size_t, std::vector<std::size_t> > star; // movable vertex -> its faces
  std::vector<std::size_t> free_vertices; // sorted
  std::vector<char> flippable;
  std::unordered_set<std::pair<std::size_t, std::size_t>, Pair_hash> edges;
  std::unordered_map<std::pair<std::size_t, std::size_t>, std::size_t, Pair_hash> face_of; // directed edge -> flippable face
};

/// Relaxes the faces `polygons[first_region ..]` (the region's side) next to the seam, see the
/// file comment. `pos`: double coordinates of every point (updated for the moved ones);
/// `seam[x]` / `fixed[x]`: point `x` is a seam vertex / may not move and its faces may not change;
/// `shape[f - first_region]`: the source triangle of region face `f` (its corners in the same
/// order), if `has_shape[f - first_region]` (not for the pieces of a split face).
inline Seam_relaxation_counts relax_region_seam(std::vector<std::array<double, 3> >& pos,
                                                std::vector<std::array<std::size_t, 3> >& polygons,
                                                const std::size_t first_region, const std::vector<char>& seam,
                                                const std::vector<char>& fixed,
                                                const std::vector<std::array<std::array<double, 3>, 3> >& shape,
                                                const std::vector<char>& has_shape, const double angle_bound)
{
  Seam_relaxation_counts counts;
  Region_seam_relaxer relaxer(pos, polygons, first_region, seam, fixed, shape, has_shape, angle_bound);
  if(!relaxer.find_free_vertices()) return counts;
  relaxer.relax_vertices(counts); // 1. tangential relaxation
  relaxer.flip_edges(counts);     // 2. flips
  return counts;
}

/// Step 8 of the remeshed strip (stitch_remesh.h): its 3D angles. The strip is refined in the
/// chart; where the chart stretches (steep parts of the target), a point well placed in the chart
/// can make a cap in 3D. After the flips of `Stitch_chart_triangulation::improve_by_flips()`, each
/// Steiner point may move towards the point of the target nearest to the 3D centroid of its
/// neighbours (its chart step through the lift's Jacobian) or towards the chart centroid of its
/// neighbours, by 1, 1/2 or 1/4 of the way, lifted back onto the target (through the triangles
/// `faces` of `grid`); the best move is kept when it increases the smallest 3D angle of the
/// point's triangles and keeps them counterclockwise in the chart. Points whose triangles all
/// have a largest angle cosine below `good_cosine` are left where they are.
class Strip_relaxer
{
  using CT = Stitch_chart_triangulation;
  using Point_2 = CT::Point_2;

  // the chart step of the lift's Jacobian by differences, relative to the shortest ring edge
  static constexpr double jacobian_step = 1e-3;
  // below this relative determinant the Jacobian's normal equations are singular (a flat lift)
  static constexpr double singular_jacobian = 1e-12;
  // the sweeps over the Steiner points, each followed by flips
  static constexpr int max_sweeps = 5;

public:
  Strip_relaxer(CT& ct, const Chart_face_grid& grid, const std::vector<char>& faces, const double good_cosine)
    : ct(ct), grid(grid), faces(faces), good_cosine(good_cosine) {}

  /// flips, then (if `move_points`) sweeps over the Steiner points `steiner`; returns the number of
  /// flips and adds the number of moved points to `moved_points`
  std::size_t run(const std::vector<int>& steiner, const bool move_points, std::size_t& moved_points)
  {
    const std::size_t max_flips = ct.flip_budget();
    std::size_t flips = ct.improve_by_flips(max_flips);
    std::vector<char> moved(ct.vs.size(), 0);
    for(int sweep = 0, moved_in_sweep = move_points ? 1 : 0; sweep < max_sweeps && moved_in_sweep > 0; ++sweep) {
      moved_in_sweep = 0;
      for(const int x : steiner)
        if(move_steiner_point(x)) { ++moved_in_sweep; moved[x] = 1; }
      if(moved_in_sweep > 0) flips += ct.improve_by_flips(max_flips);
    }
    for(char m : moved) moved_points += m;
    return flips;
  }

private:
  const Point_2& uv(int x) const { return ct.vs[x].uv; }
  bool lift(const Point_2& c, std::array<double, 3>& p) const { return lift_chart_point(ct, grid, faces, c, p); }

  /// the largest cosine of the smallest angles of the triangles `st` (lower is better), infinite
  /// if one of them is not counterclockwise in the chart
  double worst_cos(const std::vector<int>& st) const
  {
    double w = -1;
    for(int t : st) {
      const auto& v = ct.ts[t].v;
      if(CT::orient(uv(v[0]), uv(v[1]), uv(v[2])) <= 0) return std::numeric_limits<double>::infinity();
      w = (std::max)(w, largest_angle_cosine(ct.vs[v[0]].p, ct.vs[v[1]].p, ct.vs[v[2]].p));
    }
    return w;
  }

  /// moves Steiner point `x` to the best of the tried points; whether its star got better
  bool move_steiner_point(const int x)
  {
    const std::vector<int> st = ct.star(x);
    std::vector<int> ring;
    for(int t : st) ring.push_back(ct.next_in(t, x));
    const Point_2 c0 = ct.vs[x].uv;
    const std::array<double, 3> p0 = ct.vs[x].p;
    const double w0 = worst_cos(st);
    if(st.size() < 3 || w0 < good_cosine) return false;
    double best = w0;
    Point_2 best_c = c0;
    std::array<double, 3> best_p = p0;
    for(const Point_2& goal : steiner_goals(ring, c0, p0))
      for(double step : {1., 0.5, 0.25}) {
        const Point_2 c(c0.x() + step * (goal.x() - c0.x()), c0.y() + step * (goal.y() - c0.y()));
        std::array<double, 3> p;
        if(!lift(c, p)) continue;
        ct.vs[x].uv = c;
        ct.vs[x].p = p;
        const double w = worst_cos(st);
        if(w < best - CT::min_cosine_gain) { best = w; best_c = c; best_p = p; }
      }
    ct.vs[x].uv = best_c;
    ct.vs[x].p = best_p;
    return best < w0;
  }

  /// the goals of a Steiner point at `c0`, `p0` with neighbours `ring`: the chart centroid, and the
  /// chart step du minimizing |J du - (g - p0)| for the 3D centroid g of the ring, J the lift's
  /// Jacobian (by differences over a small chart step)
  std::vector<Point_2> steiner_goals(const std::vector<int>& ring, const Point_2& c0,
                                     const std::array<double, 3>& p0) const
  {
    double gx = 0, gy = 0, h = std::numeric_limits<double>::infinity();
    std::array<double, 3> g = {0, 0, 0};
    for(int y : ring) {
      gx += uv(y).x() / ring.size(); gy += uv(y).y() / ring.size();
      for(int k = 0; k < 3; ++k) g[k] += ct.vs[y].p[k] / ring.size();
      h = (std::min)(h, std::sqrt(CGAL::to_double(CGAL::squared_distance(uv(y), c0))));
    }
    std::vector<Point_2> goals = {Point_2(gx, gy)};
    h *= jacobian_step;
    std::array<double, 3> px, py;
    if(lift(Point_2(c0.x() + h, c0.y()), px) && lift(Point_2(c0.x(), c0.y() + h), py)) {
      std::array<double, 3> ju, jv, d;
      for(int k = 0; k < 3; ++k) { ju[k] = (px[k] - p0[k]) / h; jv[k] = (py[k] - p0[k]) / h; d[k] = g[k] - p0[k]; }
      const double a11 = dot(ju, ju), a12 = dot(ju, jv), a22 = dot(jv, jv), b1 = dot(ju, d), b2 = dot(jv, d);
      const double det = a11 * a22 - a12 * a12;
      if(det > singular_jacobian * a11 * a22)
        goals.emplace_back(c0.x() + (a22 * b1 - a12 * b2) / det, c0.y() + (a11 * b2 - a12 * b1) / det);
    }
    return goals;
  }

  CT& ct;
  const Chart_face_grid& grid;
  const std::vector<char>& faces;
  const double good_cosine;
};

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_RELAX_H
