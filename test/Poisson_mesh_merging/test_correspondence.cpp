// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of correspondence.h: closed-form answers on coplanar meshes (pure translation for the
// identity alignment, the requested similarity otherwise), on-surface / inside-Ω1 / no-flip
// properties on curved regions (sphere caps, CGAL meshes), and the error paths. Also the charts'
// LSCM (internal/lscm.h) against CGAL's LSCM_parameterizer_3 on the same pins.

#define BOOST_TEST_MODULE correspondence
#include <boost/test/unit_test.hpp>

#include <CGAL/Poisson_mesh_merging/correspondence.h>
#include <CGAL/Poisson_mesh_merging/internal/lscm.h>

#include "pmm_test_meshes.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Two_vertices_parameterizer_3.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <set>
#include <unordered_set>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using Vector = K::Vector_3;
using SMesh = CGAL::Surface_mesh<Point>;
using Poly = CGAL::Polyhedron_3<K>;

namespace CGAL {
namespace Poisson_mesh_merging {
std::ostream& operator<<(std::ostream& os, Error_code c) { return os << get_error_message(c); }
} // namespace Poisson_mesh_merging
} // namespace CGAL

namespace {

using pmm_test::face_t;
using pmm_test::vertex_t;

// point access that works for Surface_mesh and Polyhedron_3
template <typename Mesh>
Point pt(const Mesh& m, vertex_t<Mesh> v) { return get(CGAL::vertex_point, m, v); }

/// faces of a make_grid mesh (nx cells wide) whose cell (i, j) satisfies pred(i, j)
template <typename Mesh, typename Pred>
std::vector<face_t<Mesh> > grid_cells(const Mesh& m, int nx, Pred pred)
{
  std::vector<face_t<Mesh> > out;
  int k = 0;
  for(face_t<Mesh> f : faces(m)) {
    const int cell = k / 2;
    if(pred(cell % nx, cell / nx)) out.push_back(f);
    ++k;
  }
  return out;
}

template <typename Mesh, typename Pred>
std::vector<face_t<Mesh> > faces_where(const Mesh& m, Pred pred)
{
  std::vector<face_t<Mesh> > out;
  for(face_t<Mesh> f : faces(m)) {
    auto h = halfedge(f, m);
    const Point a = pt(m, source(h, m)), b = pt(m, target(h, m)), c = pt(m, target(next(h, m), m));
    if(pred(CGAL::centroid(a, b, c))) out.push_back(f);
  }
  return out;
}


template <typename Mesh>
vertex_t<Mesh> source_of(typename boost::graph_traits<Mesh>::halfedge_descriptor h, const Mesh& m) { return source(h, m); }
template <typename Mesh>
vertex_t<Mesh> target_of(typename boost::graph_traits<Mesh>::halfedge_descriptor h, const Mesh& m) { return target(h, m); }

template <typename Mesh>
std::vector<Point> all_points(const Mesh& m)
{
  std::vector<Point> out;
  for(auto v : vertices(m)) out.push_back(pt(m, v));
  return out;
}

/// band vertices computed independently: vertices of roi faces that are not feature faces
template <typename Mesh>
std::set<vertex_t<Mesh> > band_vertices(const Mesh& m, const std::vector<face_t<Mesh> >& roi,
                                         const std::vector<face_t<Mesh> >& feature)
{
  std::set<face_t<Mesh> > fs(feature.begin(), feature.end());
  std::set<vertex_t<Mesh> > out;
  for(auto f : roi)
    if(!fs.count(f))
      for(auto h : halfedges_around_face(halfedge(f, m), m)) out.insert(target(h, m));
  return out;
}

/// area centroid of a triangle set given by its point triples
Point area_centroid(const std::vector<std::array<Point, 3> >& tris)
{
  double a = 0, x = 0, y = 0, z = 0;
  for(const auto& t : tris) {
    const double w = std::sqrt(CGAL::squared_area(t[0], t[1], t[2]));
    const Point c = CGAL::centroid(t[0], t[1], t[2]);
    a += w; x += w * c.x(); y += w * c.y(); z += w * c.z();
  }
  return Point(x / a, y / a, z / a);
}

template <typename Mesh>
std::vector<std::array<Point, 3> > face_points(const Mesh& m, const std::vector<face_t<Mesh> >& fs)
{
  std::vector<std::array<Point, 3> > out;
  for(auto f : fs) {
    auto h = halfedge(f, m);
    out.push_back({{pt(m, source(h, m)), pt(m, target(h, m)), pt(m, target(next(h, m), m))}});
  }
  return out;
}

struct Planar_setup_sizes
{
  static constexpr int snx = 20, sny = 20;  // source: [0,1]^2
  static constexpr int tnx = 41, tny = 37;  // target: [0,1.6]x[0,1.5], finer, other jitter
};

// The planar case: the map must be x -> c1 + (tx e1 + ty e2) + s R (x - c_f) with e1 = (0,1,0),
// e2 = (-1,0,0) (the canonical frame's basis for n = +z: e1 = n x a / |n x a|, e2 = n x e1 with
// a = x, the world axis least aligned with n), c_f the area centroid of the filled hole,
// c1 that of Ω1: all computed here independently of the implementation.
template <typename Mesh>
void check_planar(double tx, double ty, double angle_deg, double scale)
{
  using P = Planar_setup_sizes;
  const Mesh source = pmm_test::make_flat_grid<Mesh>(P::snx, P::sny, 1., 1., 0.3, 1);
  const Mesh target = pmm_test::make_flat_grid<Mesh>(P::tnx, P::tny, 1.6, 1.5, 0.2, 7);
  const auto roi = grid_cells(source, P::snx, [](int i, int j) { return std::abs(i - 10) <= 7 && std::abs(j - 9) <= 6; });
  const auto feature = grid_cells(source, P::snx, [](int i, int j) { return std::abs(i - 10) <= 2 && std::abs(j - 9) <= 3; });
  const auto troi = grid_cells(target, P::tnx, [](int i, int j) { return i >= 1 && i <= 39 && j >= 1 && j <= 35; });

  std::map<vertex_t<Mesh>, Point> cmap;
  const auto r = PMM::compute_correspondence(
    source, roi, feature, target, troi, boost::make_assoc_property_map(cmap),
    PMM::parameters::parameterization_alignment(PMM::Chart_alignment::chart_similarity(tx, ty, angle_deg, scale)));

  const auto band = band_vertices(source, roi, feature);
  BOOST_TEST(r.vertices.size() == band.size());
  BOOST_TEST(cmap.size() == band.size());

  // c_f from the filled triangles; the filled hole must span exactly ∂Ωf (area = feature area)
  std::vector<std::array<Point, 3> > filled;
  for(const auto& t : r.filled_triangles) filled.push_back({{pt(source, t[0]), pt(source, t[1]), pt(source, t[2])}});
  const Point cf = area_centroid(filled);
  const Point c1 = area_centroid(face_points(target, troi));
  double filled_area = 0, feature_area = 0;
  for(const auto& t : filled) filled_area += std::sqrt(CGAL::squared_area(t[0], t[1], t[2]));
  for(const auto& t : face_points(source, feature)) feature_area += std::sqrt(CGAL::squared_area(t[0], t[1], t[2]));
  BOOST_TEST(std::abs(filled_area - feature_area) < 1e-12);

  const double pi = std::acos(-1.);
  const double co = scale * std::cos(angle_deg * pi / 180), si = scale * std::sin(angle_deg * pi / 180);
  const Vector e1(0, 1, 0), e2(-1, 0, 0);
  double max_err = 0, max_err_closed = 0;
  const auto& e0 = r.vertices.front();
  const Vector t0 = e0.point - pt(source, e0.source_vertex);
  std::set<vertex_t<Mesh> > seen;
  for(const auto& e : r.vertices) {
    BOOST_TEST(band.count(e.source_vertex) == 1);
    seen.insert(e.source_vertex);
    BOOST_TEST(cmap.at(e.source_vertex) == e.point);
    const Vector d = pt(source, e.source_vertex) - cf;
    const Point expected = c1 + tx * e1 + ty * e2 + Vector(co * d.x() - si * d.y(), si * d.x() + co * d.y(), 0);
    max_err_closed = (std::max)(max_err_closed, std::sqrt(CGAL::squared_distance(expected, e.point)));
    if(angle_deg == 0 && scale == 1) {
      const Vector t = e.point - pt(source, e.source_vertex);
      max_err = (std::max)(max_err, std::sqrt((t - t0).squared_length()));
    }
  }
  BOOST_TEST(seen.size() == band.size());
  BOOST_TEST_MESSAGE("planar (" << tx << "," << ty << "," << angle_deg << "," << scale << ") "
                     << r.vertices.size() << " band vertices: max error vs closed form " << max_err_closed
                     << ", vs common translation " << max_err);
  BOOST_TEST(max_err_closed < 1e-6);
  BOOST_TEST(max_err < 1e-6);

  // pairwise: every vector between two mapped vertices is the source vector rotated by the angle
  // and scaled by the scale
  double max_pair = 0;
  for(std::size_t i = 0; i < r.vertices.size(); i += 7)
    for(std::size_t j = 0; j < r.vertices.size(); ++j) {
      const Vector s = pt(source, r.vertices[j].source_vertex) - pt(source, r.vertices[i].source_vertex);
      const Vector q = r.vertices[j].point - r.vertices[i].point;
      const Vector expected(co * s.x() - si * s.y(), si * s.x() + co * s.y(), 0);
      max_pair = (std::max)(max_pair, std::sqrt((q - expected).squared_length()));
    }
  BOOST_TEST(max_pair < 1e-6);
}

} // namespace

BOOST_AUTO_TEST_CASE(planar_identity_is_translation_surface_mesh) { check_planar<SMesh>(0, 0, 0, 1); }
BOOST_AUTO_TEST_CASE(planar_identity_is_translation_polyhedron) { check_planar<Poly>(0, 0, 0, 1); }
BOOST_AUTO_TEST_CASE(planar_similarity_surface_mesh) { check_planar<SMesh>(0.1, -0.05, 30, 1.2); }
BOOST_AUTO_TEST_CASE(planar_similarity_polyhedron) { check_planar<Poly>(0.1, -0.05, 30, 1.2); }

namespace {

// On curved regions: every mapped point on the target surface and in an Ω1 face, barycentric
// coordinates that reproduce it, no band triangle flipped in the target chart.
template <typename Mesh>
void check_curved(const Mesh& src, const std::vector<face_t<Mesh> >& roi,
                  const std::vector<face_t<Mesh> >& feature, const Mesh& tgt,
                  const std::vector<face_t<Mesh> >& troi, bool check_3d_orientation)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  const auto src_before = all_points(src);
  const auto tgt_before = all_points(tgt);
  std::map<vertex_t<Mesh>, Point> cmap;
  const auto r = PMM::compute_correspondence(src, roi, feature, tgt, troi, boost::make_assoc_property_map(cmap));
  BOOST_TEST((all_points(src) == src_before));
  BOOST_TEST((all_points(tgt) == tgt_before));

  const auto band = band_vertices(src, roi, feature);
  BOOST_TEST(r.vertices.size() == band.size());

  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> >;
  Tree tree(faces(tgt).first, faces(tgt).second, tgt);
  const CGAL::Bbox_3 bb = PMP::bbox(tgt);
  const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                CGAL::square(bb.zmax() - bb.zmin()));
  const std::set<face_t<Mesh> > troi_set(troi.begin(), troi.end());
  double max_dist = 0, max_bary_err = 0;
  std::size_t outside_roi = 0, bad_bary = 0;
  std::map<vertex_t<Mesh>, std::size_t> entry_of;
  for(std::size_t i = 0; i < r.vertices.size(); ++i) {
    const auto& e = r.vertices[i];
    entry_of[e.source_vertex] = i;
    max_dist = (std::max)(max_dist, std::sqrt(tree.squared_distance(e.point)));
    if(!troi_set.count(e.target_face)) ++outside_roi;
    const auto& b = e.barycentric;
    if(!(std::abs(b[0] + b[1] + b[2] - 1) < 1e-9 && b[0] > -1e-9 && b[1] > -1e-9 && b[2] > -1e-9)) ++bad_bary;
    auto h = halfedge(e.target_face, tgt);
    const Point p0 = pt(tgt, source(h, tgt)), p1 = pt(tgt, target(h, tgt)),
                p2 = pt(tgt, target(next(h, tgt), tgt));
    const Point q(b[0] * p0.x() + b[1] * p1.x() + b[2] * p2.x(), b[0] * p0.y() + b[1] * p1.y() + b[2] * p2.y(),
                  b[0] * p0.z() + b[1] * p1.z() + b[2] * p2.z());
    max_bary_err = (std::max)(max_bary_err, std::sqrt(CGAL::squared_distance(q, e.point)));
  }
  BOOST_TEST(max_dist < 1e-9 * diag);
  BOOST_TEST(max_bary_err < 1e-9 * diag);
  BOOST_TEST(outside_roi == 0u);
  BOOST_TEST(bad_bary == 0u);

  // each location is its chart point's (the band is located by walks in the target chart, with
  // the AABB tree as a fallback): the image of the target face in Ω1's chart, weighted by the
  // barycentric coordinates, is the chart point
  double max_chart_err = 0., chart_extent = 0.;
  for(const auto& kv : r.target_chart)
    chart_extent = (std::max)({chart_extent, std::abs(kv.second.x()), std::abs(kv.second.y())});
  for(const auto& e : r.vertices) {
    auto h = halfedge(e.target_face, tgt);
    const K::Point_2 c[3] = {r.target_chart.at(source(h, tgt)), r.target_chart.at(target(h, tgt)),
                             r.target_chart.at(target(next(h, tgt), tgt))};
    const auto& b = e.barycentric;
    const K::Point_2 p(b[0] * c[0].x() + b[1] * c[1].x() + b[2] * c[2].x(), b[0] * c[0].y() + b[1] * c[1].y() + b[2] * c[2].y());
    max_chart_err = (std::max)(max_chart_err, std::sqrt(CGAL::squared_distance(p, e.chart_point)));
  }
  BOOST_TEST(chart_extent > 0.);
  BOOST_TEST(max_chart_err < 1e-9 * chart_extent);

  // no band triangle flipped: signed area in the source chart vs its image in the target chart;
  // and (smooth surfaces) the 3D image triangle agrees with the target's orientation
  std::set<face_t<Mesh> > fs(feature.begin(), feature.end());
  std::size_t flipped = 0, flipped_3d = 0, nband = 0;
  for(auto f : roi) {
    if(fs.count(f)) continue;
    ++nband;
    auto h = halfedge(f, src);
    const vertex_t<Mesh> v[3] = {source(h, src), target(h, src), target(next(h, src), src)};
    std::array<K::Point_2, 3> a, b;
    std::array<Point, 3> q;
    for(int k = 0; k < 3; ++k) {
      a[k] = r.source_chart.at(v[k]);
      const auto& e = r.vertices[entry_of.at(v[k])];
      b[k] = e.chart_point;
      q[k] = e.point;
    }
    const double sa = CGAL::area(a[0], a[1], a[2]), sb = CGAL::area(b[0], b[1], b[2]);
    if(!(sa > 0 && sb > 0)) ++flipped;
    if(check_3d_orientation) {
      // target normal at the image of the first vertex
      const auto& e = r.vertices[entry_of.at(v[0])];
      auto th = halfedge(e.target_face, tgt);
      const Vector tn = CGAL::cross_product(pt(tgt, target(th, tgt)) - pt(tgt, source(th, tgt)),
                                            pt(tgt, target(next(th, tgt), tgt)) - pt(tgt, source(th, tgt)));
      if(!(CGAL::cross_product(q[1] - q[0], q[2] - q[0]) * tn > 0)) ++flipped_3d;
    }
  }
  BOOST_TEST_MESSAGE("curved: " << r.vertices.size() << " band vertices, " << nband << " band faces, max distance "
                     << max_dist << " (diag " << diag << "), flipped " << flipped << ", flipped in 3D " << flipped_3d);
  BOOST_TEST(flipped == 0u);
  BOOST_TEST(flipped_3d == 0u);
}

template <typename Mesh>
void sphere_caps()
{
  const double pi = std::acos(-1.);
  const Mesh source = pmm_test::make_uv_sphere<Mesh>(1., 24, 32);
  const Mesh target = pmm_test::make_uv_sphere<Mesh>(1.5, 30, 44, 3., 1., -2.);
  const auto roi = faces_where(source, [&](const Point& c) { return c.z() > std::cos(50 * pi / 180); });
  const auto feature = faces_where(source, [&](const Point& c) { return c.z() > std::cos(20 * pi / 180); });
  const auto troi = faces_where(target, [&](const Point& c) { return c.z() + 2. > 1.5 * std::cos(70 * pi / 180); });
  check_curved(source, roi, feature, target, troi, true);
}

/// faces all of whose vertices are within `rings` breadth-first rings of `center`
template <typename Mesh>
std::vector<face_t<Mesh> > ring_faces(const Mesh& m, vertex_t<Mesh> center, int rings)
{
  std::map<vertex_t<Mesh>, int> depth;
  std::vector<vertex_t<Mesh> > queue{center};
  depth[center] = 0;
  for(std::size_t i = 0; i < queue.size(); ++i) {
    const int d = depth[queue[i]];
    if(d == rings) continue;
    for(auto w : vertices_around_target(halfedge(queue[i], m), m))
      if(!depth.count(w)) { depth[w] = d + 1; queue.push_back(w); }
  }
  std::vector<face_t<Mesh> > out;
  for(auto f : faces(m)) {
    bool in = true;
    for(auto h : halfedges_around_face(halfedge(f, m), m)) in = in && depth.count(target(h, m));
    if(in) out.push_back(f);
  }
  return out;
}

template <typename Mesh>
bool is_disk(const Mesh& m, const std::vector<face_t<Mesh> >& fs)
{
  PMM::internal::Face_set<Mesh> s(m, fs);
  return s.number_of_edge_connected_components() == 1 && s.border_cycles().size() == 1 && s.euler_characteristic() == 1;
}

template <typename Mesh>
vertex_t<Mesh> nth_vertex(const Mesh& m, std::size_t n)
{
  auto it = vertices(m).first;
  std::advance(it, n);
  return *it;
}

template <typename Mesh>
void cgal_meshes()
{
  const Mesh source = pmm_test::read_cgal_mesh<Mesh>("elephant.off");
  const Mesh target = pmm_test::read_cgal_mesh<Mesh>("bear.off");
  // the first vertex (in steps of 97) around which the ring regions are disks
  std::vector<face_t<Mesh> > roi, feature, troi;
  for(std::size_t i = 0; i < num_vertices(source) && roi.empty(); i += 97) {
    const auto sv = nth_vertex(source, i);
    auto r = ring_faces(source, sv, 6), f = ring_faces(source, sv, 2);
    if(is_disk(source, r) && is_disk(source, f)) { roi = r; feature = f; }
  }
  for(std::size_t i = 0; i < num_vertices(target) && troi.empty(); i += 97) {
    auto t = ring_faces(target, nth_vertex(target, i), 12);
    if(is_disk(target, t)) troi = t;
  }
  BOOST_REQUIRE(!roi.empty());
  BOOST_REQUIRE(!troi.empty());
  BOOST_TEST_MESSAGE("elephant region " << roi.size() << " faces, feature " << feature.size() << ", bear region " << troi.size());
  check_curved(source, roi, feature, target, troi, false);
}

} // namespace

BOOST_AUTO_TEST_CASE(sphere_caps_surface_mesh) { sphere_caps<SMesh>(); }
BOOST_AUTO_TEST_CASE(sphere_caps_polyhedron) { sphere_caps<Poly>(); }
BOOST_AUTO_TEST_CASE(cgal_meshes_surface_mesh) { cgal_meshes<SMesh>(); }
BOOST_AUTO_TEST_CASE(cgal_meshes_polyhedron) { cgal_meshes<Poly>(); }

BOOST_AUTO_TEST_CASE(epick_planar)
{
  // EPICK points through the same code (the CLI uses it)
  using KE = CGAL::Exact_predicates_inexact_constructions_kernel;
  using EMesh = CGAL::Surface_mesh<KE::Point_3>;
  const EMesh source = pmm_test::make_flat_grid<EMesh>(12, 12, 1., 1., 0.2, 3);
  const EMesh target = pmm_test::make_flat_grid<EMesh>(20, 20, 2., 2., 0.2, 4);
  const auto roi = grid_cells(source, 12, [](int i, int j) { return std::abs(i - 6) <= 4 && std::abs(j - 6) <= 4; });
  const auto feature = grid_cells(source, 12, [](int i, int j) { return std::abs(i - 6) <= 1 && std::abs(j - 6) <= 1; });
  const auto troi = grid_cells(target, 20, [](int, int) { return true; });
  std::map<vertex_t<EMesh>, KE::Point_3> cmap;
  const auto r = PMM::compute_correspondence(source, roi, feature, target, troi, boost::make_assoc_property_map(cmap),
                                             PMM::parameters::parameterization_alignment(PMM::Chart_alignment::fixed(0, 0, 0, 1)));
  const auto& e0 = r.vertices.front();
  const KE::Vector_3 t0 = e0.point - source.point(e0.source_vertex);
  double err = 0;
  for(const auto& e : r.vertices)
    err = (std::max)(err, std::sqrt(CGAL::to_double(((e.point - source.point(e.source_vertex)) - t0).squared_length())));
  BOOST_TEST(err < 1e-6);
  // the resolved alignment is reported: given parts, chart scale and measured 3D scale
  BOOST_TEST(!r.alignment.is_automatic());
  BOOST_TEST(std::abs(r.alignment.chart_scale - 1.) < 1e-9); // flat charts are in 3D units
  BOOST_TEST(std::abs(r.alignment.scale - 1.) < 1e-9);
  BOOST_TEST(r.alignment_trials.empty());
}

// ---------------------------------------------------------------------------------------------
// Class form and error paths

namespace {

struct Error_setup
{
  SMesh source = pmm_test::make_flat_grid<SMesh>(20, 20, 1., 1., 0.3, 1);
  SMesh target = pmm_test::make_flat_grid<SMesh>(30, 30, 1.5, 1.5, 0.3, 2);
  std::vector<face_t<SMesh> > roi =
    grid_cells(source, 20, [](int i, int j) { return std::abs(i - 10) <= 6 && std::abs(j - 10) <= 6; });
  std::vector<face_t<SMesh> > feature =
    grid_cells(source, 20, [](int i, int j) { return std::abs(i - 10) <= 2 && std::abs(j - 10) <= 2; });
  std::vector<face_t<SMesh> > troi = grid_cells(target, 30, [](int, int) { return true; });
};

template <typename F>
PMM::Error_code error_of(F f, std::size_t* index = nullptr, std::string* what = nullptr)
{
  try {
    f();
  } catch(const PMM::Invalid_input& e) {
    if(index) *index = e.index();
    if(what) *what = e.what();
    return e.code();
  }
  BOOST_ERROR("no Invalid_input thrown");
  return PMM::Error_code::IO_ERROR;
}

} // namespace

BOOST_AUTO_TEST_CASE(class_relocates_cheaply)
{
  Error_setup s;
  PMM::Correspondence<SMesh, SMesh> c(s.source, s.roi, s.feature, s.target, s.troi);
  const auto r1 = c.locate(PMM::Chart_alignment::identity());
  const auto r2 = c.locate(PMM::Chart_alignment::chart_similarity(0.05, 0.02, -15, 0.9));
  BOOST_TEST(r1.vertices.size() == r2.vertices.size());
  // the second alignment composed with the first: chart points differ by the similarity
  const double pi = std::acos(-1.), co = 0.9 * std::cos(-15 * pi / 180), si = 0.9 * std::sin(-15 * pi / 180);
  double err = 0;
  for(std::size_t i = 0; i < r1.vertices.size(); ++i) {
    const auto& p = r1.vertices[i].chart_point; // identity: the source chart point itself
    BOOST_TEST(r1.vertices[i].source_vertex == r2.vertices[i].source_vertex);
    const auto& x = s.source.point(r1.vertices[i].source_vertex);
    (void)x;
    const double ex = co * p.x() - si * p.y() + 0.05, ey = si * p.x() + co * p.y() + 0.02;
    err = (std::max)(err, std::hypot(ex - r2.vertices[i].chart_point.x(), ey - r2.vertices[i].chart_point.y()));
    BOOST_TEST(r1.source_chart.at(r1.vertices[i].source_vertex) == p);
  }
  BOOST_TEST(err < 1e-12);
  // an alignment that fails leaves the object usable
  BOOST_TEST(error_of([&] { c.locate(PMM::Chart_alignment::chart_similarity(5, 0, 0, 1)); }) ==
             PMM::Error_code::OUTSIDE_TARGET_REGION);
  const auto r3 = c.locate(PMM::Chart_alignment::identity());
  for(std::size_t i = 0; i < r1.vertices.size(); ++i) BOOST_TEST(r3.vertices[i].point == r1.vertices[i].point);
  BOOST_TEST(error_of([&] { c.locate(PMM::Chart_alignment::chart_similarity(0, 0, 0, 0)); }) == PMM::Error_code::INVALID_PARAMETER);
  BOOST_TEST(error_of([&] { c.locate(PMM::Chart_alignment::chart_similarity(std::nan(""), 0, 0, 1)); }) ==
             PMM::Error_code::INVALID_PARAMETER);
  // out of the ranges: a scale that overflows the chart (it used to crash in GMP), that makes it
  // degenerate, an angle or a translation beyond the bounds
  for(const auto& al : {PMM::Chart_alignment::chart_similarity(0, 0, 0, 1e308), PMM::Chart_alignment::chart_similarity(0, 0, 0, 1e-300),
                        PMM::Chart_alignment::chart_similarity(0, 0, 0, 2e6), PMM::Chart_alignment::chart_similarity(0, 0, 1e308, 1),
                        PMM::Chart_alignment::chart_similarity(0, 0, 361, 1), PMM::Chart_alignment::chart_similarity(1e51, 0, 0, 1)})
    BOOST_TEST(error_of([&] { c.locate(al); }) == PMM::Error_code::INVALID_PARAMETER);
  // within the ranges but far outside the target: reported as such, without a crash
  BOOST_TEST(error_of([&] { c.locate(PMM::Chart_alignment::chart_similarity(1e50, -1e50, 360, 1e6)); }) ==
             PMM::Error_code::OUTSIDE_TARGET_REGION);
}

BOOST_AUTO_TEST_CASE(outside_target_region)
{
  Error_setup s;
  const auto src_before = all_points(s.source);
  const auto tgt_before = all_points(s.target);
  // a large shift along +e1 = +y pushes the band out of Ω1
  for(const auto& al : {PMM::Chart_alignment::chart_similarity(0.5, 0, 0, 1), PMM::Chart_alignment::chart_similarity(0, 0, 0, 3.),
                        PMM::Chart_alignment::chart_similarity(0, -0.45, 45, 1)}) {
    std::map<vertex_t<SMesh>, Point> cmap;
    std::size_t index = 0;
    std::string what;
    BOOST_TEST(error_of([&] {
                 PMM::compute_correspondence(s.source, s.roi, s.feature, s.target, s.troi,
                                             boost::make_assoc_property_map(cmap),
                                             PMM::parameters::parameterization_alignment(al));
               }, &index, &what) == PMM::Error_code::OUTSIDE_TARGET_REGION);
    BOOST_TEST(cmap.empty());
    BOOST_TEST(what.find("enlarge the target region or change the alignment") != std::string::npos);
    // the index is a band vertex, and it really maps outside Ω1 (closed form for coplanar meshes)
    BOOST_REQUIRE(index < num_vertices(s.source));
    const auto band = band_vertices(s.source, s.roi, s.feature);
    const vertex_t<SMesh> v(static_cast<SMesh::size_type>(index));
    BOOST_TEST(band.count(v) == 1);
    // under the identity the same vertex maps inside: locate it and apply the alignment by hand
    PMM::Correspondence<SMesh, SMesh> c(s.source, s.roi, s.feature, s.target, s.troi);
    const auto r = c.locate(PMM::Chart_alignment::identity());
    for(const auto& e : r.vertices)
      if(e.source_vertex == v) {
        // target chart = (y, -x) - P(c1) for n = +z: the target point of the aligned chart point
        const double pi = std::acos(-1.), co = al.scale * std::cos(al.angle_degrees * pi / 180),
                     si = al.scale * std::sin(al.angle_degrees * pi / 180);
        const auto& p = e.chart_point;
        const double u = co * p.x() - si * p.y() + al.tx, w = si * p.x() + co * p.y() + al.ty;
        // chart (u, w) = (y - c1y, -(x - c1x)) with c1 = (0.75, 0.75) (Ω1 is the whole square)
        const double x = 0.75 - w, y = 0.75 + u;
        BOOST_TEST(!(x >= 0 && x <= 1.5 && y >= 0 && y <= 1.5));
      }
  }
  BOOST_TEST((all_points(s.source) == src_before));
  BOOST_TEST((all_points(s.target) == tgt_before));
}

BOOST_AUTO_TEST_CASE(target_region_not_a_disk)
{
  Error_setup s;
  const auto tgt_before = all_points(s.target);
  std::map<vertex_t<SMesh>, Point> cmap;
  auto run = [&](const std::vector<face_t<SMesh> >& troi) {
    return error_of([&] {
      PMM::compute_correspondence(s.source, s.roi, s.feature, s.target, troi, boost::make_assoc_property_map(cmap));
    });
  };
  // an annulus
  BOOST_TEST(run(grid_cells(s.target, 30, [](int i, int j) { return !(std::abs(i - 15) <= 3 && std::abs(j - 15) <= 3); })) ==
             PMM::Error_code::REGION_NOT_A_DISK);
  // two components
  BOOST_TEST(run(grid_cells(s.target, 30, [](int i, int) { return i < 10 || i > 20; })) == PMM::Error_code::REGION_NOT_A_DISK);
  // empty, repeated face
  BOOST_TEST(run({}) == PMM::Error_code::EMPTY_REGION);
  auto dup = s.troi;
  dup.push_back(dup.front());
  BOOST_TEST(run(dup) == PMM::Error_code::INVALID_FACE);
  BOOST_TEST(cmap.empty());
  BOOST_TEST((all_points(s.target) == tgt_before));
}

BOOST_AUTO_TEST_CASE(degenerate_and_bad_band)
{
  Error_setup s;
  std::map<vertex_t<SMesh>, Point> cmap;
  // a target of zero area (all vertices at one point)
  const SMesh flat0 = pmm_test::make_flat_grid<SMesh>(5, 5, 0., 0.);
  const auto troi0 = grid_cells(flat0, 5, [](int, int) { return true; });
  BOOST_TEST(error_of([&] {
               PMM::compute_correspondence(s.source, s.roi, s.feature, flat0, troi0, boost::make_assoc_property_map(cmap));
             }) == PMM::Error_code::DEGENERATE_INPUT);
  // a band that is not an annulus: the feature reaches the border of Ω0 (any region error)
  const auto feature_wide =
    grid_cells(s.source, 20, [](int i, int j) { return std::abs(i - 10) <= 6 && std::abs(j - 10) <= 2; });
  const PMM::Error_code code = error_of([&] {
    PMM::compute_correspondence(s.source, s.roi, feature_wide, s.target, s.troi, boost::make_assoc_property_map(cmap));
  });
  BOOST_TEST((code == PMM::Error_code::BAND_NOT_ANNULUS || code == PMM::Error_code::FEATURE_TOUCHES_ROI_BORDER));
  BOOST_TEST(cmap.empty());
}

BOOST_AUTO_TEST_CASE(nearly_closed_target_is_one_to_one)
{
  // Ω1 = a sphere minus its south polar fan: a strongly distorted LSCM chart (the default pins
  // may give folds; other pins are then tried); stretched 4x along z, no pin choice gives a
  // one-to-one LSCM chart and mean value coordinates are taken. Whatever the attempts, the chart
  // that is used must be one-to-one on Ω1: checked here on the returned target chart, face by
  // face.
  const SMesh source = pmm_test::make_uv_sphere<SMesh>(1., 24, 32);
  const auto roi = faces_where(source, [](const Point& c) { return c.z() > 0.6; });
  const auto feature = faces_where(source, [](const Point& c) { return c.z() > 0.9; });
  std::size_t max_attempts = 0;
  for(const auto& zs : {std::make_pair(-0.5, 1.), std::make_pair(-0.95, 1.), std::make_pair(-0.5, 4.)}) {
    const double zmin = zs.first;
    const int res = zs.second > 1. ? 16 : 20;
    SMesh target = pmm_test::make_uv_sphere<SMesh>(1., res, res);
    const auto troi = faces_where(target, [zmin](const Point& c) { return c.z() > zmin; });
    for(auto v : vertices(target)) {
      const Point p = target.point(v);
      target.point(v) = Point(p.x(), p.y(), zs.second * p.z());
    }
    PMM::Correspondence<SMesh, SMesh> c(source, roi, feature, target, troi, 1u);
    const auto r = c.locate(PMM::Chart_alignment::identity());
    std::size_t flipped = 0;
    for(auto f : troi) {
      auto h = halfedge(f, target);
      const double a = CGAL::area(r.target_chart.at(source_of(h, target)), r.target_chart.at(target_of(h, target)),
                                  r.target_chart.at(target_of(next(h, target), target)));
      if(!(a > 0)) ++flipped;
    }
    BOOST_TEST_MESSAGE("sphere minus z < " << zmin << ", stretched " << zs.second << ": " << troi.size()
                       << " faces, LSCM attempts " << c.target_chart().lscm_attempts << " (" << c.target_chart().method << "), flipped "
                       << flipped);
    BOOST_TEST(flipped == 0u);
    BOOST_TEST(r.vertices.size() == band_vertices(source, roi, feature).size());
    max_attempts = (std::max)(max_attempts, c.target_chart().lscm_attempts);
    // the pin choices solved three at a time: the same attempts, the same chart, bit for bit
    PMM::Correspondence<SMesh, SMesh> c3(source, roi, feature, target, troi, 3u);
    BOOST_TEST(c3.target_chart().lscm_attempts == c.target_chart().lscm_attempts);
    BOOST_TEST(c3.target_chart().method == c.target_chart().method);
    const auto r3 = c3.locate(PMM::Chart_alignment::identity());
    std::size_t differ = 0;
    for(const auto& p : r.target_chart) differ += !(r3.target_chart.at(p.first) == p.second);
    BOOST_TEST(differ == 0u);
  }
  BOOST_TEST(max_attempts > 1u); // the parallel attempts were exercised
}

// The automatic scale makes Ω0 fill Ω1: the chart scale is the largest at which ∂Ω0's image
// lies in faces of Ω1 `fill_margin()` rings from ∂Ω1 (2% more reaches a face closer), or the area
// ratio; on a target 0.3 times as large and on a larger one. The rings are counted here by a
// breadth-first search on the target. Every band vertex lands inside Ω1.
BOOST_AUTO_TEST_CASE(automatic_scale_fills_the_target_region)
{
  Error_setup s;
  SMesh small = s.target;
  for(auto v : vertices(small)) small.point(v) = Point(0.3 * small.point(v).x(), 0.3 * small.point(v).y(), 0.);
  const auto band = band_vertices(s.source, s.roi, s.feature);
  // ∂Ω0: the band vertices on a border edge of Ω0
  std::set<vertex_t<SMesh> > outer;
  {
    const std::set<face_t<SMesh> > roi(s.roi.begin(), s.roi.end());
    for(auto h : halfedges(s.source))
      if(!is_border(h, s.source) && roi.count(face(h, s.source)) &&
         (is_border(opposite(h, s.source), s.source) || !roi.count(face(opposite(h, s.source), s.source))))
        outer.insert(target(h, s.source));
  }
  // the ring depth of every target vertex from the border (Ω1 is the whole grid)
  std::map<vertex_t<SMesh>, int> depth;
  {
    std::vector<vertex_t<SMesh> > queue;
    for(auto h : halfedges(s.target))
      if(is_border(h, s.target) && depth.emplace(target(h, s.target), 0).second) queue.push_back(target(h, s.target));
    for(std::size_t i = 0; i < queue.size(); ++i)
      for(auto w : vertices_around_target(halfedge(queue[i], s.target), s.target))
        if(depth.emplace(w, depth[queue[i]] + 1).second) queue.push_back(w);
  }
  for(const SMesh* tm : {&s.target, &small}) {
    PMM::Correspondence<SMesh, SMesh> c(s.source, s.roi, s.feature, *tm, s.troi);
    // the smallest ring depth of a vertex of a face where a vertex of ∂Ω0 lands
    auto clearance = [&](const PMM::Correspondence<SMesh, SMesh>::Result& r) {
      int d = std::numeric_limits<int>::max();
      for(const auto& e : r.vertices)
        if(outer.count(e.source_vertex))
          for(auto w : vertices_around_face(halfedge(e.target_face, *tm), *tm)) d = (std::min)(d, depth.at(w));
      return d;
    };
    const auto r = c.locate(PMM::Chart_alignment::automatic());
    const auto& al = r.alignment;
    BOOST_TEST_MESSAGE("automatic: angle " << al.angle_degrees << ", chart scale " << al.chart_scale
                       << ", 3D scale " << al.scale << ", " << r.alignment_trials.size() << " angles tried, margin "
                       << c.fill_margin() << ", clearance " << clearance(r));
    BOOST_TEST(al.is_automatic());
    BOOST_TEST(r.vertices.size() == band.size());
    BOOST_TEST(r.alignment_trials.size() >= 12u);
    const double area_ratio = std::sqrt(c.target_chart().area_3 / c.source_chart().area_3);
    BOOST_TEST(al.chart_scale <= area_ratio * (1. + 1e-12));
    // both charts are flat and in 3D units: the 3D scale is the chart scale
    BOOST_TEST(std::abs(al.scale - al.chart_scale) < 1e-9 * al.chart_scale);
    BOOST_TEST((c.fill_margin() == PMM::Correspondence<SMesh, SMesh>::fill_margin_rings));
    BOOST_TEST(clearance(r) >= c.fill_margin());
    if(al.chart_scale < area_ratio * (1. - 1e-9)) {
      const auto larger = c.locate(PMM::Chart_alignment::chart_similarity(0, 0, al.angle_degrees, 1.02 * al.chart_scale));
      BOOST_TEST(clearance(larger) < c.fill_margin());
    }
    const double big = tm == &small ? 0.3 : 1.;
    for(const auto& e : r.vertices) { // inside the square [0, 1.5 big]^2
      BOOST_TEST(e.point.x() >= -1e-12);
      BOOST_TEST(e.point.x() <= 1.5 * big + 1e-12);
      BOOST_TEST(e.point.y() >= -1e-12);
      BOOST_TEST(e.point.y() <= 1.5 * big + 1e-12);
    }
  }
}

// A 3D scale (`fixed()`, `keep_size()`) is the band's length ratio, computed here from the band's
// edges, on a curved target whose chart is not in 3D units near its centre (a sphere's cap): the
// chart scale differs from it, the 3D scale does not. Too large a scale is refused with the
// factor by which Ω1 falls short.
BOOST_AUTO_TEST_CASE(a_given_scale_is_in_3d_units)
{
  Error_setup s;
  const SMesh sphere = pmm_test::read_cgal_mesh<SMesh>("sphere.off");
  std::vector<face_t<SMesh> > cap;
  for(auto f : faces(sphere)) {
    double z = 0.;
    for(auto v : vertices_around_face(halfedge(f, sphere), sphere)) z += sphere.point(v).z() / 3.;
    if(z > 0.2) cap.push_back(f);
  }
  PMM::Correspondence<SMesh, SMesh> c(s.source, s.roi, s.feature, sphere, cap);
  for(double scale : {0.5, 0.8, 1.}) {
    const auto r = c.locate(PMM::Chart_alignment::fixed(0, 0, 20, scale));
    std::map<vertex_t<SMesh>, Point> q;
    for(const auto& e : r.vertices) q.emplace(e.source_vertex, e.point);
    double image = 0., band = 0.;
    const std::set<face_t<SMesh> > feature(s.feature.begin(), s.feature.end());
    for(auto e : edges(s.source)) {
      const auto h = halfedge(e, s.source);
      const auto a = source(h, s.source), b = target(h, s.source);
      bool in_band = false;
      for(auto g : {h, opposite(h, s.source)})
        if(!is_border(g, s.source) && std::count(s.roi.begin(), s.roi.end(), face(g, s.source)) &&
           !feature.count(face(g, s.source)))
          in_band = true;
      if(!in_band) continue;
      image += std::sqrt(CGAL::squared_distance(q.at(a), q.at(b)));
      band += std::sqrt(CGAL::squared_distance(s.source.point(a), s.source.point(b)));
    }
    BOOST_TEST_MESSAGE("3D scale " << scale << ": chart scale " << r.alignment.chart_scale << ", length ratio "
                       << image / band);
    BOOST_TEST(std::abs(image / band - scale) < 1e-5 * scale);
    BOOST_TEST(std::abs(r.alignment.scale - scale) < 1e-5 * scale);
    BOOST_TEST(std::abs(r.alignment.chart_scale - scale) > 0.01 * scale); // the chart is not in 3D units
    BOOST_TEST(r.alignment.angle_degrees == 20.);
  }
  std::string what;
  BOOST_TEST(error_of([&] { c.locate(PMM::Chart_alignment::fixed(0, 0, 20, 10.)); }, nullptr, &what) ==
             PMM::Error_code::OUTSIDE_TARGET_REGION);
  BOOST_TEST_MESSAGE(what);
  BOOST_TEST(what.find("would need a radius about") != std::string::npos);
  const double factor = std::stod(what.substr(what.find("about") + 6));
  const double fits = c.locate(PMM::Chart_alignment::automatic()).alignment.scale; // the largest, at its angle
  BOOST_TEST(factor > 1.);
  BOOST_TEST(factor < 10. / fits * 1.3); // about the ratio of the scales
}

// The automatic rotation finds the rotation of a rotated copy: a height field with an elongated
// ridge on one side of the feature (a single best angle), rotated by 37 degrees about the vertical
// and moved; the target is the unmoved mesh with a larger region. At the source's own size
// (`keep_size()`), every band vertex must land back on itself, up to the sweep's resolution. A
// brute-force sweep of every degree, done here with the chart similarity and
// `compute_optimal_boundary()`, finds its smallest energy within a degree and a half of it.
BOOST_AUTO_TEST_CASE(the_rotation_of_a_rotated_copy_is_recovered)
{
  auto ridge = [](double x, double y) {
    return 0.08 * std::exp(-((x - 0.62) * (x - 0.62) / 0.002 + (y - 0.5) * (y - 0.5) / 0.02));
  };
  const SMesh target = pmm_test::make_grid<SMesh>(30, 30, 1., 1., ridge, 0.2, 3);
  SMesh source = target;
  const double pi = std::acos(-1.), a = 37. * pi / 180.;
  for(auto v : vertices(source)) {
    const Point p = target.point(v);
    source.point(v) = Point(std::cos(a) * p.x() - std::sin(a) * p.y() + 3., std::sin(a) * p.x() + std::cos(a) * p.y() - 1.,
                            p.z() + 0.5);
  }
  const auto roi = grid_cells(source, 30, [](int i, int j) { return std::hypot(i - 14.5, j - 14.5) <= 8; });
  const auto feature = grid_cells(source, 30, [](int i, int j) { return std::hypot(i - 14.5, j - 14.5) <= 2.5; });
  const auto troi = grid_cells(target, 30, [](int i, int j) { return std::hypot(i - 14.5, j - 14.5) <= 13.5; });
  PMM::Correspondence<SMesh, SMesh> c(source, roi, feature, target, troi);
  const auto r = c.locate(PMM::Chart_alignment::keep_size());
  // the angle between the charts: 2D Procrustes of each band vertex's source chart point onto
  // the target chart point of the same vertex of the unmoved copy
  std::array<double, 2> xm = {{0., 0.}}, ym = {{0., 0.}};
  for(const auto& e : r.vertices)
    for(int k = 0; k < 2; ++k) {
      xm[k] += r.source_chart.at(e.source_vertex)[k] / r.vertices.size();
      ym[k] += r.target_chart.at(e.source_vertex)[k] / r.vertices.size();
    }
  double dot = 0., cross = 0.;
  for(const auto& e : r.vertices) {
    const auto &x = r.source_chart.at(e.source_vertex), &y = r.target_chart.at(e.source_vertex);
    dot += (x[0] - xm[0]) * (y[0] - ym[0]) + (x[1] - xm[1]) * (y[1] - ym[1]);
    cross += (x[0] - xm[0]) * (y[1] - ym[1]) - (x[1] - xm[1]) * (y[0] - ym[0]);
  }
  const double expected = std::atan2(cross, dot) * 180. / pi;
  double err = 0.;
  for(const auto& e : r.vertices) err = (std::max)(err, std::sqrt(CGAL::squared_distance(e.point, target.point(e.source_vertex))));
  BOOST_TEST_MESSAGE("angle " << r.alignment.angle_degrees << " (the charts' " << expected << "), scale "
                     << r.alignment.scale << ": largest distance of a band vertex from itself " << err);
  BOOST_TEST(std::abs(std::remainder(r.alignment.angle_degrees - expected, 360.)) <= 1.);
  BOOST_TEST(std::abs(r.alignment.scale - 1.) < 1e-5);
  BOOST_TEST(err < 0.02); // the band's radius is 0.27; the two charts are of different regions

  // brute force: the same score (the optimal boundary's energy over its scale) at every degree
  double best = std::numeric_limits<double>::infinity(), best_angle = 0.;
  for(int d = -180; d < 180; ++d) {
    PMM::Chart_alignment al = PMM::Chart_alignment::chart_similarity(0, 0, d, r.alignment.chart_scale);
    std::map<vertex_t<SMesh>, Point> q;
    try {
      for(const auto& e : c.locate(al).vertices) q.emplace(e.source_vertex, e.point);
    } catch(const PMM::Invalid_input&) { continue; }
    const auto b = PMM::compute_optimal_boundary(source, roi, feature, boost::make_assoc_property_map(q));
    if(b.energy / b.transform.scale() < best) { best = b.energy / b.transform.scale(); best_angle = d; }
  }
  double chosen = std::numeric_limits<double>::infinity();
  for(const auto& t : r.alignment_trials)
    if(t.angle_degrees == r.alignment.angle_degrees) chosen = t.energy;
  BOOST_TEST_MESSAGE("brute force: smallest energy " << best << " at " << best_angle << " degrees; the search's "
                     << chosen);
  BOOST_TEST(std::abs(std::remainder(best_angle - r.alignment.angle_degrees, 360.)) <= 1.5);
  BOOST_TEST(chosen <= 1.5 * best + 1e-12); // within a degree of the same minimum
}

// ---------------------------------------------------------------------------------------------
// The charts' LSCM (internal/lscm.h) against CGAL's LSCM_parameterizer_3

namespace {

namespace SMP = CGAL::Surface_mesh_parameterization;
using Uv_map = SMesh::Property_map<vertex_t<SMesh>, K::Point_2>;
using Pin_map = SMesh::Property_map<vertex_t<SMesh>, bool>;

/// a border halfedge of `m` (null if none)
pmm_test::halfedge_t<SMesh> border_halfedge(const SMesh& m)
{
  for(auto h : halfedges(m))
    if(is_border(h, m)) return h;
  return boost::graph_traits<SMesh>::null_halfedge();
}

/// the breadth-first ring region of `rings` rings around the first vertex (in steps of 997) of `m`
/// where it is a disk, copied into a Surface_mesh of its own as the charts are
SMesh ring_disk_copy(const SMesh& m, int rings)
{
  for(std::size_t i = 0; i < num_vertices(m); i += 997) {
    const std::vector<face_t<SMesh> > fs = ring_faces(m, nth_vertex(m, i), rings);
    if(!is_disk(m, fs)) continue;
    SMesh out;
    CGAL::copy_face_graph(CGAL::Face_filtered_graph<SMesh>(m, fs), out);
    return out;
  }
  return SMesh();
}

/// ours against CGAL's LSCM on `chart`, pinned at CGAL's default pins (through
/// `lscm_parameterize()`), then at two other border vertices and at one of the default pins and
/// another border vertex, each through an `LSCM_system` solved again for the new pins and through
/// the factorisation of the first pins (`solve_with()`), as `Chart::parameterize()` does: the
/// largest |uv difference| over the extent of CGAL's chart
double lscm_difference_to_cgal(SMesh& chart)
{
  using Two_pins = SMP::Two_vertices_parameterizer_3<SMesh>;
  using Cgal_lscm = SMP::LSCM_parameterizer_3<SMesh, Two_pins>;
  const auto bh = border_halfedge(chart);
  BOOST_REQUIRE(bh != boost::graph_traits<SMesh>::null_halfedge());
  std::vector<vertex_t<SMesh> > border;
  for(auto h : halfedges_around_face(bh, chart)) border.push_back(target(h, chart));
  auto vimap = get(CGAL::vertex_index, chart);
  Uv_map uv_cgal = chart.add_property_map<vertex_t<SMesh>, K::Point_2>("v:test_uv_cgal").first;
  Uv_map uv_ours = chart.add_property_map<vertex_t<SMesh>, K::Point_2>("v:test_uv_ours").first;
  Uv_map uv_shared = chart.add_property_map<vertex_t<SMesh>, K::Point_2>("v:test_uv_shared").first;
  Pin_map pin_cgal = chart.add_property_map<vertex_t<SMesh>, bool>("v:test_pin_cgal").first;
  Pin_map pin_ours = chart.add_property_map<vertex_t<SMesh>, bool>("v:test_pin_ours").first;
  using System = PMM::internal::LSCM_system<SMesh, decltype(vimap)>;
  const System system(chart, bh, vimap);
  BOOST_REQUIRE(system.status() == SMP::OK);
  BOOST_TEST(system.number_of_vertices() == num_vertices(chart));
  typename System::Pinned_factorization first; // of CGAL's default pins
  std::vector<vertex_t<SMesh> > default_pins;
  double worst = 0.;
  for(int k = 0; k < 3; ++k) {
    for(auto v : vertices(chart)) {
      put(uv_cgal, v, K::Point_2(0, 0)); put(uv_ours, v, K::Point_2(0, 0)); put(uv_shared, v, K::Point_2(0, 0));
      put(pin_cgal, v, false); put(pin_ours, v, false);
    }
    const vertex_t<SMesh> other = border[border.size() / 2] != (k == 2 ? default_pins[0] : border[0])
                                    ? border[border.size() / 2] : border[border.size() / 3];
    const Two_pins pins = k == 0 ? Two_pins() : Two_pins(k == 1 ? border[0] : default_pins[0], other);
    BOOST_REQUIRE(Cgal_lscm(pins).parameterize(chart, bh, uv_cgal, vimap, pin_cgal) == SMP::OK);
    if(k == 0) {
      BOOST_REQUIRE(PMM::internal::lscm_parameterize(chart, bh, uv_ours, vimap, pin_ours) == SMP::OK);
      for(auto v : vertices(chart))
        if(get(pin_ours, v)) default_pins.push_back(v);
      BOOST_REQUIRE(default_pins.size() == 2u);
      BOOST_REQUIRE(system.solve(uv_ours, pin_ours, &first) == SMP::OK); // the same solve, kept
      BOOST_REQUIRE(first.ok());
    } else {
      Two_pins p = pins;
      BOOST_REQUIRE(p.parameterize(chart, bh, uv_ours, vimap, pin_ours) == SMP::OK);
      for(auto v : vertices(chart)) put(uv_shared, v, get(uv_ours, v));
      BOOST_REQUIRE(system.solve(uv_ours, pin_ours) == SMP::OK);
      BOOST_REQUIRE(system.solve_with(first, uv_shared, pin_ours) == SMP::OK);
    }
    double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    double hi[2] = {-lo[0], -lo[1]}, diff = 0.;
    for(auto v : vertices(chart)) {
      const K::Point_2 a = get(uv_cgal, v), b = get(uv_ours, v);
      BOOST_TEST(get(pin_cgal, v) == get(pin_ours, v));
      for(int c = 0; c < 2; ++c) { lo[c] = (std::min)(lo[c], a[c]); hi[c] = (std::max)(hi[c], a[c]); }
      diff = (std::max)(diff, (std::max)(std::abs(a.x() - b.x()), std::abs(a.y() - b.y())));
      if(k > 0) {
        const K::Point_2 c = get(uv_shared, v);
        diff = (std::max)(diff, (std::max)(std::abs(a.x() - c.x()), std::abs(a.y() - c.y())));
      }
    }
    const double extent = (std::max)(hi[0] - lo[0], hi[1] - lo[1]);
    BOOST_REQUIRE(extent > 0.);
    worst = (std::max)(worst, diff / extent);
  }
  return worst;
}

void check_lscm_against_cgal(const std::string& name, int rings)
{
  const SMesh m = pmm_test::read_cgal_mesh<SMesh>(name);
  SMesh chart = ring_disk_copy(m, rings);
  BOOST_REQUIRE(num_faces(chart) > 0);
  const double d = lscm_difference_to_cgal(chart);
  BOOST_TEST_MESSAGE(name << " region of " << num_vertices(chart)
                     << " vertices: our LSCM differs from CGAL's by "
                     << d << " of the chart's extent at most");
  BOOST_TEST(d < 1e-8);
}

} // namespace

BOOST_AUTO_TEST_CASE(lscm_equals_cgal_small_region) { check_lscm_against_cgal("bear.off", 40); }
BOOST_AUTO_TEST_CASE(lscm_equals_cgal_medium_region)
{
  check_lscm_against_cgal("refined_elephant.off", 60);
}

BOOST_AUTO_TEST_CASE(lscm_equals_cgal_on_a_plane)
{
  // a flat chart, where LSCM has more null directions (any similarity) than on a curved one
  SMesh chart = pmm_test::make_flat_grid<SMesh>(30, 20, 3., 2., 0.3, 7);
  BOOST_TEST(lscm_difference_to_cgal(chart) < 1e-8);
}

BOOST_AUTO_TEST_CASE(lscm_error_status)
{
  // a system that cannot be factored or gives no finite solution is reported, and nothing written
  auto check = [](SMesh& m, SMP::Error_code expected) {
    const auto bh = border_halfedge(m);
    auto vimap = get(CGAL::vertex_index, m);
    Uv_map uv = m.add_property_map<vertex_t<SMesh>, K::Point_2>("v:test_uv", K::Point_2(7, 7)).first;
    Pin_map pin = m.add_property_map<vertex_t<SMesh>, bool>("v:test_pin", false).first;
    const auto p = target(bh, m), q = source(bh, m);
    put(pin, p, true); put(uv, p, K::Point_2(0, 0));
    put(pin, q, true); put(uv, q, K::Point_2(1, 0));
    const PMM::internal::LSCM_system<SMesh, decltype(vimap)> system(m, bh, vimap);
    BOOST_TEST(system.status() == SMP::OK);
    BOOST_TEST(system.solve(uv, pin) == expected);
    std::size_t written = 0;
    for(auto v : vertices(m)) written += get(uv, v) != K::Point_2(7, 7) && v != p && v != q;
    BOOST_TEST(written == (expected == SMP::OK ? num_vertices(m) - 2 : 0u));
    // without a factorisation of a first pin choice, solve_with() solves nothing
    std::map<vertex_t<SMesh>, K::Point_2> before;
    for(auto v : vertices(m)) before[v] = get(uv, v);
    typename PMM::internal::LSCM_system<SMesh, decltype(vimap)>::Pinned_factorization unfactored;
    BOOST_TEST(!unfactored.ok());
    BOOST_TEST(system.solve_with(unfactored, uv, pin) == SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM);
    for(auto v : vertices(m)) BOOST_TEST(get(uv, v) == before[v]);
    // inside a halfedge that has no face: an empty component
    const PMM::internal::LSCM_system<SMesh, decltype(vimap)> none(m, opposite(bh, m), vimap);
    BOOST_TEST(none.status() == SMP::ERROR_EMPTY_MESH);
    BOOST_TEST(none.solve(uv, pin) == SMP::ERROR_EMPTY_MESH);
  };
  // all vertices at one point: every row is zero, so is the normal matrix
  SMesh point = pmm_test::make_flat_grid<SMesh>(5, 5, 0., 0.);
  check(point, SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM);
  // a non-finite vertex
  SMesh nan = pmm_test::make_flat_grid<SMesh>(5, 5, 1., 1.);
  nan.point(nth_vertex(nan, 14)) = Point(std::numeric_limits<double>::quiet_NaN(), 0.5, 0.);
  check(nan, SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM);
  // and a well-posed one still solves
  SMesh flat = pmm_test::make_flat_grid<SMesh>(5, 5, 1., 1.);
  check(flat, SMP::OK);
}
