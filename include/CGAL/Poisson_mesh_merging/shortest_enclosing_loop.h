// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The cheapest simple cycle of an annulus that separates its two borders, for non-negative edge
// weights. The search opens the annulus along a cut path and joins the two copies of every cut
// vertex by a shortest path (the paper, §4.2). With the cut taken as a shortest path under the
// loop weights themselves, some optimal loop crosses the cut once (Itai and Shiloach 1979), so the
// search is globally optimal. The shortest paths are goal-directed (A* with the landmark bounds
// of Goldberg and Harrelson 2005, the landmarks being the ends of the cut), and only those of the
// cut vertices whose lower bound does not exceed the best loop are searched; where that would
// cost more than a fraction of the band, a divide and conquer on the cut (Reif 1983) finishes
// the search with the same bounds. Written by hand: no library offers the cut-open search, and
// Boost.Graph's Dijkstra cannot stop at its target or be rerun on a sub-region without
// re-initialising every vertex.

#ifndef CGAL_POISSON_MESH_MERGING_SHORTEST_ENCLOSING_LOOP_H
#define CGAL_POISSON_MESH_MERGING_SHORTEST_ENCLOSING_LOOP_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/parameters.h>
#include <CGAL/Poisson_mesh_merging/internal/face_set.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// A closed loop of band edges, as returned by `shortest_enclosing_loop()`.
template <typename TriangleMesh>
struct Enclosing_loop
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;

  /// the loop's halfedges in order, `target(halfedges[i]) == source(halfedges[i+1])` cyclically;
  /// oriented so that the side of the inner border is on their left
  std::vector<halfedge_descriptor> halfedges;
  /// `vertices[i] == source(halfedges[i])`; every vertex at most once (the loop is simple)
  std::vector<vertex_descriptor> vertices;
  /// the sum of the weights of the loop's edges
  double cost = (std::numeric_limits<double>::infinity)();
  /// the cut path used by the search, from the outer border to the inner border
  std::vector<vertex_descriptor> cut;
};

/// \ingroup PkgPoissonMeshMergingRef
/// The defaults of the named parameters of `shortest_enclosing_loop()`, which the functions that
/// call it (`compute_optimal_boundary()`, `merge_meshes()`) and the command-line tool share.
struct Enclosing_loop_defaults
{
  /// `loop_search`: the globally optimal search
  static constexpr Loop_search loop_search = Loop_search::EXACT;
};

namespace internal {

// Dijkstra (or A*, with a heuristic) on a compressed (CSR) graph, with a 4-ary heap that holds
// each node once (decrease-key: a heap of at most n entries, about half the work of a heap of
// stale entries). The per-node state carries the stamp of the run that wrote it, so that a run
// starts in O(1) instead of O(n): the loop search runs it once per cut vertex on one graph (or on
// sub-regions of it), and each run must cost only what it visits.
class Bounded_dijkstra
{
public:
  static constexpr double infinity = (std::numeric_limits<double>::infinity)();

  // makes room for `n` nodes (state of earlier runs is kept or discarded, it is never read)
  void resize(std::size_t n)
  {
    if(m_state.size() < n) m_state.resize(n, Node_state{infinity, -1, 0, -1});
  }

  // no heuristic: a plain Dijkstra
  struct No_heuristic {};
  // nothing to do when a node gets a new predecessor
  struct No_relax_visitor {};
  // no node ends the run early
  struct No_goal {};

  // Distances from the sources, stopping when `target` is settled (target < 0: never) or when
  // the smallest key reaches `bound`, through the arcs `a` with `allowed(a)`. Returns
  // dist(target), infinity if not reached below the bound. Ties are settled by node id.
  // With a heuristic h (a lower bound on the distance from each node to `target`), the key of a
  // node is its distance plus h (A*); a node whose distance decreases after it was settled is
  // queued again, so that an admissible h that is not exactly consistent (rounding) stays exact.
  // `relaxed(u, v)` is called whenever node v gets settled node u as its predecessor.
  // Without a heuristic, `goal(u)` is asked of each node u settled: once one is a goal, the run
  // settles the other nodes at its distance and stops (so that every goal at the smallest
  // distance is settled, with the distances and predecessors of the full run).
  template <typename Graph, typename ArcFilter, typename Heuristic = No_heuristic,
            typename RelaxVisitor = No_relax_visitor, typename Goal = No_goal>
  double run(const Graph& g, const int* sources_begin, const int* sources_end, int target,
             double bound, const ArcFilter& allowed, const Heuristic& h = Heuristic(),
             const RelaxVisitor& relaxed = RelaxVisitor(), const Goal& goal = Goal())
  {
    constexpr bool plain = std::is_same<Heuristic, No_heuristic>::value;
    static_assert(plain || std::is_same<Goal, No_goal>::value, "goals are for plain runs");
    if(++m_stamp == 0) { // wrapped around: forget every stamp
      for(Node_state& s : m_state) s.stamp = 0;
      m_stamp = 1;
    }
    m_heap.clear();
    m_settled = 0;
    m_stopped = false;
    const std::size_t settle_limit = m_settle_limit;
    m_settle_limit = (std::numeric_limits<std::size_t>::max)();
    for(const int* it = sources_begin; it != sources_end; ++it) {
      const int s = *it;
      Node_state& st = state(s);
      if(st.dist == 0.) continue; // a repeated source
      st.dist = 0.;
      st.pred_arc = -1;
      if constexpr(plain) push(0., s);
      else push(h(s), s);
    }
    while(!m_heap.empty()) {
      const Entry top = m_heap.front();
      pop();
      if(top.dist >= bound) break;
      const int u = top.node;
      const double d = plain ? top.dist : m_state[u].dist;
      if(++m_settled > settle_limit) {
        m_stopped = true;
        break;
      }
      if(u == target) return d;
      if constexpr(!std::is_same<Goal, No_goal>::value)
        if(goal(u)) bound = std::nextafter(d, infinity); // the keys above d stop it
      const int end = g.offsets[u + 1];
      for(int a = g.offsets[u]; a < end; ++a) {
        if(!allowed(a)) continue;
        const int v = g.heads[a];
        const double nd = d + g.weights[a];
        Node_state& sv = state(v);
        if(nd < sv.dist) { // without a heuristic, v is not settled: weights are non-negative
          sv.dist = nd;
          sv.pred_arc = a;
          if constexpr(!std::is_same<RelaxVisitor, No_relax_visitor>::value) relaxed(u, v);
          double key = nd;
          if constexpr(!plain) key += h(v);
          if(sv.heap_position >= 0) sift_up(std::size_t(sv.heap_position), Entry{key, v});
          else push(key, v);
        }
      }
    }
    return infinity;
  }

  template <typename Graph, typename ArcFilter, typename Heuristic = No_heuristic>
  double run(const Graph& g, const std::vector<int>& sources, int target, double bound,
             const ArcFilter& allowed, const Heuristic& h = Heuristic())
  {
    return run(g, sources.data(), sources.data() + sources.size(), target, bound, allowed, h);
  }

  template <typename Graph>
  double run(const Graph& g, const std::vector<int>& sources, int target, double bound)
  {
    return run(g, sources, target, bound, [](int) { return true; });
  }

  // the state of the last run; nodes it did not reach are at infinity
  double distance(int v) const { return m_state[v].stamp == m_stamp ? m_state[v].dist : infinity; }
  int predecessor_arc(int v) const { return m_state[v].stamp == m_stamp ? m_state[v].pred_arc : -1; }
  // the number of nodes the last run settled (a node settled again counts again)
  std::size_t settled_in_last_run() const { return m_settled; }
  // the next run stops (returning infinity, with stopped() true) when it would settle more than
  // `limit` nodes
  void set_settle_limit(std::size_t limit) { m_settle_limit = limit; }
  bool stopped() const { return m_stopped; }

private:
  struct Node_state
  {
    double dist;
    int pred_arc;
    unsigned stamp;
    int heap_position; // while queued
  };
  struct Entry
  {
    double dist;
    int node;
    // the heap's order: by key (the distance, plus the heuristic if any), ties by node id
    bool operator<(const Entry& o) const { return dist < o.dist || (dist == o.dist && node < o.node); }
  };

  Node_state& state(int v)
  {
    Node_state& s = m_state[v];
    if(s.stamp != m_stamp) s = Node_state{infinity, -1, m_stamp, -1};
    return s;
  }
  void place(std::size_t i, const Entry& e)
  {
    m_heap[i] = e;
    m_state[e.node].heap_position = int(i);
  }
  // moves `e` from position i towards the root to its place
  void sift_up(std::size_t i, const Entry& e)
  {
    while(i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if(!(e < m_heap[parent])) break;
      place(i, m_heap[parent]);
      i = parent;
    }
    place(i, e);
  }
  void push(double d, int v)
  {
    m_heap.push_back(Entry{d, v});
    sift_up(m_heap.size() - 1, Entry{d, v});
  }
  // removes the root
  void pop()
  {
    m_state[m_heap.front().node].heap_position = -1;
    const Entry last = m_heap.back();
    m_heap.pop_back();
    const std::size_t n = m_heap.size();
    if(n == 0) return;
    std::size_t i = 0;
    for(;;) {
      const std::size_t first = 4 * i + 1;
      if(first >= n) break;
      std::size_t best = first;
      const std::size_t end = std::min(first + 4, n);
      for(std::size_t c = first + 1; c < end; ++c)
        if(m_heap[c] < m_heap[best]) best = c;
      if(!(m_heap[best] < last)) break;
      place(i, m_heap[best]);
      i = best;
    }
    place(i, last);
  }

  std::vector<Node_state> m_state;
  std::vector<Entry> m_heap;
  unsigned m_stamp = 0;
  std::size_t m_settled = 0;
  std::size_t m_settle_limit = (std::numeric_limits<std::size_t>::max)();
  bool m_stopped = false;
};

// A compressed sparse row graph; `arc_tails` and `arc_edges` describe each arc for path recovery.
struct Csr_graph
{
  std::vector<int> offsets, heads, tails, arc_edges;
  std::vector<double> weights;
  std::vector<unsigned char> arc_forward; // the arc runs like the edge's reference halfedge

  // builds from undirected edges (u, v, weight, edge id); each becomes two arcs
  void build(int number_of_nodes, const std::vector<std::array<int, 3> >& edges,
             const std::vector<double>& edge_weights)
  {
    offsets.assign(number_of_nodes + 1, 0);
    for(const auto& e : edges) {
      ++offsets[e[0] + 1];
      ++offsets[e[1] + 1];
    }
    for(int i = 0; i < number_of_nodes; ++i) offsets[i + 1] += offsets[i];
    const std::size_t m = 2 * edges.size();
    heads.resize(m); tails.resize(m); arc_edges.resize(m); weights.resize(m); arc_forward.resize(m);
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for(std::size_t i = 0; i < edges.size(); ++i) {
      const auto& e = edges[i];
      for(int dir = 0; dir < 2; ++dir) {
        const int from = dir == 0 ? e[0] : e[1], to = dir == 0 ? e[1] : e[0];
        const int a = fill[from]++;
        heads[a] = to; tails[a] = from; arc_edges[a] = e[2];
        weights[a] = edge_weights[i];
        arc_forward[a] = (dir == 0);
      }
    }
  }
};

// The band's combinatorics, built once and reused by every search on it (the optimal-boundary
// alternation searches the same band with new weights at every iteration).
template <typename TriangleMesh>
class Annulus_loop_searcher
{
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using Vertex_index_map = decltype(CGAL::get_initialized_vertex_index_map(std::declval<const TriangleMesh&>()));
  using Face_index_map = decltype(CGAL::get_initialized_face_index_map(std::declval<const TriangleMesh&>()));

  // Local ids of vertices and faces through the mesh's index maps: a vector per kind, -1 outside
  // the band (hash maps would cost several hundred bytes per band vertex). Edges get their id
  // from the first band face that has them, and are found again through their faces.
  template <typename IndexMap, typename Key>
  static int local_id(const std::vector<int>& ids, const IndexMap& map, const Key& k)
  {
    const std::size_t i = static_cast<std::size_t>(get(map, k));
    return i < ids.size() ? ids[i] : -1;
  }
  template <typename IndexMap, typename Key>
  static int insert_id(std::vector<int>& ids, const IndexMap& map, const Key& k, int next)
  {
    const std::size_t i = static_cast<std::size_t>(get(map, k));
    if(i >= ids.size()) ids.resize(std::max<std::size_t>(2 * ids.size(), i + 1), -1);
    if(ids[i] < 0) ids[i] = next;
    return ids[i];
  }
  int vertex_id(vertex_descriptor v) const { return local_id(m_vertex_ids, m_vim, v); }
  int face_id(face_descriptor f) const
  {
    return f == GT::null_face() ? -1 : local_id(m_face_ids, m_fim, f);
  }

public:
  using Loop = Enclosing_loop<TriangleMesh>;

  // `inner_border` is a halfedge of the border of the band that the loops should enclose (it
  // or its opposite); throws Invalid_input(BAND_NOT_ANNULUS) if the faces are not an annulus.
  template <typename FaceRange>
  Annulus_loop_searcher(const TriangleMesh& tm, const FaceRange& band_faces,
                        halfedge_descriptor inner_border)
    : m_tm(tm), m_vim(CGAL::get_initialized_vertex_index_map(tm)),
      m_fim(CGAL::get_initialized_face_index_map(tm))
  {
    Face_set<TriangleMesh> band(tm);
    for(face_descriptor f : band_faces)
      if(f == GT::null_face() || !band.insert(f))
        throw Invalid_input(Error_code::INVALID_FACE, "a band face is null or repeated");
    if(band.size() == 0) throw Invalid_input(Error_code::EMPTY_REGION, "the band has no face");

    // local numbering of faces, corners, vertices and edges
    // faces in mesh index order, so that ties (in the cut, in the heap) and the loop found do not
    // depend on the order of `band_faces`
    m_faces = band.faces();
    std::sort(m_faces.begin(), m_faces.end(), [this](face_descriptor a, face_descriptor b) {
      return get(m_fim, a) < get(m_fim, b);
    });
    for(std::size_t f = 0; f < m_faces.size(); ++f) insert_id(m_face_ids, m_fim, m_faces[f], int(f));
    m_corner_vertex.reserve(3 * m_faces.size());
    for(face_descriptor f : m_faces) {
      halfedge_descriptor h = halfedge(f, tm);
      if(next(next(next(h, tm), tm), tm) != h)
        throw Invalid_input(Error_code::NOT_A_TRIANGLE_MESH, "a band face is not a triangle");
      for(int j = 0; j < 3; ++j, h = next(h, tm)) {
        const int v = insert_id(m_vertex_ids, m_vim, source(h, tm), int(m_vertices.size()));
        if(v == int(m_vertices.size())) m_vertices.push_back(source(h, tm));
        m_corner_vertex.push_back(v);
        m_corner_edge.push_back(-1); // set below, once every face has its id
      }
    }
    for(std::size_t f = 0; f < m_faces.size(); ++f) {
      halfedge_descriptor h = halfedge(m_faces[f], tm);
      for(int j = 0; j < 3; ++j, h = next(h, tm)) {
        const int g = face_id(face(opposite(h, tm), tm));
        if(g >= 0 && g < int(f)) { // the edge got its id from the face across
          m_corner_edge[3 * f + j] = m_corner_edge[corner_of(g, opposite(h, tm))];
        } else {
          m_corner_edge[3 * f + j] = int(m_edges.size());
          m_edges.push_back(edge(h, tm));
        }
      }
    }
    m_edge_corners.assign(m_edges.size(), {-1, -1, -1, -1});
    for(std::size_t f = 0; f < m_faces.size(); ++f) {
      halfedge_descriptor h = halfedge(m_faces[f], tm);
      for(int j = 0; j < 3; ++j, h = next(h, tm)) {
        const int e = m_corner_edge[3 * f + j];
        const int a = int(3 * f + j), b = int(3 * f + (j + 1) % 3); // corners of source, target
        const bool ref = (h == halfedge(m_edges[e], tm));
        auto& c = m_edge_corners[e];
        // c[0], c[1]: corners of the source/target of the reference halfedge in its face;
        // c[2], c[3]: the same vertices in the face of the opposite halfedge
        if(ref) { c[0] = a; c[1] = b; } else { c[2] = b; c[3] = a; }
      }
    }

    // the two borders
    const auto cycles = band.border_cycles();
    if(cycles.size() != 2 || band.euler_characteristic() != 0 ||
       band.number_of_edge_connected_components() != 1)
      throw Invalid_input(Error_code::BAND_NOT_ANNULUS,
                          "the band has " + std::to_string(cycles.size()) +
                            " border cycles and Euler characteristic " +
                            std::to_string(band.euler_characteristic()) +
                            " (an annulus has 2 and 0)");
    int inner = -1;
    for(int c = 0; c < 2; ++c)
      for(halfedge_descriptor h : cycles[c])
        if(h == inner_border || opposite(h, tm) == inner_border) inner = c;
    if(inner < 0)
      throw Invalid_input(Error_code::INVALID_PARAMETER,
                          "the inner border halfedge is not on the border of the band");
    m_side.assign(m_vertices.size(), 0);
    for(int c = 0; c < 2; ++c)
      for(halfedge_descriptor h : cycles[c]) {
        int& s = m_side[vertex_id(source(h, tm))];
        const int mark = (c == inner) ? 2 : 1;
        if(s != 0) // a vertex twice on the borders: the band is pinched there
          throw Invalid_input(Error_code::BAND_NOT_ANNULUS,
                              "a band vertex lies twice on the band's borders (pinched band)");
        s = mark;
        m_border_edges[c == inner ? 1 : 0].push_back(edge_id(edge(h, tm)));
      }

    // primal graph of the band, for the cut
    std::vector<std::array<int, 3> > primal;
    primal.reserve(m_edges.size());
    for(std::size_t e = 0; e < m_edges.size(); ++e) {
      halfedge_descriptor h = halfedge(m_edges[e], tm);
      primal.push_back({vertex_id(source(h, tm)), vertex_id(target(h, tm)), int(e)});
    }
    // built once: a search only writes its weights (the arc's edge id is the band edge) and
    // patches it at the cut into the graph of the opened band (build_opened_graph())
    m_primal.build(int(m_vertices.size()), primal, std::vector<double>(primal.size(), 0.));
    m_corner_node = m_corner_vertex;
    m_cut_index.assign(m_vertices.size(), -1);
  }

  const std::vector<edge_descriptor>& edges() const { return m_edges; }
  const std::vector<vertex_descriptor>& vertices() const { return m_vertices; }
  std::size_t number_of_edges() const { return m_edges.size(); }
  // Scales the work allowed to the goal-directed searches before the divide and conquer takes
  // over (1 by default; for tests: 0 leaves every search to the divide and conquer, a huge
  // value none). The loop found does not depend on it where the cheapest loop is unique.
  void set_goal_directed_budget(double scale) { m_budget_scale = scale; }
  int edge_id(edge_descriptor e) const
  {
    halfedge_descriptor h = halfedge(e, m_tm);
    int f = face_id(face(h, m_tm));
    if(f < 0) {
      h = opposite(h, m_tm);
      f = face_id(face(h, m_tm));
    }
    return f < 0 ? -1 : m_corner_edge[corner_of(f, h)];
  }

  // the corner of band face `f` whose halfedge is `h`
  int corner_of(int f, halfedge_descriptor h) const
  {
    halfedge_descriptor fh = halfedge(m_faces[f], m_tm);
    for(int j = 0; j < 3; ++j, fh = next(fh, m_tm))
      if(fh == h) return 3 * f + j;
    return -1;
  }

  // The cheapest simple separating loop for `weights` (one per edge of edges()). The cut is a
  // shortest path from the outer to the inner border under `cut_weights`. If no loop is cheaper
  // than `upper_bound`, returns a loop with an empty halfedge list.
  Loop search(const std::vector<double>& weights, const std::vector<double>& cut_weights,
              double upper_bound = Bounded_dijkstra::infinity)
  {
    check_weights(weights);
    if(&cut_weights != &weights) check_weights(cut_weights);
    restore_band_graph(); // after an exception in the last search
    m_weights = &weights;
    m_cut = shortest_cut(cut_weights);
    const int K = int(m_cut.size());
    const int F = int(m_faces.size());

    // Node of every face corner in the band opened along the cut: the left copy of a cut
    // vertex keeps the vertex's id, the right copy is N + (its index on the cut).
    for(int i = 0; i < K; ++i) assign_sides(i);
    build_opened_graph(&cut_weights == &weights);
    m_rank.assign(K, 0);
    int next_rank = 0;
    rank_in_recursion(0, K - 1, next_rank);
    m_cut_position.assign(K, 0.);
    for(int i = 0; i + 1 < K; ++i) {
      const halfedge_descriptor h = halfedge(m_vertices[m_cut[i]], m_vertices[m_cut[i + 1]], m_tm).first;
      m_cut_position[i + 1] = m_cut_position[i] + weights[edge_id(edge(h, m_tm))];
    }
    m_best = upper_bound;
    m_best_index = -1;
    m_best_path.clear();
    m_landmarks = 0;

    // Goal-directed searches first (landmark_search()); if they would cost more than the divide
    // and conquer, the divide and conquer finishes (with their lower bounds and heuristics).
    if(!landmark_search()) {
      prepare_divide_and_conquer();
      // Shortest paths from right to left copies of the cut vertices, by divide and conquer on
      // the cut (Reif 1983): the paths of two cut vertices can be taken non-crossing, so once the
      // path of the middle cut vertex is known, each half searches only on its side of that path.
      std::vector<int> all(F);
      for(int f = 0; f < F; ++f) all[f] = f;
      solve(0, K - 1, std::move(all), -1, -1);
    }

    restore_band_graph();

    Loop loop;
    for(int v : m_cut) loop.cut.push_back(m_vertices[v]);
    if(m_best_index < 0) return loop;
    make_simple_loop(m_best_path, int(m_vertices.size()), loop);
    loop.cost = 0.;
    for(halfedge_descriptor h : loop.halfedges) loop.cost += weights[edge_id(edge(h, m_tm))];
    return loop;
  }

private:
  static void check_weights(const std::vector<double>& w)
  {
    for(std::size_t e = 0; e < w.size(); ++e)
      if(!(w[e] >= 0.) || !std::isfinite(w[e]))
        throw Invalid_input(Error_code::INVALID_PARAMETER,
                            "edge weights must be finite and non-negative (band edge " +
                              std::to_string(e) + " has " + std::to_string(w[e]) + ")",
                            e);
  }

  // shortest path (vertex ids) from the outer border to the inner border, touching each border
  // only at its ends
  std::vector<int> shortest_cut(const std::vector<double>& w)
  {
    const int N = int(m_vertices.size());
    Csr_graph& g = m_primal;
    for(std::size_t a = 0; a < g.heads.size(); ++a) g.weights[a] = w[g.arc_edges[a]];
    std::vector<int> sources;
    for(int v = 0; v < N; ++v)
      if(m_side[v] == 1) sources.push_back(v);
    m_dijkstra.resize(N);
    // until the nearest inner border vertices are settled (about half the band)
    m_dijkstra.run(g, sources.data(), sources.data() + sources.size(), -1, Bounded_dijkstra::infinity,
                   [](int) { return true; }, Bounded_dijkstra::No_heuristic(),
                   Bounded_dijkstra::No_relax_visitor(), [this](int v) { return m_side[v] == 2; });
    int t = -1;
    for(int v = 0; v < N; ++v)
      if(m_side[v] == 2 && (t < 0 || m_dijkstra.distance(v) < m_dijkstra.distance(t))) t = v;
    std::vector<int> path;
    for(int v = t; ; v = g.tails[m_dijkstra.predecessor_arc(v)]) {
      path.push_back(v);
      if(m_dijkstra.predecessor_arc(v) < 0) break;
    }
    std::reverse(path.begin(), path.end());
    // with zero weights the path may touch the inner border before its end: stop there
    std::size_t first_inner = 0;
    while(m_side[path[first_inner]] != 2) ++first_inner;
    path.resize(first_inner + 1);
    return path;
  }

  // Gives the corners of cut vertex `m_cut[i]` on the right of the cut (directed from the outer
  // to the inner border) the node N + i, its right copy; those on the left keep the vertex's own
  // node (restore_band_graph() undoes it).
  void assign_sides(int i)
  {
    const std::vector<int>& cut = m_cut;
    const int K = int(cut.size());
    const int right_node = int(m_vertices.size()) + i;
    const bool on_border = (i == 0 || i + 1 == K);
    const vertex_descriptor c = m_vertices[cut[i]];
    const vertex_descriptor back = i > 0 ? m_vertices[cut[i - 1]] : GT::null_vertex();
    // Rotate counter-clockwise through the outgoing halfedges h of c; the wedge after h is
    // face(h). An interior cut vertex: left from the forward cut edge to the backward one, then
    // right. A border end: its band faces form one fan, split by its only cut edge.
    const halfedge_descriptor start =
      halfedge(c, m_vertices[cut[i + 1 < K ? i + 1 : i - 1]], m_tm).first;
    bool right = (i + 1 == K), outside = false;
    halfedge_descriptor h = start;
    do {
      const face_descriptor f = face(h, m_tm);
      const int fid = face_id(f);
      if(fid < 0) {
        if(on_border && !outside) right = !right;
        outside = true;
      } else {
        outside = false;
        if(!on_border && target(h, m_tm) == back) right = true;
        if(right) {
          halfedge_descriptor fh = halfedge(f, m_tm);
          for(int j = 0; j < 3; ++j, fh = next(fh, m_tm))
            if(source(fh, m_tm) == c) {
              m_corner_node[3 * fid + j] = right_node;
              m_patched_corners.push_back(3 * fid + j);
            }
        }
      }
      h = opposite(prev(h, m_tm), m_tm);
    } while(h != start);
  }

  // One directed arc of the opened band: the edge `edge` from node `tail` to node `head`, along
  // the edge's reference halfedge if `forward`.
  // the edge's piece `piece` of the opened band (see build_opened_graph()).
  struct Arc
  {
    int tail, head, edge;
    bool forward;
    int piece;
  };

  // The graph of the opened band, once per search (its nodes depend on the cut), made from the
  // band's graph m_primal by patching its arcs at the cut (restore_band_graph() undoes it): the
  // nodes are the band's vertices (a cut vertex stands for its left copy) and N + i, the right
  // copy of cut vertex i; the arcs are those of the band in place (an arc leaving a cut vertex on
  // the right side of the cut disabled by an infinite weight, an arc entering it there led to
  // the right copy), then the arcs leaving the right copies. Each band edge is one piece of the
  // opened band, an edge of the cut two (one per side: the right one is piece E + k); the arcs of
  // a piece carry its id in `arc_edges`.
  void build_opened_graph(bool same_weights)
  {
    const int N = int(m_vertices.size()), K = int(m_cut.size()), E = int(m_edges.size());
    const int M = 2 * E;
    Csr_graph& g = m_primal;
    const std::vector<double>& w = *m_weights;
    if(!same_weights) // the cut was found with other weights
      for(int a = 0; a < M; ++a) g.weights[a] = w[g.arc_edges[a]];
    for(int i = 0; i < K; ++i) m_cut_index[m_cut[i]] = i;
    // the band edges at the cut, once each, before any patch
    m_cut_edges.clear();
    for(int i = 0; i < K; ++i)
      for(int a = g.offsets[m_cut[i]]; a < g.offsets[m_cut[i] + 1]; ++a) {
        const int j = m_cut_index[g.heads[a]];
        if(j < 0 || j > i) m_cut_edges.push_back(g.arc_edges[a]);
      }
    for(int i = 0; i < K; ++i)
      for(int a = g.offsets[m_cut[i]]; a < g.offsets[m_cut[i] + 1]; ++a) g.weights[a] = Bounded_dijkstra::infinity;
    m_extra_arcs.clear();
    m_second_piece_edge.clear();
    // arc tail -> head of piece `piece` of edge e: in place if the tail is a band vertex
    auto place = [&](int e, int piece, int tail, int head, bool forward) {
      if(tail < N) {
        int a = g.offsets[tail];
        while(g.arc_edges[a] != e) ++a;
        m_patched_heads.push_back({a, g.heads[a]});
        g.heads[a] = head;
        g.weights[a] = w[e];
      } else {
        m_extra_arcs.push_back(Extra_arc{tail, head, piece, forward});
      }
    };
    for(int e : m_cut_edges) {
      const auto& c = m_edge_corners[e];
      // c[0], c[1] (c[2], c[3]): the ends of the reference halfedge in its face (the other face)
      const int* nd = m_corner_node.data();
      const bool joined = c[0] >= 0 && c[2] >= 0 && nd[c[0]] == nd[c[2]] && nd[c[1]] == nd[c[3]];
      for(int k = 0; k < 2; ++k) {
        if(c[2 * k] < 0 || (k == 1 && joined)) continue;
        const int x = nd[c[2 * k]], y = nd[c[2 * k + 1]];
        // an edge of the cut is two pieces: the left one (between band vertices) keeps the
        // edge's arcs and id, the right one (between right copies) gets a new id
        int piece = e;
        if(!joined && c[0] >= 0 && c[2] >= 0 && x >= N) {
          piece = E + int(m_second_piece_edge.size());
          m_second_piece_edge.push_back(e);
        }
        place(e, piece, x, y, true);
        place(e, piece, y, x, false);
      }
    }
    // the arcs leaving the right copies, by copy
    std::sort(m_extra_arcs.begin(), m_extra_arcs.end(),
              [](const Extra_arc& a, const Extra_arc& b) { return a.tail < b.tail || (a.tail == b.tail && a.piece < b.piece); });
    const int X = int(m_extra_arcs.size());
    g.offsets.resize(N + K + 1);
    std::fill(g.offsets.begin() + N + 1, g.offsets.end(), 0);
    for(const Extra_arc& x : m_extra_arcs) ++g.offsets[x.tail + 1];
    for(int i = 0; i < K; ++i) g.offsets[N + i + 1] += g.offsets[N + i];
    g.heads.resize(M + X); g.tails.resize(M + X); g.arc_edges.resize(M + X);
    g.weights.resize(M + X); g.arc_forward.resize(M + X);
    for(int k = 0; k < X; ++k) {
      const Extra_arc& x = m_extra_arcs[k];
      g.heads[M + k] = x.head; g.tails[M + k] = x.tail; g.arc_edges[M + k] = x.piece;
      g.weights[M + k] = w[piece_edge(x.piece)]; g.arc_forward[M + k] = x.forward;
    }
    m_dijkstra.resize(N + K);
  }

  int piece_edge(int piece) const
  {
    const int E = int(m_edges.size());
    return piece < E ? piece : m_second_piece_edge[piece - E];
  }

  // undoes build_opened_graph() and assign_sides(): the band's graph and corner nodes again
  void restore_band_graph()
  {
    Csr_graph& g = m_primal;
    for(auto it = m_patched_heads.rbegin(); it != m_patched_heads.rend(); ++it) g.heads[it->first] = it->second;
    m_patched_heads.clear();
    for(int c : m_patched_corners) m_corner_node[c] = m_corner_vertex[c];
    m_patched_corners.clear();
    for(int v : m_cut) m_cut_index[v] = -1;
    const std::size_t N = m_vertices.size(), M = 2 * m_edges.size();
    g.offsets.resize(N + 1);
    g.heads.resize(M); g.tails.resize(M); g.arc_edges.resize(M); g.weights.resize(M); g.arc_forward.resize(M);
  }

  // the state of the divide and conquer, for the current cut
  void prepare_divide_and_conquer()
  {
    const int K = int(m_cut.size()), F = int(m_faces.size());
    const int* nd = m_corner_node.data();
    // neighbours of the faces in the opened band (-1 across its border and across the cut)
    m_neighbor.assign(3 * F, -1);
    for(std::size_t e = 0; e < m_edges.size(); ++e) {
      const auto& c = m_edge_corners[e];
      if(c[0] >= 0 && c[2] >= 0 && nd[c[0]] == nd[c[2]] && nd[c[1]] == nd[c[3]]) {
        m_neighbor[c[0]] = c[2] / 3; // the corner of a halfedge's source names that halfedge
        m_neighbor[c[3]] = c[0] / 3;
      }
    }
    // the faces beside each arc, for the region filter (a piece beside one face only names it
    // twice): both faces of a joined edge, else the face whose corners are the piece's nodes
    const Csr_graph& g = m_primal;
    m_arc_faces.resize(g.heads.size());
    for(std::size_t a = 0; a < g.heads.size(); ++a) {
      const auto& c = m_edge_corners[piece_edge(g.arc_edges[a])];
      std::array<int, 2>& f = m_arc_faces[a];
      if(c[0] < 0) f = {c[2] / 3, c[2] / 3};
      else if(c[2] < 0) f = {c[0] / 3, c[0] / 3};
      else if(nd[c[0]] == nd[c[2]] && nd[c[1]] == nd[c[3]]) f = {c[0] / 3, c[2] / 3};
      else {
        const int t = g.tails[a], h = g.heads[a];
        const bool first = (nd[c[0]] == t && nd[c[1]] == h) || (nd[c[0]] == h && nd[c[1]] == t);
        f = first ? std::array<int, 2>{c[0] / 3, c[0] / 3} : std::array<int, 2>{c[2] / 3, c[2] / 3};
      }
    }
    m_piece_stamp.assign(m_edges.size() + m_second_piece_edge.size(), -1);
    m_region_stamp = -1;
    m_in_region.assign(F, 0);
    m_blocked.assign(m_edges.size(), 0);
    m_paths.assign(K, {});
    m_path_cost.assign(K, Bounded_dijkstra::infinity);
  }

  // The shortest path (into m_paths[mid]) from the right to the left copy of cut vertex `mid` in
  // the region made of the faces marked in m_in_region and the bounding paths `low`, `high`.
  void find_path(int mid, int low, int high)
  {
    const int N = int(m_vertices.size());
    const int stamp = ++m_region_stamp;
    for(int b : {low, high})
      if(b >= 0)
        for(const Arc& a : m_paths[b]) m_piece_stamp[a.piece] = stamp;
    const Csr_graph& g = m_primal;
    auto in_region = [&](int a) {
      const std::array<int, 2>& f = m_arc_faces[a];
      return m_in_region[f[0]] == 1 || m_in_region[f[1]] == 1 || m_piece_stamp[g.arc_edges[a]] == stamp;
    };
    const int from = N + mid, to = m_cut[mid];
    std::vector<Arc>& path = m_paths[mid];
    const Landmark_heuristic h = heuristic(mid);
    // the first region is the whole opened band: no filter
    const double d = (low < 0 && high < 0)
                       ? m_dijkstra.run(g, &from, &from + 1, to, Bounded_dijkstra::infinity,
                                        [](int) { return true; }, h)
                       : m_dijkstra.run(g, &from, &from + 1, to, Bounded_dijkstra::infinity, in_region, h);
    m_path_cost[mid] = d;
    if(d < Bounded_dijkstra::infinity) {
      read_path(mid, path);
      if(improves(mid, d)) {
        m_best = d;
        m_best_index = mid;
        m_best_path = path;
      }
    }
  }

  // A* heuristic towards the left copy of cut vertex `i` from the landmarks (ALT: the distance
  // from v to the target is at least dist(landmark, v) - dist(landmark, target)), lowered by a
  // margin that covers the rounding of the distances, so that it stays a lower bound.
  struct Landmark_heuristic
  {
    const double* distance[2];
    double offset[2];
    int number;
    double margin;
    double operator()(int v) const
    {
      if(number == 0) return 0.;
      double h = distance[0][v] - offset[0];
      if(number > 1) h = (std::max)(h, distance[1][v] - offset[1]);
      return (std::max)(h - margin, 0.);
    }
  };
  Landmark_heuristic heuristic(int i) const
  {
    Landmark_heuristic h{{nullptr, nullptr}, {0., 0.}, m_landmarks, m_landmark_margin};
    for(int k = 0; k < m_landmarks; ++k) {
      h.distance[k] = m_landmark[k].data();
      h.offset[k] = m_landmark[k][m_cut[i]];
    }
    return h;
  }
  // no loop costing more than this can be the one to return: the best one so far, or the
  // landmarks' trees' upper bound (raised by the rounding margin)
  double pruning_bound() const { return (std::min)(m_best, m_tree_bound + 2. * m_landmark_margin); }
  // a lower bound on the cost of the loop through cut vertex i (the heuristic at its right copy)
  double lower_bound(int i) const { return heuristic(i)(int(m_vertices.size()) + i); }

  // Distances from `node` (the left copy of an end of the cut) over the whole opened band, and the
  // upper bound of their shortest-path tree: a tree path from a left copy l_j to a right copy r_k
  // with no cut vertex in between, closed along the cut, is a separating closed walk, so that
  // the loops of j and k cost at most d(l_j, r_k) + |position(k) - position(j)|.
  void add_landmark(int node)
  {
    const int N = int(m_vertices.size()), K = int(m_cut.size()), n = N + K;
    // the last cut vertex copy before each node on its tree path
    m_label.resize(n);
    m_label[node] = -1;
    auto relaxed = [this, N](int u, int v) {
      m_label[v] = (u >= N || m_cut_index[u] >= 0) ? u : m_label[u];
    };
    m_dijkstra.run(m_primal, &node, &node + 1, -1, Bounded_dijkstra::infinity, [](int) { return true; },
                   Bounded_dijkstra::No_heuristic(), relaxed);
    std::vector<double>& d = m_landmark[m_landmarks++];
    d.resize(n);
    double largest = m_cut_position.back();
    for(int v = 0; v < n; ++v) {
      d[v] = m_dijkstra.distance(v);
      if(d[v] < Bounded_dijkstra::infinity) largest = (std::max)(largest, d[v]);
    }
    // A path has at most n arcs and each addition rounds by at most eps times the partial sum;
    // the distances, their differences, the positions on the cut and the costs of the paths
    // compared with them are below twice `largest` (every node is within `largest` of the
    // landmark), so that 8 (n + 2) eps times `largest` bounds the rounding of a heuristic, of an
    // upper bound and of a path's cost.
    m_landmark_margin = (std::max)(m_landmark_margin,
                                   8. * (n + 2) * std::numeric_limits<double>::epsilon() * largest);
    for(int k = 0; k < K; ++k) {
      const int l = m_label[N + k];
      if(l < 0 || l >= N || !(d[N + k] < Bounded_dijkstra::infinity)) continue; // after a right copy
      const int j = m_cut_index[l];
      const double bound = d[N + k] - d[l] + std::abs(m_cut_position[k] - m_cut_position[j]);
      if(bound < m_tree_bound) {
        m_tree_bound = bound;
        m_tree_candidate = j;
      }
    }
  }

  // records the path found by the last run from the right copy of cut vertex `i` to its left copy
  void read_path(int i, std::vector<Arc>& path) const
  {
    const Csr_graph& g = m_primal;
    const int from = int(m_vertices.size()) + i, to = m_cut[i];
    path.clear();
    for(int v = to; v != from;) {
      const int a = m_dijkstra.predecessor_arc(v);
      const int p = g.arc_edges[a];
      path.push_back(Arc{g.tails[a], g.heads[a], piece_edge(p), bool(g.arc_forward[a]), p});
      v = g.tails[a];
    }
    std::reverse(path.begin(), path.end());
  }

  // the loop of cut vertex i costs d: whether it is the best so far; among equal costs (a loop
  // along the cut passes through several cut vertices), the first cut vertex in the order of the
  // unpruned recursion of solve(), so that neither pruning nor the order of the searches changes
  // the loop
  bool improves(int i, double d) const
  {
    return d < m_best || (d == m_best && m_best_index >= 0 && m_rank[i] < m_rank[m_best_index]);
  }

  // The loop of every cut vertex that may be the cheapest, by A* from its right copy to its left
  // copy over the whole opened band (an exact shortest path, as the divide and conquer's, without
  // its regions): the trees' candidate first, then in the order of the lower bounds, each bounded
  // by the best loop so far and the trees' bound (most searches end at once, or follow their
  // loop). The heuristics come from the distances of one end of the cut (the outer one if the
  // inner border is the cheaper loop: where the loops get cheaper towards the inner border, the
  // outer end's bounds are exact), then also of the other end once the searches have settled one
  // unit of nodes (see `budget`). Returns false, leaving the search to the divide and conquer,
  // once they have settled two units: the landmarks' bounds cannot be tight everywhere (a spiral
  // around the band is not closed, and may be cheaper than every loop).
  bool landmark_search()
  {
    const int N = int(m_vertices.size()), K = int(m_cut.size());
    m_landmark_margin = 0.;
    m_tree_bound = Bounded_dijkstra::infinity;
    m_tree_candidate = -1;
    double border_cost[2] = {0., 0.};
    for(int c = 0; c < 2; ++c)
      for(int e : m_border_edges[c]) border_cost[c] += (*m_weights)[e];
    const bool outer_first = border_cost[1] <= border_cost[0];
    add_landmark(m_cut[outer_first ? 0 : K - 1]);
    std::vector<int> pending(K); // not yet searched nor pruned, by decreasing lower bound
    std::vector<double> bound(K);
    for(int i = 0; i < K; ++i) pending[i] = i;
    auto sort_pending = [&] {
      for(int i : pending) bound[i] = lower_bound(i);
      std::sort(pending.begin(), pending.end(), [&](int a, int b) {
        return bound[a] > bound[b] || (bound[a] == bound[b] && m_rank[a] > m_rank[b]);
      });
    };
    // The nodes the searches may settle with one landmark, and in all: a search with a tight
    // heuristic settles about the nodes of its loop, so the unit is the borders' length (at
    // least a twentieth of the band).
    const double border_vertices = double(m_border_edges[0].size() + m_border_edges[1].size());
    const double unit = m_budget_scale * (std::max)(N / 20., 8. * border_vertices);
    const std::size_t budget[2] = {std::size_t((std::min)(unit, 1e18)), std::size_t((std::min)(2. * unit, 1e18))};
    std::size_t work = 0;
    // the loop of cut vertex i if it costs at most the best loop so far or the trees' bound;
    // false if the search stopped at the budget
    auto search_loop = [&](int i) {
      const int from = N + i;
      const double limit = std::nextafter(pruning_bound(), Bounded_dijkstra::infinity);
      const std::size_t allowed = budget[m_landmarks - 1];
      m_dijkstra.set_settle_limit(work < allowed ? allowed - work : 0);
      const double d = m_dijkstra.run(m_primal, &from, &from + 1, m_cut[i], limit,
                                      [](int) { return true; }, heuristic(i));
      work += m_dijkstra.settled_in_last_run();
      if(m_dijkstra.stopped()) return false;
      pending.erase(std::find(pending.begin(), pending.end(), i));
      if(d < Bounded_dijkstra::infinity && improves(i, d)) {
        m_best = d;
        m_best_index = i;
        read_path(i, m_best_path);
      }
      return true;
    };
    sort_pending();
    while(!pending.empty()) {
      const double limit = pruning_bound();
      // the trees' candidate first (its loop costs at most their bound), then by lower bound
      int i = pending.back();
      if(m_tree_candidate >= 0 && bound[m_tree_candidate] <= limit &&
         std::find(pending.begin(), pending.end(), m_tree_candidate) != pending.end())
        i = m_tree_candidate;
      // strictly above: a loop as cheap as the best one may still be the one to return
      if(bound[i] > limit) break;
      if(search_loop(i)) continue;
      if(m_landmarks == 2) return false;
      add_landmark(m_cut[outer_first ? K - 1 : 0]);
      sort_pending();
    }
    return true;
  }

  // the rank of the cut vertices first..last in the pre-order of the unpruned recursion of solve()
  void rank_in_recursion(int first, int last, int& next_rank)
  {
    if(first > last) return;
    const int mid = (first + last) / 2;
    m_rank[mid] = next_rank++;
    rank_in_recursion(first, mid - 1, next_rank);
    rank_in_recursion(mid + 1, last, next_rank);
  }

  // Whether no loop through cut vertex `i` is cheaper than the best one, by the loops of `low`
  // and `high` (-1: none): walking along the cut from i to b on both sides of the opened band
  // turns the loop of i into a walk between the copies of b, so that
  //   cost(i) >= cost(b) - 2 |position(i) - position(b)|
  // with positions along the cut under the loop weights. The slack covers the rounding of the
  // sums (the bound only prunes, so a weaker one costs time, never exactness).
  static constexpr double relative_rounding_slack = 1e-9;
  bool cannot_improve(int i, int low, int high) const
  {
    const double limit = pruning_bound();
    // strictly above: a loop as cheap as the best one may still be the one to return
    if(m_landmarks > 0 && lower_bound(i) > limit) return true;
    for(int b : {low, high}) {
      if(b < 0 || !(m_path_cost[b] < Bounded_dijkstra::infinity)) continue;
      const double walk = 2. * std::abs(m_cut_position[i] - m_cut_position[b]);
      if(m_path_cost[b] - walk - relative_rounding_slack * (m_path_cost[b] + walk) > limit) return true;
    }
    return false;
  }

  // drops from the range first..last the cut vertices that cannot improve (see cannot_improve())
  void shrink(int& first, int& last, int low, int high) const
  {
    while(first <= last && cannot_improve(first, low, high)) ++first;
    while(first <= last && cannot_improve(last, low, high)) --last;
  }

  // Solves the cut vertices first..last in the region made of `faces` and bounded by the paths
  // of cut vertices `low` (on the outer side, -1: none) and `high` (inner side, -1: none).
  void solve(int first, int last, std::vector<int> faces, int low, int high)
  {
    // the cut vertices whose loops cannot beat the best one need no path; the bounds fall off
    // away from `low` and `high`, so those are at the two ends of the range
    shrink(first, last, low, high);
    if(first > last) return;
    const int mid = (first + last) / 2;
    for(int f : faces) m_in_region[f] = 1;
    find_path(mid, low, high);
    const std::vector<Arc>& path = m_paths[mid];

    // split the region by the path: the left side holds the inner border (cut vertices after
    // mid), the right side the outer border (cut vertices before mid)
    std::vector<int> left, right;
    // a side whose cut vertices are all pruned by now (by the path just found) is not collected:
    // at the deeper levels most of a region is on such a side
    int right_first = first, right_last = mid - 1, left_first = mid + 1, left_last = last;
    if(!path.empty()) {
      shrink(right_first, right_last, low, mid);
      shrink(left_first, left_last, mid, high);
    }
    if(path.empty()) { // cannot happen in an annulus; stay correct anyway: no split
      left = faces;
      right = faces;
    } else {
      for(const Arc& a : path) m_blocked[a.edge] = 1;
      std::vector<std::pair<int, std::vector<int>*> > seeds;
      for(const Arc& a : path) {
        const auto& c = m_edge_corners[a.edge];
        // the face of the reference halfedge has corners c[0] (source), c[1]; the other c[2], c[3]
        const bool along_ref = a.forward;
        for(int k = 0; k < 2; ++k) {
          const int cs = c[2 * k], ct = c[2 * k + 1];
          if(cs < 0) continue;
          const int f = cs / 3;
          if(!m_in_region[f]) continue;
          if(m_corner_node[cs] != (along_ref ? a.tail : a.head) ||
             m_corner_node[ct] != (along_ref ? a.head : a.tail))
            continue; // this face is attached to the other copy of a cut edge
          // k == 0: the face on the left of the reference halfedge
          const bool on_left = (k == 0) == along_ref;
          if(on_left ? left_first <= left_last : right_first <= right_last)
            seeds.push_back({f, on_left ? &left : &right});
        }
      }
      for(auto& seed : seeds) {
        if(m_in_region[seed.first] != 1) continue;
        std::vector<int>& out = *seed.second;
        const unsigned char mark = (&out == &left) ? 2 : 3;
        m_in_region[seed.first] = mark;
        out.push_back(seed.first);
        for(std::size_t i = out.size() - 1; i < out.size(); ++i) {
          const int f = out[i];
          for(int j = 0; j < 3; ++j) {
            const int gf = m_neighbor[3 * f + j];
            if(gf >= 0 && m_in_region[gf] == 1 && !m_blocked[m_corner_edge[3 * f + j]]) {
              m_in_region[gf] = mark;
              out.push_back(gf);
            }
          }
        }
      }
      for(const Arc& a : path) m_blocked[a.edge] = 0;
    }
    for(int f : faces) m_in_region[f] = 0;
    faces.clear();
    faces.shrink_to_fit();
    solve(right_first, right_last, std::move(right), low, path.empty() ? high : mid);
    solve(left_first, left_last, std::move(left), path.empty() ? low : mid, high);
  }

  // Turns a path from a right copy to a left copy into a simple loop, keeping a sub-loop whose
  // lift joins two different copies of a vertex (an odd loop: it separates the borders) and
  // dropping closed sub-walks of the opened band (even: weights >= 0, so the result is not more
  // expensive).
  void make_simple_loop(const std::vector<Arc>& arcs, int N, Loop& loop) const
  {
    std::vector<int> nodes;
    nodes.push_back(arcs.front().tail);
    for(const Arc& a : arcs) nodes.push_back(a.head);
    std::vector<int> vertex(nodes.size());
    for(std::size_t i = 0; i < nodes.size(); ++i)
      vertex[i] = nodes[i] < N ? nodes[i] : m_cut[nodes[i] - N];
    std::unordered_map<int, std::size_t> position; // vertex -> position on the stack
    std::vector<std::size_t> stack;                // positions of the path kept so far
    std::size_t first = 0, last = 0;
    bool found = false;
    for(std::size_t i = 0; i < nodes.size(); ++i) {
      auto it = position.find(vertex[i]);
      if(it != position.end()) {
        const std::size_t p = it->second;
        if(nodes[stack[p]] != nodes[i]) { first = p; last = i; found = true; break; }
        // a closed walk of the opened band: drop it
        while(stack.size() > p + 1) {
          position.erase(vertex[stack.back()]);
          stack.pop_back();
        }
        continue;
      }
      position.emplace(vertex[i], stack.size());
      stack.push_back(i);
    }
    CGAL_assertion(found);
    CGAL_USE(found);
    std::vector<std::size_t> kept(stack.begin() + first, stack.end());
    kept.push_back(last);
    const bool counter_clockwise = nodes[kept.front()] >= N; // right copy -> left copy
    std::vector<halfedge_descriptor> hs;
    for(std::size_t k = 0; k + 1 < kept.size(); ++k) {
      // the arc entering position kept[k+1]; dropped walks start and end at the same node, so
      // it leaves the node of position kept[k]
      const Arc& a = arcs[kept[k + 1] - 1];
      const halfedge_descriptor h = halfedge(m_edges[a.edge], m_tm);
      hs.push_back(a.forward ? h : opposite(h, m_tm));
    }
    if(!counter_clockwise) {
      std::reverse(hs.begin(), hs.end());
      for(halfedge_descriptor& h : hs) h = opposite(h, m_tm);
    }
    loop.halfedges = std::move(hs);
    loop.vertices.clear();
    for(halfedge_descriptor h : loop.halfedges) loop.vertices.push_back(source(h, m_tm));
  }

  const TriangleMesh& m_tm;
  std::vector<face_descriptor> m_faces;
  Vertex_index_map m_vim;
  Face_index_map m_fim;
  std::vector<int> m_face_ids, m_vertex_ids; // mesh index -> local id, or -1
  std::vector<vertex_descriptor> m_vertices;
  std::vector<edge_descriptor> m_edges;
  std::vector<int> m_corner_vertex;                  // local vertex of each face corner
  std::vector<std::array<int, 4> > m_edge_corners;   // see the constructor
  Csr_graph m_primal;                                // the band's graph, for the cut; during a
                                                     // search, the opened band's (build_opened_graph())
  std::vector<int> m_side;                           // 0 interior, 1 outer border, 2 inner border
  std::vector<int> m_corner_edge;                    // local edge of each face corner's halfedge
  // state of the current search
  const std::vector<double>* m_weights = nullptr;
  std::vector<int> m_cut;                            // the cut (vertex ids)
  std::vector<int> m_corner_node;                    // node of each corner in the opened band
  std::vector<int> m_neighbor;                       // face across each corner's halfedge
  std::vector<int> m_cut_index;                      // index on the cut of each vertex, or -1
  std::vector<int> m_cut_edges;                      // the band edges at the cut
  struct Extra_arc { int tail, head, piece; bool forward; };
  std::vector<Extra_arc> m_extra_arcs;               // the arcs leaving the right copies
  std::vector<int> m_second_piece_edge;              // band edge of piece E + k
  std::vector<std::pair<int, int> > m_patched_heads; // arcs led to a right copy, old head
  std::vector<int> m_patched_corners;                // corners of right copies
  std::vector<std::array<int, 2> > m_arc_faces;      // band faces beside each arc of m_primal
  std::vector<int> m_piece_stamp;                    // pieces of the current bounding paths
  int m_region_stamp = -1;
  std::vector<unsigned char> m_in_region;            // 1: in the region; 2, 3: left, right
  std::vector<unsigned char> m_blocked;              // edges of the splitting path
  std::vector<std::vector<Arc> > m_paths;            // shortest path of each cut vertex
  std::vector<double> m_path_cost;                   // its cost, infinity if not searched
  std::vector<int> m_rank;                           // see rank_in_recursion()
  std::vector<double> m_cut_position;                // distance from cut[0] along the cut
  double m_best = 0.;
  int m_best_index = -1;
  std::vector<Arc> m_best_path;                      // the path of m_best_index
  std::vector<int> m_border_edges[2];                // edges of the outer, inner border
  std::vector<double> m_landmark[2];                 // see add_landmark()
  int m_landmarks = 0;
  double m_landmark_margin = 0.;
  std::vector<int> m_label;                          // see add_landmark()
  double m_tree_bound = 0.;                          // the landmarks' trees' upper bound
  int m_tree_candidate = -1;                         // a cut vertex whose loop costs at most that
  double m_budget_scale = 1.;                        // see set_goal_directed_budget()
  Bounded_dijkstra m_dijkstra;
};

// Euclidean length of every edge of `edges`
template <typename TriangleMesh, typename VertexPointMap, typename EdgeRange>
std::vector<double> edge_lengths(const TriangleMesh& tm, VertexPointMap vpm, const EdgeRange& edges)
{
  std::vector<double> len;
  len.reserve(edges.size());
  for(const auto& e : edges) {
    const auto h = halfedge(e, tm);
    len.push_back(std::sqrt(CGAL::to_double(
      CGAL::squared_distance(get(vpm, source(h, tm)), get(vpm, target(h, tm))))));
  }
  return len;
}

} // namespace internal

/// \ingroup PkgPoissonMeshMergingRef
/// computes the cheapest simple cycle of band edges that separates the two borders of an
/// annulus, for non-negative edge weights.
///
/// The band is opened along a cut from one border to the other and, for every cut vertex whose
/// lower bound does not exceed the best loop found, a shortest path joins the vertex's two copies
/// (goal-directed searches, or a divide and conquer on the cut where they would be slow: the
/// paths of two cut vertices can be taken non-crossing, so each half of the cut is searched on
/// its side of the middle one's path). With `Loop_search::EXACT` the cut is a
/// shortest path under `weight_map` itself; then some optimal loop crosses the cut once
/// (Itai and Shiloach 1979), so the result is a globally cheapest separating cycle. With
/// `Loop_search::PAPER` the cut is a shortest path by Euclidean edge length, as in the paper;
/// its result is a separating cycle that is not always the cheapest.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (triangles)
/// \tparam FaceRange a range of `face_descriptor`
/// \tparam EdgeWeightMap a model of `ReadablePropertyMap` from `edge_descriptor` to a number
///
/// \param tm the mesh
/// \param band_faces the faces of the band: a topological annulus
/// \param inner_border_halfedge a halfedge (or the opposite of one) on the border of the band
///        that the loop encloses; it decides only the orientation of the result
/// \param weight_map the weight of each band edge, finite and non-negative
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{loop_search}
///     \cgalParamDescription{`Loop_search::EXACT` or `Loop_search::PAPER`, see above}
///     \cgalParamDefault{`Loop_search::EXACT`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the positions of the vertices, for the paper's cut}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the loop, oriented with the inner border's side on its left, its cost and the cut.
/// \throws Invalid_input with `BAND_NOT_ANNULUS`, `INVALID_FACE`, `EMPTY_REGION`,
///         `NOT_A_TRIANGLE_MESH` or `INVALID_PARAMETER` (a negative or non-finite weight, with
///         the band edge's index in the order of first appearance in `band_faces`).
template <typename TriangleMesh, typename FaceRange, typename EdgeWeightMap,
          typename NamedParameters = parameters::Default_named_parameters>
Enclosing_loop<TriangleMesh>
shortest_enclosing_loop(const TriangleMesh& tm, const FaceRange& band_faces,
                        typename boost::graph_traits<TriangleMesh>::halfedge_descriptor
                          inner_border_halfedge,
                        EdgeWeightMap weight_map,
                        const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const Loop_search mode = choose_parameter(get_parameter(np, internal_np::loop_search),
                                            Enclosing_loop_defaults::loop_search);
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  internal::Annulus_loop_searcher<TriangleMesh> searcher(tm, band_faces, inner_border_halfedge);
  std::vector<double> w;
  w.reserve(searcher.number_of_edges());
  for(const auto& e : searcher.edges()) w.push_back(CGAL::to_double(get(weight_map, e)));
  if(mode == Loop_search::EXACT) return searcher.search(w, w);
  return searcher.search(w, internal::edge_lengths(tm, vpm, searcher.edges()));
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_SHORTEST_ENCLOSING_LOOP_H
