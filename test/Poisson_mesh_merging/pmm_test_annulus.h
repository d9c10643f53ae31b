// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Test helpers for annuli: a polar grid annulus, and two independent ways of computing the
// cheapest separating cycle — a minimum cut in the dual graph (planar duality: the minimal edge
// cuts of the dual separating the two border caps are exactly the simple separating cycles of
// the primal) and, on tiny annuli, the exhaustive enumeration of all simple cycles.

#ifndef PMM_TEST_ANNULUS_H
#define PMM_TEST_ANNULUS_H

#include "pmm_test_meshes.h"

#include <CGAL/Poisson_mesh_merging/internal/face_set.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace pmm_test {

/// an annulus in the plane: `n_rings` + 1 circles of `n_sectors` vertices between radii 1 and 2,
/// diagonals chosen at random (seeded), z = bump(x, y)
template <typename Mesh, typename Bump>
Mesh make_polar_annulus(int n_rings, int n_sectors, unsigned seed, Bump bump)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;
  const double pi = std::acos(-1.);
  std::mt19937 rng(seed);
  std::vector<Point> pts;
  for(int r = 0; r <= n_rings; ++r)
    for(int s = 0; s < n_sectors; ++s) {
      const double rad = 1. + double(r) / n_rings, th = 2 * pi * s / n_sectors;
      const double x = rad * std::cos(th), y = rad * std::sin(th);
      pts.emplace_back(x, y, bump(x, y));
    }
  auto id = [n_sectors](int r, int s) { return r * n_sectors + (s % n_sectors); };
  std::vector<std::array<int, 3> > tris;
  for(int r = 0; r < n_rings; ++r)
    for(int s = 0; s < n_sectors; ++s) {
      if(rng() % 2) {
        tris.push_back({id(r, s), id(r, s + 1), id(r + 1, s + 1)});
        tris.push_back({id(r, s), id(r + 1, s + 1), id(r + 1, s)});
      } else {
        tris.push_back({id(r, s), id(r, s + 1), id(r + 1, s)});
        tris.push_back({id(r, s + 1), id(r + 1, s + 1), id(r + 1, s)});
      }
    }
  Mesh m;
  build_mesh(pts, tris, m);
  return m;
}

/// Dinic's maximum flow on a small undirected capacity graph.
class Max_flow
{
public:
  explicit Max_flow(int n) : m_adj(n), m_level(n), m_it(n) {}
  void add_undirected(int u, int v, double c)
  {
    m_adj[u].push_back({v, int(m_adj[v].size()), c});
    m_adj[v].push_back({u, int(m_adj[u].size()) - 1, c});
  }
  double run(int s, int t)
  {
    double flow = 0;
    while(bfs(s, t)) {
      std::fill(m_it.begin(), m_it.end(), 0);
      double f;
      while((f = dfs(s, t, std::numeric_limits<double>::infinity())) > 0) flow += f;
    }
    return flow;
  }

private:
  struct Arc { int to, rev; double cap; };
  bool bfs(int s, int t)
  {
    std::fill(m_level.begin(), m_level.end(), -1);
    std::queue<int> q;
    m_level[s] = 0;
    q.push(s);
    while(!q.empty()) {
      int u = q.front(); q.pop();
      for(const Arc& a : m_adj[u])
        if(a.cap > 1e-15 && m_level[a.to] < 0) { m_level[a.to] = m_level[u] + 1; q.push(a.to); }
    }
    return m_level[t] >= 0;
  }
  double dfs(int u, int t, double f)
  {
    if(u == t) return f;
    for(int& i = m_it[u]; i < int(m_adj[u].size()); ++i) {
      Arc& a = m_adj[u][i];
      if(a.cap > 1e-15 && m_level[a.to] == m_level[u] + 1) {
        double d = dfs(a.to, t, std::min(f, a.cap));
        if(d > 0) { a.cap -= d; m_adj[a.to][a.rev].cap += d; return d; }
      }
    }
    return 0;
  }
  std::vector<std::vector<Arc> > m_adj;
  std::vector<int> m_level, m_it;
};

/// The band's faces and its two borders, read independently of the code under test.
template <typename Mesh>
struct Band_view
{
  using GT = boost::graph_traits<Mesh>;
  using face_descriptor = typename GT::face_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;

  const Mesh& m;
  std::vector<face_descriptor> faces;
  std::unordered_map<face_descriptor, int> face_id;
  std::unordered_set<edge_descriptor> inner_edges, outer_edges;
  std::vector<edge_descriptor> edges;

  Band_view(const Mesh& mesh, const std::vector<face_descriptor>& band, halfedge_descriptor inner)
    : m(mesh), faces(band)
  {
    for(std::size_t i = 0; i < faces.size(); ++i) face_id[faces[i]] = int(i);
    CGAL::Poisson_mesh_merging::internal::Face_set<Mesh> fs(m, faces);
    auto cycles = fs.border_cycles();
    if(cycles.size() != 2) throw std::runtime_error("Band_view: not two border cycles");
    bool first_is_inner = false;
    for(halfedge_descriptor h : cycles[0])
      if(h == inner || opposite(h, m) == inner) first_is_inner = true;
    for(halfedge_descriptor h : cycles[first_is_inner ? 0 : 1]) inner_edges.insert(edge(h, m));
    for(halfedge_descriptor h : cycles[first_is_inner ? 1 : 0]) outer_edges.insert(edge(h, m));
    edges = fs.edges();
  }
  bool in_band(face_descriptor f) const { return f != GT::null_face() && face_id.count(f); }

  /// minimum over separating cycles of the total weight, by a minimum cut in the dual
  template <typename Weight>
  double min_cut(Weight w) const
  {
    const int O = int(faces.size()), I = O + 1;
    Max_flow mf(int(faces.size()) + 2);
    for(edge_descriptor e : edges) {
      halfedge_descriptor h = halfedge(e, m);
      face_descriptor f = face(h, m), g = face(opposite(h, m), m);
      int a = in_band(f) ? face_id.at(f) : -1, b = in_band(g) ? face_id.at(g) : -1;
      if(a < 0) std::swap(a, b);
      if(b < 0) b = inner_edges.count(e) ? I : O;
      mf.add_undirected(a, b, w(e));
    }
    return mf.run(O, I);
  }

  /// true if the edges separate the inner border from the outer border within the band
  bool separates(const std::set<edge_descriptor>& cycle) const
  {
    // flood the faces from the inner border without crossing the cycle
    std::vector<bool> seen(faces.size(), false);
    std::vector<int> stack;
    for(std::size_t i = 0; i < faces.size(); ++i)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(faces[i], m), m))
        if(inner_edges.count(edge(h, m)) && !cycle.count(edge(h, m)) && !seen[i]) {
          seen[i] = true;
          stack.push_back(int(i));
        }
    while(!stack.empty()) {
      int i = stack.back(); stack.pop_back();
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(faces[i], m), m)) {
        if(cycle.count(edge(h, m))) continue;
        if(outer_edges.count(edge(h, m))) return false;
        face_descriptor g = face(opposite(h, m), m);
        if(in_band(g) && !seen[face_id.at(g)]) { seen[face_id.at(g)] = true; stack.push_back(face_id.at(g)); }
      }
    }
    return true;
  }

  /// exhaustive minimum over all simple cycles of the band graph that separate (tiny bands only;
  /// branches already as expensive as the best separating cycle found are cut, weights being >= 0)
  template <typename Weight>
  double exhaustive_minimum(Weight w) const
  {
    using vertex_descriptor = typename GT::vertex_descriptor;
    std::map<vertex_descriptor, std::vector<std::pair<vertex_descriptor, edge_descriptor> > > adj;
    for(edge_descriptor e : edges) {
      adj[source(e, m)].push_back({target(e, m), e});
      adj[target(e, m)].push_back({source(e, m), e});
    }
    std::vector<vertex_descriptor> order;
    for(auto& kv : adj) order.push_back(kv.first);
    std::map<vertex_descriptor, int> rank;
    for(std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = int(i);
    double best = std::numeric_limits<double>::infinity();
    std::set<edge_descriptor> path;
    std::set<vertex_descriptor> on_path;
    // cycles whose smallest-rank vertex is `start`
    std::function<void(vertex_descriptor, vertex_descriptor, double)> dfs =
      [&](vertex_descriptor start, vertex_descriptor u, double cost) {
        for(auto& nb : adj[u]) {
          if(rank[nb.first] < rank[start] || path.count(nb.second)) continue;
          if(nb.first == start) {
            if(path.size() >= 2) {
              path.insert(nb.second);
              if(cost + w(nb.second) < best && separates(path)) best = cost + w(nb.second);
              path.erase(nb.second);
            }
            continue;
          }
          if(on_path.count(nb.first) || cost + w(nb.second) >= best) continue; // weights >= 0
          path.insert(nb.second); on_path.insert(nb.first);
          dfs(start, nb.first, cost + w(nb.second));
          path.erase(nb.second); on_path.erase(nb.first);
        }
      };
    for(vertex_descriptor s : order) {
      on_path = {s};
      dfs(s, s, 0.);
    }
    return best;
  }
};

/// Dijkstra distances by edge length from `center` to every vertex
template <typename Mesh>
std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, double>
edge_distances(const Mesh& m, typename boost::graph_traits<Mesh>::vertex_descriptor center)
{
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  auto vpm = get(CGAL::vertex_point, m);
  std::map<vertex_descriptor, double> dist;
  using QE = std::pair<double, vertex_descriptor>;
  std::priority_queue<QE, std::vector<QE>, std::greater<QE> > q;
  dist[center] = 0;
  q.push({0, center});
  while(!q.empty()) {
    auto [d, u] = q.top();
    q.pop();
    if(d > dist[u]) continue;
    for(auto h : CGAL::halfedges_around_target(halfedge(u, m), m)) {
      auto v = source(h, m);
      double nd = d + std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, u), get(vpm, v))));
      if(!dist.count(v) || nd < dist[v]) { dist[v] = nd; q.push({nd, v}); }
    }
  }
  return dist;
}

/// the faces whose three vertices are closer than `radius` in `dist`
template <typename Mesh, typename Dist>
std::vector<typename boost::graph_traits<Mesh>::face_descriptor>
ball_faces(const Mesh& m, const Dist& dist, double radius)
{
  std::vector<typename boost::graph_traits<Mesh>::face_descriptor> out;
  for(auto f : faces(m)) {
    double dm = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) dm = std::max(dm, dist.at(target(h, m)));
    if(dm < radius) out.push_back(f);
  }
  return out;
}

} // namespace pmm_test

#endif // PMM_TEST_ANNULUS_H
