// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of compute_correspondence()'s steps on a large region: a CGAL mesh Loop-subdivided
// until it has enough vertices, a breadth-first ring region around a vertex as Ω0 (and, on the
// same mesh, as Ω1), a smaller ring region as Ωf.
//
// usage: bench_correspondence [mesh.off] [--levels L] [--region-vertices N] [--feature-fraction F]
//                             [--repeat R] [--grid N] [--lscm-sizes N1,N2,...]
// then the same on an N x N height field (Ω0: the central 80% square, about 100K vertices for N = 396),
// then the charts' LSCM (internal/lscm.h) against CGAL's LSCM_parameterizer_3, same pins, on the
// mesh's Ω0 and on height fields of about N1, N2, ... vertices (default 10000,30000,100000)

#include <CGAL/Poisson_mesh_merging/correspondence.h>
#include <CGAL/Poisson_mesh_merging/internal/lscm.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Two_vertices_parameterizer_3.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/subdivision_method_3.h>

#include "../../test/Poisson_mesh_merging/pmm_test_meshes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using vertex_descriptor = boost::graph_traits<Mesh>::vertex_descriptor;
using face_descriptor = boost::graph_traits<Mesh>::face_descriptor;

// breadth-first ring depth of every vertex from `center` (by hand: a plain BFS)
static std::vector<int> ring_depths(const Mesh& m, vertex_descriptor center)
{
  std::vector<int> depth(num_vertices(m), -1);
  std::vector<vertex_descriptor> queue{center};
  depth[center] = 0;
  for(std::size_t i = 0; i < queue.size(); ++i)
    for(vertex_descriptor w : vertices_around_target(halfedge(queue[i], m), m))
      if(depth[w] < 0) { depth[w] = depth[queue[i]] + 1; queue.push_back(w); }
  return depth;
}

// faces all of whose vertices have depth <= rings
static std::vector<face_descriptor> ring_faces(const Mesh& m, const std::vector<int>& depth, int rings)
{
  std::vector<face_descriptor> out;
  for(face_descriptor f : faces(m)) {
    bool in = true;
    for(vertex_descriptor v : vertices_around_face(halfedge(f, m), m)) in = in && depth[v] >= 0 && depth[v] <= rings;
    if(in) out.push_back(f);
  }
  return out;
}

static bool is_disk(const Mesh& m, const std::vector<face_descriptor>& fs)
{
  PMM::internal::Face_set<Mesh> s(m, fs);
  return !fs.empty() && s.number_of_edge_connected_components() == 1 && s.border_cycles().size() == 1 &&
         s.euler_characteristic() == 1;
}

// times the steps of the correspondence of the band of roi \ feature onto roi itself
static int run(const Mesh& mesh, const std::vector<face_descriptor>& roi,
               const std::vector<face_descriptor>& feature, int repeat)
{
  for(int rep = 0; rep < repeat; ++rep) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    std::unique_ptr<PMM::Correspondence<Mesh, Mesh> > cp;
    try {
      cp.reset(new PMM::Correspondence<Mesh, Mesh>(mesh, roi, feature, mesh, roi));
    } catch(const PMM::Invalid_input& e) {
      std::cerr << e.what() << "\n";
      return 1;
    }
    const PMM::Correspondence<Mesh, Mesh>& c = *cp;
    // Ω1 = Ω0, so shrink a little to keep the band inside the (differently centred) target chart
    PMM::Correspondence<Mesh, Mesh>::Result r;
    double scale = 0.95;
    for(;; scale *= 0.9) {
      try {
        const auto t1 = clock::now();
        r = c.locate(PMM::Chart_alignment::chart_similarity(0, 0, 0, scale));
        const double loc = std::chrono::duration<double>(clock::now() - t1).count();
        const auto& tm = c.timings();
        const double total = std::chrono::duration<double>(clock::now() - t0).count();
        std::printf("\n| step                          | time (s) |\n|-------------------------------|----------|\n");
        std::printf("| copy + min-area hole filling  | %8.3f |\n", tm.copy_and_fill);
        std::printf("| source LSCM (band ∪ filled)   | %8.3f |\n", tm.source_lscm);
        std::printf("| target LSCM (Ω1, with copy)   | %8.3f |\n", tm.target_lscm);
        std::printf("| canonical frames              | %8.3f |\n", tm.frames);
        std::printf("| AABB tree of the target chart | %8.3f |\n", tm.aabb);
        std::printf("| location of %7zu vertices   | %8.3f |\n", r.vertices.size(), loc);
        std::printf("| total                         | %8.3f |\n", total);
        std::printf("(band %zu vertices, filled hole %zu triangles, LSCM attempts source %zu target %zu, "
                    "near-degenerate chart faces source %zu target %zu, alignment scale %.3f)\n",
                    r.vertices.size(), r.filled_triangles.size(), c.source_chart().lscm_attempts,
                    c.target_chart().lscm_attempts, c.source_chart().number_of_degenerate_faces,
                    c.target_chart().number_of_degenerate_faces, scale);
        break;
      } catch(const PMM::Invalid_input& e) {
        if(e.code() != PMM::Error_code::OUTSIDE_TARGET_REGION || scale < 0.3) {
          std::cerr << e.what() << "\n";
          return 1;
        }
      }
    }
  }
  return 0;
}

// our LSCM against CGAL's on a copy of `faces` of `m`, CGAL's default pins; then another pin pair
// solved on the same assembled system (the pin retries of Chart::parameterize() reuse it)
static int bench_lscm(const std::string& name, const Mesh& m, const std::vector<face_descriptor>& fs)
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  using clock = std::chrono::steady_clock;
  using Point_2 = K::Point_2;
  using Two_pins = SMP::Two_vertices_parameterizer_3<Mesh>;
  Mesh chart;
  CGAL::copy_face_graph(CGAL::Face_filtered_graph<Mesh>(m, fs), chart);
  Mesh::Halfedge_index bh;
  for(Mesh::Halfedge_index h : halfedges(chart))
    if(is_border(h, chart)) { bh = h; break; }
  auto vimap = get(CGAL::vertex_index, chart);
  auto uv_cgal = chart.add_property_map<vertex_descriptor, Point_2>("v:uv_cgal", Point_2(0, 0)).first;
  auto uv_ours = chart.add_property_map<vertex_descriptor, Point_2>("v:uv_ours", Point_2(0, 0)).first;
  auto pin_cgal = chart.add_property_map<vertex_descriptor, bool>("v:pin_cgal", false).first;
  auto pin_ours = chart.add_property_map<vertex_descriptor, bool>("v:pin_ours", false).first;

  auto t0 = clock::now();
  const SMP::Error_code sc =
    SMP::LSCM_parameterizer_3<Mesh, Two_pins>().parameterize(chart, bh, uv_cgal, vimap, pin_cgal);
  const double t_cgal = std::chrono::duration<double>(clock::now() - t0).count();
  t0 = clock::now();
  const PMM::internal::LSCM_system<Mesh, decltype(vimap)> system(chart, bh, vimap);
  const double t_assembly = std::chrono::duration<double>(clock::now() - t0).count();
  SMP::Error_code so = Two_pins().parameterize(chart, bh, uv_ours, vimap, pin_ours);
  if(so == SMP::OK) so = system.solve(uv_ours, pin_ours);
  const double t_ours = std::chrono::duration<double>(clock::now() - t0).count();
  if(sc != SMP::OK || so != SMP::OK) {
    std::cerr << name << ": LSCM failed (CGAL: " << SMP::get_error_message(sc) << ", ours: "
              << SMP::get_error_message(so) << ")\n";
    return 1;
  }
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300}, diff = 0.;
  for(vertex_descriptor v : vertices(chart)) {
    const Point_2 a = get(uv_cgal, v), b = get(uv_ours, v);
    for(int c = 0; c < 2; ++c) { lo[c] = std::min(lo[c], a[c]); hi[c] = std::max(hi[c], a[c]); }
    diff = std::max(diff, std::max(std::abs(a.x() - b.x()), std::abs(a.y() - b.y())));
  }
  // another pin pair on the same system: two border vertices half the border apart
  std::vector<vertex_descriptor> border;
  for(Mesh::Halfedge_index h : halfedges_around_face(bh, chart)) border.push_back(target(h, chart));
  for(vertex_descriptor v : vertices(chart)) { put(uv_ours, v, Point_2(0, 0)); put(pin_ours, v, false); }
  t0 = clock::now();
  Two_pins other(border[0], border[border.size() / 2]);
  so = other.parameterize(chart, bh, uv_ours, vimap, pin_ours);
  if(so == SMP::OK) so = system.solve(uv_ours, pin_ours);
  const double t_retry = std::chrono::duration<double>(clock::now() - t0).count();
  std::printf("| %-26s | %8zu | %8.3f | %8.3f | %8.3f | %8.3f | %6.1f | %9.1e |\n", name.c_str(),
              num_vertices(chart), t_cgal, t_ours, t_assembly, t_retry, t_cgal / t_ours,
              diff / std::max(hi[0] - lo[0], hi[1] - lo[1]));
  return so == SMP::OK ? 0 : 1;
}

int main(int argc, char** argv)
{
  std::string file = std::string(CGAL_DATA_DIR) + "/meshes/elephant.off";
  int levels = 3, repeat = 1, grid = 396;
  std::size_t region_vertices = 40000;
  double feature_fraction = 0.3;
  std::vector<std::size_t> lscm_sizes = {10000, 30000, 100000};
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--levels" && i + 1 < argc) levels = std::atoi(argv[++i]);
    else if(a == "--region-vertices" && i + 1 < argc) region_vertices = std::strtoul(argv[++i], nullptr, 10);
    else if(a == "--feature-fraction" && i + 1 < argc) feature_fraction = std::atof(argv[++i]);
    else if(a == "--repeat" && i + 1 < argc) repeat = std::atoi(argv[++i]);
    else if(a == "--grid" && i + 1 < argc) grid = std::atoi(argv[++i]);
    else if(a == "--lscm-sizes" && i + 1 < argc) {
      lscm_sizes.clear();
      for(char* p = argv[++i]; *p;) {
        lscm_sizes.push_back(std::strtoul(p, &p, 10));
        if(*p == ',') ++p;
        else if(*p) { std::cerr << "bad --lscm-sizes\n"; return 2; }
      }
    }
    else if(a[0] != '-') file = a;
    else { std::cerr << "unknown option " << a << "\n"; return 2; }
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read triangle mesh " << file << "\n";
    return 1;
  }
  CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(levels));
  std::cout << file << " Loop-subdivided " << levels << "x: " << num_vertices(mesh) << " vertices, "
            << num_faces(mesh) << " faces" << std::endl;

  // grow a ring region around a vertex until it has region_vertices vertices, keeping the last
  // one that is a disk; try a few centres and keep the largest region
  std::vector<face_descriptor> roi;
  std::vector<int> depth;
  int rings = 0;
  std::size_t roi_v = 0;
  for(std::size_t c = 0; c < 8 && roi_v < region_vertices; ++c) {
    const vertex_descriptor center(static_cast<Mesh::size_type>(c * (num_vertices(mesh) / 8)));
    const std::vector<int> d = ring_depths(mesh, center);
    for(int r = 8;; r += 8) {
      std::vector<face_descriptor> fs = ring_faces(mesh, d, r);
      if(!is_disk(mesh, fs)) break;
      const std::size_t nv = PMM::internal::Face_set<Mesh>(mesh, fs).vertices().size();
      if(nv > roi_v) { roi.swap(fs); rings = r; roi_v = nv; depth = d; }
      if(nv >= region_vertices) break;
    }
  }
  const int feature_rings = std::max(1, static_cast<int>(feature_fraction * rings));
  const std::vector<face_descriptor> feature = ring_faces(mesh, depth, feature_rings);
  std::cout << "Ω0: " << rings << " rings, " << roi.size() << " faces, " << roi_v << " vertices; Ωf: "
            << feature_rings << " rings, " << feature.size() << " faces; Ω1 = Ω0 on the same mesh" << std::endl;

  int status = run(mesh, roi, feature, repeat);

  // a smooth height field with a region of about the same size, where LSCM is one-to-one
  {
    const int n = grid;
    Mesh g = pmm_test::make_grid<Mesh>(n, n, 1., 1.,
                                       [](double x, double y) { return 0.15 * std::sin(3 * x) * std::cos(2 * y); },
                                       0.2, 5);
    std::vector<face_descriptor> groi, gfeature;
    int k = 0;
    for(face_descriptor f : faces(g)) {
      const int cell = k++ / 2, i = cell % n, j = cell / n;
      const double x = (i + 0.5) / n - 0.5, y = (j + 0.5) / n - 0.5;
      if(std::abs(x) < 0.4 && std::abs(y) < 0.4) groi.push_back(f);
      if(std::abs(x) < 0.12 && std::abs(y) < 0.12) gfeature.push_back(f);
    }
    std::cout << "\nheight field " << n << "x" << n << ": " << num_vertices(g) << " vertices; Ω0 "
              << groi.size() << " faces, "
              << PMM::internal::Face_set<Mesh>(g, groi).vertices().size() << " vertices; Ωf "
              << gfeature.size() << " faces; Ω1 = Ω0" << std::endl;
    status |= run(g, groi, gfeature, repeat);
  }

  // the charts' LSCM: ours (assembly + factorisation by Spd_factorization) against CGAL's, default
  // pins; "retry" is one more pin pair solved on our assembled system; difference: max |uv|
  // difference over the chart's extent
  std::printf("\nLSCM, ours (%s) against CGAL's LSCM_parameterizer_3:\n",
              PMM::internal::Spd_factorization::name());
  std::printf("| region                     | vertices | CGAL (s) | ours (s) | assembly | retry(s) | ratio  "
              "| max diff  |\n|----------------------------|----------|----------|----------|----------|----------"
              "|--------|-----------|\n");
  status |= bench_lscm("Ω0 of the subdivided mesh ", mesh, roi); // Ω: 2 bytes, 1 column
  for(std::size_t nv : lscm_sizes) {
    const int n = std::max(2, static_cast<int>(std::lround(std::sqrt(static_cast<double>(nv)))) - 1);
    Mesh g = pmm_test::make_grid<Mesh>(
      n, n, 1., 1., [](double x, double y) { return 0.15 * std::sin(3 * x) * std::cos(2 * y); }, 0.2, 5);
    std::vector<face_descriptor> all(faces(g).begin(), faces(g).end());
    status |= bench_lscm("height field " + std::to_string(n) + "x" + std::to_string(n), g, all);
  }
  return status;
}
