// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The optimal merging boundary (paper, §4): alternate a Horn fit of the similarity T on the
// current loop with the cheapest enclosing loop for T, from ∂Ω0, until the loop stops changing.

#ifndef CGAL_POISSON_MESH_MERGING_OPTIMAL_BOUNDARY_H
#define CGAL_POISSON_MESH_MERGING_OPTIMAL_BOUNDARY_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/parameters.h>
#include <CGAL/Poisson_mesh_merging/regions.h>
#include <CGAL/Poisson_mesh_merging/shortest_enclosing_loop.h>
#include <CGAL/Poisson_mesh_merging/similarity_transform.h>
#include <CGAL/Poisson_mesh_merging/internal/face_set.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <functional>
#include <map>
#include <queue>
#include <type_traits>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// The result of `compute_optimal_boundary()`.
///
/// The reported pair (`boundary`, `transform`) is the pair of lowest energy among those the
/// alternation produced: `transform` is the Horn fit of the loop `fitted_on`, and `boundary` is
/// a globally cheapest enclosing loop for `transform` (with `Loop_search::EXACT`), so `energy`
/// is the exact optimum of `E(·, transform)` (of its weighted form with `feature_proximity`;
/// not after `clip_loop_ears`).
template <typename TriangleMesh, typename Kernel>
struct Optimal_boundary
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;

  /// the loop `∂Ω` in order, `target(halfedges[i]) == source(halfedges[i+1])` cyclically, with
  /// the enclosed region `Ω` on its left
  std::vector<halfedge_descriptor> halfedges;
  /// `vertices[i] == source(halfedges[i])`
  std::vector<vertex_descriptor> vertices;
  /// the faces of `Ω`: the feature and the part of the band inside the loop
  std::vector<face_descriptor> enclosed_faces;
  /// the similarity the loop was searched with, `q ≈ s R p + t`
  Similarity_transformation_3<Kernel> transform;
  /// the loop `transform` was fitted on: equal to `vertices` when the reported pair is the fixed
  /// point itself, the previous loop when an earlier pair had a lower energy (the Horn fit does
  /// not minimise `E`, so the fixed-point pair is not always the best one seen)
  std::vector<vertex_descriptor> fitted_on;
  /// the Horn fit of the loop `vertices` itself (`transform` when `fitted_on == vertices`): the
  /// similarity that the pinned loop undergoes, whose scale the deformation uses
  Similarity_transformation_3<Kernel> loop_transform;
  /// `E(boundary, transform) = Σ ‖s R e − e*‖ · |e|` over the loop's edges (the paper's energy,
  /// also with `feature_proximity`)
  double energy = (std::numeric_limits<double>::infinity)();
  /// the energy `E(L_{k+1}, T_k)` of every iteration `k`, `T_k` fitted on `L_k`, `L_0 = ∂Ω0`
  /// (weighted as minimised, with `feature_proximity`)
  std::vector<double> energy_history;
  /// the number of loop searches done
  std::size_t iterations = 0;
  /// `true` if the alternation reached a fixed point (the loop found equals the loop fitted on);
  /// the reported pair is still the one of lowest energy seen, see `fitted_on`
  bool converged = false;
  /// `true` if the alternation came back to an earlier loop that was not a fixed point (a cycle)
  bool cycle_detected = false;
};

/// \ingroup PkgPoissonMeshMergingRef
/// The defaults of the named parameters of `compute_optimal_boundary()`, shared by `merge_meshes()`
/// and the command-line tool.
struct Optimal_boundary_defaults
{
  /// `number_of_iterations`: the cap of the alternation, which stops earlier at its fixed point
  /// or a cycle
  static constexpr std::size_t number_of_iterations = 50;
  /// `clip_loop_ears`
  static constexpr bool clip_loop_ears = false;
  /// `feature_proximity`: the paper's energy
  static constexpr double feature_proximity = 0.;
};

/// \ingroup PkgPoissonMeshMergingRef
/// The largest accepted `feature_proximity`: its factor next to the feature, 11^64 (about 4e66),
/// keeps every weighted loop cost far from overflow.
constexpr double max_feature_proximity = 64.;

namespace internal {

struct No_progress_visitor
{
  void operator()(std::size_t /*iteration*/, double /*energy*/) const {}
};

// the loop's edges as a sorted list: two loops are the same iff their keys are equal
template <typename TriangleMesh>
std::vector<int> loop_key(const Annulus_loop_searcher<TriangleMesh>& searcher,
                          const TriangleMesh& tm,
                          const std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>& hs)
{
  std::vector<int> key;
  key.reserve(hs.size());
  for(auto h : hs) key.push_back(searcher.edge_id(edge(h, tm)));
  std::sort(key.begin(), key.end());
  return key;
}


// grows `set` from the faces of `stack` (already in it) across every halfedge `h` of a face of
// the set whose opposite face `g` satisfies `may_enter(h, g)`
template <typename TriangleMesh, typename MayEnter>
void flood_fill(const TriangleMesh& tm, Face_set<TriangleMesh>& set,
                std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor> stack,
                const MayEnter& may_enter)
{
  while(!stack.empty()) {
    const auto f = stack.back();
    stack.pop_back();
    for(auto h : halfedges_around_face(halfedge(f, tm), tm)) {
      const auto g = face(opposite(h, tm), tm);
      if(may_enter(h, g) && set.insert(g)) stack.push_back(g);
    }
  }
}

// Shortest-path distances along the edges of `band` from `sources` (Dijkstra, by hand: the
// band's vertices are a subset of the mesh's, numbered by `id(v)`, their position in
// `band.vertices`).
template <typename TriangleMesh, typename LocalId, typename PointOf>
std::vector<double> band_distances(
  const TriangleMesh& tm, const Band<TriangleMesh>& band, const LocalId& id,
  const std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>& sources,
  const PointOf& point)
{
  const Face_set<TriangleMesh> band_set(tm, band.faces);
  std::vector<std::vector<std::pair<std::size_t, double> > > adjacent(band.vertices.size());
  for(auto e : band_set.edges()) {
    const auto h = halfedge(e, tm);
    const std::size_t a = id(source(h, tm)), b = id(target(h, tm));
    const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(point(source(h, tm)), point(target(h, tm)))));
    adjacent[a].emplace_back(b, l);
    adjacent[b].emplace_back(a, l);
  }
  std::vector<double> d(band.vertices.size(), (std::numeric_limits<double>::infinity)());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  for(auto h : sources) {
    const std::size_t a = id(source(h, tm));
    d[a] = 0.;
    queue.emplace(0., a);
  }
  while(!queue.empty()) {
    const Entry top = queue.top();
    queue.pop();
    if(top.first > d[top.second]) continue;
    for(const auto& [b, l] : adjacent[top.second])
      if(top.first + l < d[b]) { d[b] = top.first + l; queue.emplace(d[b], b); }
  }
  return d;
}

// The relative position across the band of each edge of `searcher`: the mean of
// t = d_f / (d_f + d_0) at its two vertices (d_f, d_0: distances along band edges to ∂Ωf and to
// ∂Ω0; t = 0 on ∂Ωf, 1 on ∂Ω0). It does not depend on the feature proximity: the callers that
// search one band at several proximities compute it once.
template <typename TriangleMesh, typename Searcher, typename PointOf>
std::vector<double> band_edge_positions(const TriangleMesh& tm, const Band<TriangleMesh>& band,
                                        const Searcher& searcher, const PointOf& point)
{
  // the band vertices' positions in `band.vertices`, by vertex index (not a hash map: 1M-vertex bands)
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  std::vector<std::size_t> position;
  for(std::size_t i = 0; i < band.vertices.size(); ++i) {
    const std::size_t k = std::size_t(get(vim, band.vertices[i]));
    if(k >= position.size()) position.resize((std::max)(k + 1, 2 * position.size()));
    position[k] = i;
  }
  const auto id = [&](typename boost::graph_traits<TriangleMesh>::vertex_descriptor v) {
    return position[std::size_t(get(vim, v))];
  };
  const std::vector<double> d_f = band_distances(tm, band, id, band.inner_border, point);
  const std::vector<double> d_0 = band_distances(tm, band, id, band.outer_border, point);
  auto t = [&](std::size_t i) { return d_f[i] + d_0[i] > 0. ? d_f[i] / (d_f[i] + d_0[i]) : 0.; };
  std::vector<double> edge_position(searcher.number_of_edges());
  for(std::size_t i = 0; i < edge_position.size(); ++i) {
    const auto h = halfedge(searcher.edges()[i], tm);
    edge_position[i] = 0.5 * (t(id(source(h, tm))) + t(id(target(h, tm))));
  }
  return edge_position;
}

// The factor of each edge for `feature_proximity = alpha > 0`, from the edges' positions t_e
// across the band (band_edge_positions()): ((1 + c) / (t_e + c))^alpha with c = 0.1, 1 on ∂Ω0,
// 11^alpha next to the feature.
inline std::vector<double> feature_proximity_factors(const std::vector<double>& edge_position, double alpha)
{
  constexpr double c = 0.1;
  std::vector<double> factor(edge_position.size());
  for(std::size_t i = 0; i < factor.size(); ++i) factor[i] = std::pow((1. + c) / (edge_position[i] + c), alpha);
  return factor;
}

// the loop searcher of `band` (as extract_band() returned it), for compute_optimal_boundary_of_band()
template <typename TriangleMesh>
Annulus_loop_searcher<TriangleMesh> band_loop_searcher(const TriangleMesh& tm, const Band<TriangleMesh>& band)
{
  return Annulus_loop_searcher<TriangleMesh>(tm, band.faces, band.inner_border.front());
}

// The boundary alternation of compute_optimal_boundary_of_band() on one band: the loop searcher
// of the band, the edge vectors e, e* and lengths |e| of every band edge (once), the factors of
// the feature proximity, and the weighted edge costs w of the current fit
template <typename TriangleMesh, typename K, typename VertexPointMap, typename CorrespondenceMap>
class Boundary_alternation
{
  using GT = boost::graph_traits<TriangleMesh>;
  using Vector_3 = typename K::Vector_3;
  using Point_3 = typename K::Point_3;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using vertex_descriptor = typename GT::vertex_descriptor;

public:
  using Result = Optimal_boundary<TriangleMesh, K>;

  // `prototype`, if not null, is the band's searcher as built and not yet searched (copied: the
  // copy is much cheaper than building it again); `edge_position`, if not null, its edges'
  // band_edge_positions() with `vpm`
  Boundary_alternation(const TriangleMesh& tm, const Band<TriangleMesh>& band, const VertexPointMap& vpm,
                       const CorrespondenceMap& correspondence, Loop_search mode, double alpha,
                       const Annulus_loop_searcher<TriangleMesh>* prototype,
                       const std::vector<double>* edge_position = nullptr)
    : tm(tm), band(band), vpm(vpm), correspondence(correspondence), mode(mode),
      searcher(prototype ? Annulus_loop_searcher<TriangleMesh>(*prototype) : band_loop_searcher(tm, band)),
      m(searcher.number_of_edges()), e_src(m), e_tgt(m),
      length(m), w(m)
  {
    for(std::size_t i = 0; i < m; ++i) {
      const halfedge_descriptor h = halfedge(searcher.edges()[i], tm);
      e_src[i] = point(target(h, tm)) - point(source(h, tm));
      e_tgt[i] = corresponding(target(h, tm)) - corresponding(source(h, tm));
      length[i] = std::sqrt(CGAL::to_double(e_src[i].squared_length()));
    }
    if(alpha > 0.)
      factor = feature_proximity_factors(
        edge_position ? *edge_position
                      : band_edge_positions(tm, band, searcher, [this](vertex_descriptor v) { return point(v); }),
        alpha);
    else
      factor.assign(m, 1.);
    if(mode == Loop_search::PAPER) cut_lengths = length;
  }

  /// the similarity fitted on the loop's points and their correspondents; throws for a loop of
  /// zero length
  Similarity_transformation_3<K> fit(const std::vector<vertex_descriptor>& loop) const
  {
    std::vector<Point_3> p, q;
    double loop_length = 0.;
    for(vertex_descriptor v : loop) { p.push_back(point(v)); q.push_back(corresponding(v)); }
    for(std::size_t i = 0; i < p.size(); ++i) loop_length += std::sqrt(CGAL::squared_distance(p[i], p[(i + 1) % p.size()]));
    if(!(loop_length > 0.))
      throw Invalid_input(Error_code::DEGENERATE_INPUT, "a loop of the band (" + std::to_string(loop.size()) +
                          " vertices) has zero length: its vertices coincide; the band's geometry is degenerate");
    return fit_similarity_transformation(p, q, parameters::geom_traits(K()));
  }

  /// the alternation from ∂Ω0 into `result`: up to `max_iterations` loop searches, each on the
  /// weights of the similarity fitted on the previous loop, the cheapest loop kept, until a loop
  /// comes back; with no iteration, ∂Ω0 with the T fitted on it
  template <typename Visitor>
  void alternate(std::size_t max_iterations, const Visitor& visitor, Result& result)
  {
    double weighted_energy = (std::numeric_limits<double>::infinity)(); // of the reported pair
    std::vector<halfedge_descriptor> loop = band.outer_border; // Ω0 on their left
    std::vector<vertex_descriptor> loop_vertices;
    for(halfedge_descriptor h : loop) loop_vertices.push_back(source(h, tm));
    std::map<std::vector<int>, std::size_t> seen;
    seen.emplace(loop_key(searcher, tm, loop), 0);

    if(max_iterations == 0) { // the unoptimized boundary: ∂Ω0 with the T fitted on it
      result.transform = fit(loop_vertices);
      set_weights(result.transform);
      result.halfedges = loop;
      result.vertices = loop_vertices;
      result.fitted_on = loop_vertices;
      weighted_energy = energy_of(loop);
    }
    for(std::size_t it = 1; it <= max_iterations; ++it) {
      const Similarity_transformation_3<K> T = fit(loop_vertices);
      set_weights(T);
      std::vector<halfedge_descriptor> next_loop = search_from(loop);
      const double E = energy_of(next_loop);
      result.energy_history.push_back(E);
      result.iterations = it;
      visitor(it, E);
      if(E < weighted_energy) {
        weighted_energy = E;
        result.transform = T;
        result.halfedges = next_loop;
        result.fitted_on = loop_vertices;
        result.vertices.clear();
        for(halfedge_descriptor h : next_loop) result.vertices.push_back(source(h, tm));
      }
      const std::vector<int> key = loop_key(searcher, tm, next_loop);
      auto previous = seen.find(key);
      if(previous != seen.end()) {
        if(previous->second + 1 == it) result.converged = true; // same loop as the one fitted on
        else result.cycle_detected = true;
        break;
      }
      seen.emplace(key, it);
      loop = std::move(next_loop);
      loop_vertices.clear();
      for(halfedge_descriptor h : loop) loop_vertices.push_back(source(h, tm));
    }
  }

  /// the paper's energy of the loop `hs` under `T`, unweighted
  double paper_energy(const Similarity_transformation_3<K>& T, const std::vector<halfedge_descriptor>& hs) const
  {
    double energy = 0.;
    for(halfedge_descriptor h : hs) {
      const std::size_t i = searcher.edge_id(edge(h, tm));
      energy += T.edge_deviation(e_src[i], e_tgt[i]) * length[i];
    }
    return energy;
  }

private:
  Point_3 point(vertex_descriptor v) const
  {
    const auto& p = get(vpm, v);
    return Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  Point_3 corresponding(vertex_descriptor v) const
  {
    const auto& q = get(correspondence, v);
    return Point_3(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  }
  // w: the weighted edge costs the search minimises (the paper's with alpha = 0)
  void set_weights(const Similarity_transformation_3<K>& T)
  {
    for(std::size_t i = 0; i < m; ++i) w[i] = T.edge_deviation(e_src[i], e_tgt[i]) * length[i] * factor[i];
  }
  double energy_of(const std::vector<halfedge_descriptor>& hs) const
  {
    double E = 0.;
    for(halfedge_descriptor h : hs) E += w[searcher.edge_id(edge(h, tm))];
    return E;
  }
  // the cheapest enclosing loop on the current weights
  std::vector<halfedge_descriptor> search_from(const std::vector<halfedge_descriptor>& loop)
  {
    if(mode == Loop_search::EXACT) {
      // The current loop is feasible: only a strictly cheaper one may replace it, which also
      // keeps the alternation from jumping between loops of equal energy.
      Enclosing_loop<TriangleMesh> found = searcher.search(w, w, energy_of(loop));
      return found.halfedges.empty() ? loop : std::move(found.halfedges);
    }
    return searcher.search(w, cut_lengths).halfedges;
  }

  const TriangleMesh& tm;
  const Band<TriangleMesh>& band;
  const VertexPointMap vpm;
  const CorrespondenceMap correspondence;
  const Loop_search mode;
  Annulus_loop_searcher<TriangleMesh> searcher;
  const std::size_t m;
  std::vector<Vector_3> e_src, e_tgt;
  std::vector<double> length, w, factor, cut_lengths;
};

// Clips the ears of `result`'s loop. An ear: a band face with two consecutive loop edges
// a -> b -> c on its side (Ω is on the left of the loop). Its three corners are pinned, so it
// takes the shape of their target points, however thin; the loop is shortened to a -> c (b leaves
// Ω: the face was its only one inside), until no ear is left.
template <typename TriangleMesh, typename FaceRange, typename K>
void clip_optimal_loop_ears(const TriangleMesh& tm, const FaceRange& feature_faces,
                            Optimal_boundary<TriangleMesh, K>& result)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  const Face_set<TriangleMesh> feature(tm, feature_faces);
  auto& hs = result.halfedges;
  for(bool clipped = true; clipped && hs.size() > 3;) {
    clipped = false;
    for(std::size_t i = 0; i < hs.size() && hs.size() > 3; ++i) {
      const std::size_t j = (i + 1) % hs.size();
      const face_descriptor f = face(hs[i], tm);
      if(f != face(hs[j], tm) || feature.contains(f)) continue;
      hs[i] = opposite(next(hs[j], tm), tm); // a -> c
      hs.erase(hs.begin() + static_cast<std::ptrdiff_t>(j));
      clipped = true;
    }
  }
  result.vertices.clear();
  for(auto h : hs) result.vertices.push_back(source(h, tm));
}

// Ω into `result.enclosed_faces`: the feature and the band faces reached from it without
// crossing the loop
template <typename TriangleMesh, typename FaceRange1, typename FaceRange2, typename K>
void enclose_optimal_loop(const TriangleMesh& tm, const FaceRange1& roi_faces, const FaceRange2& feature_faces,
                          Optimal_boundary<TriangleMesh, K>& result)
{
  using GT = boost::graph_traits<TriangleMesh>;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  Face_set<TriangleMesh> roi(tm, roi_faces), enclosed(tm, feature_faces);
  std::unordered_set<typename GT::edge_descriptor> wall;
  for(halfedge_descriptor h : result.halfedges) wall.insert(edge(h, tm));
  flood_fill(tm, enclosed, enclosed.faces(), [&](halfedge_descriptor h, face_descriptor g) {
    return !wall.count(edge(h, tm)) && roi.contains(g);
  });
  result.enclosed_faces = enclosed.faces();
}

// compute_optimal_boundary() on `band`, the band of `roi_faces` and `feature_faces` that
// extract_band() returned: callers that search many boundaries of the same band (the rotation
// search, the automatic choice's candidates) extract it once, and build its loop searcher once
// (`band_loop_searcher()`, passed as `searcher`: building it was about 30% of a rotation search
// on a 96K-vertex band, a copy is a few memcpy); null: built here. Without `enclose`, the result's
// `enclosed_faces` stay empty (the rotation search needs only the energy and the transform; the
// flood fill over Ω0, for the 20 angles and the 7 candidates, was 1.9% of a merge's processor
// time at 126K region vertices). `edge_position`, if not null, is the searcher's edges'
// band_edge_positions() with the vertex point map of `np`, which the boundaries at several feature
// proximities share; null: computed here when the feature proximity is positive.
template <typename TriangleMesh, typename FaceRange1, typename FaceRange2, typename CorrespondenceMap,
          typename NamedParameters>
Optimal_boundary<TriangleMesh, typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
compute_optimal_boundary_of_band(const TriangleMesh& tm, const Band<TriangleMesh>& band,
                                 const FaceRange1& roi_faces, const FaceRange2& feature_faces,
                                 CorrespondenceMap correspondence, const NamedParameters& np,
                                 const Annulus_loop_searcher<TriangleMesh>* searcher = nullptr,
                                 bool enclose = true, const std::vector<double>* edge_position = nullptr)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using K = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Result = Optimal_boundary<TriangleMesh, K>;

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const long long requested_iterations =
    choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                     static_cast<long long>(Optimal_boundary_defaults::number_of_iterations));
  if(requested_iterations < 0)
    throw Invalid_input(Error_code::INVALID_PARAMETER, "number_of_iterations must be >= 0");
  const std::size_t max_iterations = static_cast<std::size_t>(requested_iterations);
  const Loop_search mode =
    choose_parameter(get_parameter(np, internal_np::loop_search), Enclosing_loop_defaults::loop_search);
  const auto visitor = choose_parameter(get_parameter(np, CGAL::internal_np::visitor),
                                        No_progress_visitor());

  const bool clip_ears = choose_parameter(get_parameter(np, internal_np::clip_loop_ears),
                                          Optimal_boundary_defaults::clip_loop_ears);
  const double alpha = choose_parameter(get_parameter(np, internal_np::feature_proximity),
                                        Optimal_boundary_defaults::feature_proximity);
  if(!(alpha >= 0. && alpha <= max_feature_proximity))
    throw Invalid_input(Error_code::INVALID_PARAMETER, "feature_proximity must be from 0 to " +
                        number_to_string(max_feature_proximity) + ", not " +
                        number_to_string(alpha));

  check_correspondence(tm, band, correspondence, np);
  Boundary_alternation<TriangleMesh, K, std::remove_const_t<decltype(vpm)>, CorrespondenceMap> alternation(
    tm, band, vpm, correspondence, mode, alpha, searcher, edge_position);
  Result result;
  alternation.alternate(max_iterations, visitor, result);
  if(clip_ears && max_iterations > 0) clip_optimal_loop_ears(tm, feature_faces, result);
  result.loop_transform = result.fitted_on == result.vertices ? result.transform : alternation.fit(result.vertices);
  result.energy = alternation.paper_energy(result.transform, result.halfedges); // the paper's energy, unweighted
  if(enclose) enclose_optimal_loop(tm, roi_faces, feature_faces, result);
  return result;
}


} // namespace internal

/// \ingroup PkgPoissonMeshMergingRef
/// computes the optimal merging boundary of the paper (§4): a closed loop of edges of the band
/// `Ω0 \ Ωf` that encloses the feature and whose change towards its corresponding points is
/// closest to a similarity.
///
/// Starting from `∂Ω0`, the function alternates (1) the fit of a similarity `T` to the current
/// loop's vertices and their corresponding points (`fit_similarity_transformation()`: Horn 1987
/// rotation, scale `Σ|e*| / Σ|e|` over the loop's edges) and (2) the cheapest enclosing loop for
/// `T`, the edge `e = (u,v)` costing `‖s R (p_v − p_u) − (q_v − q_u)‖ · ‖p_v − p_u‖`
/// (`shortest_enclosing_loop()`), until the loop no longer changes or `number_of_iterations`
/// searches were done. The energy is not monotone along the alternation and it can cycle; the
/// function stops when a loop comes back, and returns the pair (loop, `T`) of lowest energy.
/// With `number_of_iterations = 0` it returns `∂Ω0` and the `T` fitted on it (the unoptimized
/// boundary).
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangles)
/// \tparam FaceRange1, FaceRange2 ranges of `face_descriptor`
/// \tparam CorrespondenceMap a model of `ReadablePropertyMap` from `vertex_descriptor` to a
///         point of the kernel; read for the band vertices only (a non-finite point: missing)
///
/// \param tm the source mesh
/// \param roi_faces `Ω0`, a topological disk
/// \param feature_faces `Ωf ⊂ Ω0`, connected with one border, not touching `∂Ω0`
/// \param correspondence the point `q_v` on the target of each band vertex `v`
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDefault{the kernel of the vertex points}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the maximal number of loop searches}
///     \cgalParamDefault{50}
///   \cgalParamNEnd
///   \cgalParamNBegin{loop_search}
///     \cgalParamDescription{`Loop_search::EXACT` (the globally cheapest loop for each `T`) or
///       `Loop_search::PAPER` (the paper's search, not always the cheapest)}
///     \cgalParamDefault{`Loop_search::EXACT`}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_proximity}
///     \cgalParamDescription{an exponent `α >= 0` that makes deviations near the feature cost more:
///       the loop search minimises `Σ ‖s R e − e*‖ · |e| · ((1 + 0.1) / (t_e + 0.1))^α`, where
///       `t_e` is the edge's relative position `d_f / (d_f + d_0)` across the band (`d_f`, `d_0`:
///       distances along band edges to `∂Ωf` and `∂Ω0`; 0 on `∂Ωf`, 1 on `∂Ω0`). A loop next to
///       the feature leaves the deformation no room to spread its error out before the feature;
///       a larger `α` trades some energy for distance (`merge_meshes()` tries several).
///       `energy` is still the paper's energy of the loop found; `energy_history` holds the
///       weighted energies minimised.}
///     \cgalParamDefault{0 (the paper's energy)}
///   \cgalParamNEnd
///   \cgalParamNBegin{clip_loop_ears}
///     \cgalParamDescription{if `true`, the loop found is then shortened across every band face
///       that has two consecutive loop edges (an ear: its three corners would be pinned, and it
///       would take the shape of their corresponding points, however thin), repeatedly; `energy`
///       and `loop_transform` are those of the shortened loop, `transform` is unchanged. Not
///       applied with `number_of_iterations = 0` (`∂Ω0` as it is).}
///     \cgalParamDefault{`false` (the exact optimum)}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{called as `visitor(iteration, energy)` after each search}
///     \cgalParamDefault{no call}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map, face_index_map}
///     \cgalParamDescription{the indices reported in errors}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input as `extract_band()` and `check_correspondence()` do, for bad regions
///         or a missing corresponding point; `DEGENERATE_INPUT` if a loop has zero length;
///         `INVALID_PARAMETER` for a negative `number_of_iterations` or a negative or non-finite `feature_proximity`.
template <typename TriangleMesh, typename FaceRange1, typename FaceRange2,
          typename CorrespondenceMap,
          typename NamedParameters = parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
Optimal_boundary<TriangleMesh, GeomTraits>
#else
Optimal_boundary<TriangleMesh, typename GetGeomTraits<TriangleMesh, NamedParameters>::type>
#endif
compute_optimal_boundary(const TriangleMesh& tm, const FaceRange1& roi_faces,
                         const FaceRange2& feature_faces, CorrespondenceMap correspondence,
                         const NamedParameters& np = parameters::default_values())
{
  const Band<TriangleMesh> band = extract_band(tm, roi_faces, feature_faces, np);
  return internal::compute_optimal_boundary_of_band(tm, band, roi_faces, feature_faces, correspondence, np);
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_OPTIMAL_BOUNDARY_H
