// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of stitch_into_target(), with both seam triangulations (remeshed strip, exact embedding):
// flat closed-form cases (exact areas), a closed sphere, real meshes, degenerate loops (on target
// vertices and edges; snapping), a region with a handle, every documented error, and the seam
// relaxation on the region's side (on its own, on jittered grids; the exact area and position
// checks of the other cases run without it, since it moves region vertices by design).

#define BOOST_TEST_MODULE test_stitch
#include <boost/test/unit_test.hpp>

#include <CGAL/Poisson_mesh_merging/stitch.h>

#include "pmm_test_geometry.h"
#include "pmm_test_meshes.h"
#include "pmm_test_stitch_flat.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>

namespace PMM = CGAL::Poisson_mesh_merging;
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Simple_cartesian<double>;
using EK = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = K::Point_3;
using Point_2 = K::Point_2;
using SM = CGAL::Surface_mesh<Point_3>;
using PH = CGAL::Polyhedron_3<K>;
using SM_EPICK = CGAL::Surface_mesh<EK::Point_3>;
using Seam = PMM::Seam_triangulation;
constexpr Seam REMESHED = Seam::REMESHED, EMBEDDED = Seam::EMBEDDED;

namespace {

const double pi = std::acos(-1.);

using pmm_test::d3;
using pmm_test::euler;
using pmm_test::min_angle_deg;
using pmm_test::tri_area;

using pmm_test::all_faces;
using pmm_test::disk_border;
using pmm_test::faces_where;
using pmm_test::make_disk;
using pmm_test::Seam_quality;
using pmm_test::seam_quality;
using pmm_test::vertex_list;
using pmm_test::xy_chart;

struct Quality { double min_area = 1e300, min_angle = 1e300; };

/// quality of all faces, or only of the faces with a vertex in `only` (output indices)
template <typename Mesh>
Quality quality(const Mesh& m, const std::set<std::size_t>* only = nullptr)
{
  auto vl = vertex_list(m);
  std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, std::size_t> idx;
  for(std::size_t i = 0; i < vl.size(); ++i) idx[vl[i]] = i;
  Quality q;
  for(auto f : faces(m)) {
    std::vector<std::array<double, 3> > p;
    bool touch = only == nullptr;
    for(auto h : halfedges_around_face(halfedge(f, m), m)) {
      p.push_back(d3(get(CGAL::vertex_point, m, target(h, m))));
      if(only && only->count(idx[target(h, m)])) touch = true;
    }
    if(!touch) continue;
    q.min_area = (std::min)(q.min_area, tri_area(p[0], p[1], p[2]));
    q.min_angle = (std::min)(q.min_angle, min_angle_deg(p[0], p[1], p[2]));
  }
  return q;
}

double polygon_area(const std::vector<Point_2>& c)
{
  double a = 0;
  for(std::size_t i = 0; i < c.size(); ++i) {
    const Point_2 &p = c[i], &q = c[(i + 1) % c.size()];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return a / 2;
}

bool inside_polygon(const std::vector<Point_2>& c, double x, double y)
{
  bool in = false;
  for(std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++)
    if(((c[i].y() > y) != (c[j].y() > y)) &&
       (x < (c[j].x() - c[i].x()) * (y - c[i].y()) / (c[j].y() - c[i].y()) + c[i].x()))
      in = !in;
  return in;
}
double distance_to_polygon(const std::vector<Point_2>& c, double x, double y)
{
  double d = 1e300;
  for(std::size_t i = 0; i < c.size(); ++i) {
    const Point_2 &a = c[i], &b = c[(i + 1) % c.size()];
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    double t = ((x - a.x()) * dx + (y - a.y()) * dy) / (dx * dx + dy * dy);
    t = (std::max)(0., (std::min)(1., t));
    d = (std::min)(d, std::hypot(x - a.x() - t * dx, y - a.y() - t * dy));
  }
  return d;
}

/// checks the seam: closed chain of output edges, each an interior edge (two faces), distinct vertices
template <typename Mesh>
void check_seam(const Mesh& out, const PMM::Stitch_result& r)
{
  auto vl = vertex_list(out);
  BOOST_TEST(r.seam.size() == r.number_of_seam_vertices);
  BOOST_TEST(std::set<std::size_t>(r.seam.begin(), r.seam.end()).size() == r.seam.size());
  std::size_t bad = 0;
  for(std::size_t i = 0; i < r.seam.size(); ++i) {
    auto e = halfedge(vl[r.seam[i]], vl[r.seam[(i + 1) % r.seam.size()]], out);
    if(!e.second || is_border_edge(e.first, out)) ++bad;
  }
  BOOST_TEST(bad == 0u);
}

/// the vertex count of a stitch output, computed from its parts: the kept target vertices, the seam
/// vertices that are not kept target vertices, the region's vertices off the loop, the Steiner
/// vertices and (remeshed) the points put on kept target edges
/// the stitch's Steiner vertices: in split region faces and, remeshed, in the strip
std::size_t steiner_vertices(const PMM::Stitch_result& res)
{
  return res.number_of_region_steiner_vertices + res.remeshed.number_of_steiner_vertices;
}

template <typename Mesh>
std::size_t expected_vertex_count(const PMM::Stitch_result& res, const Mesh& disk, std::size_t loop_size, Seam mode)
{
  std::set<std::ptrdiff_t> kept;
  for(auto x : res.target_to_output) if(x >= 0) kept.insert(x);
  std::size_t new_seam = 0;
  for(auto x : res.seam) if(!kept.count(static_cast<std::ptrdiff_t>(x))) ++new_seam;
  return kept.size() + new_seam + (num_vertices(disk) - loop_size) + steiner_vertices(res) +
         (mode == REMESHED ? res.remeshed.number_of_points_on_kept_edges : 0u);
}

template <typename Mesh, typename OutMesh = Mesh>
Seam_quality run_flat(double tolerance, int nloop, unsigned seed, bool check_exact_area, Seam mode = REMESHED,
                      PMM::Stitch_result* res_out = nullptr)
{
  pmm_test::Flat_case<Mesh> fc(nloop, seed);
  const Mesh &target = fc.target, &disk = fc.disk;
  const auto &omega = fc.omega;
  const auto &chart = fc.chart;
  const auto &loop = fc.loop;
  const double target_area = PMP::area(target), disk_area = PMP::area(disk);
  const long target_euler = euler(target);
  const Quality q_in_t = quality(target), q_in_d = quality(disk);

  OutMesh out;
  PMM::Stitch_result res;
  const bool remeshed = mode == REMESHED;
  // (without the seam relaxation, which moves region vertices and flips region edges by design:
  // the positions and areas are checked exactly below; the relaxation has its own tests)
  if(tolerance < 0) { // the default tolerance
    res = remeshed ? PMM::stitch_into_target(disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart, target,
                                             omega, xy_chart(target), out, PMM::parameters::relax_seam(false))
                   : PMM::stitch_into_target(disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart, target,
                                             omega, xy_chart(target), out,
                                             PMM::parameters::seam_triangulation(mode, PMM::parameters::relax_seam(false)));
    tolerance = 0.1;
    BOOST_TEST(res.embedded.snap_tolerance_used == (remeshed ? 0. : tolerance));
  } else
    res = PMM::stitch_into_target(disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart, target, omega,
                                  xy_chart(target), out,
                                  PMM::parameters::seam_triangulation(mode, PMM::parameters::snap_tolerance(
                                    tolerance, PMM::parameters::relax_seam(false))));
  double longest_edge = 0;
  for(auto e : edges(target))
    longest_edge = (std::max)(longest_edge, std::sqrt(CGAL::squared_distance(get(CGAL::vertex_point, target, source(e, target)),
                                                                           get(CGAL::vertex_point, target, CGAL::target(e, target)))));
  // how close to the loop a target vertex may be removed: the snapping radius (embedded), half
  // its shortest edge or inside the diametral circle of a loop segment (remeshed)
  const double reach = 1e-9 + (remeshed ? 0.5 * longest_edge : 0.1 * tolerance);
  auto encroaches_the_loop = [&](double x, double y) {
    for(std::size_t i = 0; remeshed && i < chart.size(); ++i) {
      const auto &a = chart[i], &b = chart[(i + 1) % chart.size()];
      const double cx = 0.5 * (a.x() + b.x()), cy = 0.5 * (a.y() + b.y());
      const double r2 = 0.25 * ((b.x() - a.x()) * (b.x() - a.x()) + (b.y() - a.y()) * (b.y() - a.y()));
      if((x - cx) * (x - cx) + (y - cy) * (y - cy) < r2 * (1 + 1e-9)) return true;
    }
    return false;
  };

  BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
  BOOST_TEST(CGAL::is_triangle_mesh(out));
  BOOST_TEST(euler(out) == target_euler);
  check_seam(out, res);
  BOOST_TEST(res.number_of_removed_target_faces > 0u);
  if(!remeshed) BOOST_TEST(res.embedded.number_of_split_target_edges > 0u);
  // each mode fills its own group only
  if(remeshed)
    BOOST_TEST(res.embedded.number_of_split_target_edges + res.embedded.number_of_flips +
               res.embedded.number_of_loop_points_on_target_vertices + res.embedded.number_of_vertices_passed_through == 0u);
  else
    BOOST_TEST((res.remeshed.number_of_steiner_vertices + res.remeshed.number_of_points_on_kept_edges +
                res.remeshed.number_of_points_on_loop_segments + res.remeshed.number_of_flips == 0u &&
                res.remeshed.quality_reached));
  // the counts: the output's vertices are its parts'; embedded, each loop point is a target
  // vertex, a point of a split edge or the centre of a split face; remeshed, nothing is snapped
  BOOST_TEST(num_vertices(out) == expected_vertex_count(res, disk, loop.size(), mode));
  if(remeshed)
    BOOST_TEST(res.embedded.number_of_snapped_points + res.embedded.number_of_split_target_faces == 0u);
  else
    BOOST_TEST(res.embedded.number_of_loop_points_on_target_vertices + res.embedded.number_of_loop_points_on_target_edges +
               res.embedded.number_of_split_target_faces == loop.size());
  if(!remeshed && tolerance == 0) BOOST_TEST(res.embedded.number_of_snapped_points == 0u);
  if(!remeshed) BOOST_TEST((res.embedded.snap_tolerance_used == tolerance || res.embedded.snap_tolerance_used == 0.)); // 0: retried

  // target vertices: exact coordinates outside, removed inside
  auto tl = vertex_list(target), ol = vertex_list(out);
  BOOST_TEST(res.target_to_output.size() == tl.size());
  std::size_t wrong_outside = 0, wrong_inside = 0, checked_in = 0;
  for(std::size_t i = 0; i < tl.size(); ++i) {
    auto p = get(CGAL::vertex_point, target, tl[i]);
    const double d = distance_to_polygon(chart, p.x(), p.y());
    if(d < reach || encroaches_the_loop(p.x(), p.y())) continue;
    if(inside_polygon(chart, p.x(), p.y())) {
      ++checked_in;
      if(res.target_to_output[i] != -1) ++wrong_inside;
    } else {
      if(res.target_to_output[i] < 0) { ++wrong_outside; continue; }
      if(d3(get(CGAL::vertex_point, out, ol[res.target_to_output[i]])) != d3(p)) ++wrong_outside;
    }
  }
  BOOST_TEST(checked_in > 10u);
  BOOST_TEST(wrong_inside == 0u);
  BOOST_TEST(wrong_outside == 0u);
  // region vertices: interior ones with their exact deformed coordinates, border ones on the loop point
  auto dl = vertex_list(disk);
  std::set<typename boost::graph_traits<Mesh>::vertex_descriptor> loopset(loop.begin(), loop.end());
  std::size_t wrong_region = 0;
  double max_loop_move = 0;
  for(std::size_t i = 0; i < dl.size(); ++i) {
    if(res.source_to_output[i] < 0) { ++wrong_region; continue; }
    auto po = d3(get(CGAL::vertex_point, out, ol[res.source_to_output[i]]));
    auto pi_ = d3(get(CGAL::vertex_point, disk, dl[i]));
    if(loopset.count(dl[i]))
      max_loop_move = (std::max)(max_loop_move, std::hypot(po[0] - pi_[0], po[1] - pi_[1], po[2] - pi_[2]));
    else if(po != pi_) ++wrong_region;
  }
  BOOST_TEST(wrong_region == 0u);
  BOOST_TEST(max_loop_move <= (tolerance == 0 || remeshed ? 1e-12 : tolerance * 0.1));
  // area: target - inside of the loop + region
  const double expected = target_area - polygon_area(chart) + disk_area;
  const double got = PMP::area(out);
  if(check_exact_area || remeshed) BOOST_TEST(std::abs(got - expected) <= 1e-9 * expected);
  else BOOST_TEST(std::abs(got - expected) <= (1e-9 + 0.2 * tolerance) * expected); // seam moved by <= tol * 0.06
  // quality at the seam
  std::set<std::size_t> seam(res.seam.begin(), res.seam.end());
  const Quality qs = quality(out, &seam), qa = quality(out);
  BOOST_TEST_MESSAGE("flat " << (remeshed ? "remeshed" : "embedded") << " (tol " << tolerance << ", " << nloop << " loop points): V=" << num_vertices(out)
            << " F=" << num_faces(out) << " seam=" << res.number_of_seam_vertices
            << " removed=" << res.number_of_removed_target_faces << " split edges=" << res.embedded.number_of_split_target_edges
            << " points on kept edges=" << res.remeshed.number_of_points_on_kept_edges
            << " split faces=" << res.embedded.number_of_split_target_faces << " snapped=" << res.embedded.number_of_snapped_points
            << " | area rel err " << std::abs(got - expected) / expected
            << " | min area in: target " << q_in_t.min_area << " region " << q_in_d.min_area
            << " seam " << qs.min_area << " | min angle in: target " << q_in_t.min_angle << " region "
            << q_in_d.min_angle << " seam " << qs.min_angle << " all " << qa.min_angle);
  BOOST_TEST(qs.min_area > 0);
  const Seam_quality sq = seam_quality(out, res);
  if(remeshed) {
    BOOST_TEST(res.remeshed.quality_reached);
    // the strip is Delaunay refined to 20.7 degrees except at sharp input corners; the loop's
    // corners here are above 90 degrees on the strip's side, the target's angles above 15
    BOOST_TEST(sq.target_side >= (std::min)(20.7, q_in_t.min_angle) - 1e-6);
  } else if(tolerance > 0) {
    // a seam triangle cannot be thinner than the snapping tolerance allows
    double h = 1e300; // shortest target edge or loop edge
    for(std::size_t i = 0; i < chart.size(); ++i)
      h = (std::min)(h, std::sqrt(CGAL::squared_distance(chart[i], chart[(i + 1) % chart.size()])));
    for(auto e : edges(target))
      h = (std::min)(h, std::sqrt(CGAL::squared_distance(get(CGAL::vertex_point, target, source(e, target)),
                                                         get(CGAL::vertex_point, target, CGAL::target(e, target)))));
    // (a seam segment is at least tolerance * h long; the Steiner triangles above it are about
    // equilateral, area (sqrt(3)/4) (tolerance h)^2, and the rows coarsen away from it)
    BOOST_TEST(qs.min_area >= 0.1 * tolerance * tolerance * h * h);
  }
  if(res_out) *res_out = res;
  return sq;
}

} // namespace

BOOST_AUTO_TEST_CASE(flat_surface_mesh_exact_area)
{
  for(unsigned seed : {1u, 2u, 3u}) {
    run_flat<SM>(0., 40, seed, true, EMBEDDED);
    run_flat<SM>(0., 40, seed, true, REMESHED);
  }
}
BOOST_AUTO_TEST_CASE(flat_surface_mesh_remeshed)
{
  for(unsigned seed : {1u, 4u}) run_flat<SM>(-1, 40, seed, false);
  run_flat<SM>(-1, 200, 5u, false); // loop finer than the target
  run_flat<SM>(-1, 7, 6u, false);   // loop much coarser than the target
}
BOOST_AUTO_TEST_CASE(flat_surface_mesh_with_snapping)
{
  for(unsigned seed : {1u, 4u}) run_flat<SM>(-1, 40, seed, false, EMBEDDED); // default tolerance
  run_flat<SM>(-1, 200, 5u, false, EMBEDDED); // loop finer than the target
  run_flat<SM>(-1, 7, 6u, false, EMBEDDED);   // loop much coarser than the target
  for(unsigned seed : {1u, 4u}) run_flat<SM>(1e-3, 40, seed, false, EMBEDDED);
}
// The snap tolerances and loop sizes of the sweep of bench_stitch (which prints the smallest seam
// angles of the table in benchmark/README.md), on fewer loops: for every tolerance, each run_flat
// check (a valid triangle mesh with the target's Euler characteristic, a closed seam, the target
// kept exactly away from the loop and removed inside it, the region's vertices where they were,
// loop points moved by at most 0.1 x the tolerance, the area to within 0.2 x the tolerance, the
// output's vertex count from its parts, every loop point placed once; remeshed: the strip's angles
// on the target side at least 20.7 degrees or the target's smallest; embedded: the seam triangles
// no smaller than the tolerance allows); and at every tolerance at least one seam face.
BOOST_AUTO_TEST_CASE(tolerance_sweep)
{
  for(int nloop : {12, 40, 150})
    for(double tol : {-1., 0., 1e-3, 1e-2, 0.05, 0.1, 0.2})
      for(unsigned seed = 20; seed < 24; ++seed) { // (bench_stitch: 20 to 29)
        BOOST_TEST_CONTEXT("loop points " << nloop << ", tolerance " << tol << ", seed " << seed) {
          PMM::Stitch_result r;
          const Seam_quality q = tol < 0 ? run_flat<SM>(0., nloop, seed, true, REMESHED, &r)
                                         : run_flat<SM>(tol, nloop, seed, tol == 0, EMBEDDED, &r);
          BOOST_TEST(q.faces > 0u);
          BOOST_TEST(r.number_of_seam_vertices >= std::size_t(nloop));
        }
      }
}

BOOST_AUTO_TEST_CASE(flat_polyhedron)
{
  run_flat<PH>(0., 40, 7u, true, EMBEDDED);
  run_flat<PH>(-1, 30, 8u, false);
}
BOOST_AUTO_TEST_CASE(flat_epick_output)
{
  run_flat<SM, SM_EPICK>(0., 40, 9u, true);
  run_flat<SM, SM_EPICK>(0., 40, 9u, true, EMBEDDED);
}

// ---------------------------------------------------------------------------------------------
// Closed target: a UV sphere, Ω1 = the northern cap, chart = orthographic projection on z = 0.

template <typename Mesh>
void run_sphere(int nloop, Seam mode = REMESHED)
{
  Mesh target = pmm_test::make_uv_sphere<Mesh>(1., 18, 28);
  auto omega = faces_where(target, [](double, double, double z) { return z > 0.35; });
  const double z0 = 0.8, rho = 0.6;
  std::vector<Point_3> border;
  std::vector<Point_2> chart;
  for(int j = 0; j < nloop; ++j) {
    const double a = 2 * pi * (j + 0.37) / nloop;
    border.emplace_back(rho * std::cos(a), rho * std::sin(a), z0);
    chart.emplace_back(border.back().x(), border.back().y());
  }
  Mesh cap = make_disk<Mesh>(border, Point_3(0, 0, 1.3), 5, 0.1);
  auto loop = disk_border(cap, nloop, 5);
  Mesh out;
  auto res = PMM::stitch_into_target(cap, all_faces(cap), get(CGAL::vertex_point, cap), loop, chart, target,
                                     omega, xy_chart(target), out, PMM::parameters::seam_triangulation(mode));
  BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
  BOOST_TEST(CGAL::is_closed(out));
  BOOST_TEST(euler(out) == 2);
  BOOST_TEST(PMP::is_outward_oriented(out));
  check_seam(out, res);
  // every target vertex below the loop's plane is kept with its exact coordinates
  auto tl = vertex_list(target), ol = vertex_list(out);
  std::size_t wrong = 0, removed = 0;
  for(std::size_t i = 0; i < tl.size(); ++i) {
    auto p = get(CGAL::vertex_point, target, tl[i]);
    // (remeshed: vertices within half an edge of the loop are replaced; the edges are < 0.25)
    if(std::hypot(p.x(), p.y()) > rho + (mode == REMESHED ? 0.125 : 1e-3) || p.z() < 0) {
      if(res.target_to_output[i] < 0 || d3(get(CGAL::vertex_point, out, ol[res.target_to_output[i]])) != d3(p)) ++wrong;
    } else if(std::hypot(p.x(), p.y()) < rho - 0.05 && p.z() > 0 && res.target_to_output[i] >= 0) ++wrong;
    if(res.target_to_output[i] < 0) ++removed;
  }
  BOOST_TEST(wrong == 0u);
  BOOST_TEST(removed > 0u);
  std::set<std::size_t> seam(res.seam.begin(), res.seam.end());
  const Quality qs = quality(out, &seam);
  BOOST_TEST_MESSAGE("sphere (" << nloop << " loop points): V=" << num_vertices(out) << " F=" << num_faces(out)
            << " seam=" << res.number_of_seam_vertices << " removed faces=" << res.number_of_removed_target_faces
            << " target min angle " << quality(target).min_angle << " cap min angle " << quality(cap).min_angle
            << " seam min angle " << qs.min_angle << " seam min area " << qs.min_area);
  BOOST_TEST(num_vertices(out) == expected_vertex_count(res, cap, loop.size(), mode));
  BOOST_TEST(num_faces(out) == 2 * num_vertices(out) - 4); // a closed triangle mesh of genus 0
  BOOST_TEST(res.number_of_removed_target_faces > 0u);
  BOOST_TEST(qs.min_area > 0);
}

BOOST_AUTO_TEST_CASE(closed_sphere)
{
  run_sphere<SM>(36);
  run_sphere<SM>(11);
  run_sphere<PH>(36);
  run_sphere<SM>(36, EMBEDDED);
  run_sphere<SM>(11, EMBEDDED);
}

BOOST_AUTO_TEST_CASE(region_face_with_two_split_border_edges)
{
  // a coarse disk (8 border points) with an ear triangle (b1, b0, e) outside the chord b0 b1:
  // the ear has two border edges, both crossed by the target grid, so it is fanned from a centroid
  SM target = pmm_test::make_flat_grid<SM>(20, 20, 1., 1., 0.2, 3u);
  const int N = 8;
  std::vector<Point_3> border;
  for(int j = 0; j < N; ++j)
    border.emplace_back(0.5 + 0.3 * std::cos(2 * pi * (j + 0.1) / N), 0.5 + 0.3 * std::sin(2 * pi * (j + 0.1) / N), 0.);
  SM disk0 = make_disk<SM>(border, Point_3(0.5, 0.5, 0), 2, 0.1);
  std::vector<Point_3> pts;
  std::vector<std::array<int, 3> > tris;
  pmm_test::mesh_to_soup(disk0, pts, tris);
  const int b0 = 1 + N, b1 = 2 + N; // the border ring of make_disk with R = 2
  const double a = 2 * pi * 0.6 / N;
  pts.emplace_back(0.5 + 0.42 * std::cos(a), 0.5 + 0.42 * std::sin(a), 0.);
  const int e = static_cast<int>(pts.size()) - 1;
  tris.push_back({b1, b0, e});
  SM disk;
  pmm_test::build_mesh(pts, tris, disk);
  auto vl = vertex_list(disk);
  std::vector<SM::Vertex_index> loop = {vl[b0], vl[e]};
  for(int j = 1; j < N; ++j) loop.push_back(vl[1 + N + j]);
  std::vector<Point_2> chart;
  for(auto v : loop) chart.emplace_back(disk.point(v).x(), disk.point(v).y());
  for(Seam mode : {EMBEDDED, REMESHED}) {
    SM out;
    auto res = PMM::stitch_into_target(disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart, target,
                                       all_faces(target), xy_chart(target), out,
                                       PMM::parameters::seam_triangulation(mode, PMM::parameters::snap_tolerance(
                                         0., PMM::parameters::relax_seam(false))));
    BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
    BOOST_TEST(euler(out) == 1);
    check_seam(out, res);
    BOOST_TEST(steiner_vertices(res) >= 1u);
    // vertex count: kept target vertices + new seam vertices + region interior vertices + Steiner
    // vertices (+ remeshed: the points put on kept target edges)
    BOOST_TEST(num_vertices(out) == expected_vertex_count(res, disk, loop.size(), mode));
    const double expected = PMP::area(target) - polygon_area(chart) + PMP::area(disk);
    BOOST_TEST(std::abs(PMP::area(out) - expected) <= 1e-12 * expected);
  }
}

// ---------------------------------------------------------------------------------------------
// Real CGAL meshes as targets: Ω1 = a few rings of faces around a vertex, chart = projection on
// the plane of the region's area-weighted normal (checked to be orientation preserving), region =
// a dome whose border lies on a circle of that chart.

template <typename Mesh>
void run_real(const std::string& name, std::size_t seed_vertex, int rings, Seam mode = REMESHED)
{
  using vd = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using fd = typename boost::graph_traits<Mesh>::face_descriptor;
  Mesh tm = pmm_test::read_cgal_mesh<Mesh>(name);
  auto tl = vertex_list(tm);
  const vd v0 = tl[seed_vertex % tl.size()];
  // faces within `rings` rings of v0 (fewer if the projection is not orientation preserving)
  std::set<vd> vin;
  std::set<fd> fin;
  std::vector<fd> omega;
  std::array<double, 3> n, e1, e2;
  const std::array<double, 3> c = d3(get(CGAL::vertex_point, tm, v0));
  auto P = [&](vd v) { return d3(get(CGAL::vertex_point, tm, v)); };
  auto chart_of = [&](const std::array<double, 3>& p) {
    const double q[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    return Point_2(q[0] * e1[0] + q[1] * e1[1] + q[2] * e1[2], q[0] * e2[0] + q[1] * e2[1] + q[2] * e2[2]);
  };
  auto chart = boost::make_function_property_map<vd>([&](vd v) { return chart_of(P(v)); });
  bool ok = false;
  for(; rings >= 2 && !ok; --rings) {
  vin = {v0};
  fin.clear();
  for(int r = 0; r < rings; ++r) {
    std::set<vd> next = vin;
    for(vd v : vin)
      for(fd f : faces_around_target(halfedge(v, tm), tm)) {
        if(f == boost::graph_traits<Mesh>::null_face()) continue;
        fin.insert(f);
        for(vd w : vertices_around_face(halfedge(f, tm), tm)) next.insert(w);
      }
    vin = next;
  }
  omega.assign(fin.begin(), fin.end());
  n = {0, 0, 0};
  for(fd f : omega) {
    auto h = halfedge(f, tm);
    auto a = P(source(h, tm)), b = P(target(h, tm)), d = P(target(next(h, tm), tm));
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    n[0] += u[1] * w[2] - u[2] * w[1]; n[1] += u[2] * w[0] - u[0] * w[2]; n[2] += u[0] * w[1] - u[1] * w[0];
  }
  const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for(double& x : n) x /= nn;
  e1 = std::abs(n[0]) < 0.9 ? std::array<double, 3>{1, 0, 0} : std::array<double, 3>{0, 1, 0};
  const double dt = e1[0] * n[0] + e1[1] * n[1] + e1[2] * n[2];
  for(int i = 0; i < 3; ++i) e1[i] -= dt * n[i];
  const double l1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for(double& x : e1) x /= l1;
  e2 = {n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]};
  ok = true;
  for(fd f : omega) { // the projection must be orientation preserving on Ω1
    auto h = halfedge(f, tm);
    if(CGAL::orientation(get(chart, source(h, tm)), get(chart, target(h, tm)), get(chart, target(next(h, tm), tm))) !=
       CGAL::LEFT_TURN)
      ok = false;
  }
  }
  BOOST_REQUIRE(ok);
  // loop radius: half the chart distance from v0 to the border of Ω1
  CGAL::Poisson_mesh_merging::internal::Face_set<Mesh> fs(tm, omega);
  double rb = 1e300;
  for(const auto& cyc : fs.border_cycles())
    for(auto h : cyc) rb = (std::min)(rb, std::sqrt(CGAL::squared_distance(Point_2(0, 0), get(chart, source(h, tm)))));
  const int N = 30;
  std::vector<Point_2> lc;
  std::vector<Point_3> border;
  for(int j = 0; j < N; ++j) {
    const double a = 2 * pi * (j + 0.123) / N, x = 0.5 * rb * std::cos(a), y = 0.5 * rb * std::sin(a);
    lc.emplace_back(x, y);
    border.emplace_back(c[0] + x * e1[0] + y * e2[0], c[1] + x * e1[1] + y * e2[1], c[2] + x * e1[2] + y * e2[2]);
  }
  const double hgt = 0.3 * rb;
  Mesh dome = make_disk<Mesh>(border, Point_3(c[0] + hgt * n[0], c[1] + hgt * n[1], c[2] + hgt * n[2]), 5, 0.);
  auto loop = disk_border(dome, N, 5);
  Mesh out;
  auto res = PMM::stitch_into_target(dome, all_faces(dome), get(CGAL::vertex_point, dome), loop, lc, tm, omega,
                                     chart, out, PMM::parameters::seam_triangulation(mode));
  BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
  BOOST_TEST(CGAL::is_closed(out) == CGAL::is_closed(tm));
  BOOST_TEST(euler(out) == euler(tm));
  if(CGAL::is_closed(tm)) BOOST_TEST(PMP::is_outward_oriented(out) == PMP::is_outward_oriented(tm));
  check_seam(out, res);
  std::size_t wrong = 0;
  auto ol = vertex_list(out);
  for(std::size_t i = 0; i < tl.size(); ++i)
    if(!vin.count(tl[i]) && (res.target_to_output[i] < 0 || d3(get(CGAL::vertex_point, out, ol[res.target_to_output[i]])) != P(tl[i])))
      ++wrong;
  BOOST_TEST(wrong == 0u);
  std::set<std::size_t> seam(res.seam.begin(), res.seam.end());
  const Seam_quality q = seam_quality(out, res);
  BOOST_TEST_MESSAGE(name << (mode == REMESHED ? " remeshed" : " embedded") << ": target V=" << num_vertices(tm) << " chi=" << euler(tm) << ", Ω1 " << omega.size()
            << " faces, removed " << res.number_of_removed_target_faces << ", seam " << res.number_of_seam_vertices
            << ", snapped " << res.embedded.number_of_snapped_points << ", flips " << (mode == REMESHED ? res.remeshed.number_of_flips : res.embedded.number_of_flips)
            << " | min seam angle target side " << q.target_side << " region side " << q.region_side
            << " (target min angle " << quality(tm).min_angle << ", dome " << quality(dome).min_angle << ")");
  BOOST_TEST(num_vertices(out) == expected_vertex_count(res, dome, loop.size(), mode));
  BOOST_TEST(res.number_of_seam_vertices >= loop.size());
  BOOST_TEST(res.number_of_removed_target_faces > 0u);
  if(mode == REMESHED) BOOST_TEST(res.embedded.number_of_snapped_points == 0u);
  else BOOST_TEST(res.embedded.number_of_loop_points_on_target_vertices + res.embedded.number_of_loop_points_on_target_edges +
                  res.embedded.number_of_split_target_faces == loop.size());
}

BOOST_AUTO_TEST_CASE(real_meshes)
{
  run_real<SM>("elephant.off", 100, 5);
  run_real<PH>("elephant.off", 1000, 5);
  run_real<SM>("cow.off", 10, 4);
  run_real<PH>("bull.off", 3000, 5);
  run_real<SM>("bunny00.off", 500, 6);
  run_real<SM>("elephant.off", 100, 5, EMBEDDED);
  run_real<SM>("bunny00.off", 500, 6, EMBEDDED);
}

// ---------------------------------------------------------------------------------------------
// Snapping on a regular grid (cell 0.1): loop points exactly on vertices, exactly on edges, and
// within 1e-9 of them; segments along grid edges and through grid vertices.

namespace {

std::vector<Point_2> snap_loop(int kind, double eps, unsigned seed)
{
  // the square [0.3, 0.7]^2 walked counterclockwise with points every 0.05 (grid values at
  // multiples of 0.1 are computed as the grid does: i / 10.)
  std::vector<Point_2> c;
  auto g = [](int i) { return 1. * i / 10; };
  auto mid = [g](int i) { return (g(i) + g(i + 1)) / 2; };
  if(kind == 0) { // exactly on grid vertices: the square's corners and edge vertices
    for(int i = 3; i < 7; ++i) c.emplace_back(g(i), g(3));
    for(int j = 3; j < 7; ++j) c.emplace_back(g(7), g(j));
    for(int i = 7; i > 3; --i) c.emplace_back(g(i), g(7));
    for(int j = 7; j > 3; --j) c.emplace_back(g(3), g(j));
  } else if(kind == 1) { // exactly on grid edges (their midpoints), segments through vertices
    for(int i = 3; i < 7; ++i) c.emplace_back(mid(i), g(3));
    for(int j = 3; j < 7; ++j) c.emplace_back(g(7), mid(j));
    for(int i = 6; i >= 3; --i) c.emplace_back(mid(i), g(7));
    for(int j = 6; j >= 3; --j) c.emplace_back(g(3), mid(j));
  } else { // a diagonal diamond through grid vertices and diagonal midpoints
    c = {Point_2(g(5), g(2)), Point_2(g(6), g(3)), Point_2(g(7), g(4)), Point_2(g(8), g(5)),
         Point_2(g(7), g(6)), Point_2(g(6), g(7)), Point_2(g(5), g(8)), Point_2(g(4), g(7)),
         Point_2(g(3), g(6)), Point_2(g(2), g(5)), Point_2(g(3), g(4)), Point_2(g(4), g(3))};
  }
  if(eps > 0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    for(Point_2& p : c) p = Point_2(p.x() + eps * u(rng), p.y() + eps * u(rng));
  }
  return c;
}

template <typename Mesh>
Quality run_snap(int kind, double eps, double tolerance, PMM::Stitch_result* res_out = nullptr, Seam mode = EMBEDDED)
{
  Mesh target = pmm_test::make_flat_grid<Mesh>(10, 10, 1., 1.);
  auto omega = faces_where(target, [](double x, double y, double) { return std::abs(x - 0.5) < 0.4 && std::abs(y - 0.5) < 0.4; });
  std::vector<Point_2> chart = snap_loop(kind, eps, 3u);
  std::vector<Point_3> border;
  for(const Point_2& p : chart) border.emplace_back(p.x(), p.y(), 0.);
  Mesh disk = make_disk<Mesh>(border, Point_3(0.5, 0.5, 0), 4, 0.1);
  auto loop = disk_border(disk, static_cast<int>(border.size()), 4);
  Mesh out;
  auto res = PMM::stitch_into_target(disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart, target,
                                     omega, xy_chart(target), out,
                                     PMM::parameters::seam_triangulation(mode, PMM::parameters::snap_tolerance(tolerance)));
  BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
  BOOST_TEST(euler(out) == 1);
  check_seam(out, res);
  const double expected = PMP::area(target) - polygon_area(chart) + PMP::area(disk);
  BOOST_TEST(std::abs(PMP::area(out) - expected) <= 1e-6);
  const Quality q = quality(out), qt = quality(target), qd = quality(disk);
  BOOST_TEST_MESSAGE((mode == REMESHED ? "remeshed" : "embedded") << " snap kind " << kind << " eps " << eps << " tol " << tolerance << ": on vertices "
            << res.embedded.number_of_loop_points_on_target_vertices << ", on edges " << res.embedded.number_of_loop_points_on_target_edges
            << ", passed through " << res.embedded.number_of_vertices_passed_through << ", snapped " << res.embedded.number_of_snapped_points
            << ", split faces " << res.embedded.number_of_split_target_faces << " | min area out " << q.min_area << " (inputs "
            << (std::min)(qt.min_area, qd.min_area) << "), min angle out " << q.min_angle << " (inputs "
            << (std::min)(qt.min_angle, qd.min_angle) << ")");
  BOOST_TEST(num_vertices(out) == expected_vertex_count(res, disk, loop.size(), mode));
  if(mode == EMBEDDED)
    BOOST_TEST(res.embedded.number_of_loop_points_on_target_vertices + res.embedded.number_of_loop_points_on_target_edges +
               res.embedded.number_of_split_target_faces == loop.size());
  else BOOST_TEST(res.embedded.number_of_snapped_points == 0u);
  if(mode == REMESHED) { // the strip is refined to 20.7 degrees; the other faces are the inputs'
    BOOST_TEST(res.remeshed.quality_reached);
    BOOST_TEST(q.min_angle >= (std::min)({20., qt.min_angle, qd.min_angle}) - 1e-9);
  }
  if(res_out) *res_out = res;
  return q;
}

} // namespace

BOOST_AUTO_TEST_CASE(snapping)
{
  for(int kind : {0, 1, 2}) {
    const double input_min_area = 0.5 * 0.01 / 16; // grid triangles 0.005, disk triangles larger than this
    for(double eps : {0., 1e-9}) {
      PMM::Stitch_result r;
      const Quality q = run_snap<SM>(kind, eps, 0.1, &r);
      BOOST_TEST(q.min_area >= 0.1 * input_min_area);
      BOOST_TEST(r.embedded.number_of_split_target_faces == 0u); // every point is on a vertex or an edge
      if(kind == 0) BOOST_TEST(r.embedded.number_of_loop_points_on_target_vertices == 16u);
      if(kind == 1) BOOST_TEST(r.embedded.number_of_loop_points_on_target_edges == 16u);
      if(kind == 1) BOOST_TEST(r.embedded.number_of_vertices_passed_through >= 12u); // 12 grid vertices on the square
      if(kind == 0) BOOST_TEST(r.embedded.number_of_split_target_edges == 0u); // the square runs along grid edges
    }
    run_snap<PH>(kind, 1e-9, 0.1);
    run_snap<SM>(kind, 1e-9, 1e-3);
  }
  // without snapping the perturbed loops do produce slivers: the test above can fail
  const Quality q0 = run_snap<SM>(1, 1e-9, 0.);
  BOOST_TEST(q0.min_area < 1e-8);
  // the remeshed strip: loop points on (or 1e-9 from) target vertices and edges, segments along
  // and through them, with no snapping at all: the target vertices there are replaced
  for(int kind : {0, 1, 2})
    for(double eps : {0., 1e-9}) {
      PMM::Stitch_result r;
      const Quality q = run_snap<SM>(kind, eps, 0.1, &r, REMESHED);
      BOOST_TEST(q.min_area >= 0.1 * 0.5 * 0.01 / 16);
      BOOST_TEST(r.remeshed.number_of_removed_target_vertices > 0u);
    }
}

BOOST_AUTO_TEST_CASE(two_loop_points_on_one_vertex)
{
  SM target = pmm_test::make_flat_grid<SM>(10, 10, 1., 1.);
  auto omega = all_faces(target);
  auto tl = vertex_list(target);
  for(int variant = 0; variant < 3; ++variant) {
    // a loop with two consecutive points within 1e-9 of grid vertex (0.6, 0.3) (variant 0: the
    // second one on the edge to (0.7, 0.3), variant 1: near the diagonal, variant 2: both equal)
    std::vector<Point_2> chart = snap_loop(0, 0., 1u);
    const Point_2 g = chart[3];
    chart[3] = Point_2(g.x() - 1e-9, g.y());
    chart.insert(chart.begin() + 4, variant == 0 ? Point_2(g.x() + 1e-9, g.y())
                                    : variant == 1 ? Point_2(g.x() + 2e-9, g.y() + 1e-9) : chart[3]);
    std::vector<Point_3> border;
    for(const Point_2& p : chart) border.emplace_back(p.x(), p.y(), 0.);
    SM disk = make_disk<SM>(border, Point_3(0.5, 0.5, 0), 3, 0.1);
    auto loop = disk_border(disk, static_cast<int>(border.size()), 3);
    SM out;
    if(variant == 2) {
      try {
        PMM::stitch_into_target(disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart, target, omega,
                                xy_chart(target), out, PMM::parameters::seam_triangulation(EMBEDDED));
        BOOST_ERROR("no exception");
      } catch(const PMM::Invalid_input& e) {
        BOOST_TEST((e.code() == PMM::Error_code::DEGENERATE_INPUT));
        BOOST_TEST(e.index() == 4u);
        BOOST_TEST_MESSAGE("expected: " << e.what());
      }
      BOOST_TEST(num_vertices(out) == 0u);
      continue;
    }
    // default tolerance: the snapping radius is also bounded by 0.1 x the loop's own edge length
    // (~1e-9 here), so neither point moves onto the vertex; with snap_tolerance 0.9 the first one
    // snaps to it and the second one is not snapped to it (the vertex is taken): it is put where
    // it is, on the edge or in the face. Either way a valid output whose only thin triangles are
    // the ones the input's 1e-9 loop edge implies.
    {
      // remeshed: the vertex is replaced, the two points stay where they are
      auto res = PMM::stitch_into_target(disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart,
                                         target, omega, xy_chart(target), out);
      BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
      BOOST_TEST(euler(out) == 1);
      check_seam(out, res);
      BOOST_TEST(res.target_to_output[3 * 11 + 6] == -1);
      const auto vo = vertex_list(out);
      const auto loopd = disk_border(disk, static_cast<int>(border.size()), 3);
      for(std::size_t k : {3u, 4u}) {
        const auto p = d3(get(CGAL::vertex_point, out, vo[res.source_to_output[static_cast<std::size_t>(loopd[k])]]));
        BOOST_TEST(std::hypot(p[0] - chart[k].x(), p[1] - chart[k].y()) < 1e-15);
      }
      BOOST_TEST(quality(out).min_area > 0);
    }
    for(double tol : {-1., 0.9}) {
      auto res = PMM::stitch_into_target(disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart,
                                         target, omega, xy_chart(target), out,
                                         PMM::parameters::seam_triangulation(
                                           EMBEDDED, PMM::parameters::snap_tolerance(tol < 0 ? 0.1 : tol)));
      BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
      BOOST_TEST(euler(out) == 1);
      check_seam(out, res);
      const bool snaps = tol > 0;
      BOOST_TEST(res.embedded.number_of_loop_points_on_target_vertices == (snaps ? 16u : 15u));
      // variant 0: both on edges without snapping (exactly on y = 0.3); variant 1: point 4 in a face
      const std::size_t on_edges = variant == 0 ? (snaps ? 1u : 2u) : (snaps ? 1u : 1u);
      BOOST_TEST(res.embedded.number_of_loop_points_on_target_edges == on_edges);
      BOOST_TEST(res.embedded.number_of_split_target_faces == (variant == 1 && !snaps ? 1u : 0u));
      const auto vo = vertex_list(out);
      const auto loopd = disk_border(disk, static_cast<int>(border.size()), 3);
      const std::size_t grid_vertex = 3 * 11 + 6; // (0.6, 0.3)
      BOOST_TEST(res.target_to_output[grid_vertex] >= 0);
      BOOST_TEST((d3(get(CGAL::vertex_point, out, vo[res.target_to_output[grid_vertex]])) ==
                  d3(get(CGAL::vertex_point, target, tl[grid_vertex]))));
      const auto o3 = res.source_to_output[static_cast<std::size_t>(loopd[3])];
      const auto o4 = res.source_to_output[static_cast<std::size_t>(loopd[4])];
      BOOST_TEST(o3 != o4);
      BOOST_TEST((o3 == res.target_to_output[grid_vertex]) == snaps);
      BOOST_TEST(o4 != res.target_to_output[grid_vertex]);
      const auto p4 = d3(get(CGAL::vertex_point, out, vo[o4]));
      BOOST_TEST(std::hypot(p4[0] - chart[4].x(), p4[1] - chart[4].y()) < 2e-9);
      BOOST_TEST(std::hypot(p4[0] - g.x(), p4[1] - g.y()) > 0.5e-9);
      const Quality q = quality(out), qd = quality(disk);
      BOOST_TEST_MESSAGE("two points near one vertex (variant " << variant << ", tol " << tol << "): min area out "
                         << q.min_area << " (region input " << qd.min_area << ")");
      BOOST_TEST(q.min_area > 0);
    }
  }
  (void)tl;
}

BOOST_AUTO_TEST_CASE(snapping_conflict_retried_exactly)
{
  // a thin strip y in [0.48, 0.49] under grid vertex (0.5, 0.5): with snap_tolerance 0.3 (radius
  // 0.03) the bottom segment snaps through (0.5, 0.5) and then crosses the top segment; the
  // embedding is redone without snapping
  SM target = pmm_test::make_flat_grid<SM>(10, 10, 1., 1.);
  std::vector<Point_2> chart = {Point_2(0.33, 0.48), Point_2(0.67, 0.48), Point_2(0.67, 0.49), Point_2(0.33, 0.49)};
  std::vector<Point_3> border;
  for(const Point_2& p : chart) border.emplace_back(p.x(), p.y(), 0.);
  SM disk = make_disk<SM>(border, Point_3(0.5, 0.485, 0), 2, 0.01);
  auto loop = disk_border(disk, 4, 2);
  for(double tol : {0.3, 1e-3}) {
    SM out;
    auto res = PMM::stitch_into_target(disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart, target,
                                       all_faces(target), xy_chart(target), out,
                                       PMM::parameters::seam_triangulation(EMBEDDED, PMM::parameters::snap_tolerance(
                                         tol, PMM::parameters::relax_seam(false)))); // exact area below
    BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
    BOOST_TEST(euler(out) == 1);
    check_seam(out, res);
    BOOST_TEST(res.embedded.snap_tolerance_used == (tol == 0.3 ? 0. : tol));
    const double expected = PMP::area(target) - polygon_area(chart) + PMP::area(disk);
    BOOST_TEST(std::abs(PMP::area(out) - expected) <= 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// A region with a handle: a disk with two interior triangles removed and joined by a tube.

BOOST_AUTO_TEST_CASE(region_with_handle)
{
  for(int pass = 0; pass < 2; ++pass) {
    SM target = pass == 0 ? pmm_test::make_flat_grid<SM>(20, 20, 1., 1., 0.2) : pmm_test::make_uv_sphere<SM>(1., 16, 24);
    auto omega = pass == 0 ? all_faces(target) : faces_where(target, [](double, double, double z) { return z > 0.3; });
    const int N = 24, R = 6;
    std::vector<Point_3> border;
    std::vector<Point_2> chart;
    const double cx = pass == 0 ? 0.5 : 0, cy = cx, rr = pass == 0 ? 0.3 : 0.6;
    for(int j = 0; j < N; ++j) {
      const double a = 2 * pi * j / N;
      border.emplace_back(cx + rr * std::cos(a), cy + rr * std::sin(a), pass == 0 ? 0. : 0.8);
      chart.emplace_back(border.back().x(), border.back().y());
    }
    // the disk as a soup, then two faces replaced by a tube
    SM disk0 = make_disk<SM>(border, Point_3(cx, cy, pass == 0 ? 0 : 1.2), R, 0.2);
    std::vector<Point_3> pts;
    std::vector<std::array<int, 3> > tris;
    pmm_test::mesh_to_soup(disk0, pts, tris);
    // two faces between rings 2 and 3, on opposite sides
    const std::size_t fa = N + 2 * N * 1 + 2 * 2, fb = N + 2 * N * 1 + 2 * (2 + N / 2);
    const std::array<int, 3> A = tris[fa], B = tris[fb];
    std::vector<std::array<int, 3> > tris2;
    for(std::size_t i = 0; i < tris.size(); ++i)
      if(i != fa && i != fb) tris2.push_back(tris[i]);
    for(int i = 0; i < 3; ++i) { // quad (a_i, a_{i+1}, b_{c-i}, b_{c-i+1}), c = 0
      const int a0 = A[i], a1 = A[(i + 1) % 3], b0 = B[((0 - i) % 3 + 3) % 3], b1 = B[((1 - i) % 3 + 3) % 3];
      tris2.push_back({a0, a1, b0});
      tris2.push_back({a0, b0, b1});
    }
    SM disk;
    pmm_test::build_mesh(pts, tris2, disk);
    BOOST_TEST(euler(disk) == -1); // a disk with one handle: 1 - 2g
    auto loop = disk_border(disk, N, R);
    SM out;
    const long et = euler(target);
    auto res = PMM::stitch_into_target(disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart, target,
                                       omega, xy_chart(target), out);
    BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
    BOOST_TEST(euler(out) == et - 2);
    if(pass == 1) BOOST_TEST(CGAL::is_closed(out));
    check_seam(out, res);
  }
}

// ---------------------------------------------------------------------------------------------
// Errors

namespace {

struct Error_setup
{
  SM target, disk;
  std::vector<SM::Face_index> omega;
  std::vector<Point_2> chart;
  std::vector<SM::Vertex_index> loop;
  Error_setup(double r = 0.3, int N = 20)
  {
    target = pmm_test::make_flat_grid<SM>(20, 20, 1., 1., 0.2);
    omega = faces_where(target, [](double x, double y, double) { return std::hypot(x - 0.5, y - 0.5) < 0.4; });
    std::vector<Point_3> border;
    for(int j = 0; j < N; ++j) {
      const double a = 2 * pi * j / N;
      border.emplace_back(0.5 + r * std::cos(a), 0.5 + r * std::sin(a), 0.);
      chart.emplace_back(border.back().x(), border.back().y());
    }
    disk = make_disk<SM>(border, Point_3(0.5, 0.5, 0), 4, 0.1);
    loop = disk_border(disk, N, 4);
  }
};

std::vector<std::array<double, 3> > snapshot(const SM& m)
{
  std::vector<std::array<double, 3> > s;
  for(auto v : vertices(m)) s.push_back(d3(m.point(v)));
  s.push_back({double(num_faces(m)), double(num_edges(m)), 0.});
  return s;
}

template <typename F>
void expect_error(F f, PMM::Error_code code, const Error_setup& s)
{
  const auto ts = snapshot(s.target), ds = snapshot(s.disk);
  SM out = pmm_test::make_flat_grid<SM>(1, 1, 1., 1.);
  const auto os = snapshot(out);
  try {
    f(out);
    BOOST_ERROR("no exception");
  } catch(const PMM::Invalid_input& e) {
    BOOST_TEST((e.code() == code), "got " << e.what());
    BOOST_TEST_MESSAGE("expected: " << e.what());
  }
  BOOST_TEST((snapshot(s.target) == ts));
  BOOST_TEST((snapshot(s.disk) == ds));
  BOOST_TEST((snapshot(out) == os));
}

} // namespace

BOOST_AUTO_TEST_CASE(errors)
{
  using E = PMM::Error_code;
  // the errors that depend on the loop's geometry, in both seam triangulations
  for(Seam mode : {REMESHED, EMBEDDED}) {
  const auto seam = PMM::parameters::seam_triangulation(mode);
  {
    Error_setup s(0.45); // loop points outside Ω1
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, s.chart, s.target,
                              s.omega, xy_chart(s.target), out, seam);
    }, E::OUTSIDE_TARGET_REGION, s);
  }
  {
    // Ω1 with a notch: loop points inside Ω1, a chart segment crosses the notch
    Error_setup s(0.35, 4);
    for(Point_2& p : s.chart) { // rotate by 45°
      const double x = p.x() - 0.5, y = p.y() - 0.5, c = std::cos(pi / 4), d = std::sin(pi / 4);
      p = Point_2(0.5 + c * x - d * y, 0.5 + d * x + c * y);
    }
    s.omega = faces_where(s.target, [](double x, double y, double) {
      const double r = std::hypot(x - 0.5, y - 0.5), a = std::atan2(y - 0.5, x - 0.5);
      return r < 0.45 && !(std::abs(a) < 0.3 && r > 0.15);
    });
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, s.chart, s.target,
                              s.omega, xy_chart(s.target), out, seam);
    }, E::OUTSIDE_TARGET_REGION, s);
  }
  {
    // self-intersecting chart loop (a segment crosses another one)
    Error_setup s;
    auto crossing = s.chart;
    std::swap(crossing[4], crossing[5]);
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, crossing, s.target,
                              s.omega, xy_chart(s.target), out, seam);
    }, E::DEGENERATE_INPUT, s);
  }
  {
    // Ω1 with a hole inside the loop: the part of the target to replace is not all in Ω1
    Error_setup s;
    s.omega = faces_where(s.target, [](double x, double y, double) {
      const double r = std::hypot(x - 0.5, y - 0.5);
      return r < 0.45 && r > 0.08;
    });
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, s.chart, s.target,
                              s.omega, xy_chart(s.target), out, seam);
    }, E::OUTSIDE_TARGET_REGION, s);
  }
  }
  {
    Error_setup s;
    auto bad = s.loop;
    bad[3] = *vertices(s.disk).begin(); // the centre: not a border vertex
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), bad, s.chart, s.target,
                              s.omega, xy_chart(s.target), out);
    }, E::INVALID_LOOP, s);
    auto swapped = s.loop;
    std::swap(swapped[2], swapped[5]); // right vertices, wrong order
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), swapped, s.chart, s.target,
                              s.omega, xy_chart(s.target), out);
    }, E::INVALID_LOOP, s);
    auto shorter = s.loop;
    shorter.pop_back();
    auto chart_short = s.chart;
    chart_short.pop_back();
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), shorter, chart_short,
                              s.target, s.omega, xy_chart(s.target), out);
    }, E::INVALID_LOOP, s);
    // mismatched sizes
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, chart_short,
                              s.target, s.omega, xy_chart(s.target), out);
    }, E::INVALID_PARAMETER, s);
    // chart loop clockwise while the region is on the left of loop_vertices
    auto cw = s.chart;
    std::reverse(cw.begin(), cw.end());
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, cw, s.target,
                              s.omega, xy_chart(s.target), out);
    }, E::INVALID_LOOP, s);
    // negative tolerance
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, s.chart, s.target,
                              s.omega, xy_chart(s.target), out, PMM::parameters::snap_tolerance(-1.));
    }, E::INVALID_PARAMETER, s);
    // region with two border cycles (an annulus: the disk without its centre fan)
    std::vector<SM::Face_index> annulus;
    std::size_t k = 0;
    for(auto f : faces(s.disk))
      if(k++ >= s.loop.size()) annulus.push_back(f);
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, annulus, get(CGAL::vertex_point, s.disk), s.loop, s.chart, s.target,
                              s.omega, xy_chart(s.target), out);
    }, E::REGION_NOT_A_DISK, s);
    // empty target region, repeated face
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, s.chart, s.target,
                              std::vector<SM::Face_index>(), xy_chart(s.target), out);
    }, E::EMPTY_REGION, s);
    auto rep = s.omega;
    rep.push_back(rep.front());
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, s.chart, s.target,
                              rep, xy_chart(s.target), out);
    }, E::INVALID_FACE, s);
    // a flipped chart: (y, x) reverses the orientation of every face
    auto flipped = boost::make_function_property_map<SM::Vertex_index>([&](SM::Vertex_index v) {
      return Point_2(s.target.point(v).y(), s.target.point(v).x());
    });
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, s.chart, s.target,
                              s.omega, flipped, out);
    }, E::PARAMETERIZATION_FAILED, s);
    // too few points
    expect_error([&](SM& out) {
      PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk),
                              std::vector<SM::Vertex_index>(s.loop.begin(), s.loop.begin() + 2),
                              std::vector<Point_2>(s.chart.begin(), s.chart.begin() + 2), s.target, s.omega,
                              xy_chart(s.target), out);
    }, E::DEGENERATE_INPUT, s);
  }
}

BOOST_AUTO_TEST_CASE(reversed_and_rotated_loop)
{
  Error_setup s;
  SM out1, out2, out3;
  auto r1 = PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), s.loop, s.chart,
                                    s.target, s.omega, xy_chart(s.target), out1);
  auto loop2 = s.loop;
  auto chart2 = s.chart;
  std::reverse(loop2.begin(), loop2.end());
  std::reverse(chart2.begin(), chart2.end());
  auto r2 = PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), loop2, chart2,
                                    s.target, s.omega, xy_chart(s.target), out2);
  auto loop3 = s.loop;
  auto chart3 = s.chart;
  std::rotate(loop3.begin(), loop3.begin() + 7, loop3.end());
  std::rotate(chart3.begin(), chart3.begin() + 7, chart3.end());
  auto r3 = PMM::stitch_into_target(s.disk, all_faces(s.disk), get(CGAL::vertex_point, s.disk), loop3, chart3,
                                    s.target, s.omega, xy_chart(s.target), out3);
  for(const SM* o : {&out2, &out3}) {
    BOOST_TEST(num_faces(*o) == num_faces(out1));
    BOOST_TEST(num_vertices(*o) == num_vertices(out1));
    BOOST_TEST(std::abs(PMP::area(*o) - PMP::area(out1)) < 1e-12);
  }
  BOOST_TEST((r2.target_to_output == r1.target_to_output) );
  BOOST_TEST(r3.number_of_seam_vertices == r1.number_of_seam_vertices);
  BOOST_TEST(CGAL::is_valid_polygon_mesh(out2));
}

// The triangulation of a split region face (internal::triangulate_split_face), checked on its
// own: random triangles in 3D with seam points on one or two edges. The triangles must tile the
// face exactly (same area, same orientation, each border piece used once in the face's direction
// and no other border edge), so the neighbours are untouched; and for 6+ points on an edge its
// smallest angle must beat the fan from the opposite corner.
BOOST_AUTO_TEST_CASE(split_face_triangulation)
{
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0., 1.);
  using P = K::Point_3;
  auto angle_min = [](const P& a, const P& b, const P& c) { return min_angle_deg(d3(a), d3(b), d3(c)); };
  int better = 0, compared = 0;
  for(int trial = 0; trial < 60; ++trial) {
    std::vector<P> pts;
    for(int i = 0; i < 3; ++i) pts.emplace_back(u(gen), u(gen), u(gen));
    const K::Vector_3 n = CGAL::cross_product(pts[1] - pts[0], pts[2] - pts[0]);
    if(std::sqrt(n.squared_length()) < 0.1) continue; // a thin random triangle: skip
    std::array<std::size_t, 3> corner = {0, 1, 2};
    std::array<std::vector<std::size_t>, 3> side;
    const int k = 1 + trial % 12;
    for(int j = 0; j < (trial % 3 == 0 ? 2 : 1); ++j) {
      std::vector<double> t;
      for(int i = 0; i < k; ++i) t.push_back(0.02 + 0.96 * u(gen));
      std::sort(t.begin(), t.end());
      for(double x : t) {
        side[j].push_back(pts.size());
        pts.push_back(pts[j] + x * (pts[(j + 1) % 3] - pts[j]));
      }
    }
    const std::size_t n_before = pts.size();
    std::vector<std::array<std::size_t, 3> > tris;
    const std::size_t added = PMM::internal::triangulate_split_face(corner, side, pts, tris);
    BOOST_TEST(pts.size() == n_before + added);
    // area and orientation
    double area = 0., min_new = 180.;
    std::map<std::pair<std::size_t, std::size_t>, int> directed;
    for(const auto& t : tris) {
      const K::Vector_3 m = CGAL::cross_product(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]);
      BOOST_TEST(m * n > 0.); // same orientation as the face, not flat
      area += 0.5 * std::sqrt(m.squared_length());
      for(int i = 0; i < 3; ++i) ++directed[{t[i], t[(i + 1) % 3]}];
      min_new = (std::min)(min_new, angle_min(pts[t[0]], pts[t[1]], pts[t[2]]));
    }
    BOOST_TEST(std::abs(area - 0.5 * std::sqrt(n.squared_length())) <= 1e-9);
    // the border: corner j, side[j]..., corner j+1, each piece once in this direction, never reversed
    std::vector<std::size_t> ring;
    for(int j = 0; j < 3; ++j) {
      ring.push_back(corner[j]);
      ring.insert(ring.end(), side[j].begin(), side[j].end());
    }
    std::set<std::pair<std::size_t, std::size_t> > border;
    for(std::size_t i = 0; i < ring.size(); ++i) border.insert({ring[i], ring[(i + 1) % ring.size()]});
    for(const auto& e : border) {
      BOOST_TEST(directed[e] == 1);
      BOOST_TEST(directed.count({e.second, e.first}) == 0u);
    }
    for(const auto& d : directed) // every interior edge is used once in each direction
      if(!border.count(d.first)) {
        BOOST_TEST(d.second == 1);
        BOOST_TEST(directed.count({d.first.second, d.first.first}) == 1u);
      }
    // against the fan from the corner opposite to edge 0 (one split edge only)
    if(side[1].empty() && k >= 6) {
      double min_fan = 180.;
      std::vector<std::size_t> chain{corner[0]};
      chain.insert(chain.end(), side[0].begin(), side[0].end());
      chain.push_back(corner[1]);
      for(std::size_t i = 0; i + 1 < chain.size(); ++i)
        min_fan = (std::min)(min_fan, angle_min(pts[corner[2]], pts[chain[i]], pts[chain[i + 1]]));
      ++compared;
      if(min_new > min_fan) ++better;
    }
  }
  BOOST_TEST_MESSAGE("graded triangulation beats the fan in " << better << " of " << compared);
  BOOST_TEST(compared >= 10);
  BOOST_TEST(better >= compared * 3 / 4);
}

/// `n` loop points on the circle (cx, cy, r) of the xy plane, at angles 2 pi (j + phase) / n, lifted
/// to z = height(x, y); the chart points are their (x, y)
template <typename Height>
void circle_loop(int n, double phase, double cx, double cy, double r, const Height& height,
                 std::vector<Point_3>& border, std::vector<Point_2>& chart)
{
  for(int j = 0; j < n; ++j) {
    const double a = 2 * pi * (j + phase) / n, x = cx + r * std::cos(a), y = cy + r * std::sin(a);
    border.emplace_back(x, y, height(x, y));
    chart.emplace_back(x, y);
  }
}

// The remeshed seam splits long loop segments (its refinement needs points on them), which splits
// the region faces behind them. A region face whose three vertices are constrained (the feature's
// faces in merge_meshes) is output whole instead: a coarse disk (8 loop points, segments about 5
// target edges long) pasted into a fine grid, with the vertices of its left half constrained.
BOOST_AUTO_TEST_CASE(constrained_region_faces_stay_whole)
{
  using V = boost::graph_traits<SM>::vertex_descriptor;
  SM target = pmm_test::make_flat_grid<SM>(24, 24, 1., 1., 0.2, 7);
  const double cx = 0.5, cy = 0.5, r = 0.27;
  auto omega = faces_where(target, [&](double x, double y, double) { return std::hypot(x - cx, y - cy) < 0.42; });
  const int nloop = 8, R = 3;
  std::vector<Point_3> border;
  std::vector<Point_2> chart;
  circle_loop(nloop, 0.5, cx, cy, r, [](double, double) { return 0.; }, border, chart);
  SM disk = make_disk<SM>(border, Point_3(cx, cy, 0), R, 0.2);
  const auto loop = disk_border(disk, nloop, R);
  const long target_euler = euler(target);
  std::set<V> left;
  for(auto v : vertices(disk))
    if(disk.point(v).x() < cx) left.insert(v);
  for(int constrained = 0; constrained < 2; ++constrained) {
    std::set<V> fixed;
    if(constrained) fixed = left;
    SM out;
    const PMM::Stitch_result res = PMM::stitch_into_target(
      disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart, target, omega, xy_chart(target), out,
      CGAL::parameters::vertex_is_constrained_map(CGAL::make_boolean_property_map(fixed)));
    BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
    BOOST_TEST(euler(out) == target_euler);
    check_seam(out, res);
    BOOST_TEST(res.remeshed.quality_reached);
    const auto of = pmm_test::face_triples(out);
    std::size_t whole = 0, constrained_faces = 0, split_left = 0, split_right = 0;
    for(auto f : faces(disk)) {
      bool all = true, on_loop = false;
      for(auto v : vertices_around_face(halfedge(f, disk), disk)) {
        all = all && left.count(v);
        on_loop = on_loop || std::find(loop.begin(), loop.end(), v) != loop.end();
      }
      const bool found = of.count(pmm_test::face_triple(disk, f, [&](V v) { return res.source_to_output[std::size_t(v)]; })) == 1;
      if(all) { ++constrained_faces; whole += found; }
      if(on_loop && !found) ++(all ? split_left : split_right);
    }
    const Seam_quality sq = seam_quality(out, res);
    BOOST_TEST_MESSAGE("constrained region faces " << (constrained ? "whole" : "free") << ": points on loop segments "
              << res.remeshed.number_of_points_on_loop_segments << ", split loop faces left " << split_left << " right "
              << split_right << ", seam min angle target side " << sq.target_side << " region side " << sq.region_side);
    // the segments are about 5 target edges long: the refinement puts points on them
    BOOST_TEST(res.remeshed.number_of_points_on_loop_segments > 0u);
    BOOST_TEST(num_vertices(out) == expected_vertex_count(res, disk, loop.size(), REMESHED));
    // the right half is split in both runs (its faces are free), the left half only without constraints
    BOOST_TEST(split_right > 0u);
    if(constrained) {
      BOOST_TEST(whole == constrained_faces);
      BOOST_TEST(split_left == 0u);
    } else
      BOOST_TEST(split_left > 0u);
    BOOST_TEST(sq.target_side > 10.);
  }
}

// The remeshed strip is refined in the target chart; where the chart compresses a steep target
// (here the xy projection of z = 2x^2, slopes up to 3 on the loop), chart-quality triangles are
// thin in 3D. relax_seam moves the strip's Steiner points on the target: the smallest 3D angle of
// the triangles at Steiner points grows, every strip point stays on the target surface, and the
// kept target is untouched. (A coarse target and a fine loop: the strip grades with Steiner points.)
BOOST_AUTO_TEST_CASE(strip_relaxation_on_a_steep_target)
{
  auto height = [](double x, double) { return 2 * x * x; };
  SM target = pmm_test::make_grid<SM>(8, 8, 1., 1., height, 0.2, 3);
  const double cx = 0.5, cy = 0.5, r = 0.27;
  auto omega = faces_where(target, [&](double x, double y, double) { return std::hypot(x - cx, y - cy) < 0.45; });
  const int nloop = 60, R = 4;
  std::vector<Point_3> border;
  std::vector<Point_2> chart;
  circle_loop(nloop, 0., cx, cy, r, height, border, chart);
  SM disk = make_disk<SM>(border, Point_3(cx, cy, height(cx, cy)), R, 0.1);
  const auto loop = disk_border(disk, nloop, R);
  // the target triangle under a chart point, for the independent on-the-surface check
  auto surface_z = [&](double x, double y) {
    for(auto f : faces(target)) {
      std::array<Point_3, 3> q;
      int k = 0;
      for(auto v : vertices_around_face(halfedge(f, target), target)) q[k++] = target.point(v);
      auto cr = [](const Point_3& a, const Point_3& b, double px, double py) {
        return (b.x() - a.x()) * (py - a.y()) - (b.y() - a.y()) * (px - a.x());
      };
      const double A = cr(q[0], q[1], q[2].x(), q[2].y());
      const double b0 = cr(q[1], q[2], x, y) / A, b1 = cr(q[2], q[0], x, y) / A, b2 = 1 - b0 - b1;
      if(b0 >= -1e-12 && b1 >= -1e-12 && b2 >= -1e-12) return b0 * q[0].z() + b1 * q[1].z() + b2 * q[2].z();
    }
    return std::numeric_limits<double>::quiet_NaN();
  };
  double strip_min[2] = {0, 0};
  for(int relax = 0; relax < 2; ++relax) {
    SM out;
    const PMM::Stitch_result res = PMM::stitch_into_target(
      disk, all_faces(disk), get(CGAL::vertex_point, disk), loop, chart, target, omega, xy_chart(target), out,
      PMM::parameters::relax_seam(relax == 1));
    BOOST_TEST(CGAL::is_valid_polygon_mesh(out));
    BOOST_TEST(euler(out) == euler(target));
    check_seam(out, res);
    BOOST_TEST((res.remeshed.number_of_relaxed_steiner_vertices > 0u) == (relax == 1));
    // the output's target part: kept vertices (their exact points), then the seam and the strip's points
    auto vl = vertex_list(out);
    std::size_t kept = 0, wrong = 0;
    for(std::size_t i = 0; i < res.target_to_output.size(); ++i)
      if(res.target_to_output[i] >= 0) {
        ++kept;
        if(out.point(vl[res.target_to_output[i]]) != target.point(vertex_list(target)[i])) ++wrong;
      }
    BOOST_TEST(wrong == 0u);
    std::set<std::size_t> seam(res.seam.begin(), res.seam.end());
    std::size_t first_region = vl.size();
    for(auto x : res.source_to_output)
      if(x >= 0 && !seam.count(std::size_t(x))) first_region = (std::min)(first_region, std::size_t(x));
    double off_surface = 0;
    for(std::size_t i = kept; i < first_region; ++i) {
      const Point_3& p = out.point(vl[i]);
      off_surface = (std::max)(off_surface, std::abs(p.z() - surface_z(p.x(), p.y())));
    }
    BOOST_TEST(off_surface < 1e-9);
    // the strip's Steiner points: its new points off the seam and off the target's edges
    std::set<std::size_t> steiner;
    for(std::size_t i = kept; i < first_region; ++i) {
      if(seam.count(i)) continue;
      bool on_edge = false;
      for(auto e : edges(target))
        on_edge = on_edge || CGAL::squared_distance(out.point(vl[i]), K::Segment_3(target.point(source(e, target)),
                                                                                  target.point(CGAL::target(e, target)))) < 1e-24;
      if(!on_edge) steiner.insert(i);
    }
    BOOST_TEST(!steiner.empty());
    strip_min[relax] = 180;
    for(auto f : faces(out)) {
      std::vector<std::array<double, 3> > p;
      bool at_steiner = false;
      for(auto v : vertices_around_face(halfedge(f, out), out)) {
        p.push_back(d3(out.point(v)));
        at_steiner = at_steiner || steiner.count(std::size_t(v));
      }
      if(at_steiner) strip_min[relax] = (std::min)(strip_min[relax], min_angle_deg(p[0], p[1], p[2]));
    }
    BOOST_TEST_MESSAGE("steep target, relax_seam " << relax << ": smallest angle at Steiner points " << strip_min[relax]
              << " degrees, " << res.remeshed.number_of_relaxed_steiner_vertices << " strip points moved, "
              << res.remeshed.number_of_flips << " flips, " << steiner_vertices(res) << " Steiner points");
    // the strip's Steiner points found here are among the stitch's Steiner vertices
    BOOST_TEST(steiner.size() <= steiner_vertices(res));
    BOOST_TEST(num_vertices(out) == expected_vertex_count(res, disk, loop.size(), REMESHED));
  }
  BOOST_TEST(strip_min[1] > strip_min[0] + 3.); // (measured: 9.3 -> 18.6 degrees)
}

// The seam relaxation on the region's side (internal::relax_region_seam), on its own: a jittered
// grid, the target outside a square seam, the region inside it with a fixed block (the feature)
// in its middle, and region vertices next to the seam pushed almost onto it (caps and needles, as
// the deformation makes them). Flat (z = 0), on a paraboloid, and flat and on the paraboloid with
// the pushed vertices made seam vertices (a zigzag seam: nothing can move, only flips repair).
// The soup must stay an oriented 2-manifold with the same vertices; the seam, the target's faces, the fixed vertices and their
// faces must not change; flat, every vertex stays in the plane and the region keeps its area with
// no folded face; the smallest angle at the seam must increase, the largest distortion of a source
// triangle must not; and no flip that would improve a pair is left (checked on the result by brute
// force with the test's own geometry: the pair's smallest angle from the law of cosines, and flat,
// the empty-circle property that such flips converge to).
BOOST_AUTO_TEST_CASE(seam_relaxation)
{
  using V3 = std::array<double, 3>;
  using Tri = std::array<std::size_t, 3>;
  for(int scenario = 0; scenario < 4; ++scenario) {
    const bool curved = scenario == 1 || scenario == 3, zigzag = scenario >= 2;
    std::mt19937 gen(curved ? 11 : 5);
    std::uniform_real_distribution<double> jitter(-0.15, 0.15);
    const int N = 14, lo = 3, hi = 10; // the seam: the border of the square [lo, hi]^2
    auto id = [&](int i, int j) { return std::size_t(j * N + i); };
    auto lift = [&](double x, double y) { return V3{x, y, curved ? 0.02 * ((x - 6.5) * (x - 6.5) + (y - 6.5) * (y - 6.5)) : 0.}; };
    std::vector<V3> pos;
    std::vector<char> seam, fixed;
    for(int j = 0; j < N; ++j)
      for(int i = 0; i < N; ++i) {
        const bool on_seam = (i == lo || i == hi) ? (j >= lo && j <= hi) : ((j == lo || j == hi) && i >= lo && i <= hi);
        const bool interior = i > 0 && j > 0 && i < N - 1 && j < N - 1 && !on_seam;
        const double x = i + (interior ? jitter(gen) : 0.), y = j + (interior ? jitter(gen) : 0.);
        pos.push_back(lift(x, y));
        seam.push_back(on_seam);
        fixed.push_back(i >= 6 && i <= 7 && j >= 6 && j <= 7);
      }
    std::vector<Tri> target_faces, region_faces;
    for(int j = 0; j + 1 < N; ++j)
      for(int i = 0; i + 1 < N; ++i) {
        const bool in = i >= lo && i < hi && j >= lo && j < hi;
        auto& out = in ? region_faces : target_faces;
        out.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        out.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    const std::vector<V3> source_pos = pos; // the region's source triangles: the unpushed grid
    // caps and needles: region vertices next to the seam pushed almost onto it, towards a point of
    // the nearest seam side (a push that would fold a face is not made)
    std::uniform_real_distribution<double> u01(0., 1.);
    auto ccw = [&](const Tri& t) {
      return (pos[t[1]][0] - pos[t[0]][0]) * (pos[t[2]][1] - pos[t[0]][1]) -
             (pos[t[1]][1] - pos[t[0]][1]) * (pos[t[2]][0] - pos[t[0]][0]) > 0.;
    };
    for(int j = lo + 1; j < hi; ++j)
      for(int i = lo + 1; i < hi; ++i) {
        const int d[4] = {i - lo, hi - i, j - lo, hi - j};
        const int side = int(std::min_element(d, d + 4) - d);
        if(d[side] != 1 || u01(gen) < 0.2) continue;
        const V3 p = pos[id(i, j)];
        const double s = (side < 2 ? p[1] : p[0]) + 0.6 * (u01(gen) - 0.5);
        const double xs = side == 0 ? lo : side == 1 ? hi : s, ys = side == 2 ? lo : side == 3 ? hi : s;
        const double t = 0.9 + 0.09 * u01(gen);
        pos[id(i, j)] = lift(p[0] + t * (xs - p[0]), p[1] + t * (ys - p[1]));
        bool folds = false;
        for(const Tri& f : region_faces)
          if((f[0] == id(i, j) || f[1] == id(i, j) || f[2] == id(i, j)) && !ccw(f)) folds = true;
        if(folds) pos[id(i, j)] = p;
        else if(zigzag) seam[id(i, j)] = 1;
      }
    std::vector<Tri> polygons = target_faces;
    const std::size_t first_region = polygons.size();
    polygons.insert(polygons.end(), region_faces.begin(), region_faces.end());
    const std::vector<Tri> polygons0 = polygons;
    const std::vector<V3> pos0 = pos;

    // (radians, the test's own code: never the relaxer's helpers)
    auto angle = [&](const Tri& t) { return min_angle_deg(pos[t[0]], pos[t[1]], pos[t[2]]) * pi / 180; };
    auto normal = [&](const Tri& t) {
      const V3 u = {pos[t[1]][0] - pos[t[0]][0], pos[t[1]][1] - pos[t[0]][1], pos[t[1]][2] - pos[t[0]][2]};
      const V3 w = {pos[t[2]][0] - pos[t[0]][0], pos[t[2]][1] - pos[t[0]][1], pos[t[2]][2] - pos[t[0]][2]};
      return V3{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    };
    auto at_seam_min = [&](const std::vector<Tri>& ps) {
      double m = pi;
      for(std::size_t f = first_region; f < ps.size(); ++f)
        if(seam[ps[f][0]] || seam[ps[f][1]] || seam[ps[f][2]]) m = (std::min)(m, angle(ps[f]));
      return m;
    };
    auto below = [&](const std::vector<Tri>& ps, double bound) {
      std::size_t n = 0;
      for(std::size_t f = first_region; f < ps.size(); ++f)
        if((seam[ps[f][0]] || seam[ps[f][1]] || seam[ps[f][2]]) && angle(ps[f]) < bound) ++n;
      return n;
    };
    const double bound = 20. * pi / 180.;
    const double before = at_seam_min(polygons);
    const std::size_t below_before = below(polygons, bound);
    BOOST_TEST(before * 180 / pi < 3.); // the pushed vertices made thin triangles, not folded ones
    for(std::size_t f = first_region; f < polygons.size(); ++f) BOOST_REQUIRE(normal(polygons[f])[2] > 0.);
    double area0 = 0.;
    for(std::size_t f = first_region; f < polygons.size(); ++f) area0 += 0.5 * std::abs(normal(polygons[f])[2]);

    std::vector<std::array<V3, 3> > shape;
    for(std::size_t f = first_region; f < polygons.size(); ++f)
      shape.push_back({source_pos[polygons[f][0]], source_pos[polygons[f][1]], source_pos[polygons[f][2]]});
    auto worst_distortion = [&] { // of the source triangles, flipped or not
      double w = 0.;
      for(std::size_t f = first_region; f < polygons0.size(); ++f) {
        const Tri& t = polygons0[f];
        w = (std::max)(w, PMM::internal::conformal_distortion(shape[f - first_region], {pos[t[0]], pos[t[1]], pos[t[2]]}));
      }
      return w;
    };
    const double worst_before = worst_distortion();
    const PMM::internal::Seam_relaxation_counts counts = PMM::internal::relax_region_seam(
      pos, polygons, first_region, seam, fixed, shape, std::vector<char>(shape.size(), 1), bound);
    const double worst_after = worst_distortion();
    BOOST_TEST_MESSAGE("  largest sigma1/sigma2 of a source triangle " << worst_before << " -> " << worst_after);
    BOOST_TEST(worst_after <= worst_before); // a move never makes its faces' worst distortion larger
    const double after = at_seam_min(polygons);
    BOOST_TEST_MESSAGE((zigzag ? (curved ? "zigzag on the paraboloid" : "zigzag") : curved ? "paraboloid" : "flat") << ": smallest angle at the seam " << before * 180 / pi
                       << " -> " << after * 180 / pi << " degrees, " << counts.moved_vertices.size()
                       << " vertices moved, " << counts.flips << " flips");
    const std::size_t below_after = below(polygons, bound);
    BOOST_TEST_MESSAGE("  triangles at the seam below 20 degrees: " << below_before << " -> " << below_after);
    if(zigzag) { // the pushed seam vertices make ears of the seam that no flip can widen
      BOOST_TEST(counts.flips > 0u);
      BOOST_TEST(below_after < below_before);
    } else {
      BOOST_TEST(!counts.moved_vertices.empty());
      BOOST_TEST(after > 2. * before);
    }

    // an oriented 2-manifold with the same vertices and the same border
    BOOST_TEST(PMP::is_polygon_soup_a_polygon_mesh(polygons));
    std::map<std::pair<std::size_t, std::size_t>, int> directed, directed0;
    for(const Tri& t : polygons) for(int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
    for(const Tri& t : polygons0) for(int k = 0; k < 3; ++k) ++directed0[{t[k], t[(k + 1) % 3]}];
    std::set<std::size_t> used, used0;
    for(const Tri& t : polygons) used.insert(t.begin(), t.end());
    for(const Tri& t : polygons0) used0.insert(t.begin(), t.end());
    BOOST_TEST((used == used0));
    for(const auto& e : directed0)
      if(!directed0.count({e.first.second, e.first.first})) BOOST_TEST(directed.count(e.first) == 1u);
    // unchanged: the target's faces, the seam, the fixed vertices and every face with one of them
    for(std::size_t f = 0; f < first_region; ++f) BOOST_TEST((polygons[f] == polygons0[f]));
    for(std::size_t x = 0; x < pos.size(); ++x)
      if(seam[x] || fixed[x] || x % N == 0 || x % N == std::size_t(N - 1)) BOOST_TEST((pos[x] == pos0[x]));
    for(std::size_t f = first_region; f < polygons.size(); ++f) {
      const Tri& t = polygons0[f];
      if(fixed[t[0]] || fixed[t[1]] || fixed[t[2]]) BOOST_TEST((polygons[f] == t));
    }
    if(!curved) { // in the plane, same area, no fold
      double area = 0.;
      for(std::size_t f = first_region; f < polygons.size(); ++f) {
        const V3 n = normal(polygons[f]);
        BOOST_TEST(n[2] > 0.);
        area += 0.5 * n[2];
      }
      BOOST_TEST(std::abs(area - area0) <= 1e-12 * area0);
      for(const V3& p : pos) BOOST_TEST(p[2] == 0.);
    } else { // the moves are tangential: a vertex leaves the paraboloid by much less than the mesh size
      double off = 0.;
      for(std::size_t x = 0; x < pos.size(); ++x) off = (std::max)(off, std::abs(pos[x][2] - lift(pos[x][0], pos[x][1])[2]));
      BOOST_TEST_MESSAGE("paraboloid: largest distance of a vertex to the surface " << off);
      BOOST_TEST(off < 0.05);
    }
    // no improving flip is left, by brute force on the result. The relaxer's scope: the region
    // faces without a fixed vertex that have a seam vertex or a free vertex (a vertex off the seam
    // of a region face at the seam without a fixed vertex, before the relaxation); only pairs with
    // an angle below the bound are repaired. For every edge between two such faces, whose other
    // diagonal is no edge yet and whose flip is sound (both new triangles non-degenerate, their
    // normals within 50 degrees of the pair's mean normal: the relaxer allows 60), the flip must
    // not increase the pair's smallest angle beyond rounding. The angles here come from the edge
    // lengths (law of cosines); flat, independently of any angle, each such edge with a strictly
    // convex quadrilateral must be locally Delaunay (Lawson: a flip increases the smallest angle of
    // a convex quadrilateral exactly when the fourth vertex is inside the first face's circumcircle).
    std::vector<char> movable(pos.size(), 0);
    for(std::size_t f = first_region; f < polygons0.size(); ++f) {
      const Tri& t = polygons0[f];
      if(!fixed[t[0]] && !fixed[t[1]] && !fixed[t[2]] && (seam[t[0]] || seam[t[1]] || seam[t[2]]))
        for(std::size_t x : t) if(!seam[x]) movable[x] = 1;
    }
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> face_of;
    std::set<std::pair<std::size_t, std::size_t> > edges;
    for(std::size_t f = 0; f < polygons.size(); ++f)
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = polygons[f][k], b = polygons[f][(k + 1) % 3];
        face_of[{a, b}] = f;
        edges.insert({(std::min)(a, b), (std::max)(a, b)});
      }
    auto in_scope = [&](std::size_t f) {
      const Tri& t = polygons[f];
      if(f < first_region || fixed[t[0]] || fixed[t[1]] || fixed[t[2]]) return false;
      return bool(seam[t[0]] || seam[t[1]] || seam[t[2]] || movable[t[0]] || movable[t[1]] || movable[t[2]]);
    };
    auto length = [&](std::size_t x, std::size_t y) {
      return std::sqrt(CGAL::square(pos[x][0] - pos[y][0]) + CGAL::square(pos[x][1] - pos[y][1]) +
                       CGAL::square(pos[x][2] - pos[y][2]));
    };
    auto smallest_by_lengths = [&](std::size_t x, std::size_t y, std::size_t z) { // radians, 0 if degenerate
      std::array<double, 3> l = {length(y, z), length(z, x), length(x, y)};
      std::sort(l.begin(), l.end()); // the smallest angle is opposite the shortest side
      if(!(l[0] > 0.) || !(l[0] + l[1] > l[2])) return 0.;
      return std::acos((std::min)(1., (l[1] * l[1] + l[2] * l[2] - l[0] * l[0]) / (2 * l[1] * l[2])));
    };
    auto cosine = [](const V3& u, const V3& w) {
      return (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) /
             std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
    };
    auto orient = [&](std::size_t x, std::size_t y, std::size_t z) { // twice the signed area in the plane
      return (pos[y][0] - pos[x][0]) * (pos[z][1] - pos[x][1]) - (pos[y][1] - pos[x][1]) * (pos[z][0] - pos[x][0]);
    };
    auto incircle = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) { // > 0: d inside (abc ccw)
      double m[3][3];
      const std::size_t p[3] = {a, b, c};
      for(int r = 0; r < 3; ++r) {
        const double x = pos[p[r]][0] - pos[d][0], y = pos[p[r]][1] - pos[d][1];
        m[r][0] = x; m[r][1] = y; m[r][2] = x * x + y * y;
      }
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    std::size_t pairs = 0, improvable = 0, not_delaunay = 0;
    for(std::size_t f = first_region; f < polygons.size(); ++f)
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = polygons[f][k], b = polygons[f][(k + 1) % 3], c = polygons[f][(k + 2) % 3];
        auto it = face_of.find({b, a});
        if(it == face_of.end() || !in_scope(f) || !in_scope(it->second)) continue;
        const Tri& g = polygons[it->second];
        const std::size_t d = g[0] + g[1] + g[2] - a - b;
        const double old_angle = (std::min)(smallest_by_lengths(a, b, c), smallest_by_lengths(b, a, d));
        if(!(old_angle < bound * (1 - 1e-9)) || edges.count({(std::min)(c, d), (std::max)(c, d)})) continue;
        const Tri nf = {a, d, c}, ng = {b, c, d};
        const V3 m1 = normal(polygons[f]), m2 = normal(g);
        const V3 mean = {m1[0] + m2[0], m1[1] + m2[1], m1[2] + m2[2]};
        const double cos50 = std::cos(50 * pi / 180);
        const double new_angle = (std::min)(smallest_by_lengths(a, d, c), smallest_by_lengths(b, c, d));
        if(!(new_angle > 0.) || !(cosine(normal(nf), mean) >= cos50) || !(cosine(normal(ng), mean) >= cos50)) continue;
        ++pairs;
        if(new_angle > old_angle * (1 + 1e-6)) ++improvable;
        if(!curved && orient(a, d, c) > 0. && orient(b, c, d) > 0.) {
          double L = 0.;
          for(std::size_t x : {a, b, c, d}) for(std::size_t y : {a, b, c, d}) L = (std::max)(L, length(x, y));
          if(incircle(a, b, c, d) > 1e-6 * L * L * L * L) ++not_delaunay;
        }
      }
    BOOST_TEST_MESSAGE("  " << pairs << " flippable pairs below the bound left");
    BOOST_TEST(improvable == 0u);
    BOOST_TEST(not_delaunay == 0u);
  }
}

// internal::conformal_distortion (the seam relaxation's acceptance test) on closed-form maps: a
// similarity in 3D gives 1, a stretch by 2 gives 2, the shear [[1, 1], [0, 1]] gives the square
// of the golden ratio, a flat image gives infinity.
BOOST_AUTO_TEST_CASE(conformal_distortion_closed_form)
{
  using V3 = std::array<double, 3>;
  const std::array<V3, 3> s = {V3{0, 0, 0}, V3{1, 0, 0}, V3{0, 1, 0}};
  // rotation by 40 degrees about (1, 2, 2) / 3, scale 3, translation
  const double c = std::cos(40 * pi / 180), sn = std::sin(40 * pi / 180), a[3] = {1. / 3, 2. / 3, 2. / 3};
  auto similar = [&](const V3& p) {
    V3 r;
    const double d = a[0] * p[0] + a[1] * p[1] + a[2] * p[2];
    const V3 x = {a[1] * p[2] - a[2] * p[1], a[2] * p[0] - a[0] * p[2], a[0] * p[1] - a[1] * p[0]};
    for(int i = 0; i < 3; ++i) r[i] = 3 * (p[i] * c + x[i] * sn + a[i] * d * (1 - c)) + (i + 1) * 0.7;
    return r;
  };
  BOOST_TEST(PMM::internal::conformal_distortion(s, {similar(s[0]), similar(s[1]), similar(s[2])}) ==
             1., boost::test_tools::tolerance(1e-12));
  BOOST_TEST(PMM::internal::conformal_distortion(s, {V3{0, 0, 0}, V3{2, 0, 0}, V3{0, 1, 0}}) == 2.,
             boost::test_tools::tolerance(1e-12));
  const double golden = 0.5 * (1 + std::sqrt(5.));
  BOOST_TEST(PMM::internal::conformal_distortion(s, {V3{0, 0, 0}, V3{1, 0, 0}, V3{1, 1, 0}}) == golden * golden,
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(std::isinf(PMM::internal::conformal_distortion(s, {V3{0, 0, 0}, V3{1, 0, 0}, V3{2, 0, 0}})));
}

// The stitch's check of its soup (internal/polygon_soup.h) against CGAL's
// is_polygon_soup_a_polygon_mesh(), on the faces of meshes with and without border (a grid, a
// sphere, a torus) and on random mutations of them: a face flipped, removed or repeated, two
// vertices merged (pinches and folds), a face with a repeated vertex, a quad, a fan split in
// two around a vertex (two closed umbrellas sharing a vertex: two spheres' faces glued at a point).
BOOST_AUTO_TEST_CASE(polygon_soup_check_equals_cgal)
{
  using Soup = std::vector<std::vector<std::size_t> >;
  auto soup_of = [](const SM& m) {
    Soup s;
    for(auto f : faces(m)) {
      std::vector<std::size_t> p;
      for(auto v : vertices_around_face(halfedge(f, m), m)) p.push_back(std::size_t(v));
      s.push_back(p);
    }
    return s;
  };
  std::vector<Soup> bases = {soup_of(pmm_test::make_flat_grid<SM>(5, 4, 1., 1.)),
                             soup_of(pmm_test::make_uv_sphere<SM>(1., 6, 8)),
                             soup_of(pmm_test::make_torus<SM>(2., 0.5, 8, 6))};
  { // two closed spheres sharing one vertex: each umbrella closed, the vertex singular
    const Soup a = bases[1];
    std::size_t n = 0;
    for(const auto& p : a)
      for(std::size_t i : p) n = (std::max)(n, i + 1);
    Soup two = a;
    const std::size_t shared = a[0][0];
    for(auto p : a) {
      for(std::size_t& i : p) i = i == shared ? shared : i + n;
      two.push_back(p);
    }
    bases.push_back(two);
  }
  std::mt19937 rng(7);
  std::size_t valid = 0, invalid = 0;
  for(std::size_t b = 0; b < bases.size(); ++b)
    for(int trial = 0; trial < 300; ++trial) {
      Soup s = bases[b];
      std::size_t n = 0;
      for(const auto& p : s)
        for(std::size_t i : p) n = (std::max)(n, i + 1);
      const int mutations = trial == 0 ? 0 : 1 + int(rng() % 3);
      for(int m = 0; m < mutations && !s.empty(); ++m) {
        const std::size_t f = rng() % s.size();
        switch(rng() % 7) {
          case 0: std::reverse(s[f].begin(), s[f].end()); break;
          case 1: s.erase(s.begin() + std::ptrdiff_t(f)); break;
          case 2: s.push_back(s[f]); break;
          case 3: { // merge two vertices
            const std::size_t from = rng() % n, to = rng() % n;
            for(auto& p : s)
              for(std::size_t& i : p) if(i == from) i = to;
            break;
          }
          case 4: s[f][1] = s[f][0]; break;
          case 5: s[f].push_back(n++); break; // a quad with a new vertex
          default: { // rotate a face's vertices: the same polygon
            std::rotate(s[f].begin(), s[f].begin() + 1, s[f].end());
          }
        }
      }
      const bool ours = PMM::internal::is_oriented_manifold_polygon_soup(s);
      const bool cgal = PMP::is_polygon_soup_a_polygon_mesh(s);
      BOOST_TEST(ours == cgal, "base " << b << " trial " << trial << ": ours " << ours << ", CGAL's " << cgal);
      (cgal ? valid : invalid) += 1;
    }
  BOOST_TEST_MESSAGE("soups: " << valid << " mesh, " << invalid << " not");
  BOOST_TEST(valid > 100u);
  BOOST_TEST(invalid > 100u);
  BOOST_TEST(!PMM::internal::is_oriented_manifold_polygon_soup(bases.back())); // the pinched spheres
}
