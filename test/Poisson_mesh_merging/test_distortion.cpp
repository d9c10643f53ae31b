// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of measure_distortion(), measure_face_distortions() and write_distortion_ply():
// closed-form maps (identity, a planar affine stretch, similarities), comparison with an
// independent SVD on a non-linear deformation, degenerate faces, the PLY heat map, error paths.

#define BOOST_TEST_MODULE test_distortion
#include <boost/test/unit_test.hpp>

#include <CGAL/Poisson_mesh_merging/distortion.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/Surface_mesh/IO/PLY.h>

#include <boost/property_map/function_property_map.hpp>
#include <boost/property_map/property_map.hpp>

#include "pmm_test_meshes.h"

#include <Eigen/Dense>

#include <cmath>
#include <fstream>
#include <map>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using SM = CGAL::Surface_mesh<Point>;
using Poly = CGAL::Polyhedron_3<K>;

namespace {

using pmm_test::vertex_t;
using pmm_test::face_t;
using pmm_test::all_faces;

template <typename Mesh, typename V>
Point pt(const Mesh& m, V v) { return get(CGAL::vertex_point, m, v); }

/// deformed positions: f applied to every vertex
template <typename Mesh, typename F>
std::map<vertex_t<Mesh>, Point> deform_all(const Mesh& m, F f)
{
  std::map<vertex_t<Mesh>, Point> out;
  for(auto v : vertices(m)) out[v] = f(pt(m, v));
  return out;
}

template <typename Mesh>
struct Measured
{
  PMM::Distortion_statistics stats;
  std::map<face_t<Mesh>, PMM::Face_distortion> faces;
};

template <typename Mesh>
Measured<Mesh> measure(const Mesh& m, const std::vector<face_t<Mesh> >& fs,
                       std::map<vertex_t<Mesh>, Point>& def, double scale)
{
  Measured<Mesh> r;
  r.stats = PMM::measure_face_distortions(m, fs, boost::make_assoc_property_map(def), scale,
                                          boost::make_assoc_property_map(r.faces));
  return r;
}

double bump(double x, double y) { return 0.2 * std::sin(3 * x) * std::cos(2 * y) + 0.1 * x * y; }

// ----------------------------------------------------------------------------------------------

template <typename Mesh>
void identity_has_no_distortion()
{
  Mesh m = pmm_test::make_grid<Mesh>(12, 10, 1., 1., bump, 0.3);
  auto fs = all_faces(m);
  auto def = deform_all(m, [](const Point& p) { return p; });
  auto r = measure(m, fs, def, 1.);
  BOOST_TEST(r.stats.number_of_faces == fs.size());
  BOOST_TEST(r.stats.number_of_degenerate_faces == 0u);
  BOOST_TEST(r.faces.size() == fs.size());
  for(const auto& f : r.faces) {
    BOOST_TEST(std::abs(f.second.sigma1 - 1.) < 1e-12);
    BOOST_TEST(std::abs(f.second.sigma2 - 1.) < 1e-12);
    BOOST_TEST(f.second.similarity_deviation < 1e-24);
  }
  BOOST_TEST(std::abs(r.stats.mean_conformal - 1.) < 1e-12);
  BOOST_TEST(std::abs(r.stats.max_conformal - 1.) < 1e-12);
  BOOST_TEST(std::abs(r.stats.mean_area - 1.) < 1e-12);
  BOOST_TEST(std::abs(r.stats.min_area - 1.) < 1e-12);
  BOOST_TEST(std::abs(r.stats.max_area - 1.) < 1e-12);
  BOOST_TEST(r.stats.max_similarity_deviation < 1e-24);
  // the statistics-only overload agrees
  auto st = PMM::measure_distortion(m, fs, boost::make_assoc_property_map(def));
  BOOST_TEST(st.mean_conformal == r.stats.mean_conformal);
}

template <typename Mesh>
void planar_affine_stretch()
{
  Mesh m = pmm_test::make_flat_grid<Mesh>(10, 10, 2., 1., 0.35, 4);
  auto fs = all_faces(m);
  auto def = deform_all(m, [](const Point& p) { return Point(2 * p.x(), p.y(), p.z()); });
  auto r = measure(m, fs, def, 1.);
  for(const auto& f : r.faces) {
    BOOST_TEST(std::abs(f.second.conformal - 2.) < 1e-12);
    BOOST_TEST(std::abs(f.second.area - 2.) < 1e-12);
    BOOST_TEST(std::abs(f.second.sigma1 - 2.) < 1e-12);
    BOOST_TEST(std::abs(f.second.sigma2 - 1.) < 1e-12);
    BOOST_TEST(std::abs(f.second.similarity_deviation - 1.) < 1e-12);
  }
  BOOST_TEST(std::abs(r.stats.mean_conformal - 2.) < 1e-12);
  BOOST_TEST(std::abs(r.stats.max_area - 2.) < 1e-12);
  BOOST_TEST(std::abs(r.stats.min_area - 2.) < 1e-12);
  // dividing by scale 2: sigma = (1, 0.5): conformal still 2, area 0.5, deviation 0.25
  auto r2 = measure(m, fs, def, 2.);
  BOOST_TEST(std::abs(r2.stats.mean_conformal - 2.) < 1e-12);
  BOOST_TEST(std::abs(r2.stats.mean_area - 0.5) < 1e-12);
  BOOST_TEST(std::abs(r2.stats.mean_similarity_deviation - 0.25) < 1e-12);
}

template <typename Mesh>
void similarity_divided_by_its_scale()
{
  Mesh m = pmm_test::make_grid<Mesh>(10, 10, 1., 1., bump, 0.3);
  auto fs = all_faces(m);
  const double s = 2.7;
  Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  auto def = deform_all(m, [&](const Point& p) {
    Eigen::Vector3d q = s * (R * Eigen::Vector3d(p.x(), p.y(), p.z())) + Eigen::Vector3d(3, 1, -2);
    return Point(q.x(), q.y(), q.z());
  });
  auto r = measure(m, fs, def, s);
  BOOST_TEST(std::abs(r.stats.max_conformal - 1.) < 1e-12);
  BOOST_TEST(std::abs(r.stats.max_area - 1.) < 1e-12);
  BOOST_TEST(std::abs(r.stats.min_area - 1.) < 1e-12);
  BOOST_TEST(r.stats.max_similarity_deviation < 1e-22);
  // not divided: area = s^2
  auto r1 = measure(m, fs, def, 1.);
  BOOST_TEST(std::abs(r1.stats.mean_area - s * s) < 1e-10);
}

// a non-linear deformation of a curved mesh: compare with Eigen's SVD of the 3x2 map from the
// original triangle (in an orthonormal basis of its plane) to the deformed one
template <typename Mesh>
void matches_independent_svd()
{
  Mesh m = pmm_test::make_grid<Mesh>(8, 8, 1., 1., bump, 0.3);
  auto fs = all_faces(m);
  auto def = deform_all(m, [](const Point& p) {
    return Point(p.x() + 0.3 * p.y() * p.y(), 1.5 * p.y() + 0.2 * std::sin(4 * p.x()), p.z() + 0.5 * p.x() * p.y());
  });
  auto r = measure(m, fs, def, 1.3);
  double area_sum = 0., weighted = 0., maxc = 0.;
  for(auto f : fs) {
    auto h = halfedge(f, m);
    vertex_t<Mesh> v[3] = {source(h, m), target(h, m), target(next(h, m), m)};
    auto E = [](const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); };
    Eigen::Vector3d a = E(pt(m, v[0])), b = E(pt(m, v[1])), c = E(pt(m, v[2]));
    Eigen::Vector3d A = E(def[v[0]]), B = E(def[v[1]]), C = E(def[v[2]]);
    // orthonormal basis of the original plane via QR
    Eigen::Matrix<double, 3, 2> P; P << b - a, c - a;
    Eigen::HouseholderQR<Eigen::Matrix<double, 3, 2> > qr(P);
    Eigen::Matrix<double, 3, 2> Qb = qr.householderQ() * Eigen::Matrix<double, 3, 2>::Identity();
    Eigen::Matrix2d P2 = Qb.transpose() * P;
    Eigen::Matrix<double, 3, 2> Q; Q << B - A, C - A;
    Eigen::Matrix<double, 3, 2> J = Q * P2.inverse();
    Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2> >(J).singularValues() / 1.3;
    const PMM::Face_distortion& fd = r.faces.at(f);
    BOOST_TEST(std::abs(fd.sigma1 - sv(0)) < 1e-10);
    BOOST_TEST(std::abs(fd.sigma2 - sv(1)) < 1e-10);
    const double area = 0.5 * (b - a).cross(c - a).norm();
    area_sum += area;
    weighted += area * sv(0) / sv(1);
    maxc = (std::max)(maxc, sv(0) / sv(1));
  }
  BOOST_TEST(std::abs(r.stats.mean_conformal - weighted / area_sum) < 1e-10);
  BOOST_TEST(std::abs(r.stats.max_conformal - maxc) < 1e-10);
  BOOST_TEST(r.stats.max_conformal > 1.05); // the deformation is not conformal
}

template <typename Mesh>
void degenerate_faces()
{
  // a strip: (0,0) (1,0) (2,0) collinear on the bottom row + a cap vertex: face 0 has zero area
  std::vector<Point> pts = {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0), Point(1, 1, 0), Point(3, 1, 0)};
  std::vector<std::array<int, 3> > tris = {{0, 1, 2}, {0, 2, 3}, {2, 4, 3}};
  Mesh m;
  pmm_test::build_mesh(pts, tris, m);
  auto fs = all_faces(m);
  auto def = deform_all(m, [](const Point& p) { return p; });
  auto r = measure(m, fs, def, 1.);
  BOOST_TEST(r.stats.number_of_degenerate_faces == 1u);
  BOOST_TEST(r.stats.number_of_faces == 2u);
  BOOST_TEST(std::isfinite(r.stats.mean_conformal));
  BOOST_TEST(std::abs(r.stats.max_conformal - 1.) < 1e-12);
  std::size_t marked = 0;
  for(const auto& f : r.faces) marked += f.second.degenerate ? 1 : 0;
  BOOST_TEST(marked == 1u);
  // a deformed triangle collapsed onto a segment: sigma2 = 0, conformal infinite, area 0
  auto collapse = deform_all(m, [](const Point& p) { return Point(p.x(), p.y() == 1 && p.x() == 1 ? 0. : p.y(), 0); });
  auto r2 = measure(m, fs, collapse, 1.);
  BOOST_TEST(std::isinf(r2.stats.max_conformal));
  BOOST_TEST(r2.stats.min_area == 0.);
}

template <typename Mesh>
void heat_map_ply()
{
  Mesh m = pmm_test::make_grid<Mesh>(9, 7, 1., 1., bump, 0.2);
  auto fs = all_faces(m);
  // half of the region stretched (x > 0.5), half not
  auto def = deform_all(m, [](const Point& p) { return Point(p.x() > 0.5 ? 0.5 + 3 * (p.x() - 0.5) : p.x(), p.y(), p.z()); });
  auto r = measure(m, fs, def, 1.);
  std::map<face_t<Mesh>, double> values;
  for(const auto& f : r.faces) values[f.first] = f.second.conformal;
  const std::string file = "test_distortion_heat_map.ply";
  PMM::write_distortion_ply(file, m, fs, boost::make_assoc_property_map(def),
                            boost::make_assoc_property_map(values));
  SM back;
  std::ifstream in(file, std::ios::binary);
  BOOST_TEST(CGAL::IO::read_PLY(in, back));
  BOOST_TEST(num_vertices(back) == num_vertices(m));
  BOOST_TEST(num_faces(back) == fs.size());
  auto colors = back.property_map<SM::Vertex_index, CGAL::IO::Color>("v:color");
  BOOST_TEST(bool(colors.second));
  if(colors.second) {
    std::size_t blue = 0, red = 0;
    for(auto v : vertices(back)) {
      CGAL::IO::Color c = colors.first[v];
      if(c.r() == 0 && c.g() == 0 && c.b() == 255) ++blue;
      if(c.r() == 255 && c.g() == 0 && c.b() == 0) ++red;
    }
    BOOST_TEST_MESSAGE("heat map: " << blue << " blue and " << red << " red vertices of "
                       << num_vertices(back));
    BOOST_TEST(blue > 0u); // the unstretched part (x < 0.5, away from the seam): conformal 1
    BOOST_TEST(red > 0u);  // the worst vertex
  }
  // positions: the deformed ones
  double max_x = 0.;
  for(auto v : vertices(back)) max_x = (std::max)(max_x, back.point(v).x());
  BOOST_TEST(std::abs(max_x - 2.) < 1e-6);
  // a sub-region
  std::vector<face_t<Mesh> > half(fs.begin(), fs.begin() + fs.size() / 2);
  PMM::write_distortion_ply(file, m, half, boost::make_assoc_property_map(def),
                            boost::make_assoc_property_map(values), CGAL::parameters::use_binary_mode(false));
  SM back2;
  std::ifstream in2(file);
  BOOST_TEST(CGAL::IO::read_PLY(in2, back2));
  BOOST_TEST(num_faces(back2) == half.size());
  // unwritable file
  bool thrown = false;
  try {
    PMM::write_distortion_ply("/nonexistent_dir/x.ply", m, fs, boost::make_assoc_property_map(def),
                              boost::make_assoc_property_map(values));
  } catch(const PMM::Invalid_input& e) { thrown = e.code() == PMM::Error_code::IO_ERROR; }
  BOOST_TEST(thrown);
}

template <typename Mesh>
void errors()
{
  Mesh m = pmm_test::make_grid<Mesh>(4, 4, 1., 1., bump);
  auto fs = all_faces(m);
  auto def = deform_all(m, [](const Point& p) { return p; });
  std::map<face_t<Mesh>, PMM::Face_distortion> out;
  auto expect = [&](PMM::Error_code code, auto&& call) {
    bool thrown = false;
    try { call(); } catch(const PMM::Invalid_input& e) { thrown = e.code() == code; }
    BOOST_TEST(thrown);
    BOOST_TEST(out.empty());
  };
  auto dm = boost::make_assoc_property_map(def);
  auto om = boost::make_assoc_property_map(out);
  std::vector<face_t<Mesh> > none;
  expect(PMM::Error_code::EMPTY_REGION, [&] { PMM::measure_face_distortions(m, none, dm, 1., om); });
  auto twice = fs; twice.push_back(fs[2]);
  expect(PMM::Error_code::INVALID_FACE, [&] { PMM::measure_face_distortions(m, twice, dm, 1., om); });
  expect(PMM::Error_code::INVALID_PARAMETER, [&] { PMM::measure_face_distortions(m, fs, dm, 0., om); });
  expect(PMM::Error_code::INVALID_PARAMETER, [&] { PMM::measure_face_distortions(m, fs, dm, std::nan(""), om); });
  auto bad = def; bad.begin()->second = Point(std::nan(""), 0, 0);
  expect(PMM::Error_code::INVALID_CORRESPONDENCE, [&] {
    PMM::measure_face_distortions(m, fs, boost::make_assoc_property_map(bad), 1., om); });
}

} // namespace

BOOST_AUTO_TEST_CASE(identity_sm) { identity_has_no_distortion<SM>(); }
BOOST_AUTO_TEST_CASE(identity_poly) { identity_has_no_distortion<Poly>(); }
BOOST_AUTO_TEST_CASE(affine_sm) { planar_affine_stretch<SM>(); }
BOOST_AUTO_TEST_CASE(affine_poly) { planar_affine_stretch<Poly>(); }
BOOST_AUTO_TEST_CASE(similarity_sm) { similarity_divided_by_its_scale<SM>(); }
BOOST_AUTO_TEST_CASE(similarity_poly) { similarity_divided_by_its_scale<Poly>(); }
BOOST_AUTO_TEST_CASE(independent_svd_sm) { matches_independent_svd<SM>(); }
BOOST_AUTO_TEST_CASE(independent_svd_poly) { matches_independent_svd<Poly>(); }
BOOST_AUTO_TEST_CASE(degenerate_sm) { degenerate_faces<SM>(); }
BOOST_AUTO_TEST_CASE(degenerate_poly) { degenerate_faces<Poly>(); }
BOOST_AUTO_TEST_CASE(heat_map_sm) { heat_map_ply<SM>(); }
BOOST_AUTO_TEST_CASE(heat_map_poly) { heat_map_ply<Poly>(); }
BOOST_AUTO_TEST_CASE(errors_sm) { errors<SM>(); }
BOOST_AUTO_TEST_CASE(errors_poly) { errors<Poly>(); }
