// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The target side of the seam for `Seam_triangulation::REMESHED` (stitch.h). Embedding a loop that
// is much finer than the target, or that crosses target edges at shallow angles, exactly in the
// target leaves needles that no snapping removes: a crossing at angle θ makes an angle θ on both
// sides, and a target vertex a little off the loop makes a sliver. Here the target faces that
// meet the loop (and those around target vertices too close to it) are removed instead, and the
// strip between the loop and the kept faces is triangulated afresh in the target chart: CGAL's
// constrained Delaunay triangulation of the loop and the kept border, refined with CGAL's Mesh_2
// (the algorithm of `Delaunay_mesher_2`, Ruppert/Shewchuk, angles >= 20.7 degrees away from sharp
// input corners; encroachment seen from the strip only, see `Strip_mesher`).
// Points that the mesher puts on a loop segment become seam vertices (the source side gets them
// as split border edges), points on a kept target edge split the kept face behind it, and the
// others are lifted to the target surface through the chart.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_REMESH_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_REMESH_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_chart_grid.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_chart_triangulation.h>
#include <CGAL/Poisson_mesh_merging/internal/stitch_relax.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// Gabriel encroachment seen from the strip only (constrained Delaunay refinement, Shewchuk 2002):
/// a constrained edge is encroached by the apex of an adjacent triangle unless that triangle is
/// inside the loop polygon `loop` (the region's side, never refined). `CGAL::Delaunay_mesher_2`
/// counts both apexes, so another loop point across the region's side would split loop segments
/// that the strip does not need split, and each split splits a source face. The side is decided
/// by the triangle's centroid (a triangle of the constrained triangulation never crosses the loop).
/// (Ignoring the apexes beyond the kept border too, by the domain marks, let circumcentres escape
/// the strip there: the refinement relies on those edges being Gabriel from both sides.)
/// Loop segments flagged in `whole` (the edges of source faces that must stay whole) are never
/// encroached, by a vertex or by a refinement point: `Strip_criteria` keeps the points that they
/// would hide from the strip out.
template <typename Tr>
struct Is_locally_conforming_Gabriel_outside_loop : CGAL::Mesh_2::Is_locally_conforming_Gabriel<Tr>
{
  using Base = CGAL::Mesh_2::Is_locally_conforming_Gabriel<Tr>;
  using Vertex_handle = typename Tr::Vertex_handle;
  using Face_handle = typename Tr::Face_handle;
  using Point = typename Tr::Point;

  const std::vector<Point>* loop = nullptr;
  const std::vector<char>* whole = nullptr; // per loop segment

  bool inside_loop(const Tr& tr, const Face_handle& f) const
  {
    if(tr.is_infinite(f)) return false;
    const Point &a = f->vertex(0)->point(), &b = f->vertex(1)->point(), &c = f->vertex(2)->point();
    const Point g((a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3);
    return CGAL::bounded_side_2(loop->begin(), loop->end(), g, typename Tr::Geom_traits()) == CGAL::ON_BOUNDED_SIDE;
  }
  /// whether (va, vb) is a loop segment flagged in `whole` (loop point i has the info id -2 - i)
  bool is_whole(const Vertex_handle& va, const Vertex_handle& vb) const
  {
    const long n = static_cast<long>(whole->size());
    const long i = -2L - va->info().id, j = -2L - vb->info().id;
    if(i < 0 || j < 0 || i >= n || j >= n) return false;
    if((i + 1) % n == j) return (*whole)[static_cast<std::size_t>(i)] != 0;
    if((j + 1) % n == i) return (*whole)[static_cast<std::size_t>(j)] != 0;
    return false;
  }
  bool operator()(const Tr& tr, const Face_handle& fh, const int i) const
  {
    const Vertex_handle va = fh->vertex(tr.cw(i)), vb = fh->vertex(tr.ccw(i));
    if(is_whole(va, vb)) return true;
    const Face_handle g = fh->neighbor(i);
    const Vertex_handle vi = fh->vertex(i), mvi = tr.tds().mirror_vertex(fh, i);
    return (tr.is_infinite(vi) || Base::operator()(tr, va, vb, vi->point()) || inside_loop(tr, fh)) &&
           (tr.is_infinite(mvi) || Base::operator()(tr, va, vb, mvi->point()) || inside_loop(tr, g));
  }
  bool operator()(const Tr& tr, const Vertex_handle& va, const Vertex_handle& vb) const
  {
    Face_handle fh;
    int i;
    const bool is_edge = tr.is_edge(va, vb, fh, i);
    CGAL_assertion(is_edge);
    (void)is_edge;
    return (*this)(tr, fh, i);
  }
  /// whether the point `p` (to be inserted) leaves the edge unencroached
  bool operator()(const Tr& tr, const Vertex_handle& va, const Vertex_handle& vb, const Point& p) const
  {
    return is_whole(va, vb) || Base::operator()(tr, va, vb, p);
  }
  bool operator()(const Tr& tr, const Face_handle& fh, const int i, const Point& p) const
  {
    return (*this)(tr, fh->vertex(tr.cw(i)), fh->vertex(tr.ccw(i)), p);
  }
};

/// CGAL's criteria (smallest angle, no size bound), but a triangle whose circumcentre (the point
/// the mesher would insert) encroaches a loop segment that must stay whole, or is hidden from the
/// triangle by one, is accepted as it is: the mesher may not split that segment, nor insert a
/// point on the region's side, and a point in its diametral circle would make a triangle on it
/// with an obtuse apex. (The mesher splits any other segment in the way: a circumcentre is hidden
/// only by segments that a vertex of the triangle encroaches, Shewchuk 2002.) The segment from the
/// triangle's centroid to the circumcentre is tested against each such segment (there are few:
/// where the loop runs along the feature's border).
template <typename CDT>
class Strip_criteria : public CGAL::Delaunay_mesh_size_criteria_2<CDT>
{
  using Base = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
  using Point_2 = typename CDT::Point;
  using Segment_2 = typename CDT::Geom_traits::Segment_2;

public:
  using Quality = typename Base::Quality;

  Strip_criteria(const double aspect_bound, const std::vector<Segment_2>& whole_segments)
    : CGAL::Delaunay_mesh_criteria_2<CDT>(aspect_bound), Base(aspect_bound, 0), m_whole(&whole_segments) {}

  class Is_bad : public Base::Is_bad
  {
    const std::vector<Segment_2>* whole;

  public:
    Is_bad(const typename Base::Is_bad& base, const std::vector<Segment_2>& w) : Base::Is_bad(base), whole(&w) {}
    using Base::Is_bad::operator();
    Mesh_2::Face_badness operator()(const typename CDT::Face_handle& fh, Quality& q) const
    {
      const Mesh_2::Face_badness b = Base::Is_bad::operator()(fh, q);
      if(b == Mesh_2::NOT_BAD || whole->empty()) return b;
      const Point_2 &pa = fh->vertex(0)->point(), &pb = fh->vertex(1)->point(), &pc = fh->vertex(2)->point();
      const Point_2 g((pa.x() + pb.x() + pc.x()) / 3, (pa.y() + pb.y() + pc.y()) / 3);
      const Segment_2 to_centre(g, CGAL::circumcenter(pa, pb, pc));
      const CGAL::Bbox_2 box = to_centre.bbox();
      for(const Segment_2& s : *whole)
        if(CGAL::angle(s.source(), to_centre.target(), s.target()) != CGAL::ACUTE ||
           (CGAL::do_overlap(box, s.bbox()) && CGAL::do_intersect(to_centre, s))) {
          q.first = 1; // (a sine that is not bad)
          return Mesh_2::NOT_BAD;
        }
      return b;
    }
  };
  Is_bad is_bad_object() const { return Is_bad(Base::is_bad_object(), *m_whole); }

private:
  const std::vector<Segment_2>* m_whole;
};

/// `CGAL::Delaunay_mesher_2` (whose edge level is a fixed type) with
/// `Is_locally_conforming_Gabriel_outside_loop`; the domain must be marked beforehand.
template <typename Tr, typename Criteria>
class Strip_mesher
{
  using Conform = Is_locally_conforming_Gabriel_outside_loop<Tr>;
  struct Edges_level : CGAL::Mesh_2::Refine_edges_with_clusters<Tr, Conform>
  {
    using CGAL::Mesh_2::Refine_edges_with_clusters<Tr, Conform>::Refine_edges_with_clusters;
    void set_loop(const std::vector<typename Tr::Point>& loop, const std::vector<char>& whole)
    {
      this->is_locally_conform.loop = &loop;
      this->is_locally_conform.whole = &whole;
    }
  };
  using Faces_level = CGAL::Mesh_2::Refine_faces<Tr, Criteria, Edges_level>;

public:
  Strip_mesher(Tr& tr, const Criteria& criteria, const std::vector<typename Tr::Point>& loop,
               const std::vector<char>& whole)
    : m_criteria(criteria), m_clusters(tr), m_edges(tr, m_clusters, m_null_level),
      m_faces(tr, m_criteria, m_edges), m_visitor(m_faces, m_edges, m_null_visitor)
  {
    m_edges.set_loop(loop, whole);
    m_clusters.create_clusters();
    m_edges.scan_triangulation();
    m_faces.scan_triangulation();
  }
  /// inserts one point; false when the refinement is done
  bool step() { return m_faces.one_step(m_visitor); }

private:
  Criteria m_criteria;
  CGAL::Null_mesher_level m_null_level;
  CGAL::Null_mesh_visitor m_null_visitor;
  CGAL::Mesh_2::Clusters<Tr> m_clusters;
  Edges_level m_edges;
  Faces_level m_faces;
  CGAL::Mesh_2::Refine_edges_visitor_from_faces<Faces_level> m_visitor;
};

/// What `remesh_seam_strip()` did, for `Stitch_result` (its `remeshed` counts).
struct Remesh_counts
{
  std::size_t removed_faces = 0, removed_vertices_near_loop = 0, steiner_vertices = 0;
  std::size_t loop_splits = 0, kept_edge_splits = 0, flips = 0, relaxed_steiner_vertices = 0;
  bool quality_reached = true;
};

/// The steps of `remesh_seam_strip()`, in order (`run()`); the state that they share is in the
/// members (see `remesh_seam_strip()` for the arguments).
template <typename UserIndex>
class Strip_remesher
{
  using CT = Stitch_chart_triangulation;
  using K = CT::EPICK;
  using Point_2 = K::Point_2;
  using Error = Error_code;
  struct Info { int id = -1; }; // -1: new; loop point i: -2 - i (then its vertex of ct); kept vertex: its vertex of ct
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<Info, K>;
  using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
  using VH = typename CDT::Vertex_handle;
  using FH = typename CDT::Face_handle;
  enum : char { kept = 0, meets_loop = 1, inside = 2, around_removed_vertex = 3, joined = 4 };

  // A point that the refinement puts on a kept edge splits the kept face behind (into coplanar
  // pieces, fanned from its third corner); where those pieces would be thinner than 20 degrees and
  // than the kept face itself, the kept face joins the strip instead and the strip is redone (at
  // most `max_rounds` times; the last refinement is kept as it is).
  static constexpr int max_rounds = 3;
  // the smallest angle of those pieces below which the kept face joins the strip
  static constexpr double piece_angle_bound_degrees = 20.;
  // the refinement's bound on the squared sine of the smallest angle (20.7 degrees)
  static constexpr double sine2_bound = 0.125;
  // The cap of the refinement's steps: Delaunay refinement with a 20.7 degree bound ends by itself
  // (Shewchuk); 50 insertions per vertex only guard a strip whose input angles keep it from ending.
  static std::size_t refinement_step_budget(std::size_t vertices) { return 50 * vertices + 10000; }

public:
  Strip_remesher(Stitch_chart_triangulation& ct, const std::size_t n_target_faces,
                 const std::size_t n_target_vertices, const Chart_face_grid& grid,
                 const std::vector<std::array<double, 2> >& cpt, const std::vector<char>& keep_whole,
                 const bool relax, const double clearance, UserIndex user_index, std::vector<int>& loop_cv,
                 std::vector<std::vector<std::pair<int, int> > >& chains, std::vector<char>& removed_vertex)
    : ct(ct), n_target_faces(n_target_faces), n_target_vertices(n_target_vertices), grid(grid),
      keep_whole(keep_whole), relax(relax), clearance(clearance), user_index(user_index), n(cpt.size()),
      loop_cv(loop_cv), chains(chains), removed_vertex(removed_vertex)
  {
    L.resize(n);
    for(std::size_t i = 0; i < n; ++i) L[i] = Point_2(cpt[i][0], cpt[i][1]);
  }

  Remesh_counts run()
  {
    find_faces_meeting_loop();
    find_faces_inside_loop();
    remove_vertices_near_loop();
    remove_encroaching_vertices();
    // the vertices of the added faces are kept (they are off the loop by construction)
    triangulate_and_refine_strip();
    add_loop_vertices();
    add_loop_segment_points();
    remove_strip_faces();
    split_kept_edges();
    add_steiner_points();
    add_strip_triangles();
    improve_3d_angles();
    return counts;
  }

private:
  static int orient(const Point_2& a, const Point_2& b, const Point_2& c) { return CT::orient(a, b, c); }
  const Point_2& uv(int x) const { return ct.vs[x].uv; }
  bool contains(std::size_t f, const Point_2& c) const // closed chart triangle
  {
    const auto& v = ct.ts[f].v;
    for(int j = 0; j < 3; ++j)
      if(orient(uv(v[j]), uv(v[(j + 1) % 3]), c) < 0) return false;
    return true;
  }
  int region_neighbour(std::size_t f, int j) const // across edge j of target face f, -1 if none in Ω1
  {
    const int a = ct.ts[f].v[j], b = ct.ts[f].v[(j + 1) % 3];
    const int g = ct.triangle_of(b, a);
    return g >= 0 && ct.ts[g].in_region ? g : -1;
  }

  // ---- 1. the faces that meet the loop (R0), with the loop segments that meet each ----
  void find_faces_meeting_loop()
  {
    face_segments.assign(n_target_faces, {});
    std::vector<std::size_t> stamp(n_target_faces, std::numeric_limits<std::size_t>::max());
    for(std::size_t i = 0; i < n; ++i) {
      const Point_2 &a = L[i], &b = L[(i + 1) % n];
      const K::Segment_2 s(a, b);
      bool covered_a = false;
      grid.for_each_in_box((std::min)(a.x(), b.x()), (std::min)(a.y(), b.y()), (std::max)(a.x(), b.x()),
                           (std::max)(a.y(), b.y()), [&](int t) {
        const std::size_t f = static_cast<std::size_t>(t);
        if(stamp[f] == i) return;
        stamp[f] = i;
        const auto& v = ct.ts[f].v;
        if(!CGAL::do_intersect(s, K::Triangle_2(uv(v[0]), uv(v[1]), uv(v[2])))) return;
        if(contains(f, a)) covered_a = true;
        for(int j = 0; j < 3; ++j)
          if(region_neighbour(f, j) < 0 && CGAL::do_intersect(s, K::Segment_2(uv(v[j]), uv(v[(j + 1) % 3]))))
            throw Invalid_input(Error::OUTSIDE_TARGET_REGION, "segment " + std::to_string(user_index(i)) +
                                " of the loop in the target chart meets the border of the target region Ω1: "
                                "enlarge Ω1 or move the loop inside it", user_index(i));
        if(face_segments[f].empty()) r0.push_back(f);
        face_segments[f].push_back(i);
      });
      if(!covered_a)
        throw Invalid_input(Error::OUTSIDE_TARGET_REGION, "loop chart point " + std::to_string(user_index(i)) +
                            " is outside the chart of the target region Ω1", user_index(i));
    }
  }

  // ---- 2. the faces inside the loop: components of the other Ω1 faces next to R0 ----
  void find_faces_inside_loop()
  {
    in_R.assign(n_target_faces, kept);
    for(std::size_t f : r0) in_R[f] = meets_loop;
    std::vector<char> seen(n_target_faces, 0);
    for(std::size_t f0 : r0)
      for(int j0 = 0; j0 < 3; ++j0) {
        const int g0 = region_neighbour(f0, j0);
        if(g0 < 0 || in_R[g0] || seen[g0]) continue;
        std::vector<std::size_t> comp = {static_cast<std::size_t>(g0)};
        seen[g0] = 1;
        bool touches_border = false;
        for(std::size_t k = 0; k < comp.size(); ++k)
          for(int j = 0; j < 3; ++j) {
            const int g = region_neighbour(comp[k], j);
            if(g < 0) { touches_border = true; continue; }
            if(in_R[g] || seen[g]) continue;
            seen[g] = 1;
            comp.push_back(static_cast<std::size_t>(g));
          }
        const auto& v = ct.ts[comp[0]].v;
        const Point_2 c((uv(v[0]).x() + uv(v[1]).x() + uv(v[2]).x()) / 3,
                        (uv(v[0]).y() + uv(v[1]).y() + uv(v[2]).y()) / 3);
        if(CGAL::bounded_side_2(L.begin(), L.end(), c, K()) != CGAL::ON_BOUNDED_SIDE) continue;
        if(touches_border)
          throw Invalid_input(Error::OUTSIDE_TARGET_REGION, "the loop encloses a part of the border of the "
                              "target region Ω1: Ω1 must contain the whole part of the target inside the loop");
        for(std::size_t f : comp) in_R[f] = inside;
      }
  }

  // ---- 3. target vertices: inside, on or too close to the loop are removed ----
  bool closed_star_in_region(int x, const std::vector<int>& st) const
  {
    for(int t : st)
      if(!ct.ts[t].in_region || ct.triangle_of(ct.next_in(t, x), x) < 0) return false;
    return true;
  }
  void remove_vertex(int x, const std::vector<int>& st) // with its star
  {
    removed_vertex[x] = 1;
    for(int t : st)
      if(!in_R[t]) in_R[t] = around_removed_vertex;
  }

  void remove_vertices_near_loop()
  {
    removed_vertex.assign(n_target_vertices, 0);
    std::vector<char> decided(ct.vs.size(), 0);
    for(std::size_t f = 0; f < n_target_faces; ++f) {
      if(!in_R[f]) continue;
      for(int x : ct.ts[f].v) {
        if(decided[x]) continue;
        decided[x] = 1;
        const std::vector<int> st = ct.star(x);
        const bool interior = closed_star_in_region(x, st);
        double d2 = std::numeric_limits<double>::infinity();
        for(int t : st) {
          for(std::size_t i : face_segments[t])
            d2 = (std::min)(d2, CGAL::to_double(CGAL::squared_distance(uv(x), K::Segment_2(L[i], L[(i + 1) % n]))));
        }
        // a vertex of a face inside the loop (that does not meet it) is inside
        const CGAL::Bounded_side side = in_R[f] == inside ? CGAL::ON_BOUNDED_SIDE
                                        : CGAL::bounded_side_2(L.begin(), L.end(), uv(x), K());
        const bool near = side == CGAL::ON_BOUNDARY || d2 < clearance * clearance * ct.vs[x].radius * ct.vs[x].radius;
        if(side == CGAL::ON_BOUNDED_SIDE || (near && interior)) {
          if(!interior)
            throw Invalid_input(Error::OUTSIDE_TARGET_REGION, "the loop encloses a vertex of the border of the "
                                "target region Ω1: enlarge Ω1 or move the loop inside it");
          remove_vertex(x, st);
          if(side != CGAL::ON_BOUNDED_SIDE) ++counts.removed_vertices_near_loop;
        } else if(side == CGAL::ON_BOUNDARY) {
          throw Invalid_input(Error::OUTSIDE_TARGET_REGION, "the loop goes through a vertex of the border of "
                              "the target region Ω1: enlarge Ω1 or move the loop inside it");
        }
      }
    }
  }

  // Target vertices in the diametral circle of a loop segment would encroach it: the mesher would
  // split the segment, and each split splits a source face behind it (a fine target makes fans of
  // needles out of the coarse source's faces). They are removed too, as far as they are connected
  // to the removed faces and not on the border of Ω1, so that the strip grades from the loop's
  // lengths to the target's across its width rather than along the loop.
  void remove_encroaching_vertices()
  {
    std::vector<char> encroaching(ct.vs.size(), 0);
    for(std::size_t i = 0; i < n; ++i) {
      const Point_2 &a = L[i], &b = L[(i + 1) % n];
      const Point_2 c = CGAL::midpoint(a, b);
      const double r2 = CGAL::to_double(CGAL::squared_distance(a, b)) / 4, r = std::sqrt(r2);
      grid.for_each_in_box(c.x() - r, c.y() - r, c.x() + r, c.y() + r, [&](int t) {
        for(int x : ct.ts[t].v)
          if(CGAL::to_double(CGAL::squared_distance(uv(x), c)) < r2) encroaching[x] = 1;
      });
    }
    std::vector<int> stack;
    for(std::size_t f = 0; f < n_target_faces; ++f)
      if(in_R[f])
        for(int x : ct.ts[f].v)
          if(encroaching[x] && !removed_vertex[x]) stack.push_back(x);
    while(!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      if(removed_vertex[x]) continue;
      const std::vector<int> st = ct.star(x);
      if(!closed_star_in_region(x, st)) continue;
      remove_vertex(x, st);
      ++counts.removed_vertices_near_loop;
      for(int t : st)
        for(int y : ct.ts[t].v)
          if(encroaching[y] && !removed_vertex[y]) stack.push_back(y);
    }
  }

  // ---- 4. the constrained Delaunay triangulation of the strip ----
  std::vector<VH> constrained_neighbours(VH v) const
  {
    std::vector<VH> r;
    auto ec = cdt.incident_edges(v), done = ec;
    do {
      if(!cdt.is_infinite(*ec) && cdt.is_constrained(*ec)) {
        const FH f = ec->first;
        const int j = ec->second;
        const VH a = f->vertex(cdt.cw(j)), b = f->vertex(cdt.ccw(j));
        r.push_back(a == v ? b : a);
      }
    } while(++ec != done);
    return r;
  }
  // the new vertices along the constraint from `a` to `b` (in order); false if none leads there
  bool walk(VH a, VH b, std::vector<VH>& inner) const
  {
    for(VH first : constrained_neighbours(a)) {
      inner.clear();
      VH prev = a, cur = first;
      while(cur != b && cur->info().id == -1) {
        inner.push_back(cur);
        VH nxt = VH();
        for(VH w : constrained_neighbours(cur))
          if(w != prev) { nxt = w; break; }
        if(nxt == VH()) break;
        prev = cur;
        cur = nxt;
      }
      if(cur == b) return true;
    }
    inner.clear();
    return false;
  }
  static double param(const Point_2& a, const Point_2& b, const Point_2& c) // projection of c on ab, in [0, 1]
  {
    return (std::max)(0., (std::min)(1., segment_parameter(c, a, b)));
  }

  void triangulate_and_refine_strip()
  {
    for(std::size_t i = 0; i < n; ++i)
      if(keep_whole[i]) whole_segments.emplace_back(L[i], L[(i + 1) % n]);
    for(int round = 0;; ++round) {
      triangulate_strip();
      mark_strip();
      check_loop_borders_strip();
      refine_strip();
      if(round == max_rounds) break;
      if(join_kept_faces_split_thin() == 0) break;
    }
  }

  void triangulate_strip()
  {
    cdt.clear();
    kept_vh.clear();
    kept_border.clear();
    loop_vh.assign(n, VH());
    for(std::size_t i = 0; i < n; ++i) {
      loop_vh[i] = cdt.insert(L[i]);
      if(loop_vh[i]->info().id != -1)
        throw Internal_error("loop chart point " + std::to_string(user_index(i)) +
                             " coincides with another point of the seam (the loop points were checked distinct)");
      loop_vh[i]->info().id = -2 - static_cast<int>(i);
    }
    for(std::size_t f = 0; f < n_target_faces; ++f) {
      if(!in_R[f]) continue;
      const auto& v = ct.ts[f].v;
      for(int j = 0; j < 3; ++j) {
        const int a = v[j], b = v[(j + 1) % 3];
        const int g = ct.triangle_of(b, a);
        if(g < 0 || !in_R[g]) kept_border.emplace_back(a, b);
        if(!removed_vertex[a] && !kept_vh.count(a)) {
          VH h = cdt.insert(uv(a));
          if(h->info().id != -1)
            throw Internal_error("kept target vertex " + std::to_string(ct.vs[a].target_index) +
                                 " coincides with a loop point in the target chart (it should have been removed)");
          h->info().id = a;
          kept_vh.emplace(a, h);
        }
      }
    }
    for(std::size_t i = 0; i < n; ++i) cdt.insert_constraint(loop_vh[i], loop_vh[(i + 1) % n]);
    if(cdt.number_of_vertices() != n + kept_vh.size())
      throw Invalid_input(Error::DEGENERATE_INPUT, "the loop touches or crosses itself in the target chart: it must be simple");
    for(const auto& e : kept_border) cdt.insert_constraint(kept_vh.at(e.first), kept_vh.at(e.second));
    if(cdt.number_of_vertices() != n + kept_vh.size())
      throw Internal_error("the loop meets a kept target edge in the target chart");
  }

  /// the strip: faces at odd nesting depth (crossing a constraint changes the depth)
  void mark_strip()
  {
    for(FH f : cdt.all_face_handles()) f->set_in_domain(false);
    std::unordered_map<FH, int> depth;
    std::queue<FH> q;
    depth[cdt.infinite_face()] = 0;
    q.push(cdt.infinite_face());
    std::vector<FH> next_level;
    int level = 0;
    while(!q.empty() || !next_level.empty()) {
      if(q.empty()) {
        ++level;
        for(FH f : next_level)
          if(!depth.count(f)) { depth[f] = level; q.push(f); }
        next_level.clear();
        continue;
      }
      const FH f = q.front();
      q.pop();
      if(level % 2 == 1 && !cdt.is_infinite(f)) f->set_in_domain(true);
      for(int j = 0; j < 3; ++j) {
        const FH g = f->neighbor(j);
        if(depth.count(g)) continue;
        if(cdt.is_constrained(std::make_pair(f, j))) next_level.push_back(g);
        else { depth[g] = level; q.push(g); }
      }
    }
  }

  /// every loop segment has the strip on its right (the loop runs counterclockwise)
  void check_loop_borders_strip() const
  {
    for(std::size_t i = 0; i < n; ++i) {
      FH f;
      int j;
      bool ok = cdt.is_edge(loop_vh[i], loop_vh[(i + 1) % n], f, j);
      if(ok) {
        const FH g = f->neighbor(j);
        const VH fv = f->vertex(j);
        // (the loop is inside the kept border, so both sides are finite faces)
        const bool f_right = !cdt.is_infinite(fv) && orient(L[i], L[(i + 1) % n], fv->point()) < 0;
        const FH right = f_right ? f : g, left = f_right ? g : f;
        ok = right->is_in_domain() && !left->is_in_domain();
      }
      if(!ok)
        throw Internal_error("loop segment " + std::to_string(user_index(i)) +
                             " does not border the strip of the target that it replaces");
    }
  }

  // ---- 5. Delaunay refinement (angles >= 20.7 degrees; no size bound: sizes follow the input) ----
  void refine_strip()
  {
    counts.quality_reached = true;
    using Criteria = Strip_criteria<CDT>;
    Strip_mesher<CDT, Criteria> mesher(cdt, Criteria(sine2_bound, whole_segments), L, keep_whole);
    const std::size_t max_steps = refinement_step_budget(cdt.number_of_vertices());
    std::size_t steps = 0;
    while(mesher.step())
      if(++steps > max_steps) { counts.quality_reached = false; break; }
  }

  /// the kept faces behind split kept edges whose pieces would be too thin join the strip;
  /// returns how many
  std::size_t join_kept_faces_split_thin()
  {
    const double piece_cos_bound = std::cos(piece_angle_bound_degrees * CGAL_PI / 180);
    std::size_t enlarged = 0;
    for(const auto& e : kept_border) {
      FH f;
      int j;
      const VH va = kept_vh.at(e.first), vb = kept_vh.at(e.second);
      if(cdt.is_edge(va, vb, f, j) && cdt.is_constrained(std::make_pair(f, j))) continue;
      const int g = ct.triangle_of(e.second, e.first);
      std::vector<VH> inner;
      if(g < 0 || in_R[g] || !ct.ts[g].in_region || !walk(va, vb, inner)) continue;
      const int c = ct.third(g, e.first, e.second);
      if(!ct.vs[c].has_chart) continue;
      const auto &pa = ct.vs[e.first].p, &pb = ct.vs[e.second].p, &pc = ct.vs[c].p;
      std::array<double, 3> prev = pa;
      double worst = -1;
      for(std::size_t k = 0; k <= inner.size(); ++k) {
        std::array<double, 3> q = pb;
        if(k < inner.size()) {
          const double t = param(uv(e.first), uv(e.second), inner[k]->point());
          for(int d = 0; d < 3; ++d) q[d] = pa[d] + t * (pb[d] - pa[d]);
        }
        worst = (std::max)(worst, largest_angle_cosine(pc, prev, q));
        prev = q;
      }
      if(worst > piece_cos_bound && worst > largest_angle_cosine(pa, pb, pc)) {
        in_R[g] = joined;
        ++enlarged;
      }
    }
    return enlarged;
  }

  // ---- 6. back to the target: the new vertices ----
  bool lift(const Point_2& c, std::array<double, 3>& p) const { return lift_chart_point(ct, grid, in_R, c, p); }
  int new_vertex(const Point_2& c, const std::array<double, 3>& p) // (never snapped to: no radius)
  {
    Stitch_vertex x;
    x.uv = c;
    x.p = p;
    x.has_chart = true;
    return ct.add_vertex(x);
  }

  /// loop points: the piecewise-linear image of their chart point
  void add_loop_vertices()
  {
    loop_cv.assign(n, -1);
    for(std::size_t i = 0; i < n; ++i) {
      std::array<double, 3> p;
      if(!lift(L[i], p))
        throw Invalid_input(Error::OUTSIDE_TARGET_REGION, "loop chart point " + std::to_string(user_index(i)) +
                            " is outside the chart of the target region Ω1", user_index(i));
      loop_cv[i] = new_vertex(L[i], p);
      ct.vs[loop_cv[i]].reserved = ct.vs[loop_cv[i]].on_chain = true;
      loop_vh[i]->info().id = loop_cv[i];
    }
  }

  /// the points on loop segment i: on the 3D segment between its loop points (the seam is straight there)
  void add_loop_segment_points()
  {
    chains.assign(n, {});
    for(std::size_t i = 0; i < n; ++i) {
      std::vector<VH> inner;
      if(!walk(loop_vh[i], loop_vh[(i + 1) % n], inner))
        throw Internal_error("loop segment " + std::to_string(user_index(i)) +
                             " is lost in the triangulation of the seam strip");
      int prev = loop_cv[i];
      const int a = loop_cv[i], b = loop_cv[(i + 1) % n];
      for(VH h : inner) {
        const double t = param(L[i], L[(i + 1) % n], h->point());
        std::array<double, 3> p;
        for(int k = 0; k < 3; ++k) p[k] = ct.vs[a].p[k] + t * (ct.vs[b].p[k] - ct.vs[a].p[k]);
        const int x = new_vertex(h->point(), p);
        ct.vs[x].on_chain = true;
        h->info().id = x;
        ct.add_chain_edge(prev, x, chains[i]);
        prev = x;
        ++counts.loop_splits;
      }
      ct.add_chain_edge(prev, b, chains[i]);
    }
  }

  /// remove R (before splitting the kept border, so that only the kept side is split)
  void remove_strip_faces()
  {
    for(std::size_t f = 0; f < n_target_faces; ++f)
      if(in_R[f]) { ct.kill(static_cast<int>(f)); ++counts.removed_faces; }
  }

  /// the points on kept target edges: on the target edge; the kept face behind is split
  void split_kept_edges()
  {
    for(const auto& e : kept_border) {
      std::vector<VH> inner;
      const VH va = kept_vh.at(e.first), vb = kept_vh.at(e.second);
      {
        FH f;
        int j;
        // (an inexact split point slightly off the edge leaves a flat triangle: the edge is then
        // still there, but no longer constrained)
        if(cdt.is_edge(va, vb, f, j) && cdt.is_constrained(std::make_pair(f, j))) continue;
      }
      if(!walk(va, vb, inner))
        throw Internal_error("a kept target edge is lost in the triangulation of the seam strip");
      int prev = e.first;
      for(VH h : inner) {
        const double t = param(uv(e.first), uv(e.second), h->point());
        const Stitch_vertex x = ct.interpolate(e.first, e.second, t);
        const int id = ct.add_vertex(x);
        h->info().id = id;
        ct.split_edge(prev, e.second, id);
        prev = id;
        ++counts.kept_edge_splits;
      }
    }
  }

  /// the other new points: lifted through the chart
  void add_steiner_points()
  {
    for(VH h : cdt.finite_vertex_handles()) {
      if(h->info().id != -1) continue;
      std::array<double, 3> p;
      if(!lift(h->point(), p))
        throw Internal_error("a point of the triangulation of the seam strip is outside the target region Ω1");
      h->info().id = new_vertex(h->point(), p);
      steiner.push_back(h->info().id);
      ++counts.steiner_vertices;
    }
  }

  // ---- 7. the strip's triangles ----
  void add_strip_triangles()
  {
    for(FH f : cdt.finite_face_handles()) {
      if(!f->is_in_domain()) continue;
      if(ct.add_triangle(f->vertex(0)->info().id, f->vertex(1)->info().id, f->vertex(2)->info().id, true, -1) < 0)
        throw Internal_error("the triangulation of the seam strip does not fit the kept target faces "
                             "(non-manifold result)");
    }
  }

  // ---- 8. 3D angles: flips, and the Steiner points moved on the target (stitch_relax.h) ----
  void improve_3d_angles()
  {
    Strip_relaxer strip(ct, grid, in_R, std::sqrt(1 - sine2_bound));
    counts.flips = strip.run(steiner, relax, counts.relaxed_steiner_vertices);
  }

  // inputs
  Stitch_chart_triangulation& ct;
  const std::size_t n_target_faces, n_target_vertices;
  const Chart_face_grid& grid;
  const std::vector<char>& keep_whole;
  const bool relax;
  const double clearance;
  UserIndex user_index;
  const std::size_t n;
  std::vector<Point_2> L; // the loop's chart points
  // outputs
  std::vector<int>& loop_cv;
  std::vector<std::vector<std::pair<int, int> > >& chains;
  std::vector<char>& removed_vertex;
  Remesh_counts counts;
  // steps 1 to 3: the removed faces R
  std::vector<std::vector<std::size_t> > face_segments; // per target face: the loop segments that meet it
  std::vector<std::size_t> r0;
  std::vector<char> in_R; // per target face: kept, or why it is in R
  // steps 4 and 5: the strip
  CDT cdt;
  std::vector<VH> loop_vh;
  std::unordered_map<int, VH> kept_vh;
  std::vector<std::pair<int, int> > kept_border; // directed edges of the R faces with a kept face (or nothing) behind
  std::vector<K::Segment_2> whole_segments;      // the loop segments never split
  // step 6
  std::vector<int> steiner;
};

/// Replaces the target faces around the loop `cpt` (chart points, counterclockwise, simple) in
/// `ct` (the unrefined chart triangulation of the target, whose first `n_target_faces` triangles
/// are the target's faces) by a quality triangulation of the strip between the loop and the kept
/// faces; see the file comment. On return `loop_cv[i]` is the vertex of loop point `i`,
/// `chains[i]` the directed edges of loop segment `i` (through the points the mesher put on it),
/// and `removed_vertex[x]` tells which of the first `n_target_vertices` vertices were removed.
/// `clearance`: target vertices closer to the loop than `clearance` times their shortest chart
/// edge are removed with their faces, and so are those in the diametral circle of a loop segment
/// (connected to the removed faces, off `∂Ω1`). The loop segments `i` with `keep_whole[i]` set are
/// not split (the strip may then keep triangles below the angle bound next to them). `relax`: move
/// the strip's Steiner points for 3D angles (step 8). Throws
/// `Invalid_input` if the loop leaves the target region.
template <typename UserIndex>
Remesh_counts remesh_seam_strip(Stitch_chart_triangulation& ct, const std::size_t n_target_faces,
                                const std::size_t n_target_vertices, const Chart_face_grid& grid,
                                const std::vector<std::array<double, 2> >& cpt,
                                const std::vector<char>& keep_whole, const bool relax, const double clearance,
                                UserIndex user_index, std::vector<int>& loop_cv,
                                std::vector<std::vector<std::pair<int, int> > >& chains,
                                std::vector<char>& removed_vertex)
{
  return Strip_remesher<UserIndex>(ct, n_target_faces, n_target_vertices, grid, cpt, keep_whole, relax, clearance,
                                   user_index, loop_cv, chains, removed_vertex).run();
}

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_STITCH_REMESH_H
