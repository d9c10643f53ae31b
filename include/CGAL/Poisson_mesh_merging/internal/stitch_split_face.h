// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The triangulation of a region face whose border edges received seam vertices (stitch.h): a
// fan from the opposite corner would give needles as soon as a long source edge meets several
// target edges, so graded rows of Steiner points are added above each split edge and the face is
// triangulated by CGAL's constrained Delaunay triangulation in its plane. Only the face's interior
// changes: its corners and the points on its edges are kept, so the neighbours are untouched.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_SPLIT_FACE_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_SPLIT_FACE_H

#include <CGAL/Poisson_mesh_merging/internal/geometry.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// The seam points on an edge keep increasing parameters, at least this far apart and from the
/// corners (in units of the edge): rounding of the projection, never a real distance.
constexpr double min_edge_parameter_gap = 1e-9;
/// A Steiner row point is dropped over seam points closer than this fraction of the face's first
/// edge: a vanishing seam segment (rounding) would give a point on top of them.
constexpr double min_row_spacing = 1e-6;

/// Triangulates the face with corners `corner` (output indices, in the face's orientation) and
/// the seam points `side[j]` inside its edge `j` (from `corner[j]` to `corner[j+1]`, in order), all
/// positions in `points` (3D, double coordinates). New Steiner vertices are appended to `points`
/// (their number is returned), triangles to `triangles`, oriented as the face.
template <typename Point_3>
std::size_t triangulate_split_face(const std::array<std::size_t, 3>& corner,
                                   const std::array<std::vector<std::size_t>, 3>& side,
                                   std::vector<Point_3>& points,
                                   std::vector<std::array<std::size_t, 3> >& triangles)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using P2 = K::Point_2;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;
  using V3 = std::array<double, 3>;

  auto get = [&](std::size_t i) { return to_vec3(points[i]); };

  // the face's plane: A at the origin, B on the x axis, C above it
  const std::array<V3, 3> P = {get(corner[0]), get(corner[1]), get(corner[2])};
  const V3 ab = sub(P[1], P[0]), ac = sub(P[2], P[0]);
  const double lab = std::sqrt(dot(ab, ab));
  const V3 ex = {ab[0] / lab, ab[1] / lab, ab[2] / lab};
  V3 ey = sub(ac, V3{dot(ac, ex) * ex[0], dot(ac, ex) * ex[1], dot(ac, ex) * ex[2]});
  const double ly = std::sqrt(dot(ey, ey));
  if(!(lab > 0.) || !(ly > 0.)) { // a degenerate face: the plain fan from a corner
    std::vector<std::size_t> ring;
    for(int j = 0; j < 3; ++j) {
      ring.push_back(corner[j]);
      ring.insert(ring.end(), side[j].begin(), side[j].end());
    }
    for(std::size_t m = 1; m + 1 < ring.size(); ++m) triangles.push_back({ring[0], ring[m], ring[m + 1]});
    return 0;
  }
  ey = {ey[0] / ly, ey[1] / ly, ey[2] / ly};
  const std::array<P2, 3> Q = {P2(0, 0), P2(lab, 0), P2(dot(ac, ex), ly)};
  auto lift = [&](const P2& q) { // the 3D point of the plane at q
    return Point_3(P[0][0] + q.x() * ex[0] + q.y() * ey[0], P[0][1] + q.x() * ex[1] + q.y() * ey[1],
                   P[0][2] + q.x() * ex[2] + q.y() * ey[2]);
  };
  // signed distance of q to edge j, positive inside
  auto inside_distance = [&](const P2& q, int j) {
    const P2 &a = Q[j], &b = Q[(j + 1) % 3];
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    return (dx * (q.y() - a.y()) - dy * (q.x() - a.x())) / std::sqrt(dx * dx + dy * dy);
  };

  CDT cdt;
  std::vector<std::pair<P2, std::size_t> > border; // counterclockwise, with the edges' points
  for(int j = 0; j < 3; ++j) {
    border.emplace_back(Q[j], corner[j]);
    double last_t = 0.;
    for(std::size_t i = 0; i < side[j].size(); ++i) {
      // the seam point on the edge at the parameter of its projection (kept increasing)
      const double remaining = double(side[j].size() - i);
      double t = segment_parameter(get(side[j][i]), P[j], P[(j + 1) % 3]);
      t = (std::min)((std::max)(t, last_t + min_edge_parameter_gap), 1. - min_edge_parameter_gap * remaining);
      last_t = t;
      const P2 q(Q[j].x() + t * (Q[(j + 1) % 3].x() - Q[j].x()), Q[j].y() + t * (Q[(j + 1) % 3].y() - Q[j].y()));
      border.emplace_back(q, side[j][i]);
    }
  }
  std::vector<CDT::Vertex_handle> bv;
  for(const auto& b : border) {
    CDT::Vertex_handle v = cdt.insert(b.first);
    v->info() = b.second;
    bv.push_back(v);
  }
  for(std::size_t i = 0; i < bv.size(); ++i) cdt.insert_constraint(bv[i], bv[(i + 1) % bv.size()]);

  // graded Steiner rows above each split edge: row r+1 has one point per pair of neighbours of
  // row r (one per neighbour for the first row), at the apex of the equilateral triangle on them;
  // a point too close to the face's border is dropped, the rows stop when fewer than 2 remain
  std::size_t added = 0;
  std::size_t offset = 0;
  for(int j = 0; j < 3; ++j) {
    std::vector<P2> row;
    row.push_back(Q[j]);
    for(std::size_t i = 0; i < side[j].size(); ++i) row.push_back(border[offset + 1 + i].first);
    row.push_back(Q[(j + 1) % 3]);
    offset += 1 + side[j].size();
    if(side[j].empty()) continue;
    for(std::size_t step = 1;; step = 2) {
      std::vector<P2> next;
      for(std::size_t i = 0; i + 1 < row.size(); i += step) {
        const P2 &a = row[i], &b = row[(std::min)(i + step, row.size() - 1)];
        const double dx = b.x() - a.x(), dy = b.y() - a.y();
        const double h = 0.5 * std::sqrt(3.);
        const P2 q(0.5 * (a.x() + b.x()) - h * dy, 0.5 * (a.y() + b.y()) + h * dx);
        const double spacing = std::sqrt(dx * dx + dy * dy);
        bool keep = spacing > min_row_spacing * lab;
        for(int k = 0; k < 3; ++k)
          if(inside_distance(q, k) < 0.5 * spacing) keep = false;
        if(keep) next.push_back(q);
      }
      for(const P2& q : next) {
        const std::size_t before = cdt.number_of_vertices();
        CDT::Vertex_handle v = cdt.insert(q);
        if(cdt.number_of_vertices() > before) {
          v->info() = points.size();
          points.push_back(lift(q));
          ++added;
        }
      }
      if(next.size() < 2) break;
      row = std::move(next);
    }
  }
  // the faces inside the constrained border: not reached from the infinite face without crossing
  // it (border points are rounded onto the edges, so the convex hull may have slivers outside)
  std::unordered_set<CDT::Face_handle> outside;
  std::vector<CDT::Face_handle> stack(1, cdt.infinite_face());
  outside.insert(cdt.infinite_face());
  while(!stack.empty()) {
    const CDT::Face_handle f = stack.back();
    stack.pop_back();
    for(int i = 0; i < 3; ++i)
      if(!cdt.is_constrained(CDT::Edge(f, i)) && outside.insert(f->neighbor(i)).second)
        stack.push_back(f->neighbor(i));
  }
  for(CDT::Finite_faces_iterator f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if(!outside.count(f))
      triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return added;
}

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_SPLIT_FACE_H
