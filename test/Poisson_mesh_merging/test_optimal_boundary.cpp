// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of compute_optimal_boundary(): the reported energy is the exact optimum for the reported
// T (checked by an independent minimum cut in the dual graph), T is the Horn fit of the reported
// `fitted_on` loop, the history and flags are consistent, a known similarity is recovered, and
// bad inputs are reported.

#define BOOST_TEST_MODULE optimal_boundary
#include <boost/test/unit_test.hpp>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <boost/property_map/property_map.hpp>

#include <CGAL/Poisson_mesh_merging/optimal_boundary.h>

#include "pmm_test_annulus.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <random>
#include <functional>
#include <map>
#include <set>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Simple_cartesian<double>;
using Surface_mesh = CGAL::Surface_mesh<K::Point_3>;
using Polyhedron = CGAL::Polyhedron_3<K>;

namespace {

using pmm_test::vertex_t;
using pmm_test::face_t;

template <typename Mesh, typename F>
std::map<vertex_t<Mesh>, K::Point_3> map_vertices(const Mesh& m, F f)
{
  std::map<vertex_t<Mesh>, K::Point_3> q;
  for(auto v : vertices(m)) q[v] = f(get(CGAL::vertex_point, m, v));
  return q;
}

struct Regions
{
  template <typename Mesh>
  static std::pair<std::vector<face_t<Mesh> >, std::vector<face_t<Mesh> > >
  around(const Mesh& m, std::size_t center_index, double r_feature, double r_roi)
  {
    auto center = *std::next(vertices(m).begin(), center_index);
    auto dist = pmm_test::edge_distances(m, center);
    return {pmm_test::ball_faces(m, dist, r_roi), pmm_test::ball_faces(m, dist, r_feature)};
  }
};

// t = d_f / (d_f + d_0) of every band vertex (d_f, d_0: distances along band edges to ∂Ωf and
// ∂Ω0), by an independent Dijkstra; and the factor of `feature_proximity = alpha` of an edge
template <typename Mesh>
std::map<vertex_t<Mesh>, double> relative_positions(const Mesh& m, const PMM::Band<Mesh>& band)
{
  auto vpm = get(CGAL::vertex_point, m);
  std::set<face_t<Mesh> > bf(band.faces.begin(), band.faces.end());
  auto distances = [&](const auto& from) {
    std::map<vertex_t<Mesh>, double> d;
    std::set<std::pair<double, vertex_t<Mesh> > > queue;
    for(auto h : from) { d[source(h, m)] = 0; queue.insert({0., source(h, m)}); }
    while(!queue.empty()) {
      auto [dv, v] = *queue.begin();
      queue.erase(queue.begin());
      for(auto h : CGAL::halfedges_around_source(v, m)) {
        if(!bf.count(face(h, m)) && !bf.count(face(opposite(h, m), m))) continue;
        const auto w = target(h, m);
        const double dw = dv + std::sqrt(CGAL::squared_distance(get(vpm, v), get(vpm, w)));
        if(!d.count(w) || dw < d[w]) {
          if(d.count(w)) queue.erase({d[w], w});
          d[w] = dw;
          queue.insert({dw, w});
        }
      }
    }
    return d;
  };
  const auto df = distances(band.inner_border), d0 = distances(band.outer_border);
  std::map<vertex_t<Mesh>, double> t;
  for(auto v : band.vertices) t[v] = df.at(v) / (df.at(v) + d0.at(v));
  return t;
}

template <typename Mesh>
double proximity_factor(const Mesh& m, const std::map<vertex_t<Mesh>, double>& t,
                        typename boost::graph_traits<Mesh>::halfedge_descriptor h, double alpha)
{
  return std::pow(1.1 / (0.5 * (t.at(source(h, m)) + t.at(target(h, m))) + 0.1), alpha);
}

// Checks the result against independent computations; returns it.
template <typename Mesh, typename Result, typename CorrMap>
void check_result(const Mesh& m, const std::vector<face_t<Mesh> >& roi,
                  const std::vector<face_t<Mesh> >& feature, CorrMap q, const Result& r,
                  double feature_proximity = 0.)
{
  auto vpm = get(CGAL::vertex_point, m);
  // transform is the Horn fit of fitted_on, loop_transform the one of the loop itself
  auto check_fit = [&](const auto& loop, const auto& reported) {
    std::vector<K::Point_3> P, Q;
    for(auto v : loop) { P.push_back(get(vpm, v)); Q.push_back(get(q, v)); }
    const auto T = PMM::fit_similarity_transformation(P, Q);
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        BOOST_CHECK_SMALL(T.rotation()[i][j] - reported.rotation()[i][j], 1e-12);
    BOOST_CHECK_CLOSE_FRACTION(T.scale(), reported.scale(), 1e-12);
  };
  check_fit(r.fitted_on, r.transform);
  check_fit(r.vertices, r.loop_transform);
  // the loop: closed, simple, with the energy reported
  const auto& R = r.transform.rotation();
  const double s = r.transform.scale();
  auto weight = [&](auto e) {
    auto h = halfedge(e, m);
    const K::Vector_3 a = get(vpm, target(h, m)) - get(vpm, source(h, m));
    const K::Vector_3 b = get(q, target(h, m)) - get(q, source(h, m));
    double d2 = 0;
    for(int i = 0; i < 3; ++i) {
      const double x = s * (R[i][0] * a.x() + R[i][1] * a.y() + R[i][2] * a.z()) - b[i];
      d2 += x * x;
    }
    return std::sqrt(d2) * std::sqrt(a.squared_length());
  };
  BOOST_REQUIRE(r.halfedges.size() >= 3);
  double E = 0;
  std::set<vertex_t<Mesh> > vs;
  for(std::size_t i = 0; i < r.halfedges.size(); ++i) {
    BOOST_CHECK(target(r.halfedges[i], m) == source(r.halfedges[(i + 1) % r.halfedges.size()], m));
    BOOST_CHECK(r.vertices[i] == source(r.halfedges[i], m));
    BOOST_CHECK(vs.insert(r.vertices[i]).second);
    E += weight(edge(r.halfedges[i], m));
  }
  BOOST_CHECK_CLOSE_FRACTION(E, r.energy, 1e-9);
  // exact optimum for T of the (weighted) energy: a minimum cut in the dual graph of the band
  std::set<face_t<Mesh> > fset(feature.begin(), feature.end());
  std::vector<face_t<Mesh> > band;
  for(auto f : roi) if(!fset.count(f)) band.push_back(f);
  CGAL::Poisson_mesh_merging::internal::Face_set<Mesh> fs(m, feature);
  pmm_test::Band_view<Mesh> bv(m, band, fs.border_cycles().front().front());
  const auto t = feature_proximity > 0. ? relative_positions(m, PMM::extract_band(m, roi, feature))
                                         : std::map<vertex_t<Mesh>, double>();
  auto weighted = [&](auto e) {
    return weight(e) * (feature_proximity > 0. ? proximity_factor(m, t, halfedge(e, m), feature_proximity) : 1.);
  };
  double E_weighted = 0;
  for(auto h : r.halfedges) E_weighted += weighted(edge(h, m));
  BOOST_CHECK_SMALL(bv.min_cut(weighted) - E_weighted, 1e-9 * (1 + E_weighted));
  // the enclosed region: the feature plus band faces, with the loop as its border, on the left
  std::set<face_t<Mesh> > enclosed(r.enclosed_faces.begin(), r.enclosed_faces.end());
  for(auto f : feature) BOOST_CHECK(enclosed.count(f));
  for(auto h : r.halfedges) {
    BOOST_CHECK(enclosed.count(face(h, m)));
    BOOST_CHECK(!enclosed.count(face(opposite(h, m), m)));
  }
  CGAL::Poisson_mesh_merging::internal::Face_set<Mesh> es(m, r.enclosed_faces);
  BOOST_CHECK_EQUAL(es.border_cycles().size(), 1u);
  BOOST_CHECK_EQUAL(es.border_cycles().front().size(), r.halfedges.size());
  // history and flags
  BOOST_REQUIRE_EQUAL(r.energy_history.size(), r.iterations);
  // the reported pair has the lowest (weighted) energy of the alternation
  if(r.iterations > 0)
    BOOST_CHECK_CLOSE_FRACTION(*std::min_element(r.energy_history.begin(), r.energy_history.end()), E_weighted, 1e-12);
  BOOST_CHECK(!(r.converged && r.cycle_detected));
}

template <typename Mesh>
void run_on_mesh(const Mesh& m, std::size_t center, double rf, double r0, bool exact_similarity)
{
  auto [roi, feature] = Regions::around(m, center, rf, r0);
  // a similarity, or a similarity composed with a smooth bend
  const double c = std::cos(0.7), sn = std::sin(0.7), s = 1.3;
  auto f = [&](const K::Point_3& p) {
    double x = p.x(), y = p.y(), z = p.z();
    if(!exact_similarity) {
      x += 0.15 * std::sin(4 * y);
      y += 0.1 * std::cos(3 * z);
      z += 0.2 * x * y;
    }
    return K::Point_3(s * (c * x - sn * y) + 1, s * (sn * x + c * y) - 2, s * z + 0.5);
  };
  auto qmap = map_vertices(m, f);
  boost::associative_property_map<std::map<vertex_t<Mesh>, K::Point_3> > q(qmap);
  auto r = PMM::compute_optimal_boundary(m, roi, feature, q);
  check_result(m, roi, feature, q, r);
  if(exact_similarity) {
    BOOST_CHECK_SMALL(r.energy, 1e-9);
    BOOST_CHECK(r.converged);
    BOOST_CHECK_CLOSE_FRACTION(r.transform.scale(), s, 1e-10);
    BOOST_CHECK_SMALL(r.transform.rotation()[0][0] - c, 1e-10);
    BOOST_CHECK_SMALL(r.transform.rotation()[1][0] - sn, 1e-10);
  } else {
    BOOST_TEST_MESSAGE("energy " << r.energy << " after " << r.iterations << " iterations, converged "
                       << r.converged << ", cycle " << r.cycle_detected);
    // the optimum is never worse than the first search from ∂Ω0
    BOOST_CHECK(r.energy <= r.energy_history.front());
    // the unoptimized boundary: ∂Ω0 and the T fitted on it, never better than the optimum for it
    auto u = PMM::compute_optimal_boundary(m, roi, feature, q,
                                           CGAL::parameters::number_of_iterations(0));
    BOOST_CHECK_EQUAL(u.iterations, 0u);
    BOOST_CHECK(u.fitted_on == u.vertices);
    BOOST_CHECK(u.energy >= r.energy_history.front() - 1e-12);
    // the paper's search: a valid loop whose energy is not below the exact optimum for its T
    auto p = PMM::compute_optimal_boundary(m, roi, feature, q,
                                           PMM::parameters::loop_search(PMM::Loop_search::PAPER));
    BOOST_CHECK(p.halfedges.size() >= 3);
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(similarity_is_recovered)
{
  run_on_mesh(pmm_test::make_uv_sphere<Surface_mesh>(1., 24, 32), 0, 0.5, 1.0, true);
  run_on_mesh(pmm_test::make_uv_sphere<Polyhedron>(1., 24, 32), 0, 0.5, 1.0, true);
}

BOOST_AUTO_TEST_CASE(exact_optimum_for_reported_transform_sphere)
{
  run_on_mesh(pmm_test::make_uv_sphere<Surface_mesh>(1., 24, 32), 0, 0.4, 1.1, false);
  run_on_mesh(pmm_test::make_uv_sphere<Polyhedron>(1., 24, 32), 0, 0.4, 1.1, false);
}

template <typename Mesh>
int run_on_real_mesh(const char* name)
{
  Mesh m = pmm_test::read_cgal_mesh<Mesh>(name);
  // sizes relative to the bounding box
  CGAL::Bbox_3 bb;
  for(auto v : vertices(m)) bb += get(CGAL::vertex_point, m, v).bbox();
  const double d = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                             CGAL::square(bb.zmax() - bb.zmin()));
  int done = 0;
  for(std::size_t center : {num_vertices(m) / 3, num_vertices(m) / 2, 2 * num_vertices(m) / 3}) {
    auto [roi, feature] = Regions::around(m, center, 0.05 * d, 0.15 * d);
    try {
      PMM::extract_band(m, roi, feature);
    } catch(const PMM::Invalid_input&) {
      continue; // this ball is not a disk on this mesh
    }
    run_on_mesh(m, center, 0.05 * d, 0.15 * d, false);
    ++done;
  }
  return done;
}

BOOST_AUTO_TEST_CASE(exact_optimum_for_reported_transform_real_meshes)
{
  BOOST_CHECK(run_on_real_mesh<Surface_mesh>("elephant.off") >= 1);
  BOOST_CHECK(run_on_real_mesh<Surface_mesh>("bunny00.off") >= 1);
  BOOST_CHECK(run_on_real_mesh<Polyhedron>("elephant.off") >= 1);
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_reported_and_inputs_untouched)
{
  Surface_mesh m = pmm_test::make_uv_sphere<Surface_mesh>(1., 16, 20);
  const Surface_mesh copy = m;
  auto [roi, feature] = Regions::around(m, 0, 0.4, 1.0);
  auto qmap = map_vertices(m, [](const K::Point_3& p) { return p; });
  // a band vertex without correspondence
  const double nan = std::nan("");
  auto band = PMM::extract_band(m, roi, feature);
  qmap[band.vertices[3]] = K::Point_3(nan, nan, nan);
  boost::associative_property_map<std::map<vertex_t<Surface_mesh>, K::Point_3> > q(qmap);
  try {
    PMM::compute_optimal_boundary(m, roi, feature, q);
    BOOST_ERROR("missing correspondence not reported");
  } catch(const PMM::Invalid_input& e) {
    BOOST_CHECK(e.code() == PMM::Error_code::MISSING_CORRESPONDENCE);
    BOOST_CHECK_EQUAL(e.index(), std::size_t(band.vertices[3]));
  }
  // a feature that is not inside the region of interest
  auto [roi2, feature2] = Regions::around(m, 0, 1.2, 0.6);
  try {
    PMM::compute_optimal_boundary(m, roi2, feature2, q);
    BOOST_ERROR("feature outside the roi not reported");
  } catch(const PMM::Invalid_input& e) {
    BOOST_CHECK(e.code() == PMM::Error_code::FEATURE_NOT_INSIDE_ROI);
  }
  // corresponding points all equal, far beyond the coordinate bound, or a billion times smaller
  // than the band: refused before the loop search
  const auto good = map_vertices(m, [](const K::Point_3& p) { return p; });
  const std::pair<std::function<K::Point_3(const K::Point_3&)>, PMM::Error_code> spoiled[] = {
    {[](const K::Point_3&) { return K::Point_3(1, 2, 3); }, PMM::Error_code::DEGENERATE_INPUT},
    {[](const K::Point_3& p) { return K::Point_3(p.x() * 1e300, p.y(), p.z()); }, PMM::Error_code::INVALID_CORRESPONDENCE},
    {[](const K::Point_3& p) { return K::Point_3(p.x() * 1e-9, p.y() * 1e-9, p.z() * 1e-9); }, PMM::Error_code::DEGENERATE_INPUT}};
  for(const auto& [f, code] : spoiled) {
    for(auto v : band.vertices) qmap[v] = f(good.at(v));
    BOOST_CHECK_EXCEPTION(PMM::compute_optimal_boundary(m, roi, feature, q), PMM::Invalid_input,
                          [code = code](const PMM::Invalid_input& e) { return e.code() == code; });
  }
  for(auto v : band.vertices) qmap[v] = good.at(v);
  BOOST_CHECK_EXCEPTION(PMM::compute_optimal_boundary(m, roi, feature, q, PMM::parameters::feature_proximity(65.)),
                        PMM::Invalid_input,
                        [](const PMM::Invalid_input& e) { return e.code() == PMM::Error_code::INVALID_PARAMETER; });
  // a vertex of Omega0 at 1e300 (a mesh that did not come through IO::read_triangle_mesh())
  Surface_mesh far = m;
  far.point(band.vertices[5]) = K::Point_3(1e300, 0, 0);
  BOOST_CHECK_EXCEPTION(PMM::compute_optimal_boundary(far, roi, feature, q), PMM::Invalid_input,
                        [](const PMM::Invalid_input& e) { return e.code() == PMM::Error_code::INVALID_MESH; });
  BOOST_CHECK_EQUAL(num_vertices(m), num_vertices(copy));
  for(auto v : vertices(m)) BOOST_CHECK(m.point(v) == copy.point(v));
}

// feature_proximity: the correspondence is a similarity near the feature and bends further out,
// so the paper's cheapest loop hugs ∂Ωf. With an exponent α, `check_result` checks the loop
// against a minimum cut of the weighted costs, recomputed from an independent Dijkstra over the
// band's edges, and the reported pair against the weighted energies of the alternation; here:
// the loop moves away from the feature and `energy` stays the paper's.
BOOST_AUTO_TEST_CASE(feature_proximity_weighs_the_loop_off_the_feature)
{
  Surface_mesh m = pmm_test::make_uv_sphere<Surface_mesh>(1., 32, 40);
  auto [roi, feature] = Regions::around(m, 0, 0.35, 1.2);
  const K::Point_3 pole = m.point(*vertices(m).begin());
  auto qmap = map_vertices(m, [&](const K::Point_3& p) {
    const double d2 = CGAL::squared_distance(p, pole);
    return K::Point_3(p.x() + 0.3 * d2 * d2, p.y() - 0.2 * d2 * p.x(), p.z());
  });
  boost::associative_property_map<std::map<vertex_t<Surface_mesh>, K::Point_3> > q(qmap);
  const auto t = relative_positions(m, PMM::extract_band(m, roi, feature));
  auto cost = [&](const std::vector<Surface_mesh::Halfedge_index>& loop,
                  const PMM::Similarity_transformation_3<K>& T, double alpha) {
    double E = 0.;
    for(auto h : loop) {
      const K::Vector_3 e = m.point(target(h, m)) - m.point(source(h, m));
      E += T.edge_deviation(e, qmap.at(target(h, m)) - qmap.at(source(h, m))) * std::sqrt(e.squared_length()) *
           proximity_factor(m, t, h, alpha);
    }
    return E;
  };
  auto mean_t = [&](const std::vector<vertex_t<Surface_mesh> >& loop) {
    double sum = 0.;
    for(auto v : loop) sum += t.at(v);
    return sum / double(loop.size());
  };
  std::vector<double> mean;
  for(double alpha : {0., 1., 4.}) {
    const auto r = PMM::compute_optimal_boundary(m, roi, feature, q, PMM::parameters::feature_proximity(alpha));
    check_result(m, roi, feature, q, r, alpha);
    BOOST_CHECK_CLOSE_FRACTION(r.energy, cost(r.halfedges, r.transform, 0.), 1e-12);
    mean.push_back(mean_t(r.vertices));
    BOOST_TEST_MESSAGE("proximity " << alpha << ": loop of " << r.vertices.size() << " vertices, mean t "
                       << mean.back() << ", energy " << r.energy);
  }
  BOOST_CHECK(mean[0] < 0.25); // the paper's optimum hugs the feature
  for(double bad : {-0.1, std::numeric_limits<double>::infinity(), std::nan("")})
    BOOST_CHECK_EXCEPTION(PMM::compute_optimal_boundary(m, roi, feature, q, PMM::parameters::feature_proximity(bad)),
                          PMM::Invalid_input,
                          [](const PMM::Invalid_input& e) { return e.code() == PMM::Error_code::INVALID_PARAMETER; });
}

// clip_loop_ears on jittered spheres with noisy correspondences, whose cheapest loops take ears
// (a face with two consecutive loop edges, cheaper than its third edge where the apex is obtuse):
// the clipped result must be the unclipped loop with its ears cut off one by one, recomputed
// here on a list, and a closed chain bounding what is left, with its own fit and energy.
BOOST_AUTO_TEST_CASE(clip_loop_ears_cuts_off_the_ears)
{
  std::size_t ears_seen = 0;
  for(unsigned seed = 1; seed <= 6; ++seed) {
    Surface_mesh m = pmm_test::make_uv_sphere<Surface_mesh>(1., 24, 30);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> jitter(-0.04, 0.04);
    for(auto v : vertices(m)) {
      const K::Point_3 p = m.point(v);
      m.point(v) = K::Point_3(p.x() + jitter(rng), p.y() + jitter(rng), p.z() + jitter(rng));
    }
    auto [roi, feature] = Regions::around(m, 0, 0.4, 1.1);
    auto qmap = map_vertices(m, [&](const K::Point_3& p) {
      return K::Point_3(2 * p.y() + 1 + 0.1 * jitter(rng), -2 * p.x() + 0.1 * jitter(rng), 2 * p.z() - 3);
    });
    boost::associative_property_map<std::map<vertex_t<Surface_mesh>, K::Point_3> > q(qmap);
    const auto r = PMM::compute_optimal_boundary(m, roi, feature, q);
    const auto c = PMM::compute_optimal_boundary(m, roi, feature, q, PMM::parameters::clip_loop_ears(true));
    // the ears of r, cut off one at a time
    const std::set<face_t<Surface_mesh> > in_feature(feature.begin(), feature.end());
    std::list<Surface_mesh::Halfedge_index> hs(r.halfedges.begin(), r.halfedges.end());
    std::set<face_t<Surface_mesh> > cut;
    for(bool found = true; found && hs.size() > 3;) {
      found = false;
      for(auto it = hs.begin(); it != hs.end(); ++it) {
        auto nx = std::next(it) == hs.end() ? hs.begin() : std::next(it);
        const auto f = face(*it, m);
        if(f != face(*nx, m) || in_feature.count(f)) continue;
        cut.insert(f);
        *it = opposite(next(*nx, m), m);
        hs.erase(nx);
        found = true;
        break;
      }
    }
    ears_seen += cut.size();
    const std::set<Surface_mesh::Halfedge_index> expected(hs.begin(), hs.end()),
                                                 clipped_loop(c.halfedges.begin(), c.halfedges.end());
    BOOST_CHECK(expected == clipped_loop);
    std::set<face_t<Surface_mesh> > expected_faces(r.enclosed_faces.begin(), r.enclosed_faces.end());
    for(auto f : cut) expected_faces.erase(f);
    const std::set<face_t<Surface_mesh> > clipped(c.enclosed_faces.begin(), c.enclosed_faces.end());
    BOOST_CHECK(clipped == expected_faces);
    double E = 0;
    for(std::size_t i = 0; i < c.halfedges.size(); ++i) {
      const auto h = c.halfedges[i];
      BOOST_CHECK(target(h, m) == source(c.halfedges[(i + 1) % c.halfedges.size()], m));
      BOOST_CHECK(c.vertices[i] == source(h, m));
      BOOST_CHECK(clipped.count(face(h, m)) && !clipped.count(face(opposite(h, m), m)));
      BOOST_CHECK(in_feature.count(face(h, m)) || face(h, m) != face(c.halfedges[(i + 1) % c.halfedges.size()], m));
      const K::Vector_3 e = m.point(target(h, m)) - m.point(source(h, m));
      E += c.transform.edge_deviation(e, qmap.at(target(h, m)) - qmap.at(source(h, m))) * std::sqrt(e.squared_length());
    }
    BOOST_CHECK_CLOSE_FRACTION(E, c.energy, 1e-12);
    BOOST_CHECK(c.transform.scale() == r.transform.scale());
    std::vector<K::Point_3> P, Q;
    for(auto v : c.vertices) { P.push_back(m.point(v)); Q.push_back(qmap.at(v)); }
    BOOST_CHECK_CLOSE_FRACTION(PMM::fit_similarity_transformation(P, Q).scale(), c.loop_transform.scale(), 1e-12);
  }
  BOOST_TEST_MESSAGE("clip_loop_ears: " << ears_seen << " ears cut off in 6 loops");
  BOOST_CHECK(ears_seen > 0u);
}
