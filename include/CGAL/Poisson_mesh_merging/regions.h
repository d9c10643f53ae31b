// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// The user's regions: validation of the region of interest Ω0 and of the feature Ωf, extraction
// of the band B = Ω0 \ Ωf (an annulus), checks of a correspondence on the band, and a
// geodesic-disk selection helper.

#ifndef CGAL_POISSON_MESH_MERGING_REGIONS_H
#define CGAL_POISSON_MESH_MERGING_REGIONS_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/internal/face_set.h>
#include <CGAL/Poisson_mesh_merging/internal/geometry.h>
#include <CGAL/Poisson_mesh_merging/internal/input_checks.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/exceptions.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>


#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// The band `B = Ω0 \ Ωf` between the border of the region of interest and the border of the
/// feature, as computed by `extract_band()`.
template <typename TriangleMesh>
struct Band
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  /// the faces of `Ω0` that are not in `Ωf`, in the order of the region-of-interest range
  std::vector<face_descriptor> faces;
  /// `∂Ω0` as halfedges of band faces (the band on their left), in cycle order:
  /// `target(outer_border[i]) == source(outer_border[i+1])`, cyclically; it starts at the
  /// halfedge whose source has the smallest vertex index
  std::vector<halfedge_descriptor> outer_border;
  /// `∂Ωf` as halfedges of band faces (the band on their left, so the opposite halfedges are in
  /// `Ωf`), in cycle order, starting at the halfedge whose source has the smallest vertex index
  std::vector<halfedge_descriptor> inner_border;
  /// all the vertices of the band faces (including both borders), each once
  std::vector<vertex_descriptor> vertices;
};

#ifndef DOXYGEN_RUNNING
namespace internal {

inline std::string format_number(double x)
{
  std::ostringstream os;
  os << x;
  return os.str();
}

/// The smallest angle (radians) that every face needs for the intrinsic Delaunay mode of the heat
/// method: its flips never make a smallest angle smaller, so the cotangents stay finite
constexpr double min_angle_for_intrinsic_delaunay = 1e-3;

/// the smallest angle (radians) of the faces of a triangle mesh with double coordinates: 0 for a
/// degenerate face, NaN never (a non-finite length counts as degenerate)
template <typename Mesh>
double smallest_face_angle(const Mesh& m)
{
  double smallest = CGAL_PI;
  for(auto f : faces(m)) {
    const auto h = halfedge(f, m);
    const auto& a = m.point(source(h, m));
    const auto& b = m.point(target(h, m));
    const auto& c = m.point(target(next(h, m), m));
    const double l[3] = {std::sqrt(CGAL::squared_distance(b, c)), std::sqrt(CGAL::squared_distance(c, a)),
                         std::sqrt(CGAL::squared_distance(a, b))};
    for(int i = 0; i < 3; ++i) {
      const double x = l[(i + 1) % 3], y = l[(i + 2) % 3], z = l[i]; // the angle opposite z
      const double cosine = (x * x + y * y - z * z) / (2 * x * y);
      const double angle = std::isfinite(cosine) ? std::acos((std::max)(-1., (std::min)(1., cosine))) : 0.;
      smallest = (std::min)(smallest, angle);
    }
  }
  return smallest;
}

/// The first ball that the heat method of `select_geodesic_disk()` sees has this graph radius (in
/// units of the disk's radius): an edge path is longer than the geodesic by at most 2/sqrt(3) on an
/// equilateral grid, sqrt(2) on a grid of right triangles, so on such meshes the ball holds the disk
/// with a margin; on others the ball is grown until the margin is there (`disk_margin`).
constexpr double initial_ball_factor = 1.5;

/// The heat distances that `select_geodesic_disk()` keeps are the ones of a ball whose cut border
/// (where it was cut out of the mesh) is at least this many radii from the center in heat distance:
/// the disk is then inside the ball with a margin of a fifth of the radius, and the heat method's
/// distances in the disk are those of the whole mesh up to its discretisation error, which is what
/// the heat method's Neumann border condition on the cut makes them (its flux is the one of the
/// normalised gradient field, which the whole mesh has there too).
constexpr double disk_margin = 1.2;

/// CGAL's heat method takes the squared mean edge length as its time step t; the heat then decays
/// like exp(-d/sqrt(t)) with the distance d from the source, so beyond about 745 mean edge lengths
/// it underflows to 0, the normalised gradient is 0/0 and every distance is NaN (which CGAL's
/// shift by the source value turns into DBL_MAX). `select_geodesic_disk()` keeps its balls within
/// this many sqrt(t) by enlarging t when needed (see `heat_distances_on_ball()`): the values stay
/// far above the smallest double (exp(-400) is about 1e-174) and, the solves of these M-matrices
/// having no cancellation, componentwise accurate.
constexpr double max_ball_radius_in_time_steps = 400.;

/// The check of the heat distances allows them this much (in units of the disk's radius) beyond
/// their bounds: rounding of the solve, far below the distances' discretisation error.
constexpr double heat_check_slack = 1e-6;

/// A ball grows from the heat distance of its cut border; below this fraction of the radius (a
/// border next to the center) that distance is taken as this fraction, so that the growth is finite.
constexpr double min_cut_distance = 1e-3;

/// The faces around `center` whose three vertices are within graph distance `bound` of it
/// (Dijkstra along the edges, through vertices of finite coordinates only), in the order met;
/// `d` receives the graph distance of the vertices reached.
template <typename TriangleMesh, typename VertexPointMap>
std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>
graph_distance_ball(const TriangleMesh& tm, typename boost::graph_traits<TriangleMesh>::vertex_descriptor center,
                    double bound, const VertexPointMap& vpm,
                    std::unordered_map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, double>& d)
{
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  auto point = [&](vertex_descriptor v) { return internal::to_vec3(get(vpm, v)); };
  d.clear();
  using Entry = std::pair<double, vertex_descriptor>;
  auto later = [](const Entry& a, const Entry& b) { return a.first > b.first; };
  std::priority_queue<Entry, std::vector<Entry>, decltype(later)> queue(later);
  d[center] = 0.;
  queue.emplace(0., center);
  std::vector<vertex_descriptor> reached;
  while(!queue.empty()) {
    const Entry top = queue.top();
    queue.pop();
    if(top.first > d[top.second]) continue;
    reached.push_back(top.second);
    const std::array<double, 3> p = point(top.second);
    for(auto h : halfedges_around_target(top.second, tm)) {
      const vertex_descriptor w = source(h, tm);
      const std::array<double, 3> q = point(w);
      const double l = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                 (p[2] - q[2]) * (p[2] - q[2]));
      const double nd = top.first + l;
      if(!(nd <= bound)) continue; // beyond, or a non-finite coordinate
      const auto it = d.find(w);
      if(it == d.end() || nd < it->second) {
        d[w] = nd;
        queue.emplace(nd, w);
      }
    }
  }
  std::vector<face_descriptor> out;
  std::unordered_set<face_descriptor> seen;
  for(vertex_descriptor v : reached)
    for(auto h : halfedges_around_target(v, tm)) {
      const face_descriptor f = face(h, tm);
      if(f == GT::null_face() || !seen.insert(f).second) continue;
      bool inside = true;
      for(vertex_descriptor w : vertices_around_face(halfedge(f, tm), tm))
        if(!d.count(w)) { inside = false; break; }
      if(inside) out.push_back(f);
    }
  return out;
}

/// Geodesic distances from `center` of the vertices of the faces `ball` (which contain it), into
/// `distance`: CGAL's heat method on a copy of these faces (a Surface_mesh with the internal point
/// map that its intrinsic Delaunay mode requires), or the graph distances `graph_distance` where the
/// heat method fails. Returns whether the heat method's distances were taken.
///
/// When the ball reaches further than `max_radius_in_steps` times CGAL's time step sqrt(t) (the mean
/// edge length), the copy gets a separate equilateral triangle with edges long enough to make the
/// mean edge length a `max_radius_in_steps`-th of the ball's graph radius: CGAL offers no other way
/// to set t, and the triangle, in another connected component, has no part in the distances of the
/// ball (the matrices are block diagonal; its own distances, NaN, are not read).
template <typename TriangleMesh, typename VertexPointMap, typename NamedParameters>
bool heat_distances_on_ball(const TriangleMesh& tm,
                            const std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& ball,
                            typename boost::graph_traits<TriangleMesh>::vertex_descriptor center, double radius,
                            const VertexPointMap& vpm,
                            const std::unordered_map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor,
                                                     double>& graph_distance,
                            double max_radius_in_steps,
                            std::unordered_map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor,
                                               double>& distance,
                            const NamedParameters& np)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using SC = CGAL::Simple_cartesian<double>;
  using Copy = CGAL::Surface_mesh<SC::Point_3>;
  using copy_vertex = typename boost::graph_traits<Copy>::vertex_descriptor;
  Copy copy;
  std::vector<std::pair<vertex_descriptor, copy_vertex> > v2v;
  {
    CGAL::Face_filtered_graph<TriangleMesh> ffg(tm, ball, np);
    CGAL::copy_face_graph(ffg, copy,
                          parameters::vertex_point_map(vpm).vertex_to_vertex_output_iterator(
                            std::back_inserter(v2v)));
  }
  copy_vertex copy_center = Copy::null_vertex();
  double reach = 0.;
  for(const auto& p : v2v) {
    if(p.first == center) copy_center = p.second;
    reach = (std::max)(reach, graph_distance.at(p.first));
  }
  CGAL_assertion(copy_center != Copy::null_vertex());
  // CGAL's intrinsic Delaunay flips (Intrinsic_Delaunay_triangulation_3::loop_over_edges) never
  // end on a face whose angles are not all above zero in floating point (its cotangent weight
  // is NaN, so the edge is flipped forever), and the heat method's Laplacian is singular there:
  // balls with such faces take the graph distances, an upper bound of the geodesic one.
  bool heat_ok = internal::smallest_face_angle(copy) >= internal::min_angle_for_intrinsic_delaunay;
  {
    double length_sum = 0.;
    for(auto e : edges(copy))
      length_sum +=
        std::sqrt(CGAL::squared_distance(copy.point(source(e, copy)), copy.point(target(e, copy))));
    const double wanted_mean = reach / max_radius_in_steps;
    const double n = static_cast<double>(num_edges(copy));
    if(heat_ok && length_sum < wanted_mean * n) {
      // (length_sum + 3 l) / (n + 3) == wanted_mean
      const double l = (wanted_mean * (n + 3) - length_sum) / 3.;
      const SC::Point_3 o = copy.point(copy_center);
      const copy_vertex a = copy.add_vertex(o), b = copy.add_vertex(SC::Point_3(o.x() + l, o.y(), o.z())),
                        c = copy.add_vertex(SC::Point_3(o.x() + l / 2, o.y() + l * std::sqrt(3.) / 2, o.z()));
      copy.add_face(a, b, c);
    }
  }
  auto dist = copy.template add_property_map<copy_vertex, double>("v:pmm_geodesic", 0.).first;
  if(heat_ok) {
    try {
      CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Copy, CGAL::Heat_method_3::Intrinsic_Delaunay>
        heat(copy);
      heat.add_source(copy_center);
      heat.estimate_geodesic_distances(dist);
    } catch(const CGAL::Failure_exception&) { // CGAL_error_msg: its factorization or solve failed
      heat_ok = false;
    }
  }
  // a heat distance must lie between half the straight-line distance and twice the graph one
  const auto& pc = copy.point(copy_center);
  for(const auto& p : v2v) {
    if(!heat_ok) break;
    const double x = get(dist, p.second), g = graph_distance.at(p.first);
    const double slack = heat_check_slack * radius;
    heat_ok = std::isfinite(x) &&
              x >= 0.5 * std::sqrt(CGAL::squared_distance(copy.point(p.second), pc)) - slack &&
              x <= 2. * g + slack;
  }
  distance.clear();
  for(const auto& p : v2v) distance[p.first] = heat_ok ? get(dist, p.second) : graph_distance.at(p.first);
  return heat_ok;
}

/// Adds to `selection` the holes around it: the edge-connected pieces of its complement in the
/// mesh that touch it, except the pieces that touch the mesh border and the largest piece (when
/// no piece touches the border, the largest alone). The pieces are grown breadth first, all up to
/// `cap` faces (at least 64), then the unfinished ones up to twice that, and so on until at most one is
/// unfinished: that one is the largest, and the work stays proportional to the selection and its
/// holes, not to the mesh.
template <typename TriangleMesh>
void fill_holes_of_selection(Face_set<TriangleMesh>& selection, std::size_t cap)
{
  using GT = boost::graph_traits<TriangleMesh>;
  using face_descriptor = typename GT::face_descriptor;
  const TriangleMesh& tm = selection.mesh();
  struct Piece
  {
    std::vector<face_descriptor> faces;
    std::vector<face_descriptor> frontier; // faces whose neighbours are not visited yet
    bool touches_border = false;
    std::size_t parent;
  };
  std::vector<Piece> pieces;
  std::unordered_map<face_descriptor, std::size_t> piece_of;
  auto find = [&](std::size_t i) {
    while(pieces[i].parent != i) i = pieces[i].parent = pieces[pieces[i].parent].parent;
    return i;
  };
  auto merge = [&](std::size_t into, std::size_t from) { // both roots
    Piece& a = pieces[into];
    Piece& b = pieces[from];
    a.faces.insert(a.faces.end(), b.faces.begin(), b.faces.end());
    a.frontier.insert(a.frontier.end(), b.frontier.begin(), b.frontier.end());
    a.touches_border = a.touches_border || b.touches_border;
    b = Piece();
    b.parent = into;
  };
  for(face_descriptor f : selection.faces())
    for(auto h : halfedges_around_face(halfedge(f, tm), tm)) {
      const face_descriptor g = face(opposite(h, tm), tm);
      if(g == GT::null_face() || selection.contains(g) || piece_of.count(g)) continue;
      piece_of.emplace(g, pieces.size());
      Piece p;
      p.faces.push_back(g);
      p.frontier.push_back(g);
      p.parent = pieces.size();
      pieces.push_back(std::move(p));
    }
  auto grow = [&](std::size_t i, std::size_t limit) {
    // a piece that touches the border is out whatever its size: it is not grown further
    while(find(i) == i && !pieces[i].touches_border && !pieces[i].frontier.empty() &&
          pieces[i].faces.size() <= limit) {
      const face_descriptor f = pieces[i].frontier.back();
      pieces[i].frontier.pop_back();
      for(auto h : halfedges_around_face(halfedge(f, tm), tm)) {
        const face_descriptor g = face(opposite(h, tm), tm);
        if(g == GT::null_face()) { pieces[i].touches_border = true; continue; }
        if(selection.contains(g)) continue;
        const auto it = piece_of.find(g);
        if(it == piece_of.end()) {
          piece_of.emplace(g, i);
          pieces[i].faces.push_back(g);
          pieces[i].frontier.push_back(g);
        } else if(find(it->second) != i) {
          merge(i, find(it->second));
        }
      }
    }
  };
  for(std::size_t limit = (std::max)(cap, std::size_t(64));; limit *= 2) {
    std::size_t unfinished = 0;
    for(std::size_t i = 0; i < pieces.size(); ++i) {
      if(find(i) != i) continue;
      grow(i, limit);
      if(find(i) == i && !pieces[i].touches_border && !pieces[i].frontier.empty()) ++unfinished;
    }
    if(unfinished <= 1) break;
  }
  std::vector<std::size_t> roots;
  for(std::size_t i = 0; i < pieces.size(); ++i)
    if(find(i) == i) roots.push_back(i);
  bool some_touch = false, some_unfinished = false;
  std::size_t largest = roots.empty() ? 0 : roots.front();
  for(std::size_t i : roots) {
    some_touch = some_touch || pieces[i].touches_border;
    if(pieces[i].faces.size() > pieces[largest].faces.size()) largest = i;
  }
  for(std::size_t i : roots) {
    const bool unfinished = !pieces[i].touches_border && !pieces[i].frontier.empty();
    some_unfinished = some_unfinished || unfinished;
  }
  for(std::size_t i : roots) {
    const bool unfinished = !pieces[i].touches_border && !pieces[i].frontier.empty();
    const bool keep_out = pieces[i].touches_border || unfinished ||
                          (!some_touch && !some_unfinished && i == largest);
    if(!keep_out)
      for(face_descriptor g : pieces[i].faces) selection.insert(g);
  }
}

/// what is wrong with a face set (empty message: nothing)
struct Topology_defect
{
  std::string message;
  std::size_t index = Invalid_input::no_index;
  bool found() const { return !message.empty(); }
};

/// Checks that a non-empty face set is edge-connected, has no pinched (non-manifold) vertex and
/// has exactly `expected_cycles` border cycles, each simple. Euler characteristic: the caller.
/// `face_id`, `vertex_id`: the indices used in the messages.
template <typename TriangleMesh, typename FaceId, typename VertexId>
Topology_defect find_topology_defect(const Face_set<TriangleMesh>& fs, const FaceId& face_id,
                                     const VertexId& vertex_id, const std::string& name,
                                     std::size_t expected_cycles)
{
  using GT = boost::graph_traits<TriangleMesh>;
  using face_descriptor = typename GT::face_descriptor;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  const TriangleMesh& tm = fs.mesh();
  Topology_defect d;
  if(fs.size() == 0) {
    d.message = name + " is empty";
    return d;
  }

  // 1. edge-connected
  {
    Descriptor_set<face_descriptor> seen;
    std::vector<face_descriptor> stack(1, fs.faces().front());
    seen.insert(fs.faces().front());
    while(!stack.empty()) {
      face_descriptor f = stack.back();
      stack.pop_back();
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm)) {
        face_descriptor g = face(opposite(h, tm), tm);
        if(fs.contains(g) && seen.insert(g)) stack.push_back(g);
      }
    }
    if(seen.size() != fs.size()) {
      for(face_descriptor f : fs.faces())
        if(!seen.contains(f)) {
          d.message = name + " is not connected: its faces form " +
                      std::to_string(fs.number_of_edge_connected_components()) +
                      " pieces (connected through shared edges); face " +
                      std::to_string(face_id(fs.faces().front())) + " and face " +
                      std::to_string(face_id(f)) +
                      " are in different pieces; keep a single piece";
          d.index = face_id(f);
          return d;
        }
    }
  }

  // 2. pinched vertices: the faces around a vertex form one fan, so a vertex is the source of at
  //    most one border halfedge of the set
  {
    std::unordered_map<vertex_descriptor, int> outgoing;
    for(face_descriptor f : fs.faces())
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
        if(fs.is_border_halfedge(h)) ++outgoing[source(h, tm)];
    for(face_descriptor f : fs.faces())
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm)) {
        vertex_descriptor v = source(h, tm);
        auto it = outgoing.find(v);
        if(it != outgoing.end() && it->second >= 2) {
          d.message = "vertex " + std::to_string(vertex_id(v)) + " of " + name +
                      " is pinched (non-manifold): the faces of " + name +
                      " around it form " + std::to_string(it->second) +
                      " separate fans, so two parts of the region touch only at this vertex;"
                      " add the faces between the fans or remove all but one fan";
          d.index = vertex_id(v);
          return d;
        }
      }
  }

  // 3. border cycles
  std::vector<std::vector<halfedge_descriptor> > cycles = fs.border_cycles();
  if(cycles.size() != expected_cycles) {
    if(cycles.empty()) {
      d.message = name + " has no border: it covers a whole closed component of the mesh;"
                         " remove faces from it";
      d.index = face_id(fs.faces().front());
      return d;
    }
    // report a vertex on the shortest cycle (for a region with holes: a hole)
    std::size_t shortest = 0;
    for(std::size_t i = 1; i < cycles.size(); ++i)
      if(cycles[i].size() < cycles[shortest].size()) shortest = i;
    const vertex_descriptor v = source(cycles[shortest].front(), tm);
    d.message = name + " has " + std::to_string(cycles.size()) + " border cycles instead of " +
                std::to_string(expected_cycles) +
                (cycles.size() > expected_cycles
                   ? " (it has a hole, or it wraps around the mesh); fill its holes"
                   : "") +
                "; vertex " + std::to_string(vertex_id(v)) + " lies on a border cycle of " +
                std::to_string(cycles[shortest].size()) + " edges";
    d.index = vertex_id(v);
    return d;
  }
  for(const auto& cycle : cycles) {
    std::unordered_set<vertex_descriptor> on_cycle;
    for(halfedge_descriptor h : cycle)
      if(!on_cycle.insert(source(h, tm)).second) {
        d.message = "the border of " + name + " visits vertex " +
                    std::to_string(vertex_id(source(h, tm))) +
                    " twice (pinched border); add or remove faces around it";
        d.index = vertex_id(source(h, tm));
        return d;
      }
  }
  return d;
}

template <typename TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>
edge_connected_component(const Face_set<TriangleMesh>& fs,
                         typename boost::graph_traits<TriangleMesh>::face_descriptor seed,
                         std::unordered_set<typename boost::graph_traits<TriangleMesh>::face_descriptor>& seen)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  const TriangleMesh& tm = fs.mesh();
  std::vector<face_descriptor> comp, stack(1, seed);
  seen.insert(seed);
  while(!stack.empty()) {
    face_descriptor f = stack.back();
    stack.pop_back();
    comp.push_back(f);
    for(auto h : halfedges_around_face(halfedge(f, tm), tm)) {
      face_descriptor g = face(opposite(h, tm), tm);
      if(fs.contains(g) && seen.insert(g).second) stack.push_back(g);
    }
  }
  return comp;
}

/// rotates a cycle of halfedges so that it starts at the halfedge whose source has the smallest id
template <typename TriangleMesh, typename Halfedges, typename VertexId>
void rotate_to_smallest_source(Halfedges& cycle, const TriangleMesh& tm, const VertexId& vertex_id)
{
  if(cycle.empty()) return;
  std::size_t best = 0;
  for(std::size_t i = 1; i < cycle.size(); ++i)
    if(vertex_id(source(cycle[i], tm)) < vertex_id(source(cycle[best], tm))) best = i;
  std::rotate(cycle.begin(), cycle.begin() + static_cast<std::ptrdiff_t>(best), cycle.end());
}

} // namespace internal
#endif // DOXYGEN_RUNNING

/// \ingroup PkgPoissonMeshMergingRef
/// returns whether the faces of `faces` form a topological disk: non-empty, connected through
/// edges, no pinched (non-manifold) vertex, exactly one border cycle which is simple, and Euler
/// characteristic 1. A region may touch the border of an open mesh: mesh border edges are
/// border edges of the region then. Null faces make the answer `false`; repeated faces are
/// counted once.
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FaceRange a range of `boost::graph_traits<TriangleMesh>::face_descriptor`
/// \pre the faces are faces of `tm`
template <typename TriangleMesh, typename FaceRange>
bool is_topological_disk(const TriangleMesh& tm, const FaceRange& faces)
{
  internal::Face_set<TriangleMesh> fs(tm);
  for(auto f : faces) {
    if(f == boost::graph_traits<TriangleMesh>::null_face()) return false;
    fs.insert(f);
  }
  if(fs.size() == 0) return false;
  auto zero = [](const auto&) { return std::size_t(0); };
  if(internal::find_topology_defect(fs, zero, zero, "the region", 1).found()) return false;
  return fs.euler_characteristic() == 1;
}

/// \ingroup PkgPoissonMeshMergingRef
/// validates the region of interest `Ω0` and the feature `Ωf` and returns the band
/// `B = Ω0 \ Ωf` with its two borders.
///
/// Requirements, each checked in this order, with the exception thrown when it fails
/// (indices are those of the face and vertex index maps, that is the iteration order of
/// `faces(tm)` / `vertices(tm)`, the file order for a mesh just read from a file):
/// - every face of both ranges is a face of `tm` (`INVALID_FACE`, index: the position in the
///   range), is a triangle (`NOT_A_TRIANGLE_MESH`, index: the face) and appears once in its range
///   (`INVALID_FACE`, index: the face);
/// - neither range is empty (`EMPTY_REGION`);
/// - `Ω0` is connected through edges, has no pinched vertex (a vertex whose faces in `Ω0` form
///   several fans) and exactly one border cycle, which is simple (`REGION_NOT_A_DISK`, index: a
///   face of a second piece, the pinched vertex, a vertex of an extra border cycle);
/// - every face of `Ωf` is a face of `Ω0` (`FEATURE_NOT_INSIDE_ROI`, index: that face);
/// - `Ωf` is connected, has no pinched vertex and exactly one simple border cycle
///   (`REGION_NOT_A_DISK`); any genus is allowed for `Ωf` (its handles never enter the
///   parameterization, see the paper's Fig. 8);
/// - `Ω0` is a disk apart from the handles of `Ωf`: the genus of `Ω0` (with one border cycle,
///   `(1 - χ(Ω0)) / 2`) equals that of `Ωf`; for a feature without handles this is
///   `χ(Ω0) = 1`, that is `Ω0` is a topological disk (`REGION_NOT_A_DISK`, index: a face of `Ω0`);
/// - no vertex of `Ωf` lies on `∂Ω0` (`FEATURE_TOUCHES_ROI_BORDER`, index: that vertex);
/// - the band is connected, without pinched vertex, with exactly two simple border cycles and
///   Euler characteristic 0 (`BAND_NOT_ANNULUS`), which the checks above already imply.
///
/// Regions may touch the border of an open mesh: mesh border edges in a region's border count
/// as border edges of the region.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FaceRange1, FaceRange2 ranges of `boost::graph_traits<TriangleMesh>::face_descriptor`
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the source mesh (not modified)
/// \param roi_faces the region of interest `Ω0`
/// \param feature_faces the feature `Ωf ⊂ Ω0`
/// \param np an optional sequence of named parameters among the ones listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map associating to each face of `tm` the index reported
///       in the exceptions}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key type and
///       `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map (iteration order)}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `tm` the index reported
///       in the exceptions and used to choose the start of the border cycles}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key type and
///       `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map (iteration order)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns the band: its faces, its outer border `∂Ω0`, its inner border `∂Ωf` and its vertices
/// \throws Invalid_input as listed above; `tm` and the ranges are not modified.
template <typename TriangleMesh, typename FaceRange1, typename FaceRange2,
          typename NamedParameters = parameters::Default_named_parameters>
Band<TriangleMesh> extract_band(const TriangleMesh& tm, const FaceRange1& roi_faces,
                                const FaceRange2& feature_faces,
                                const NamedParameters& np = parameters::default_values())
{
  using GT = boost::graph_traits<TriangleMesh>;
  using face_descriptor = typename GT::face_descriptor;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;

  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto face_id = [&fim](face_descriptor f) { return static_cast<std::size_t>(get(fim, f)); };
  auto vertex_id = [&vim](vertex_descriptor v) { return static_cast<std::size_t>(get(vim, v)); };

  const internal::Descriptor_set<face_descriptor> mesh_faces(faces(tm)); // removed faces are not in faces(tm)

  auto load = [&](const auto& range, const std::string& name, internal::Face_set<TriangleMesh>& fs) {
    std::size_t position = 0;
    for(face_descriptor f : range) {
      if(f == GT::null_face() || !mesh_faces.contains(f))
        throw Invalid_input(Error_code::INVALID_FACE,
                            "face number " + std::to_string(position) + " of " + name +
                              " is not a face of the mesh (null, removed or of another mesh)",
                            position);
      if(degree(f, tm) != 3)
        throw Invalid_input(Error_code::NOT_A_TRIANGLE_MESH,
                            "face " + std::to_string(face_id(f)) + " of " + name + " has " +
                              std::to_string(degree(f, tm)) +
                              " vertices; triangulate the mesh first"
                              " (Polygon_mesh_processing::triangulate_faces)",
                            face_id(f));
      if(!fs.insert(f))
        throw Invalid_input(Error_code::INVALID_FACE,
                            "face " + std::to_string(face_id(f)) + " appears twice in " + name +
                              "; list each face once",
                            face_id(f));
      ++position;
    }
    if(fs.size() == 0)
      throw Invalid_input(Error_code::EMPTY_REGION, name + " has no face; select at least one");
  };

  const std::string roi_name = "the region of interest (Omega0)";
  const std::string feature_name = "the feature region (Omega_f)";
  internal::Face_set<TriangleMesh> roi(tm), feature(tm);
  load(roi_faces, roi_name, roi);
  load(feature_faces, feature_name, feature);

  internal::Topology_defect d = internal::find_topology_defect(roi, face_id, vertex_id, roi_name, 1);
  if(d.found()) throw Invalid_input(Error_code::REGION_NOT_A_DISK, d.message, d.index);

  for(face_descriptor f : feature.faces())
    if(!roi.contains(f))
      throw Invalid_input(Error_code::FEATURE_NOT_INSIDE_ROI,
                          "face " + std::to_string(face_id(f)) +
                            " of the feature is not in the region of interest; the feature must"
                            " lie inside Omega0 (grow Omega0 or shrink the feature)",
                          face_id(f));

  d = internal::find_topology_defect(feature, face_id, vertex_id, feature_name, 1);
  if(d.found())
    throw Invalid_input(Error_code::REGION_NOT_A_DISK,
                        d.message + " (the feature may have handles, but it must be connected"
                                    " with a single simple border)",
                        d.index);

  // with one border cycle, chi = 1 - 2 genus
  const long chi_roi = roi.euler_characteristic(), chi_feature = feature.euler_characteristic();
  if(chi_roi != chi_feature) {
    std::ostringstream os;
    os << roi_name << " is not a topological disk: its Euler characteristic is " << chi_roi
       << " (genus " << (1 - chi_roi) / 2 << ")";
    if(chi_feature == 1)
      os << " instead of 1; it has handles: remove them from the region";
    else
      os << " but the feature's is " << chi_feature << " (genus " << (1 - chi_feature) / 2
         << "); only handles inside the feature are allowed";
    throw Invalid_input(Error_code::REGION_NOT_A_DISK, os.str(), face_id(roi.faces().front()));
  }

  const std::vector<std::vector<halfedge_descriptor> > roi_cycles = roi.border_cycles();
  std::unordered_set<vertex_descriptor> on_roi_border;
  for(halfedge_descriptor h : roi_cycles.front()) on_roi_border.insert(source(h, tm));
  for(vertex_descriptor v : feature.vertices())
    if(on_roi_border.count(v))
      throw Invalid_input(Error_code::FEATURE_TOUCHES_ROI_BORDER,
                          "vertex " + std::to_string(vertex_id(v)) +
                            " of the feature lies on the border of the region of interest, so"
                            " the band Omega0 \\ Omega_f would be pinched there; grow Omega0 or"
                            " shrink the feature so that band faces separate them",
                          vertex_id(v));
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  internal::check_vertex_points(roi.vertices(), vpm, vertex_id, "the region of interest Omega0",
                                Error_code::INVALID_MESH);

  Band<TriangleMesh> band;
  internal::Face_set<TriangleMesh> band_set(tm);
  for(face_descriptor f : roi.faces())
    if(!feature.contains(f)) band_set.insert(f);
  const std::string band_name = "the band (Omega0 minus the feature)";
  d = internal::find_topology_defect(band_set, face_id, vertex_id, band_name, 2);
  if(d.found()) throw Invalid_input(Error_code::BAND_NOT_ANNULUS, d.message, d.index);
  if(band_set.euler_characteristic() != 0)
    throw Invalid_input(Error_code::BAND_NOT_ANNULUS,
                        band_name + " has Euler characteristic " +
                          std::to_string(band_set.euler_characteristic()) +
                          " instead of 0: it has handles; remove them from the band",
                        face_id(band_set.faces().front()));

  std::vector<std::vector<halfedge_descriptor> > cycles = band_set.border_cycles();
  for(auto& cycle : cycles) {
    const bool inner = feature.contains(face(opposite(cycle.front(), tm), tm));
    internal::rotate_to_smallest_source(cycle, tm, vertex_id);
    (inner ? band.inner_border : band.outer_border) = std::move(cycle);
  }
  if(band.inner_border.empty() || band.outer_border.empty()) // not reachable after the checks
    throw Invalid_input(Error_code::BAND_NOT_ANNULUS,
                        "the band's two border cycles are not the borders of Omega0 and of the"
                        " feature");
  band.faces = band_set.faces();
  band.vertices = band_set.vertices();
  return band;
}

/// \ingroup PkgPoissonMeshMergingRef
/// checks that every band vertex has a corresponding point.
///
/// Convention: a vertex without a corresponding point has a point with a non-finite coordinate
/// (NaN, e.g. `Point_3(nan, nan, nan)`) in `correspondence`.
/// \tparam CorrespondenceMap a model of `ReadablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::vertex_descriptor` as key type and a point type
///         with `x()`, `y()`, `z()` as value type
/// \param tm the mesh of the band
/// \param band a band of `tm` returned by `extract_band()`
/// \param correspondence the corresponding points, read for the band vertices only
/// \param np optional named parameters: `vertex_index_map`, the indices reported (default: the
///        iteration order of `vertices(tm)`)
/// \throws Invalid_input with `Error_code::MISSING_CORRESPONDENCE` and the vertex index for the
///         first band vertex whose corresponding point has a NaN coordinate;
///         `INVALID_CORRESPONDENCE` for an infinite coordinate or one beyond 1e50 in magnitude;
///         `DEGENERATE_INPUT` if the corresponding points all coincide or their extent (bounding-box
///         diagonal) is not between 1e-6 and 1e6 times the band's (no similarity could relate
///         them to the band), or is lost in round-off (see `read_triangle_mesh()`).
template <typename TriangleMesh, typename CorrespondenceMap,
          typename NamedParameters = parameters::Default_named_parameters>
void check_correspondence(const TriangleMesh& tm, const Band<TriangleMesh>& band,
                          const CorrespondenceMap& correspondence,
                          const NamedParameters& np = parameters::default_values())
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));
  internal::Extent_check q_extent, p_extent;
  for(auto v : band.vertices) {
    const internal::Vec3 c = internal::to_vec3(get(correspondence, v));
    const std::size_t id = static_cast<std::size_t>(get(vim, v));
    for(int i = 0; i < 3; ++i) {
      if(std::isnan(c[i]))
        throw Invalid_input(Error_code::MISSING_CORRESPONDENCE,
                            "band vertex " + std::to_string(id) +
                              " has no corresponding point (non-finite coordinates); the target"
                              " region must cover the whole band: enlarge Omega1 or adjust the"
                              " alignment",
                            id);
      const std::string d = internal::coordinate_defect(c[i]);
      if(!d.empty())
        throw Invalid_input(Error_code::INVALID_CORRESPONDENCE, "the corresponding point of band vertex " +
                              std::to_string(id) + ": its " + "xyz"[i] + " coordinate " + d, id);
    }
    q_extent.add(c[0], c[1], c[2]);
    p_extent.add_point(get(vpm, v));
  }
  const std::string d = q_extent.defect("the corresponding points of the band vertices");
  if(!d.empty()) throw Invalid_input(Error_code::DEGENERATE_INPUT, d);
  const double ratio = q_extent.diagonal() / p_extent.diagonal();
  if(!(ratio >= internal::min_correspondence_scale && ratio <= internal::max_correspondence_scale))
    throw Invalid_input(Error_code::DEGENERATE_INPUT,
                        "the corresponding points span " + internal::number_to_string(ratio) +
                          " times the band's extent; a similarity of scale between " +
                          internal::number_to_string(internal::min_correspondence_scale) + " and " +
                          internal::number_to_string(internal::max_correspondence_scale) +
                          " must relate them (are they in the band's units?)");
}

/// \ingroup PkgPoissonMeshMergingRef
/// selects the faces of a geodesic disk around a vertex: the faces whose three vertices are
/// within geodesic distance `radius` of `center`, restricted to the edge-connected piece that
/// contains a face incident to `center` (the largest one if several do), with its holes filled.
///
/// Geodesic distances are estimated with CGAL's heat method
/// (`Heat_method_3::Surface_mesh_geodesic_distances_3`) on a copy of the ball of the faces whose
/// vertices are within 1.5 times the radius of `center` along the edges, grown until the border
/// where it is cut out of the mesh is at least 1.2 times the radius away in heat distance (so the
/// time and memory are proportional to the disk, not to the mesh, and the distances in the disk
/// are those of the heat method on the whole mesh up to its approximation error): with an
/// intrinsic Delaunay triangulation. The heat method's time step is enlarged for balls whose
/// radius exceeds 400 mean edge lengths, where its heat would underflow. If a face of the ball has
/// an angle below 1e-3 radians (CGAL's intrinsic flips do not end on degenerate faces), or if the
/// heat method fails or yields implausible distances, Dijkstra distances along the edges are used
/// instead. The heat method is an approximation: faces near the radius may be in or out.
///
/// Hole filling: every edge-connected piece of the complement of the selection in the mesh is
/// added to the selection, except the pieces that touch the mesh border and the largest piece
/// (by number of faces; when no piece touches the border, the largest alone). So the result is a
/// topological disk whenever the geodesic ball is one; it is checked. The pieces are explored only
/// as far as needed to tell the largest, so the time is proportional to the disk and its holes.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \tparam FaceOutputIterator an output iterator accepting `face_descriptor`s
/// \param tm the mesh (not modified)
/// \param center the center vertex
/// \param radius the geodesic radius, in the units of the mesh
/// \param out receives the selected faces, in the iteration order of `faces(tm)`
/// \param np an optional sequence of named parameters among the ones listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key type and
///       a `Point_3` of a CGAL kernel as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the vertex indices reported in the exceptions}
///     \cgalParamType{a model of `ReadablePropertyMap` with `vertex_descriptor` as key type and
///       `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map (iteration order)}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a face index map, used to filter the component}
///     \cgalParamType{a model of `ReadablePropertyMap` with `face_descriptor` as key type and
///       `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns `out` after the selected faces were written
/// \throws Invalid_input with `INVALID_PARAMETER` if `radius` is not a finite positive number or
///         `center` is not a vertex of `tm` with an incident face; `NOT_A_TRIANGLE_MESH` if the
///         ball around `center` has a face that is not a triangle; `INVALID_MESH` or
///         `DEGENERATE_INPUT` if its points are not finite, exceed the bounds of
///         `IO::read_triangle_mesh()` or all coincide; `EMPTY_REGION` if no face
///         incident to `center` is within the radius (use a larger radius);
///         `REGION_NOT_A_DISK` if the selection is not a topological disk (the ball wraps around
///         a handle or covers a closed component: use a smaller radius).
///         Nothing is written to `out` then.
template <typename TriangleMesh, typename FaceOutputIterator,
          typename NamedParameters = parameters::Default_named_parameters>
FaceOutputIterator
select_geodesic_disk(const TriangleMesh& tm,
                     typename boost::graph_traits<TriangleMesh>::vertex_descriptor center,
                     double radius, FaceOutputIterator out,
                     const NamedParameters& np = parameters::default_values())
{
  using GT = boost::graph_traits<TriangleMesh>;
  using face_descriptor = typename GT::face_descriptor;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using parameters::choose_parameter;
  using parameters::get_parameter;

  if(!(radius > 0.) || !std::isfinite(radius))
    throw Invalid_input(Error_code::INVALID_PARAMETER,
                        "the radius of the geodesic disk must be a finite positive number, not " +
                          internal::format_number(radius));

  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto vertex_id = [&vim](vertex_descriptor v) { return static_cast<std::size_t>(get(vim, v)); };
  auto face_id = [](face_descriptor) { return std::size_t(0); };

  bool found = false;
  if(center != GT::null_vertex())
    for(vertex_descriptor v : vertices(tm))
      if(v == center) { found = true; break; }
  if(!found)
    throw Invalid_input(Error_code::INVALID_PARAMETER,
                        "the center of the geodesic disk is not a vertex of the mesh");
  const std::size_t center_id = vertex_id(center);

  // the edge-connected faces around the center
  std::vector<face_descriptor> around;
  if(halfedge(center, tm) != GT::null_halfedge())
    for(halfedge_descriptor h : halfedges_around_target(center, tm))
      if(face(h, tm) != GT::null_face()) around.push_back(face(h, tm));
  if(around.empty())
    throw Invalid_input(Error_code::INVALID_PARAMETER,
                        "the center vertex " + std::to_string(center_id) +
                          " has no incident face; choose another vertex",
                        center_id);

  // The part of the mesh that the heat method sees: the faces around the center whose vertices
  // are within graph distance (along the edges, an upper bound of the geodesic distance)
  // `factor * radius` of it, grown until its cut border is `disk_margin` radii away in heat
  // distance, so the work is proportional to the disk, not to the mesh.
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  auto no_face_within_radius = [&] {
    return Invalid_input(Error_code::EMPTY_REGION,
                         "no face around vertex " + std::to_string(center_id) +
                           " has all its vertices within geodesic distance " +
                           internal::format_number(radius) + "; use a larger radius",
                         center_id);
  };
  std::unordered_map<vertex_descriptor, double> graph_distance, distance;
  std::vector<face_descriptor> component;
  for(double factor = internal::initial_ball_factor;;) {
    component = internal::graph_distance_ball(tm, center, factor * radius, vpm, graph_distance);
    // (the one-ring of the center is in the ball when the disk has a face: an edge is as long as
    // the geodesic between its ends)
    if(component.empty()) throw no_face_within_radius();
    for(face_descriptor f : component)
      if(degree(f, tm) != 3)
        throw Invalid_input(Error_code::NOT_A_TRIANGLE_MESH,
                            "the mesh around vertex " + std::to_string(center_id) +
                              " has a face with " + std::to_string(degree(f, tm)) +
                              " vertices; triangulate it first");
    const internal::Face_set<TriangleMesh> component_set(tm, component);
    internal::check_vertex_points(component_set.vertices(), vpm, vertex_id,
                                  "the mesh around vertex " + std::to_string(center_id),
                                  Error_code::INVALID_MESH);
    const bool heat = internal::heat_distances_on_ball(tm, component, center, radius, vpm, graph_distance,
                                                       internal::max_ball_radius_in_time_steps, distance, np);
    // graph distances beyond the ball exceed `factor * radius`: the graph disk is inside
    if(!heat) break;
    // the heat distance of the cut border: its vertices have a face outside the ball
    double cut = std::numeric_limits<double>::infinity();
    for(face_descriptor f : component)
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm)) {
        const face_descriptor g = face(opposite(h, tm), tm);
        if(g != GT::null_face() && !component_set.contains(g))
          cut = (std::min)(cut, (std::min)(distance.at(source(h, tm)), distance.at(target(h, tm))));
      }
    if(!(cut < internal::disk_margin * radius)) break; // also when nothing was cut: a whole component
    // grow at least by half, and enough to reach the margin if the distances scale like the graph's
    factor *= (std::max)(1.5, 1.1 * internal::disk_margin * radius / (std::max)(cut, internal::min_cut_distance * radius));
  }

  // faces within the radius
  internal::Face_set<TriangleMesh> ball(tm);
  for(face_descriptor f : component) {
    bool inside = true;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm))
      if(!(distance[target(h, tm)] <= radius)) { inside = false; break; }
    if(inside) ball.insert(f);
  }

  // the piece of the ball that contains a face incident to the center (the largest if several)
  std::vector<face_descriptor> kept;
  {
    std::unordered_set<face_descriptor> seen_ball;
    for(face_descriptor f : around)
      if(ball.contains(f) && !seen_ball.count(f)) {
        std::vector<face_descriptor> piece = internal::edge_connected_component(ball, f, seen_ball);
        if(piece.size() > kept.size()) kept.swap(piece);
      }
  }
  if(kept.empty()) throw no_face_within_radius();

  internal::Face_set<TriangleMesh> selection(tm, kept);
  // (the first bound, small: the piece outside the disk, often the rest of the mesh, is then grown
  // only as far as the largest hole)
  internal::fill_holes_of_selection(selection, 0);

  internal::Topology_defect d =
    internal::find_topology_defect(selection, face_id, vertex_id, "the geodesic disk", 1);
  if(!d.found() && selection.euler_characteristic() != 1)
    d.message = "the geodesic disk has Euler characteristic " +
                std::to_string(selection.euler_characteristic()) + " instead of 1";
  if(d.found())
    throw Invalid_input(Error_code::REGION_NOT_A_DISK,
                        "the faces within geodesic distance " + internal::format_number(radius) +
                          " of vertex " + std::to_string(center_id) +
                          " do not form a topological disk (" + d.message +
                          "): the ball wraps around a handle or covers a whole closed part of"
                          " the mesh; use a smaller radius",
                        center_id);

  for(face_descriptor f : faces(tm))
    if(selection.contains(f)) *out++ = f;
  return out;
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_REGIONS_H
