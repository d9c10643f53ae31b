// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the loop search: on annuli of about 1K, 10K, 100K and 1M vertices, the time of one
// exact search, one paper search and (the baseline) one full Dijkstra over the band, their
// ratios, the peak memory of the process, and per band vertex the memory of the band's extraction
// and validation (growth of the peak) and of the searcher with its first exact search. Also one
// whole compute_optimal_boundary() run per size. The Dijkstra and the searches are timed three
// times each, interleaved, and the fastest run is kept (the machine may be shared); the first
// exact search, which also allocates the searcher's buffers, is shown on its own.
//
// Usage: bench_shortest_enclosing_loop [max_vertices (default 1600000)]

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Poisson_mesh_merging/optimal_boundary.h>
#include <CGAL/Poisson_mesh_merging/shortest_enclosing_loop.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

namespace {

double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double peak_rss_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.;
}

// A bumpy disk of radius 2 with `rings` x `sectors` vertices around a small central polygon:
// Ω0 = everything, Ωf = the faces within radius 1 (a disk), band = the rest.
Mesh make_disk(int rings, int sectors)
{
  Mesh m;
  const double pi = std::acos(-1.);
  std::vector<Mesh::Vertex_index> v;
  for(int r = 0; r <= rings; ++r)
    for(int s = 0; s < sectors; ++s) {
      const double rad = 0.5 + 1.5 * r / rings, th = 2 * pi * (s + 0.5 * (r % 2)) / sectors;
      const double x = rad * std::cos(th), y = rad * std::sin(th);
      v.push_back(m.add_vertex(K::Point_3(x, y, 0.1 * std::sin(3 * x) * std::cos(2 * y))));
    }
  auto id = [&](int r, int s) { return v[r * sectors + ((s % sectors) + sectors) % sectors]; };
  for(int r = 0; r < rings; ++r)
    for(int s = 0; s < sectors; ++s) {
      if(r % 2 == 0) {
        m.add_face(id(r, s), id(r, s + 1), id(r + 1, s));
        m.add_face(id(r, s + 1), id(r + 1, s + 1), id(r + 1, s));
      } else {
        m.add_face(id(r, s), id(r, s + 1), id(r + 1, s + 1));
        m.add_face(id(r, s), id(r + 1, s + 1), id(r + 1, s));
      }
    }
  // close the centre with a fan
  auto c = m.add_vertex(K::Point_3(0, 0, 0));
  for(int s = 0; s < sectors; ++s) m.add_face(c, id(0, s + 1), id(0, s));
  return m;
}

// a smooth non-similar correspondence
K::Point_3 bend(const K::Point_3& p)
{
  return K::Point_3(1.2 * p.x() + 0.1 * std::sin(2 * p.y()), 1.1 * p.y() + 0.05 * p.x() * p.x(),
                    p.z() + 0.2 * std::cos(p.x()));
}

} // namespace

int main(int argc, char** argv)
{
  const double max_vertices = argc > 1 ? std::atof(argv[1]) : 1.6e6;
  std::printf("%9s %7s %10s %10s %10s %10s %8s %8s %11s %8s %9s %8s %8s\n", "band_vtx", "cut",
              "dijkstra_s", "exact_s", "exact1_s", "paper_s", "exact/dj", "paper/dj", "boundary_s", "iters",
              "peak_MB", "band_B/v", "srch_B/v");
  for(int rings : {16, 50, 160, 612}) {
    const int sectors = 4 * rings;
    if(double(rings + 1) * sectors > max_vertices) break;
    Mesh m = make_disk(rings, sectors);
    std::vector<Mesh::Face_index> roi(faces(m).begin(), faces(m).end()), feature, band;
    for(auto f : faces(m)) {
      bool inside = true;
      for(auto vv : vertices_around_face(halfedge(f, m), m)) {
        const auto& p = m.point(vv);
        if(std::hypot(p.x(), p.y()) > 1.0) inside = false;
      }
      (inside ? feature : band).push_back(f);
    }
    auto q = m.add_property_map<Mesh::Vertex_index, K::Point_3>("v:q").first;
    for(auto vv : vertices(m)) q[vv] = bend(m.point(vv));
    const double rss0 = peak_rss_mb();

    PMM::Band<Mesh> b = PMM::extract_band(m, roi, feature);
    const double rss_band = peak_rss_mb(); // the validated band
    PMM::internal::Annulus_loop_searcher<Mesh> searcher(m, b.faces, b.inner_border.front());
    // the weights of the first iteration: T fitted on ∂Ω0
    std::vector<K::Point_3> P, Q;
    for(auto h : b.outer_border) { P.push_back(m.point(source(h, m))); Q.push_back(q[source(h, m)]); }
    const auto T = PMM::fit_similarity_transformation(P, Q);
    std::vector<double> w, len;
    for(auto e : searcher.edges()) {
      auto h = halfedge(e, m);
      const K::Vector_3 a = m.point(target(h, m)) - m.point(source(h, m));
      const K::Vector_3 c = q[target(h, m)] - q[source(h, m)];
      len.push_back(std::sqrt(a.squared_length()));
      w.push_back(T.edge_deviation(a, c) * len.back());
    }
    // baseline: one full Dijkstra over the band graph (CSR, same heap)
    PMM::internal::Csr_graph g;
    {
      std::vector<std::array<int, 3> > es;
      std::map<Mesh::Vertex_index, int> vid;
      for(auto vv : searcher.vertices()) vid.emplace(vv, int(vid.size()));
      for(std::size_t i = 0; i < searcher.edges().size(); ++i) {
        auto h = halfedge(searcher.edges()[i], m);
        es.push_back({vid[source(h, m)], vid[target(h, m)], int(i)});
      }
      g.build(int(vid.size()), es, w);
    }
    PMM::internal::Bounded_dijkstra dj;
    dj.resize(searcher.vertices().size());
    double t0 = now();
    auto exact = searcher.search(w, w);
    const double t_exact1 = now() - t0;
    const double rss_search = peak_rss_mb(); // band + searcher + one exact search
    double t_dj = 1e300, t_exact = 1e300, t_paper = 1e300;
    PMM::Enclosing_loop<Mesh> paper;
    for(int rep = 0; rep < 3; ++rep) {
      t0 = now();
      dj.run(g, {0}, -1, PMM::internal::Bounded_dijkstra::infinity);
      t_dj = std::min(t_dj, now() - t0);
      t0 = now();
      auto again = searcher.search(w, w);
      t_exact = std::min(t_exact, now() - t0);
      if(again.vertices != exact.vertices) {
        std::printf("ERROR: a second exact search on the same searcher found another loop\n");
        return 1;
      }
      t0 = now();
      paper = searcher.search(w, len);
      t_paper = std::min(t_paper, now() - t0);
    }
    t0 = now();
    auto r = PMM::compute_optimal_boundary(m, roi, feature, q);
    const double t_boundary = now() - t0;
    const double nb = double(searcher.vertices().size());
    std::printf("%9.0f %7zu %10.4f %10.4f %10.4f %10.4f %8.1f %8.1f %11.3f %8zu %9.1f %8.0f %8.0f\n", nb,
                exact.cut.size(), t_dj, t_exact, t_exact1, t_paper, t_exact / t_dj, t_paper / t_dj,
                t_boundary,
                r.iterations, peak_rss_mb(), (rss_band - rss0) * 1024 * 1024 / nb,
                (rss_search - rss_band) * 1024 * 1024 / nb);
    if(paper.cost < exact.cost - 1e-9 * (1 + exact.cost)) {
      std::printf("ERROR: paper search below the exact one (%g < %g)\n", paper.cost, exact.cost);
      return 1;
    }
    std::fflush(stdout);
  }
  return 0;
}
