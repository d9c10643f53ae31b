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
#include <random>
#include <set>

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
