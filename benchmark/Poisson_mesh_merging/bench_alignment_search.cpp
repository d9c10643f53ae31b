// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the automatic rotation search (Correspondence::search_alignment()) on pairs of
// CGAL's example meshes: would a cheaper score (the energy of one loop search) rank the angles as
// the search's score, the full alternation of compute_optimal_boundary(), does; what do the two
// scores cost per angle, and the whole search against one location of the band, in the same run?
//
// usage: bench_alignment_search [--angles N]   (N angles evenly spaced for the ranking, default 12)

#include <CGAL/Poisson_mesh_merging/correspondence.h>
#include <CGAL/Poisson_mesh_merging/optimal_boundary.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <numeric>
#include <string>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Corr = PMM::Correspondence<Mesh, Mesh>;

static Mesh read(const std::string& name)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(std::string(CGAL_DATA_DIR) + "/meshes/" + name, m)) {
    std::cerr << "cannot read " << name << "\n";
    std::exit(1);
  }
  return m;
}

static double diagonal(const Mesh& m)
{
  CGAL::Bbox_3 b;
  for(auto v : vertices(m)) b += m.point(v).bbox();
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
}

static std::vector<Mesh::Face_index> disk(const Mesh& m, std::size_t c, double r)
{
  std::vector<Mesh::Face_index> out;
  PMM::select_geodesic_disk(m, Mesh::Vertex_index(Mesh::size_type(c)), r, std::back_inserter(out));
  return out;
}

// ranks of `x` (0 = smallest; ties share the mean rank)
static std::vector<double> ranks(const std::vector<double>& x)
{
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for(std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while(j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    for(std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * double(i + j);
    i = j + 1;
  }
  return r;
}

static double spearman(const std::vector<double>& a, const std::vector<double>& b)
{
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.) / ra.size(), mb = std::accumulate(rb.begin(), rb.end(), 0.) / rb.size();
  double sab = 0., saa = 0., sbb = 0.;
  for(std::size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

int main(int argc, char** argv)
{
  int n_angles = 12;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--angles" && i + 1 < argc) n_angles = std::atoi(argv[++i]);
    else { std::cerr << "unknown option " << a << "\n"; return 2; }
  }
  struct Pair { const char *name, *source; std::size_t sc; double fr, rr; const char* target; std::size_t tc; double tr; };
  const Pair pairs[] = {{"ear_elephant", "bunny00.off", 17440, 0.075, 0.125, "elephant.off", 691, 0.18},
                        {"horn_sphere966", "mannequin-devil.off", 11829, 0.1, 0.2, "sphere966.off", 848, 0.45},
                        {"horn_head", "mannequin-devil.off", 11829, 0.1, 0.2, "head.off", 206, 0.25},
                        {"nose_bear", "homer.off", 131, 0.05, 0.1, "bear.off", 6647, 0.133},
                        {"nose_bunny", "lion-head.off", 6353, 0.05, 0.1, "bunny00.off", 6350, 0.19}};
  using clock = std::chrono::steady_clock;
  auto ms = [](clock::time_point a) { return std::chrono::duration<double, std::milli>(clock::now() - a).count(); };
  std::printf("| pair | Spearman (one loop, full) | same best angle | best full energy / at one loop's best | search ms | "
              "locate ms | one loop search ms | full boundary ms | search / full boundary |\n"
              "|---|---|---|---|---|---|---|---|---|\n");
  for(const Pair& p : pairs) {
    const Mesh source = read(p.source), target = read(p.target);
    const double ds = diagonal(source), dt = diagonal(target);
    const auto roi = disk(source, p.sc, p.rr * ds), feature = disk(source, p.sc, p.fr * ds), troi = disk(target, p.tc, p.tr * dt);
    const Corr c(source, roi, feature, target, troi);
    clock::time_point t = clock::now();
    const PMM::Chart_alignment best = c.resolve_alignment(PMM::Chart_alignment::automatic());
    const double search_ms = ms(t);
    std::vector<double> proxy, full;
    double locate_ms = 0., full_ms = 0., one_ms = 0.;
    for(int k = 0; k < n_angles; ++k) {
      const double angle = std::remainder(best.angle_degrees + 360. * k / n_angles, 360.);
      t = clock::now();
      const auto r = c.locate(PMM::Chart_alignment::chart_similarity(0, 0, angle, best.chart_scale));
      locate_ms += ms(t) / n_angles;
      std::map<Mesh::Vertex_index, K::Point_3> q;
      for(const auto& e : r.vertices) q.emplace(e.source_vertex, e.point);
      t = clock::now();
      const auto one = PMM::compute_optimal_boundary(source, roi, feature, boost::make_assoc_property_map(q),
                                                     CGAL::parameters::number_of_iterations(1));
      one_ms += ms(t) / n_angles;
      t = clock::now();
      const auto all = PMM::compute_optimal_boundary(source, roi, feature, boost::make_assoc_property_map(q));
      full_ms += ms(t) / n_angles;
      proxy.push_back(one.energy / one.transform.scale());
      full.push_back(all.energy / all.transform.scale());
    }
    const std::size_t bp = std::min_element(proxy.begin(), proxy.end()) - proxy.begin();
    const std::size_t bf = std::min_element(full.begin(), full.end()) - full.begin();
    std::printf("| %s | %.3f | %s | %.3f | %.1f | %.1f | %.1f | %.1f | %.2f |\n", p.name, spearman(proxy, full),
                bp == bf ? "yes" : "no", full[bf] / full[bp], search_ms, locate_ms, one_ms, full_ms, search_ms / full_ms);
  }
  std::printf("(angles: %d evenly spaced from the search's, at its chart scale; energies divided by the fit's "
              "scale; locate and full boundary: mean per angle)\n", n_angles);
  return 0;
}
