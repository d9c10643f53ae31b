// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of shortest_enclosing_loop(): the exact search equals a minimum cut in the dual graph
// (an independent computation) and, on tiny annuli, the exhaustive minimum over all simple
// cycles; the paper's search is never below it, and strictly above it on a constructed case.

#define BOOST_TEST_MODULE shortest_enclosing_loop
#include <boost/test/unit_test.hpp>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <CGAL/Poisson_mesh_merging/shortest_enclosing_loop.h>

#include "pmm_test_annulus.h"

#include <map>
#include <queue>
#include <random>
#include <set>
#include <unordered_map>

// A reference search, written plainly: the same divide and conquer with a graph built per region
// and distances reset per run. The optimised search (one graph of the opened band, stamped state,
// pruning) must return the same loop, vertex for vertex, wherever the cheapest loop is unique.
namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {
namespace reference {

// Binary-heap Dijkstra on a compressed (CSR) graph whose distance array is reset through the
// list of touched nodes, so that many bounded searches on one graph cost only what they visit.
class Bounded_dijkstra
{
public:
  static constexpr double infinity = (std::numeric_limits<double>::infinity)();

  void resize(std::size_t n)
  {
    m_dist.assign(n, infinity);
    m_pred_arc.assign(n, -1);
    m_touched.clear();
  }

  // Distances from the sources, stopping when `target` is settled (target < 0: never) or when
  // the smallest tentative distance reaches `bound`. Returns dist(target), infinity if not reached
  // below the bound.
  template <typename Graph>
  double run(const Graph& g, const std::vector<int>& sources, int target, double bound)
  {
    reset();
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > heap;
    for(int s : sources) {
      touch(s);
      m_dist[s] = 0.;
      heap.emplace(0., s);
    }
    while(!heap.empty()) {
      const Entry top = heap.top();
      heap.pop();
      const double d = top.first;
      const int u = top.second;
      if(d > m_dist[u]) continue; // stale entry
      if(d >= bound) break;
      if(u == target) return d;
      for(int a = g.offsets[u]; a < g.offsets[u + 1]; ++a) {
        const int v = g.heads[a];
        const double nd = d + g.weights[a];
        if(nd < m_dist[v]) {
          touch(v);
          m_dist[v] = nd;
          m_pred_arc[v] = a;
          heap.emplace(nd, v);
        }
      }
    }
    return target >= 0 && m_dist[target] < bound ? m_dist[target] : infinity;
  }

  double distance(int v) const { return m_dist[v]; }
  int predecessor_arc(int v) const { return m_pred_arc[v]; }

private:
  void touch(int v)
  {
    if(m_dist[v] == infinity && m_pred_arc[v] == -1) m_touched.push_back(v);
  }
  void reset()
  {
    for(int v : m_touched) {
      m_dist[v] = infinity;
      m_pred_arc[v] = -1;
    }
    m_touched.clear();
  }

  std::vector<double> m_dist;
  std::vector<int> m_pred_arc;
  std::vector<int> m_touched;
};

// A compressed sparse row graph; `arc_tails` and `arc_edges` describe each arc for path recovery.
struct Csr_graph
{
  std::vector<int> offsets, heads, tails, arc_edges;
  std::vector<double> weights;
  std::vector<bool> arc_forward; // the arc runs like the edge's reference halfedge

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
    m_primal_edges = std::move(primal);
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
    m_local.assign(N + K, -1);
    m_in_region.assign(F, 0);
    m_blocked.assign(m_edges.size(), 0);
    m_paths.assign(K, {});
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
    Csr_graph g;
    g.build(N, m_primal_edges, w);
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
  struct Arc
  {
    int tail, head, edge;
    bool forward;
  };

  // the arc of face corner `c` (the face's halfedge from corner c to the next corner)
  Arc corner_arc(int c) const
  {
    const int f = c / 3, j = c % 3;
    const int n = 3 * f + (j + 1) % 3;
    const int e = m_corner_edge[c];
    return Arc{m_corner_node[c], m_corner_node[n], e, m_edge_corners[e][0] == c};
  }

  // The shortest path (into m_paths[mid]) from the right to the left copy of cut vertex `mid` in
  // the region made of `faces` (marked in m_in_region) and the bounding paths `low`, `high`. A
  // function of its own so that the region's graph is freed before the recursion goes deeper.
  void find_path(int mid, const std::vector<int>& faces, int low, int high)
  {
    const int N = int(m_vertices.size());
    // the region's graph: its faces' edges (each once) and its bounding paths
    std::vector<Arc> arcs;
    arcs.reserve(3 * faces.size() / 2 + 16);
    for(int f : faces)
      for(int j = 0; j < 3; ++j) {
        const int g = m_neighbor[3 * f + j];
        if(g < 0 || !m_in_region[g] || g > f) arcs.push_back(corner_arc(3 * f + j));
      }
    for(int b : {low, high})
      if(b >= 0) arcs.insert(arcs.end(), m_paths[b].begin(), m_paths[b].end());
    std::vector<int> nodes;
    for(const Arc& a : arcs)
      for(int v : {a.tail, a.head})
        if(m_local[v] < 0) { m_local[v] = int(nodes.size()); nodes.push_back(v); }
    std::vector<std::array<int, 3> > local_edges;
    std::vector<double> local_weights;
    local_edges.reserve(arcs.size());
    local_weights.reserve(arcs.size());
    for(std::size_t i = 0; i < arcs.size(); ++i) {
      local_edges.push_back({m_local[arcs[i].tail], m_local[arcs[i].head], int(i)});
      local_weights.push_back((*m_weights)[arcs[i].edge]);
    }
    Csr_graph g;
    g.build(int(nodes.size()), local_edges, local_weights);
    const int from = m_local[N + mid], to = m_local[m_cut[mid]];
    std::vector<Arc>& path = m_paths[mid];
    if(from >= 0 && to >= 0) {
      m_dijkstra.resize(nodes.size());
      const double d = m_dijkstra.run(g, {from}, to, Bounded_dijkstra::infinity);
      if(d < Bounded_dijkstra::infinity) {
        for(int v = to; v != from;) {
          const int a = m_dijkstra.predecessor_arc(v);
          Arc arc = arcs[g.arc_edges[a]];
          if(!g.arc_forward[a]) { std::swap(arc.tail, arc.head); arc.forward = !arc.forward; }
          path.push_back(arc);
          v = g.tails[a];
        }
        std::reverse(path.begin(), path.end());
        if(d < m_best) { m_best = d; m_best_index = mid; }
      }
    }
    for(int v : nodes) m_local[v] = -1;
  }

  // Solves the cut vertices first..last in the region made of `faces` and bounded by the paths
  // of cut vertices `low` (on the outer side, -1: none) and `high` (inner side, -1: none).
  void solve(int first, int last, std::vector<int> faces, int low, int high)
  {
    if(first > last) return;
    const int mid = (first + last) / 2;
    for(int f : faces) m_in_region[f] = 1;
    find_path(mid, faces, low, high);
    const std::vector<Arc>& path = m_paths[mid];

    // split the region by the path: the left side holds the inner border (cut vertices after
    // mid), the right side the outer border (cut vertices before mid)
    std::vector<int> left, right;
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
    solve(first, mid - 1, std::move(right), low, path.empty() ? high : mid);
    solve(mid + 1, last, std::move(left), path.empty() ? low : mid, high);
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
  std::vector<std::array<int, 3> > m_primal_edges;
  std::vector<int> m_side;                           // 0 interior, 1 outer border, 2 inner border
  std::vector<int> m_corner_edge;                    // local edge of each face corner's halfedge
  // state of the current search
  const std::vector<double>* m_weights = nullptr;
  std::vector<int> m_cut;                            // the cut (vertex ids)
  std::vector<int> m_corner_node;                    // node of each corner in the opened band
  std::vector<int> m_neighbor;                       // face across each corner's halfedge
  std::vector<int> m_local;                          // node -> local node of a region
  std::vector<unsigned char> m_in_region;            // 1: in the region; 2, 3: left, right
  std::vector<unsigned char> m_blocked;              // edges of the splitting path
  std::vector<std::vector<Arc> > m_paths;            // shortest path of each cut vertex
  double m_best = 0.;
  int m_best_index = -1;
  Bounded_dijkstra m_dijkstra;
};

} // namespace reference
} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Simple_cartesian<double>;
using Surface_mesh = CGAL::Surface_mesh<K::Point_3>;
using Polyhedron = CGAL::Polyhedron_3<K>;
using EPICK = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

template <typename Mesh>
using edge_t = typename boost::graph_traits<Mesh>::edge_descriptor;

// A weight table that reads like a property map.
template <typename Mesh>
struct Weights
{
  std::map<edge_t<Mesh>, double> w;
  double operator()(edge_t<Mesh> e) const { return w.at(e); }
  friend double get(const Weights& m, edge_t<Mesh> e) { return m.w.at(e); }
};
} // namespace

namespace boost {
template <typename Mesh>
struct property_traits<Weights<Mesh> >
{
  using key_type = edge_t<Mesh>;
  using value_type = double;
  using reference = double;
  using category = readable_property_map_tag;
};
} // namespace boost

namespace {

// all faces of the mesh, and a halfedge of the border cycle nearest to the origin
template <typename Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor inner_border_of_polar(const Mesh& m)
{
  auto vpm = get(CGAL::vertex_point, m);
  for(auto h : halfedges(m))
    if(is_border(h, m)) {
      const auto& p = get(vpm, source(h, m));
      if(std::abs(std::hypot(CGAL::to_double(p.x()), CGAL::to_double(p.y())) - 1.) < 1e-9) return h;
    }
  throw std::runtime_error("no inner border");
}

// checks everything a returned loop must satisfy; returns its recomputed cost
template <typename Mesh>
double check_loop(const pmm_test::Band_view<Mesh>& band, const PMM::Enclosing_loop<Mesh>& loop,
                  const Weights<Mesh>& w)
{
  const Mesh& m = band.m;
  BOOST_REQUIRE(loop.halfedges.size() >= 3);
  BOOST_REQUIRE_EQUAL(loop.halfedges.size(), loop.vertices.size());
  std::set<typename boost::graph_traits<Mesh>::vertex_descriptor> vs;
  std::set<edge_t<Mesh> > es;
  std::set<edge_t<Mesh> > band_edges(band.edges.begin(), band.edges.end());
  double cost = 0;
  for(std::size_t i = 0; i < loop.halfedges.size(); ++i) {
    auto h = loop.halfedges[i], n = loop.halfedges[(i + 1) % loop.halfedges.size()];
    BOOST_CHECK(target(h, m) == source(n, m));
    BOOST_CHECK(loop.vertices[i] == source(h, m));
    BOOST_CHECK(vs.insert(source(h, m)).second); // simple
    BOOST_CHECK(band_edges.count(edge(h, m)));
    es.insert(edge(h, m));
    cost += w(edge(h, m));
  }
  BOOST_CHECK(band.separates(es));
  // orientation: the face on the left of each loop halfedge is on the inner side: flood from
  // the inner border without crossing the loop
  std::set<typename boost::graph_traits<Mesh>::face_descriptor> inner_side;
  std::vector<typename boost::graph_traits<Mesh>::face_descriptor> stack;
  for(auto f : band.faces)
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
      if(band.inner_edges.count(edge(h, m)) && !es.count(edge(h, m)) && inner_side.insert(f).second)
        stack.push_back(f);
  while(!stack.empty()) {
    auto f = stack.back(); stack.pop_back();
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) {
      auto g = face(opposite(h, m), m);
      if(!es.count(edge(h, m)) && band.in_band(g) && inner_side.insert(g).second) stack.push_back(g);
    }
  }
  for(auto h : loop.halfedges) {
    auto f = face(h, m);
    if(band.in_band(f))
      BOOST_CHECK_MESSAGE(inner_side.count(f), "loop halfedge with an outer face on its left");
    else
      BOOST_CHECK_MESSAGE(band.inner_edges.count(edge(h, m)), "left face outside the band");
  }
  BOOST_CHECK_CLOSE_FRACTION(cost, loop.cost, 1e-12);
  return cost;
}

using pmm_test::all_faces;

template <typename Mesh>
Weights<Mesh> random_weights(const Mesh& m, unsigned seed, double zero_probability)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0., 1.);
  Weights<Mesh> w;
  for(auto e : edges(m)) w.w[e] = u(rng) < zero_probability ? 0. : u(rng);
  return w;
}

template <typename Mesh>
void compare_on_polar_annuli()
{
  struct Case { int rings, sectors; bool exhaustive; };
  const Case cases[] = {{2, 6, true}, {3, 7, true}, {6, 20, false}, {12, 40, false}};
  unsigned seed = 1;
  for(const Case& c : cases)
    for(int trial = 0; trial < 4; ++trial, ++seed) {
      Mesh m = pmm_test::make_polar_annulus<Mesh>(c.rings, c.sectors, seed,
                                                  [trial](double x, double y) { return trial % 2 ? 0.3 * x * y : 0.; });
      auto inner = inner_border_of_polar(m);
      pmm_test::Band_view<Mesh> band(m, all_faces(m), inner);
      const Weights<Mesh> w = random_weights(m, seed, trial == 3 ? 0.4 : 0.);
      auto exact = PMM::shortest_enclosing_loop(m, all_faces(m), inner, w);
      auto paper = PMM::shortest_enclosing_loop(m, all_faces(m), inner, w,
                                                PMM::parameters::loop_search(PMM::Loop_search::PAPER));
      const double e = check_loop(band, exact, w), p = check_loop(band, paper, w);
      const double cut = band.min_cut(w);
      // the result does not depend on the order of the band's faces
      auto reversed = all_faces(m);
      std::reverse(reversed.begin(), reversed.end());
      auto again = PMM::shortest_enclosing_loop(m, reversed, inner, w);
      std::set<edge_t<Mesh> > e1, e2;
      for(auto h : exact.halfedges) e1.insert(edge(h, m));
      for(auto h : again.halfedges) e2.insert(edge(h, m));
      BOOST_CHECK(e1 == e2);
      BOOST_CHECK_EQUAL(exact.cost, again.cost);
      BOOST_TEST_CONTEXT("rings " << c.rings << " sectors " << c.sectors << " seed " << seed) {
        BOOST_CHECK_SMALL(e - cut, 1e-9);
        BOOST_CHECK(p >= e - 1e-12);
        if(c.exhaustive) BOOST_CHECK_SMALL(e - band.exhaustive_minimum(w), 1e-12);
      }
    }
}

} // namespace

BOOST_AUTO_TEST_CASE(exact_equals_min_cut_and_exhaustive_surface_mesh) { compare_on_polar_annuli<Surface_mesh>(); }
BOOST_AUTO_TEST_CASE(exact_equals_min_cut_and_exhaustive_polyhedron) { compare_on_polar_annuli<Polyhedron>(); }
BOOST_AUTO_TEST_CASE(exact_equals_min_cut_epick) { compare_on_polar_annuli<CGAL::Surface_mesh<EPICK::Point_3> >(); }

// A loop that crosses the paper's straight cut three times (a switchback) is the only cheap
// loop: the paper's search misses it, the exact one finds it.
BOOST_AUTO_TEST_CASE(paper_search_strictly_worse_on_a_switchback)
{
  using Mesh = Surface_mesh;
  const int R = 6, S = 24;
  Mesh m = pmm_test::make_polar_annulus<Mesh>(R, S, 7, [](double, double) { return 0.; });
  auto inner = inner_border_of_polar(m);
  Weights<Mesh> ones;
  for(auto e : edges(m)) ones.w[e] = 1.;
  // the paper's cut does not depend on the weights: a radial line of some sector s0
  auto probe = PMM::shortest_enclosing_loop(m, all_faces(m), inner, ones,
                                            PMM::parameters::loop_search(PMM::Loop_search::PAPER));
  BOOST_REQUIRE_EQUAL(probe.cut.size(), std::size_t(R + 1));
  const auto& p0 = get(CGAL::vertex_point, m, probe.cut.front());
  const double pi = std::acos(-1.);
  const int s0 = int(std::lround(std::atan2(p0.y(), p0.x()) / (2 * pi) * S + S)) % S;
  auto vid = [&](int r, int s) { return Mesh::Vertex_index(r * S + ((s % S) + S) % S); };
  for(auto v : probe.cut) BOOST_REQUIRE(std::abs(int(v) % S - s0) == 0); // straight radial cut
  // the switchback, in (ring, sector offset) steps
  std::vector<std::pair<int, int> > pts;
  for(int s = -3; s <= 1; ++s) pts.push_back({2, s});
  pts.push_back({3, 1}); pts.push_back({4, 1});
  for(int s = 0; s >= -1; --s) pts.push_back({4, s});
  pts.push_back({5, -1});
  for(int s = 0; s <= S - 4; ++s) pts.push_back({5, s});
  pts.push_back({4, -3}); pts.push_back({3, -3});
  Weights<Mesh> w;
  for(auto e : edges(m)) w.w[e] = 1000.;
  for(std::size_t i = 0; i < pts.size(); ++i) {
    auto a = vid(pts[i].first, s0 + pts[i].second);
    auto b = vid(pts[(i + 1) % pts.size()].first, s0 + pts[(i + 1) % pts.size()].second);
    auto h = halfedge(a, b, m);
    BOOST_REQUIRE(h.second);
    w.w[edge(h.first, m)] = 1.;
  }
  pmm_test::Band_view<Mesh> band(m, all_faces(m), inner);
  auto exact = PMM::shortest_enclosing_loop(m, all_faces(m), inner, w);
  auto paper = PMM::shortest_enclosing_loop(m, all_faces(m), inner, w,
                                            PMM::parameters::loop_search(PMM::Loop_search::PAPER));
  const double e = check_loop(band, exact, w), p = check_loop(band, paper, w);
  BOOST_CHECK_EQUAL(e, double(pts.size()));
  BOOST_CHECK_SMALL(e - band.min_cut(w), 1e-9);
  BOOST_CHECK(p > e + 900.);
}

// Bands on real meshes: two Dijkstra balls around a vertex of CGAL's elephant and of a sphere.
template <typename Mesh>
void compare_on_real_band(const Mesh& m, unsigned seed)
{
  using GT = boost::graph_traits<Mesh>;
  auto vpm = get(CGAL::vertex_point, m);
  // Dijkstra from the first vertex by edge length
  std::map<typename GT::vertex_descriptor, double> dist;
  using QE = std::pair<double, typename GT::vertex_descriptor>;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE> > q;
  auto v0 = *std::next(vertices(m).begin(), num_vertices(m) / 3);
  dist[v0] = 0; q.push({0, v0});
  while(!q.empty()) {
    auto [d, u] = q.top(); q.pop();
    if(d > dist[u]) continue;
    for(auto h : CGAL::halfedges_around_target(halfedge(u, m), m)) {
      auto v = source(h, m);
      double nd = d + std::sqrt(CGAL::squared_distance(get(vpm, u), get(vpm, v)));
      if(!dist.count(v) || nd < dist[v]) { dist[v] = nd; q.push({nd, v}); }
    }
  }
  double dmax = 0;
  for(auto& kv : dist) dmax = std::max(dmax, kv.second);
  int tested = 0;
  for(double r1 : {0.04, 0.06, 0.08})
    for(double r0 : {0.12, 0.16}) {
      std::vector<typename GT::face_descriptor> band;
      CGAL::Poisson_mesh_merging::internal::Face_set<Mesh> feature(m);
      for(auto f : faces(m)) {
        double dm = 0;
        for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) dm = std::max(dm, dist[target(h, m)]);
        if(dm < r1 * dmax) feature.insert(f);
        else if(dm < r0 * dmax) band.push_back(f);
      }
      CGAL::Poisson_mesh_merging::internal::Face_set<Mesh> bs(m, band);
      auto cycles = bs.border_cycles();
      BOOST_TEST_MESSAGE("band " << band.size() << " faces, " << cycles.size() << " border cycles, chi "
                         << bs.euler_characteristic());
      if(cycles.size() != 2 || bs.euler_characteristic() != 0 || feature.border_cycles().size() != 1) continue;
      auto inner = feature.border_cycles()[0].front();
      Weights<Mesh> w = random_weights(m, seed++, 0.05);
      for(auto& kv : w.w) { // weight ~ random deviation times length, as in the energy
        auto h = halfedge(kv.first, m);
        kv.second *= std::sqrt(CGAL::squared_distance(get(vpm, source(h, m)), get(vpm, target(h, m))));
      }
      pmm_test::Band_view<Mesh> bv(m, band, inner);
      auto exact = PMM::shortest_enclosing_loop(m, band, inner, w);
      auto paper = PMM::shortest_enclosing_loop(m, band, inner, w,
                                                PMM::parameters::loop_search(PMM::Loop_search::PAPER));
      const double e = check_loop(bv, exact, w), p = check_loop(bv, paper, w);
      BOOST_CHECK_SMALL(e - bv.min_cut(w), 1e-9 * (1 + e));
      BOOST_CHECK(p >= e - 1e-12);
      ++tested;
    }
  BOOST_CHECK(tested >= 2);
}

BOOST_AUTO_TEST_CASE(real_mesh_bands)
{
  compare_on_real_band(pmm_test::read_cgal_mesh<Surface_mesh>("elephant.off"), 11);
  compare_on_real_band(pmm_test::read_cgal_mesh<Polyhedron>("elephant.off"), 21);
  compare_on_real_band(pmm_test::make_uv_sphere<Surface_mesh>(1., 30, 40), 31);
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_reported)
{
  using Mesh = Surface_mesh;
  Mesh m = pmm_test::make_polar_annulus<Mesh>(3, 10, 3, [](double, double) { return 0.; });
  auto inner = inner_border_of_polar(m);
  Weights<Mesh> w = random_weights(m, 5, 0.);
  auto code_of = [&](auto&& f) {
    try { f(); } catch(const PMM::Invalid_input& e) { return int(e.code()); }
    return -1;
  };
  Weights<Mesh> neg = w;
  neg.w.begin()->second = -1.;
  BOOST_CHECK_EQUAL(code_of([&] { PMM::shortest_enclosing_loop(m, all_faces(m), inner, neg); }),
                    int(PMM::Error_code::INVALID_PARAMETER));
  Weights<Mesh> nan = w;
  nan.w.begin()->second = std::nan("");
  BOOST_CHECK_EQUAL(code_of([&] { PMM::shortest_enclosing_loop(m, all_faces(m), inner, nan); }),
                    int(PMM::Error_code::INVALID_PARAMETER));
  // a disk is not an annulus
  Mesh disk = pmm_test::make_flat_grid<Mesh>(4, 4, 1, 1);
  Weights<Mesh> wd = random_weights(disk, 1, 0.);
  BOOST_CHECK_EQUAL(code_of([&] {
                      PMM::shortest_enclosing_loop(disk, all_faces(disk), *halfedges(disk).begin(), wd);
                    }),
                    int(PMM::Error_code::BAND_NOT_ANNULUS));
  // an interior halfedge is not on a border
  Mesh::Halfedge_index interior;
  for(auto h : halfedges(m)) if(!is_border_edge(h, m)) { interior = h; break; }
  BOOST_CHECK_EQUAL(code_of([&] { PMM::shortest_enclosing_loop(m, all_faces(m), interior, w); }),
                    int(PMM::Error_code::INVALID_PARAMETER));
  BOOST_CHECK_EQUAL(code_of([&] {
                      PMM::shortest_enclosing_loop(m, std::vector<Mesh::Face_index>(), inner, w);
                    }),
                    int(PMM::Error_code::EMPTY_REGION));
}

// The optimised divide and conquer against the reference search on medium annuli: the same cut,
// the same loop vertex for vertex and the same cost where the cheapest loop is unique (random
// weights), the same cost where ties abound (many zero weights, unit weights), with and without
// an upper bound, and for several searches on one searcher (as in the optimal-boundary loop).
BOOST_AUTO_TEST_CASE(same_loop_as_the_reference_search)
{
  using Mesh = Surface_mesh;
  // smooth weights (length times a function of the position: 1, the cheapest loops at the inner
  // border; 2, in a valley inside the band) are those where the goal-directed searches suffice
  struct Case { int rings, sectors; double zero_probability; bool unit; int smooth; };
  const Case cases[] = {{30, 90, 0., false, 0}, {60, 150, 0., false, 0}, {40, 120, 0.4, false, 0},
                        {25, 80, 0., true, 0},  {40, 160, 0., false, 1}, {40, 160, 0., false, 2}};
  unsigned seed = 101;
  for(const Case& c : cases) {
    Mesh m = pmm_test::make_polar_annulus<Mesh>(c.rings, c.sectors, seed,
                                                [](double x, double y) { return 0.2 * x * y; });
    auto inner = inner_border_of_polar(m);
    const auto band = all_faces(m);
    PMM::internal::Annulus_loop_searcher<Mesh> fast(m, band, inner);
    PMM::internal::reference::Annulus_loop_searcher<Mesh> slow(m, band, inner);
    BOOST_REQUIRE(fast.edges() == slow.edges());
    for(int trial = 0; trial < 3; ++trial, ++seed) {
      const Weights<Mesh> wm = random_weights(m, seed, c.zero_probability);
      std::vector<double> w, len;
      for(auto e : fast.edges()) {
        auto h = halfedge(e, m);
        len.push_back(std::sqrt(CGAL::squared_distance(m.point(source(h, m)), m.point(target(h, m)))));
        const auto p = CGAL::midpoint(m.point(source(h, m)), m.point(target(h, m)));
        const double r = std::hypot(p.x(), p.y()), bump = 1. + 0.2 * std::sin(5. * p.x() + trial);
        if(c.smooth == 1) w.push_back(len.back() * r * bump);
        else if(c.smooth == 2) w.push_back(len.back() * (1. + 4. * (r - 1.4) * (r - 1.4)) * bump);
        else w.push_back(c.unit ? 1. : wm(e));
      }
      for(const std::vector<double>* cut_w : {&w, &len}) {
        const auto b = slow.search(w, *cut_w);
        // budget 0: the divide and conquer alone; 1: the default; 1e30: the A* searches alone
        for(double budget : {0., 1., 1e30})
        BOOST_TEST_CONTEXT("rings " << c.rings << " sectors " << c.sectors << " seed " << seed
                           << " budget " << budget << (cut_w == &w ? "" : " paper cut")) {
          fast.set_goal_directed_budget(budget);
          const auto a = fast.search(w, *cut_w);
          BOOST_CHECK(a.cut == b.cut);
          if(c.zero_probability == 0. && !c.unit) {
            BOOST_CHECK(a.vertices == b.vertices);
            BOOST_CHECK_EQUAL(a.cost, b.cost);
          } else {
            BOOST_CHECK_CLOSE_FRACTION(a.cost, b.cost, 1e-12);
          }
          // an upper bound above the cost does not change the loop; one at the cost hides it
          const auto above = fast.search(w, *cut_w, a.cost * 1.01 + 1e-12);
          BOOST_CHECK(above.vertices == a.vertices);
          BOOST_CHECK(fast.search(w, *cut_w, a.cost * 0.99).halfedges.empty());
        }
      }
    }
  }
}
