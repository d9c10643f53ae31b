// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of min_area_hole_filling.h: the dynamic program against an exhaustive enumeration of
// all triangulations, planar convex polygons (area = shoelace area), a 1000-edge hole, CGAL's
// own triangulate_hole on real meshes, forbidden diagonals, degenerate triangles, error paths.

#define BOOST_TEST_MODULE test_min_area_hole_filling
#include <boost/test/unit_test.hpp>
#include <boost/mpl/list.hpp>

#include <CGAL/Poisson_mesh_merging/min_area_hole_filling.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include "pmm_test_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
namespace PMP = CGAL::Polygon_mesh_processing;

typedef CGAL::Simple_cartesian<double> K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::mpl::list<Surface_mesh, Polyhedron> Meshes;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
// CGAL's triangulate_hole builds a Delaunay_triangulation_3, whose preconditions fail with
// Simple_cartesian<double> in Debug builds: compare with CGAL on EPICK meshes
typedef boost::mpl::list<CGAL::Surface_mesh<Epick::Point_3>, CGAL::Polyhedron_3<Epick> > Epick_meshes;
typedef std::array<int, 3> Tri;

namespace {

double triangle_area(const Point& a, const Point& b, const Point& c)
{
  return std::sqrt(CGAL::to_double(CGAL::squared_area(a, b, c)));
}

double total_area(const std::vector<Point>& P, const std::vector<Tri>& T)
{
  double a = 0.;
  for(const Tri& t : T) a += triangle_area(P[t[0]], P[t[1]], P[t[2]]);
  return a;
}

// Independent enumeration of all triangulations of the polygon whose vertices are `poly` (in
// order): the triangle on the first edge (poly[0], poly[1]) has some apex poly[m], m >= 2, and
// splits the rest into the polygons poly[1..m] and poly[m..end] + poly[0].
std::vector<std::vector<Tri> > all_triangulations(const std::vector<int>& poly)
{
  std::vector<std::vector<Tri> > result;
  const std::size_t n = poly.size();
  if(n < 3) { result.emplace_back(); return result; }
  for(std::size_t m = 2; m < n; ++m) {
    std::vector<int> left(poly.begin() + 1, poly.begin() + m + 1);
    std::vector<int> right(poly.begin() + m, poly.end());
    right.push_back(poly[0]);
    const auto L = all_triangulations(left), R = all_triangulations(right);
    Tri t = {poly[0], poly[1], poly[m]};
    std::sort(t.begin(), t.end());
    for(const auto& l : L)
      for(const auto& r : R) {
        std::vector<Tri> s = l;
        s.insert(s.end(), r.begin(), r.end());
        s.push_back(t);
        result.push_back(s);
      }
  }
  return result;
}

// n-2 distinct triangles, i<j<k, every polygon edge used once and in the polygon's direction,
// every other edge (diagonal) twice, once in each direction (consistent orientation)
bool is_valid_triangulation(int n, const std::vector<Tri>& T, std::string& why)
{
  if(int(T.size()) != n - 2) { why = "wrong number of triangles"; return false; }
  std::set<Tri> distinct(T.begin(), T.end());
  if(distinct.size() != T.size()) { why = "repeated triangle"; return false; }
  std::map<std::pair<int, int>, int> directed;
  for(const Tri& t : T) {
    if(!(0 <= t[0] && t[0] < t[1] && t[1] < t[2] && t[2] < n)) { why = "bad indices"; return false; }
    for(int e = 0; e < 3; ++e) ++directed[std::make_pair(t[e], t[(e + 1) % 3])];
  }
  for(const auto& d : directed) {
    const int a = d.first.first, b = d.first.second;
    const bool polygon_edge = (b == (a + 1) % n) || (a == (b + 1) % n);
    if(d.second != 1) { why = "directed edge used twice"; return false; }
    const bool has_opposite = directed.count(std::make_pair(b, a)) > 0;
    if(polygon_edge) {
      if(b != (a + 1) % n) { why = "polygon edge against the polygon's direction"; return false; }
      if(has_opposite) { why = "polygon edge used twice"; return false; }
    }
    else if(!has_opposite) { why = "diagonal used once"; return false; }
  }
  for(int a = 0; a < n; ++a)
    if(!directed.count(std::make_pair(a, (a + 1) % n))) { why = "polygon edge missing"; return false; }
  return true;
}

std::vector<Tri> run_dp(const std::vector<Point>& P)
{
  std::vector<Tri> T;
  PMM::triangulate_hole_polyline_min_area(P, std::back_inserter(T));
  return T;
}

template <typename Mesh>
using point_t = typename boost::property_traits<
  typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>::value_type;

template <typename Mesh, typename V>
point_t<Mesh> point_of(const Mesh& m, V v)
{
  return get(CGAL::vertex_point, m, v);
}

using pmm_test::halfedge_t;
using pmm_test::face_t;

template <typename Mesh>
std::vector<halfedge_t<Mesh> > border_cycles(const Mesh& m)
{
  std::vector<halfedge_t<Mesh> > cycles;
  PMP::extract_boundary_cycles(m, std::back_inserter(cycles));
  return cycles;
}

template <typename Mesh>
std::vector<point_t<Mesh> > hole_points(const Mesh& m, halfedge_t<Mesh> h)
{
  std::vector<point_t<Mesh> > P;
  for(halfedge_t<Mesh> g : CGAL::halfedges_around_face(h, m)) P.push_back(point_of(m, source(g, m)));
  return P;
}

template <typename Mesh>
double faces_area(const std::vector<face_t<Mesh> >& faces, const Mesh& m)
{
  double a = 0.;
  for(face_t<Mesh> f : faces) a += CGAL::to_double(PMP::face_area(f, m));
  return a;
}

template <typename Mesh>
bool has_collinear_face(const std::vector<face_t<Mesh> >& faces, const Mesh& m)
{
  for(face_t<Mesh> f : faces) {
    halfedge_t<Mesh> h = halfedge(f, m);
    if(CGAL::collinear(point_of(m, source(h, m)), point_of(m, target(h, m)), point_of(m, target(next(h, m), m))))
      return true;
  }
  return false;
}

template <typename Mesh>
std::vector<point_t<Mesh> > all_points(const Mesh& m)
{
  std::vector<point_t<Mesh> > P;
  for(auto v : vertices(m)) P.push_back(point_of(m, v));
  return P;
}

template <typename Mesh>
int error_code_of_fill(Mesh& m, halfedge_t<Mesh> h)
{
  std::vector<face_t<Mesh> > out;
  try {
    PMM::triangulate_hole_min_area(m, h, std::back_inserter(out));
  } catch(const PMM::Invalid_input& e) {
    return static_cast<int>(e.code());
  }
  return -1;
}

template <typename F>
int error_code_of(F&& f)
{
  try { f(); } catch(const PMM::Invalid_input& e) { return static_cast<int>(e.code()); }
  return -1;
}

} // namespace

// (a) the DP equals the exhaustive minimum on random non-planar polylines of 3..10 points
BOOST_AUTO_TEST_CASE(dp_equals_exhaustive_minimum)
{
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-1., 1.);
  double worst_rel = 0.;
  int cases = 0;
  for(int n = 3; n <= 10; ++n) {
    std::vector<int> poly(n);
    for(int i = 0; i < n; ++i) poly[i] = i;
    const auto all = all_triangulations(poly);
    // Catalan numbers: the enumeration is complete
    const long catalan[] = {1, 1, 2, 5, 14, 42, 132, 429, 1430};
    BOOST_TEST(long(all.size()) == catalan[n - 2]);
    for(int trial = 0; trial < 30; ++trial) {
      std::vector<Point> P;
      const double pi = std::acos(-1.);
      for(int i = 0; i < n; ++i) {
        const double ph = 2 * pi * i / n + 0.3 * u(rng);
        // a bumpy, non-planar loop; every third trial fully random points
        if(trial % 3 == 0) P.emplace_back(u(rng), u(rng), u(rng));
        else P.emplace_back(std::cos(ph) * (1 + 0.3 * u(rng)), std::sin(ph), 0.8 * u(rng));
      }
      double best = std::numeric_limits<double>::infinity();
      for(const auto& T : all) {
        std::string why;
        BOOST_REQUIRE(is_valid_triangulation(n, T, why)); // the checker accepts every triangulation
        best = (std::min)(best, total_area(P, T));
      }
      const std::vector<Tri> T = run_dp(P);
      std::string why;
      BOOST_TEST(is_valid_triangulation(n, T, why), why);
      const double a = total_area(P, T);
      worst_rel = (std::max)(worst_rel, std::abs(a - best) / best);
      BOOST_TEST(a <= best * (1 + 1e-12));
      BOOST_TEST(a >= best * (1 - 1e-12));
      ++cases;
    }
  }
  BOOST_TEST_MESSAGE("exhaustive: " << cases << " polylines of 3..10 points, max relative gap "
                     << worst_rel);
}

// output iterators of several value types, and the named-parameter overload
BOOST_AUTO_TEST_CASE(output_types)
{
  const std::vector<Point> P = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0.2), Point(0, 1, 0)};
  std::vector<std::tuple<int, int, int> > a;
  std::vector<std::array<int, 3> > b;
  std::vector<std::array<std::size_t, 3> > c;
  std::vector<CGAL::Triple<int, int, int> > d;
  PMM::triangulate_hole_polyline_min_area(P, std::back_inserter(a));
  PMM::triangulate_hole_polyline_min_area(P, std::back_inserter(b));
  PMM::triangulate_hole_polyline_min_area(P, std::back_inserter(c));
  PMM::triangulate_hole_polyline_min_area(P, std::back_inserter(d));
  std::vector<std::array<int, 3> > e;
  PMM::triangulate_hole_polyline_min_area(P, std::back_inserter(e),
                                          CGAL::parameters::geom_traits(K()));
  BOOST_TEST(a.size() == 2u);
  BOOST_TEST(b.size() == 2u);
  BOOST_TEST(c.size() == 2u);
  BOOST_TEST(d.size() == 2u);
  BOOST_TEST(e.size() == 2u);
  for(std::size_t i = 0; i < 2; ++i) {
    BOOST_TEST(std::get<0>(a[i]) == b[i][0]);
    BOOST_TEST(std::get<1>(a[i]) == b[i][1]);
    BOOST_TEST(std::get<2>(a[i]) == b[i][2]);
    BOOST_TEST(int(c[i][1]) == b[i][1]);
    BOOST_TEST(d[i].second == b[i][1]);
    BOOST_TEST(e[i] == b[i]);
  }
  // EPICK points
  std::vector<Epick::Point_3> Q;
  for(const Point& p : P) Q.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::array<int, 3> > f;
  PMM::triangulate_hole_polyline_min_area(Q, std::back_inserter(f));
  BOOST_TEST(f == b);
}

// (b) planar convex polygons: the total area is the polygon's (shoelace) area
BOOST_AUTO_TEST_CASE(planar_convex_polygons)
{
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0., 1.);
  const double pi = std::acos(-1.);
  double worst_rel = 0.;
  for(int trial = 0; trial < 60; ++trial) {
    const int n = (trial < 30) ? 3 + trial : 3 + int(u(rng) * 200);
    std::vector<double> angles;
    if(trial < 30 || trial % 2 == 0)
      for(int i = 0; i < n; ++i) angles.push_back(2 * pi * i / n); // regular
    else {
      for(int i = 0; i < n; ++i) angles.push_back(2 * pi * u(rng));
      std::sort(angles.begin(), angles.end());
      angles.erase(std::unique(angles.begin(), angles.end()), angles.end());
    }
    const double ra = 0.5 + 2 * u(rng), rb = 0.5 + 2 * u(rng);
    std::vector<std::array<double, 2> > q;
    for(double a : angles) q.push_back({ra * std::cos(a), rb * std::sin(a)});
    const int m = int(q.size());
    double shoelace = 0.;
    for(int i = 0; i < m; ++i)
      shoelace += q[i][0] * q[(i + 1) % m][1] - q[(i + 1) % m][0] * q[i][1];
    shoelace = 0.5 * std::abs(shoelace);
    // embed in a random plane
    std::array<double, 3> e1 = {u(rng) - .5, u(rng) - .5, u(rng) - .5}, e2 = {u(rng) - .5, u(rng) - .5, u(rng) - .5};
    auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    };
    const double l1 = std::sqrt(dot(e1, e1));
    for(double& c : e1) c /= l1;
    const double d12 = dot(e1, e2);
    for(int c = 0; c < 3; ++c) e2[c] -= d12 * e1[c];
    const double l2 = std::sqrt(dot(e2, e2));
    for(double& c : e2) c /= l2;
    std::vector<Point> P;
    for(const auto& xy : q)
      P.emplace_back(3 + xy[0] * e1[0] + xy[1] * e2[0], -1 + xy[0] * e1[1] + xy[1] * e2[1],
                     2 + xy[0] * e1[2] + xy[1] * e2[2]);
    const std::vector<Tri> T = run_dp(P);
    std::string why;
    BOOST_TEST(is_valid_triangulation(m, T, why), why);
    const double a = total_area(P, T);
    worst_rel = (std::max)(worst_rel, std::abs(a - shoelace) / shoelace);
    BOOST_TEST(std::abs(a - shoelace) <= 1e-12 * shoelace);
  }
  BOOST_TEST_MESSAGE("planar convex: max relative area error " << worst_rel);
}

// (c) a hole of 1000 edges on a wavy open sphere is filled; the mesh becomes closed and valid
BOOST_AUTO_TEST_CASE_TEMPLATE(thousand_edge_hole, Mesh, Meshes)
{
  Mesh m = pmm_test::make_open_wavy_sphere<Mesh>(1., 5, 1000, 0.1);
  const auto cycles = border_cycles(m);
  BOOST_REQUIRE(cycles.size() == 1u);
  const std::vector<Point> P = hole_points(m, cycles[0]);
  BOOST_REQUIRE(P.size() == 1000u);
  const std::size_t nv = num_vertices(m), nf = num_faces(m);
  std::vector<face_t<Mesh> > faces;
  PMM::triangulate_hole_min_area(m, cycles[0], std::back_inserter(faces));
  BOOST_TEST(faces.size() == 998u);
  BOOST_TEST(num_vertices(m) == nv);
  BOOST_TEST(num_faces(m) == nf + 998);
  BOOST_TEST(CGAL::is_valid_polygon_mesh(m));
  BOOST_TEST(CGAL::is_triangle_mesh(m));
  BOOST_TEST(CGAL::is_closed(m));
  BOOST_TEST(PMP::is_outward_oriented(m));
  // the filled area is the polyline DP's minimum (no degenerate triangles here)
  const double a_mesh = faces_area(faces, m), a_dp = total_area(P, run_dp(P));
  BOOST_TEST_MESSAGE("1000-edge hole: filled area " << a_mesh << ", polyline DP " << a_dp);
  BOOST_TEST(std::abs(a_mesh - a_dp) <= 1e-9 * a_dp);
  BOOST_TEST(!has_collinear_face(faces, m));
}

// (c') the dynamic program on several threads (the blocks of rows pipelined column by column)
// gives the triangulation of one thread: on a 300-edge hole of the wavy sphere (small enough for
// the sanitizer build), and on a square hole of a flat grid (144 edges), whose collinear sides
// take the degenerate-avoiding path
BOOST_AUTO_TEST_CASE(same_triangulation_on_several_threads)
{
  // the faces' vertex triples (in the order written), after filling the hole (the shortest
  // border cycle) of a copy of `m` on `threads` threads
  auto filled = [](const Surface_mesh& m, unsigned threads) {
    Surface_mesh copy = m;
    halfedge_t<Surface_mesh> hole = border_cycles(copy).front();
    for(auto h : border_cycles(copy))
      if(hole_points(copy, h).size() < hole_points(copy, hole).size()) hole = h;
    std::vector<face_t<Surface_mesh> > faces;
    PMM::triangulate_hole_min_area(copy, hole, std::back_inserter(faces), PMM::parameters::number_of_threads(threads));
    std::vector<std::array<std::size_t, 3> > triples;
    for(auto f : faces) {
      std::array<std::size_t, 3> t;
      int k = 0;
      for(auto v : CGAL::vertices_around_face(halfedge(f, copy), copy)) t[k++] = std::size_t(v);
      triples.push_back(t);
    }
    BOOST_TEST(CGAL::is_valid_polygon_mesh(copy));
    return triples;
  };
  const Surface_mesh sphere = pmm_test::make_open_wavy_sphere<Surface_mesh>(1., 5, 300, 0.1);
  // a flat grid of 48 x 48 vertices without the cells inside [6, 42]^2: a square hole
  Surface_mesh grid = pmm_test::make_flat_grid<Surface_mesh>(48, 48, 48., 48.);
  std::vector<face_t<Surface_mesh> > inner;
  for(face_t<Surface_mesh> f : faces(grid)) {
    bool in = true;
    for(auto v : CGAL::vertices_around_face(halfedge(f, grid), grid)) {
      const Point& p = grid.point(v);
      if(p.x() < 6 || p.x() > 42 || p.y() < 6 || p.y() > 42) in = false;
    }
    if(in) inner.push_back(f);
  }
  for(face_t<Surface_mesh> f : inner) CGAL::Euler::remove_face(halfedge(f, grid), grid);
  grid.collect_garbage();
  std::size_t shortest = std::numeric_limits<std::size_t>::max();
  for(auto h : border_cycles(grid)) shortest = (std::min)(shortest, hole_points(grid, h).size());
  BOOST_REQUIRE(shortest >= std::size_t(PMM::internal::Min_area_triangulator::parallel_from));
  for(const Surface_mesh* m : std::array<const Surface_mesh*, 2>{{&sphere, &grid}}) {
    const auto one = filled(*m, 1);
    BOOST_TEST(one.size() == (m == &sphere ? std::size_t(298) : shortest - 2));
    for(unsigned threads : {2u, 3u}) BOOST_TEST((filled(*m, threads) == one), threads << " threads");
  }
}

// (d) on CGAL's elephant-with-holes.off and on a patch cut out of elephant.off: never more
// area than CGAL's triangulate_hole on the same hole, and a valid mesh
BOOST_AUTO_TEST_CASE_TEMPLATE(not_larger_than_cgal_triangulate_hole, Mesh, Epick_meshes)
{
  int compared = 0;
  for(int source = 0; source < 2; ++source) {
    Mesh ours, cgal;
    if(source == 0) {
      ours = pmm_test::read_cgal_mesh<Mesh>("elephant-with-holes.off");
    }
    else {
      // remove a geodesic-ish disk (8 rings of faces around a vertex) from elephant.off
      ours = pmm_test::read_cgal_mesh<Mesh>("elephant.off");
      auto center = *std::next(vertices(ours).begin(), 1000);
      std::set<face_t<Mesh> > patch;
      std::set<typename boost::graph_traits<Mesh>::vertex_descriptor> ring = {center};
      for(int r = 0; r < 8; ++r) {
        std::set<typename boost::graph_traits<Mesh>::vertex_descriptor> next_ring;
        for(auto v : ring)
          for(face_t<Mesh> f : CGAL::faces_around_target(halfedge(v, ours), ours)) {
            if(f == boost::graph_traits<Mesh>::null_face() || !patch.insert(f).second) continue;
            for(auto w : CGAL::vertices_around_face(halfedge(f, ours), ours)) next_ring.insert(w);
          }
        ring = next_ring;
      }
      for(face_t<Mesh> f : patch) CGAL::Euler::remove_face(halfedge(f, ours), ours);
    }
    cgal = ours;
    const auto our_cycles = border_cycles(ours), cgal_cycles = border_cycles(cgal);
    BOOST_REQUIRE(our_cycles.size() == cgal_cycles.size());
    BOOST_REQUIRE(!our_cycles.empty());
    double sum_ours = 0., sum_cgal = 0., min_ratio = 1.;
    std::size_t max_edges = 0;
    for(std::size_t c = 0; c < our_cycles.size(); ++c) {
      const auto P = hole_points(ours, our_cycles[c]);
      BOOST_REQUIRE(P == hole_points(cgal, cgal_cycles[c])); // same hole in both copies
      std::vector<face_t<Mesh> > f_ours, f_cgal;
      PMM::triangulate_hole_min_area(ours, our_cycles[c], std::back_inserter(f_ours));
      PMP::triangulate_hole(cgal, cgal_cycles[c], std::back_inserter(f_cgal));
      BOOST_TEST(f_ours.size() == P.size() - 2);
      const double a_ours = faces_area(f_ours, ours), a_cgal = faces_area(f_cgal, cgal);
      sum_ours += a_ours;
      sum_cgal += a_cgal;
      min_ratio = (std::min)(min_ratio, a_ours / a_cgal);
      max_edges = (std::max)(max_edges, P.size());
      if(f_cgal.size() == P.size() - 2) { // CGAL added no Steiner points: same polyline
        BOOST_TEST(a_ours <= a_cgal * (1 + 1e-12));
        ++compared;
      }
    }
    BOOST_TEST_MESSAGE((source == 0 ? "elephant-with-holes.off" : "elephant.off minus a patch")
                       << ": " << our_cycles.size() << " holes (up to " << max_edges
                       << " edges), total area ours " << sum_ours << ", CGAL " << sum_cgal
                       << ", smallest ratio ours/CGAL " << min_ratio);
    BOOST_TEST(CGAL::is_valid_polygon_mesh(ours));
    BOOST_TEST(CGAL::is_closed(ours));
    BOOST_TEST(CGAL::is_valid_polygon_mesh(cgal));
    BOOST_TEST(PMP::is_outward_oriented(ours));
  }
  BOOST_TEST(compared >= 2);
}

// a diagonal that already is an edge of the mesh is never used, even when it is the cheapest
BOOST_AUTO_TEST_CASE_TEMPLATE(existing_edge_is_forbidden, Mesh, Meshes)
{
  // two wings glued along the edge a-c; the hole is the quad a, b, c, d
  const std::vector<Point> pts = {Point(0, 0, 0), Point(1, 3, 1),  Point(2, 0, 0),
                                  Point(1, -3, 1), Point(1, 1, -1), Point(1, -1, -1)};
  enum { a, b, c, d, e, f };
  Mesh m;
  pmm_test::build_mesh(pts, {{a, b, e}, {b, c, e}, {c, a, e}, {a, c, f}, {c, d, f}, {d, a, f}}, m);
  const auto cycles = border_cycles(m);
  BOOST_REQUIRE(cycles.size() == 1u);
  const std::vector<Point> P = hole_points(m, cycles[0]);
  BOOST_REQUIRE(P.size() == 4u);
  // without the mesh, the cheapest diagonal is a-c
  const std::vector<Tri> T = run_dp(P);
  std::set<Point> diag_free;
  {
    std::map<std::pair<int, int>, int> count;
    for(const Tri& t : T)
      for(int k = 0; k < 3; ++k) ++count[std::minmax(t[k], t[(k + 1) % 3])];
    for(const auto& x : count)
      if(x.second == 2) { diag_free.insert(P[x.first.first]); diag_free.insert(P[x.first.second]); }
  }
  BOOST_TEST((diag_free == std::set<Point>{pts[a], pts[c]}));
  std::vector<face_t<Mesh> > faces;
  PMM::triangulate_hole_min_area(m, cycles[0], std::back_inserter(faces));
  BOOST_TEST(faces.size() == 2u);
  BOOST_TEST(CGAL::is_valid_polygon_mesh(m));
  BOOST_TEST(CGAL::is_closed(m));
  // the new edge is b-d: both new faces contain b and d
  for(face_t<Mesh> fc : faces) {
    std::set<Point> fp;
    for(auto v : CGAL::vertices_around_face(halfedge(fc, m), m)) fp.insert(point_of(m, v));
    BOOST_TEST(fp.count(pts[b]) == 1u);
    BOOST_TEST(fp.count(pts[d]) == 1u);
  }
}

// a hole of 3 edges becomes one triangle; a closed mesh minus one face is closed again
BOOST_AUTO_TEST_CASE_TEMPLATE(triangle_hole, Mesh, Meshes)
{
  Mesh m = pmm_test::make_uv_sphere<Mesh>(1., 3, 5);
  const std::size_t nf = num_faces(m);
  const face_t<Mesh> f0 = *faces(m).begin();
  const halfedge_t<Mesh> h0 = halfedge(f0, m);
  const std::vector<Point> before = hole_points(m, h0);
  CGAL::Euler::remove_face(h0, m);
  const auto cycles = border_cycles(m);
  BOOST_REQUIRE(cycles.size() == 1u);
  std::vector<face_t<Mesh> > out;
  PMM::triangulate_hole_min_area(m, cycles[0], std::back_inserter(out));
  BOOST_TEST(out.size() == 1u);
  BOOST_TEST(num_faces(m) == nf);
  BOOST_TEST(CGAL::is_closed(m));
  BOOST_TEST(CGAL::is_valid_polygon_mesh(m));
  BOOST_TEST(PMP::is_outward_oriented(m));
  BOOST_TEST(std::abs(faces_area(out, m) - triangle_area(before[0], before[1], before[2])) <= 1e-15);
}

// internal DP: when every triangulation uses a forbidden chord, no triangulation is returned
BOOST_AUTO_TEST_CASE(all_chords_forbidden)
{
  std::vector<double> x = {0, 1, 1, 0, -0.5}, y = {0, 0, 1, 1, 0.5}, z = {0, 0, 0, 0, 0.1};
  PMM::internal::Min_area_triangulator dp(x, y, z);
  std::vector<Tri> T;
  auto res = dp.run<true>([](int, int) { return true; }, [](int, int, int) { return false; }, T);
  BOOST_TEST(!res.valid);
  BOOST_TEST(T.empty());
  // only the fan from vertex 0 allowed
  res = dp.run<true>([](int i, int) { return i != 0; }, [](int, int, int) { return false; }, T);
  BOOST_TEST(res.valid);
  BOOST_TEST(T.size() == 3u);
  for(const Tri& t : T) BOOST_TEST(t[0] == 0);
}

// degenerate triangles are avoided by the mesh version when possible
BOOST_AUTO_TEST_CASE_TEMPLATE(degenerate_triangles_avoided, Mesh, Meshes)
{
  // a 4x4 flat grid without its central 2x2 block: an 8-edge hole with 3 collinear vertices
  // per side; every triangulation of it has the same area (4 cells), some have zero-area faces
  Mesh m = pmm_test::make_flat_grid<Mesh>(4, 4, 4., 4.);
  std::vector<face_t<Mesh> > inner;
  for(face_t<Mesh> f : faces(m)) {
    bool in = true;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) {
      const Point& p = point_of(m, v);
      if(p.x() < 1 || p.x() > 3 || p.y() < 1 || p.y() > 3) in = false;
    }
    if(in) inner.push_back(f);
  }
  BOOST_REQUIRE(inner.size() == 8u);
  for(face_t<Mesh> f : inner) CGAL::Euler::remove_face(halfedge(f, m), m);
  const auto cycles = border_cycles(m);
  halfedge_t<Mesh> hole = cycles[0];
  for(auto h : cycles)
    if(hole_points(m, h).size() == 8u) hole = h;
  const std::vector<Point> P = hole_points(m, hole);
  BOOST_REQUIRE(P.size() == 8u);
  // exhaustive: some triangulations have a collinear triangle
  std::vector<int> poly = {0, 1, 2, 3, 4, 5, 6, 7};
  int with_degenerate = 0;
  for(const auto& T : all_triangulations(poly))
    for(const Tri& t : T)
      if(CGAL::collinear(P[t[0]], P[t[1]], P[t[2]])) { ++with_degenerate; break; }
  BOOST_TEST(with_degenerate > 0);
  std::vector<face_t<Mesh> > faces;
  PMM::triangulate_hole_min_area(m, hole, std::back_inserter(faces));
  BOOST_TEST(faces.size() == 6u);
  BOOST_TEST(!has_collinear_face(faces, m));
  BOOST_TEST(std::abs(faces_area(faces, m) - 4.) <= 1e-12);
  BOOST_TEST(CGAL::is_valid_polygon_mesh(m));
}

// an EPICK mesh: exact collinearity decides the degenerate triangles
BOOST_AUTO_TEST_CASE(epick_mesh_degenerate_triangles_avoided)
{
  typedef CGAL::Surface_mesh<Epick::Point_3> Emesh;
  // a square hole with 4 collinear vertices per side (integer coordinates: exactly on the lines)
  std::vector<Epick::Point_3> pts;
  for(int i = 0; i < 3; ++i) pts.emplace_back(i, 0., 0.);
  for(int i = 0; i < 3; ++i) pts.emplace_back(3., i, 0.);
  for(int i = 0; i < 3; ++i) pts.emplace_back(3. - i, 3., 0.);
  for(int i = 0; i < 3; ++i) pts.emplace_back(0., 3. - i, 0.);
  // the hole as the border of a one-face-wide frame: an outer ring of vertices around it
  const int n = int(pts.size());
  for(int i = 0; i < n; ++i) {
    const auto& p = pts[i];
    pts.emplace_back(2. * p.x() - 1.5, 2. * p.y() - 1.5, 0.05);
  }
  std::vector<std::array<int, 3> > tris;
  for(int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    tris.push_back({i, n + i, n + j});
    tris.push_back({i, n + j, j});
  }
  Emesh m;
  pmm_test::build_mesh(pts, tris, m);
  std::vector<Emesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(m, std::back_inserter(cycles));
  BOOST_REQUIRE(cycles.size() == 2u);
  Emesh::Halfedge_index inner = cycles[0];
  for(auto h : cycles)
    if(CGAL::abs(m.point(source(h, m)).z()) == 0.) inner = h;
  std::vector<Emesh::Face_index> out;
  PMM::triangulate_hole_min_area(m, inner, std::back_inserter(out));
  BOOST_TEST(out.size() == std::size_t(n - 2));
  double area = 0.;
  for(auto f : out) {
    auto h = halfedge(f, m);
    const auto &a = m.point(source(h, m)), &b = m.point(target(h, m)),
               &c = m.point(target(next(h, m), m));
    BOOST_TEST(!CGAL::collinear(a, b, c));
    area += std::sqrt(CGAL::to_double(CGAL::squared_area(a, b, c)));
  }
  BOOST_TEST(std::abs(area - 9.) <= 1e-12);
  BOOST_TEST(CGAL::is_valid_polygon_mesh(m));
}

// (e) error paths; the inputs are unchanged afterwards
BOOST_AUTO_TEST_CASE(polyline_errors)
{
  const int degenerate = static_cast<int>(PMM::Error_code::DEGENERATE_INPUT);
  std::vector<Tri> T;
  for(int n = 0; n < 3; ++n) {
    std::vector<Point> P;
    for(int i = 0; i < n; ++i) P.emplace_back(i, i * i, 0);
    BOOST_TEST(error_code_of([&] { run_dp(P); }) == degenerate);
  }
  std::vector<Point> P = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 0)};
  BOOST_TEST(error_code_of([&] { run_dp(P); }) == degenerate); // first point repeated
  P = {Point(0, 0, 0), Point(1, std::numeric_limits<double>::quiet_NaN(), 0), Point(0, 1, 0)};
  BOOST_TEST(error_code_of([&] { run_dp(P); }) == degenerate);
  try { run_dp(P); } catch(const PMM::Invalid_input& e) { BOOST_TEST(e.index() == 1u); }
  P[1] = Point(std::numeric_limits<double>::infinity(), 0, 0);
  BOOST_TEST(error_code_of([&] { run_dp(P); }) == degenerate);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(mesh_errors_leave_mesh_unchanged, Mesh, Meshes)
{
  const int invalid_param = static_cast<int>(PMM::Error_code::INVALID_PARAMETER);
  const int degenerate = static_cast<int>(PMM::Error_code::DEGENERATE_INPUT);
  Mesh m = pmm_test::make_open_wavy_sphere<Mesh>(1., 4, 12, 0.1);
  const std::size_t nv = num_vertices(m), nf = num_faces(m), ne = num_edges(m);
  const std::vector<Point> pts = all_points(m);
  auto unchanged = [&]() {
    return num_vertices(m) == nv && num_faces(m) == nf && num_edges(m) == ne &&
           all_points(m) == pts && CGAL::is_valid_polygon_mesh(m) &&
           border_cycles(m).size() == 1u;
  };
  // a halfedge with a face
  halfedge_t<Mesh> inner = halfedge(*faces(m).begin(), m);
  BOOST_TEST(error_code_of_fill(m, inner) == invalid_param);
  BOOST_TEST(unchanged());
  BOOST_TEST(error_code_of_fill(m, boost::graph_traits<Mesh>::null_halfedge()) == invalid_param);
  BOOST_TEST(unchanged());

  // a pinched hole: two triangles sharing one vertex, whose border cycle visits it twice
  Mesh bowtie;
  pmm_test::build_mesh(std::vector<Point>{Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0),
                                          Point(-1, 0, 0), Point(-1, -1, 0)},
                       {{0, 1, 2}, {0, 3, 4}}, bowtie);
  const auto cycles = border_cycles(bowtie);
  const std::size_t bv = num_vertices(bowtie), bf = num_faces(bowtie);
  for(auto h : cycles) {
    const std::size_t len = hole_points(bowtie, h).size();
    if(len == 6u) BOOST_TEST(error_code_of_fill(bowtie, h) == degenerate);
    BOOST_TEST_MESSAGE("bowtie border cycle of " << len << " edges");
  }
  BOOST_TEST(num_vertices(bowtie) == bv);
  BOOST_TEST(num_faces(bowtie) == bf);

  // a non-finite hole point
  Mesh open = pmm_test::make_open_wavy_sphere<Mesh>(1., 4, 12, 0.1);
  const auto oc = border_cycles(open);
  put(get(CGAL::vertex_point, open), source(oc[0], open),
      Point(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  const std::size_t of = num_faces(open);
  BOOST_TEST(error_code_of_fill(open, oc[0]) == degenerate);
  BOOST_TEST(num_faces(open) == of);
  BOOST_TEST(CGAL::is_valid_polygon_mesh(open));
}
