// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The cheapest simple cycle of an annulus that separates its two borders, for non-negative edge
// weights. The search opens the annulus along a cut path and joins the two copies of every cut
// vertex by a shortest path (the paper, §4.2), by divide and conquer on the cut (Reif 1983). With
// the cut taken as a shortest path under the loop weights themselves, some optimal loop crosses
// the cut once (Itai and Shiloach 1979), so the search is globally optimal. Written by hand: no
// library offers the cut-open search, and Boost.Graph's Dijkstra cannot stop at its target or be
// rerun on a sub-region without re-initialising every vertex.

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

namespace internal {

// Dijkstra on a compressed (CSR) graph, with a 4-ary heap that holds each node once (decrease-key:
// a heap of at most n entries, about half the work of a heap of stale entries). The per-node state
// carries the stamp of the run that wrote it, so that a run starts in O(1) instead of O(n): the
// divide and conquer of the loop search runs it once per cut vertex on sub-regions of one graph,
// and each run must cost only what it visits.
class Bounded_dijkstra
{
public:
  static constexpr double infinity = (std::numeric_limits<double>::infinity)();

  // makes room for `n` nodes (state of earlier runs is kept or discarded, it is never read)
  void resize(std::size_t n)
  {
    if(m_state.size() < n) m_state.resize(n, Node_state{infinity, -1, 0, -1});
  }

  // Distances from the sources, stopping when `target` is settled (target < 0: never) or when
  // the smallest tentative distance reaches `bound`, through the arcs `a` with `allowed(a)`.
  // Returns dist(target), infinity if not reached below the bound. Ties are settled by node id.
  template <typename Graph, typename ArcFilter>
  double run(const Graph& g, const std::vector<int>& sources, int target, double bound,
             const ArcFilter& allowed)
  {
    if(++m_stamp == 0) { // wrapped around: forget every stamp
      for(Node_state& s : m_state) s.stamp = 0;
      m_stamp = 1;
    }
    m_heap.clear();
    for(int s : sources) {
      Node_state& st = state(s);
      if(st.dist == 0.) continue; // a repeated source
      st.dist = 0.;
      st.pred_arc = -1;
      push(0., s);
    }
    while(!m_heap.empty()) {
      const Entry top = m_heap.front();
      pop();
      const double d = top.dist;
      const int u = top.node;
      if(d >= bound) break;
      if(u == target) return d;
      const int end = g.offsets[u + 1];
      for(int a = g.offsets[u]; a < end; ++a) {
        if(!allowed(a)) continue;
        const int v = g.heads[a];
        const double nd = d + g.weights[a];
        Node_state& sv = state(v);
        if(nd < sv.dist) { // v is not settled: weights are non-negative
          const bool queued = sv.dist < infinity;
          sv.dist = nd;
          sv.pred_arc = a;
          if(queued) sift_up(sv.heap_position, Entry{nd, v});
          else push(nd, v);
        }
      }
    }
    return target >= 0 && distance(target) < bound ? distance(target) : infinity;
  }

  template <typename Graph>
  double run(const Graph& g, const std::vector<int>& sources, int target, double bound)
  {
    return run(g, sources, target, bound, [](int) { return true; });
  }

  // the state of the last run; nodes it did not reach are at infinity
  double distance(int v) const { return m_state[v].stamp == m_stamp ? m_state[v].dist : infinity; }
  int predecessor_arc(int v) const { return m_state[v].stamp == m_stamp ? m_state[v].pred_arc : -1; }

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
    // the heap's order: by distance, ties by node id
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
      }

    // primal graph of the band, for the cut
    std::vector<std::array<int, 3> > primal;
    primal.reserve(m_edges.size());
    for(std::size_t e = 0; e < m_edges.size(); ++e) {
      halfedge_descriptor h = halfedge(m_edges[e], tm);
      primal.push_back({vertex_id(source(h, tm)), vertex_id(target(h, tm)), int(e)});
    }
    // built once: a search only writes its weights (the arc's edge id is the band edge)
    m_primal.build(int(m_vertices.size()), primal, std::vector<double>(primal.size(), 0.));
    std::vector<unsigned char>().swap(m_primal.arc_forward); // not needed for the cut
  }

  const std::vector<edge_descriptor>& edges() const { return m_edges; }
  const std::vector<vertex_descriptor>& vertices() const { return m_vertices; }
  std::size_t number_of_edges() const { return m_edges.size(); }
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
    check_weights(cut_weights);
    m_weights = &weights;
    m_cut = shortest_cut(cut_weights);
    const int N = int(m_vertices.size());
    const int K = int(m_cut.size());
    const int F = int(m_faces.size());

    // Node of every face corner in the band opened along the cut: the left copy of a cut
    // vertex keeps the vertex's id, the right copy is N + (its index on the cut).
    m_corner_node = m_corner_vertex;
    for(int i = 0; i < K; ++i) assign_sides(m_cut, i, N + i, m_corner_node);
    // neighbours of the faces in the opened band (-1 across its border and across the cut)
    m_neighbor.assign(3 * F, -1);
    for(std::size_t e = 0; e < m_edges.size(); ++e) {
      const auto& c = m_edge_corners[e];
      if(c[0] >= 0 && c[2] >= 0 && m_corner_node[c[0]] == m_corner_node[c[2]] &&
         m_corner_node[c[1]] == m_corner_node[c[3]]) {
        m_neighbor[c[0]] = c[2] / 3; // the corner of a halfedge's source names that halfedge
        m_neighbor[c[3]] = c[0] / 3;
      }
    }
    build_opened_graph(N + K);
    m_in_region.assign(F, 0);
    m_blocked.assign(m_edges.size(), 0);
    m_paths.assign(K, {});
    m_path_cost.assign(K, Bounded_dijkstra::infinity);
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

    // Shortest paths from right to left copies of the cut vertices, by divide and conquer on the
    // cut (Reif 1983): the paths of two cut vertices can be taken non-crossing, so once the path
    // of the middle cut vertex is known, each half searches only on its side of that path.
    std::vector<int> all(F);
    for(int f = 0; f < F; ++f) all[f] = f;
    solve(0, K - 1, std::move(all), -1, -1);

    Loop loop;
    for(int v : m_cut) loop.cut.push_back(m_vertices[v]);
    if(m_best_index < 0) return loop;
    make_simple_loop(m_paths[m_best_index], N, loop);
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
    m_dijkstra.run(g, sources, -1, Bounded_dijkstra::infinity);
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

  // Gives the corners of cut vertex `cut[i]` on the right of the cut (directed from the outer to
  // the inner border) the node `right_node`; those on the left keep the vertex's own node.
  void assign_sides(const std::vector<int>& cut, int i, int right_node,
                    std::vector<int>& corner_node) const
  {
    const int K = int(cut.size());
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
            if(source(fh, m_tm) == c) corner_node[3 * fid + j] = right_node;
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

  // The graph of the whole opened band, once per search (its nodes depend on the cut): one piece
  // per band edge, two for an edge of the cut (one per side), each with the band faces beside it.
  // Every region of the divide and conquer is a subgraph: its pieces are those beside one of its
  // faces and those of its bounding paths, so that find_path() filters arcs instead of building
  // a graph of its own.
  void build_opened_graph(int number_of_nodes)
  {
    std::vector<std::array<int, 3> > pieces;
    std::vector<double> piece_weights;
    pieces.reserve(m_edges.size() + m_cut.size());
    piece_weights.reserve(m_edges.size() + m_cut.size());
    std::vector<std::array<int, 2> > piece_faces; // band faces beside each piece, -1: none
    piece_faces.reserve(m_edges.size() + m_cut.size());
    m_piece_edge.clear();
    auto add = [&](int e, int source_corner, int target_corner, int f, int g) {
      const int id = int(pieces.size());
      const int u = m_corner_node[source_corner], v = m_corner_node[target_corner];
      pieces.push_back({u, v, id});
      piece_weights.push_back((*m_weights)[e]);
      m_piece_edge.push_back(e);
      piece_faces.push_back({f, g});
    };
    for(std::size_t e = 0; e < m_edges.size(); ++e) {
      const auto& c = m_edge_corners[e];
      // c[0], c[1] (c[2], c[3]): the ends of the reference halfedge in its face (the other face)
      const bool joined = c[0] >= 0 && m_neighbor[c[0]] >= 0;
      if(c[0] >= 0) add(int(e), c[0], c[1], c[0] / 3, joined ? c[2] / 3 : -1);
      if(c[2] >= 0 && !joined) add(int(e), c[2], c[3], c[2] / 3, -1);
    }
    m_opened.build(number_of_nodes, pieces, piece_weights);
    // the faces beside each arc, next to it for the region filter (a piece beside one face only
    // names it twice)
    m_arc_faces.resize(m_opened.heads.size());
    for(std::size_t a = 0; a < m_arc_faces.size(); ++a) {
      const std::array<int, 2>& f = piece_faces[m_opened.arc_edges[a]];
      m_arc_faces[a] = {f[0], f[1] >= 0 ? f[1] : f[0]};
    }
    m_piece_stamp.assign(pieces.size(), -1);
    m_region_stamp = -1;
    m_dijkstra.resize(number_of_nodes);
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
    const Csr_graph& g = m_opened;
    auto in_region = [&](int a) {
      const std::array<int, 2>& f = m_arc_faces[a];
      return m_in_region[f[0]] == 1 || m_in_region[f[1]] == 1 || m_piece_stamp[g.arc_edges[a]] == stamp;
    };
    const int from = N + mid, to = m_cut[mid];
    std::vector<Arc>& path = m_paths[mid];
    // the first region is the whole opened band: no filter
    const double d = (low < 0 && high < 0)
                       ? m_dijkstra.run(g, {from}, to, Bounded_dijkstra::infinity)
                       : m_dijkstra.run(g, {from}, to, Bounded_dijkstra::infinity, in_region);
    m_path_cost[mid] = d;
    if(d < Bounded_dijkstra::infinity) {
      for(int v = to; v != from;) {
        const int a = m_dijkstra.predecessor_arc(v);
        const int p = g.arc_edges[a];
        path.push_back(Arc{g.tails[a], g.heads[a], m_piece_edge[p], bool(g.arc_forward[a]), p});
        v = g.tails[a];
      }
      std::reverse(path.begin(), path.end());
      // among equal costs (a loop along the cut passes through several cut vertices), the first
      // cut vertex in the order of the unpruned recursion, so that pruning never changes the loop
      if(d < m_best || (d == m_best && m_best_index >= 0 && m_rank[mid] < m_rank[m_best_index])) {
        m_best = d;
        m_best_index = mid;
      }
    }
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
  bool cannot_improve(int i, int low, int high) const
  {
    for(int b : {low, high}) {
      if(b < 0 || !(m_path_cost[b] < Bounded_dijkstra::infinity)) continue;
      const double walk = 2. * std::abs(m_cut_position[i] - m_cut_position[b]);
      // strictly above: a loop as cheap as the best one may still be the one to return
      if(m_path_cost[b] - walk - 1e-9 * (m_path_cost[b] + walk) > m_best) return true;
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
  Csr_graph m_primal;                                // the band's graph, for the cut
  std::vector<int> m_side;                           // 0 interior, 1 outer border, 2 inner border
  std::vector<int> m_corner_edge;                    // local edge of each face corner's halfedge
  // state of the current search
  const std::vector<double>* m_weights = nullptr;
  std::vector<int> m_cut;                            // the cut (vertex ids)
  std::vector<int> m_corner_node;                    // node of each corner in the opened band
  std::vector<int> m_neighbor;                       // face across each corner's halfedge
  Csr_graph m_opened;                                // the opened band (build_opened_graph())
  std::vector<int> m_piece_edge;                     // band edge of each piece of m_opened
  std::vector<std::array<int, 2> > m_arc_faces;      // band faces beside each arc of m_opened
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
/// The band is opened along a cut from one border to the other and, for every cut vertex, a
/// shortest path joins the vertex's two copies (divide and conquer on the cut: the paths of two
/// cut vertices can be taken non-crossing, so each half of the cut is searched on its side of
/// the middle one's path). With `Loop_search::EXACT` the cut is a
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
                                            Loop_search::EXACT);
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
