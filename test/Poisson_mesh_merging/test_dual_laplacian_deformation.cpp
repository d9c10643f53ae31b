// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of deform_region() and deform_dual_laplacian(): closed-form cases (similarities are reproduced exactly,
// rigid motions keep the shape), large rotations without shear, non-rigid borders give valid
// surfaces, the scale parameter, the ARAP alternative, error paths.

#define BOOST_TEST_MODULE test_dual_laplacian_deformation
#include <boost/test/unit_test.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <CGAL/Poisson_mesh_merging/dual_laplacian_deformation.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <boost/property_map/property_map.hpp>

#include "pmm_test_meshes.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <unordered_map>
#include <type_traits>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Simple_cartesian<double>;
using Point = K::Point_3;
using SM = CGAL::Surface_mesh<Point>;
using Poly = CGAL::Polyhedron_3<K>;

namespace {

const double pi = std::acos(-1.);

Eigen::Vector3d E(const Point& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

template <typename Mesh, typename V>
auto pt(const Mesh& m, V v) { return get(CGAL::vertex_point, m, v); }

struct Similarity
{
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  double s = 1.;
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Similarity(Eigen::Vector3d axis, double degrees, double scale, Eigen::Vector3d tr)
    : R(Eigen::AngleAxisd(degrees * pi / 180., axis.normalized()).toRotationMatrix()), s(scale), t(tr) {}
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const { return s * (R * p) + t; }
  Point operator()(const Point& p) const { Eigen::Vector3d q = (*this)(E(p)); return Point(q.x(), q.y(), q.z()); }
};

using pmm_test::vertex_t;
using pmm_test::face_t;
using pmm_test::all_faces;

/// border vertices of a face set (independent of the header: by counting edge uses)
template <typename Mesh>
std::vector<vertex_t<Mesh> > region_border(const Mesh& m, const std::vector<face_t<Mesh> >& fs)
{
  std::set<face_t<Mesh> > in(fs.begin(), fs.end());
  std::set<vertex_t<Mesh> > b;
  for(auto f : fs)
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) {
      auto g = face(opposite(h, m), m);
      if(g == boost::graph_traits<Mesh>::null_face() || !in.count(g)) {
        b.insert(source(h, m));
        b.insert(target(h, m));
      }
    }
  return std::vector<vertex_t<Mesh> >(b.begin(), b.end());
}

template <typename Mesh>
std::set<vertex_t<Mesh> > region_vertices(const Mesh& m, const std::vector<face_t<Mesh> >& fs)
{
  std::set<vertex_t<Mesh> > r;
  for(auto f : fs)
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) r.insert(v);
  return r;
}

/// faces whose centroid is within `radius` of (cx, cy) in the xy plane
template <typename Mesh>
std::vector<face_t<Mesh> > disk_faces(const Mesh& m, double cx, double cy, double radius)
{
  std::vector<face_t<Mesh> > r;
  for(auto f : faces(m)) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) c += E(pt(m, v)) / 3.;
    if(std::hypot(c.x() - cx, c.y() - cy) < radius) r.push_back(f);
  }
  return r;
}

template <typename Mesh>
using Out = std::map<vertex_t<Mesh>, Point>;

template <typename Mesh, typename F, typename NP = CGAL::parameters::Default_named_parameters>
std::pair<PMM::Deformation_result, Out<Mesh> >
deform(const Mesh& m, const std::vector<face_t<Mesh> >& fs, F border_map,
       const NP& np = CGAL::parameters::default_values())
{
  std::vector<std::pair<vertex_t<Mesh>, Point> > cons;
  for(auto v : region_border(m, fs)) cons.emplace_back(v, border_map(pt(m, v)));
  Out<Mesh> out;
  PMM::Deformation_result r =
    PMM::deform_region(m, fs, cons, boost::make_assoc_property_map(out), np);
  return {r, out};
}

/// singular values of the map between the rest and deformed triangle, each in its own 2D frame
/// (computed here with Eigen's SVD, independently of distortion.h)
inline Eigen::Vector2d triangle_singular_values(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                const Eigen::Vector3d& c, const Eigen::Vector3d& A,
                                                const Eigen::Vector3d& B, const Eigen::Vector3d& C)
{
  auto frame2d = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Eigen::Vector3d& r) {
    Eigen::Vector3d e1 = (q - p).normalized();
    Eigen::Vector3d n = (q - p).cross(r - p).normalized();
    Eigen::Vector3d e2 = n.cross(e1);
    Eigen::Matrix2d M;
    M << e1.dot(q - p), e1.dot(r - p), e2.dot(q - p), e2.dot(r - p);
    return M;
  };
  Eigen::Matrix2d J = frame2d(A, B, C) * frame2d(a, b, c).inverse();
  return Eigen::JacobiSVD<Eigen::Matrix2d>(J).singularValues();
}

template <typename Mesh>
Eigen::Vector3d unit_normal(const Mesh& m, face_t<Mesh> f, const Out<Mesh>& out)
{
  auto h = halfedge(f, m);
  Eigen::Vector3d a = E(out.at(source(h, m))), b = E(out.at(target(h, m))),
                  c = E(out.at(target(next(h, m), m)));
  return (b - a).cross(c - a).normalized();
}

template <typename Mesh>
double size_of(const Mesh& m)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for(auto v : vertices(m)) { lo = lo.cwiseMin(E(pt(m, v))); hi = hi.cwiseMax(E(pt(m, v))); }
  return (hi - lo).norm();
}

template <typename Mesh>
double max_error_to(const Mesh& m, const Out<Mesh>& out, const Similarity& S)
{
  double e = 0.;
  for(const auto& p : out) e = (std::max)(e, (E(p.second) - S(E(pt(m, p.first)))).norm());
  return e;
}

double bump(double x, double y)
{
  return 0.25 * std::exp(-((x - 0.45) * (x - 0.45) + (y - 0.5) * (y - 0.5)) / 0.03) +
         0.1 * std::exp(-((x - 0.75) * (x - 0.75) + (y - 0.3) * (y - 0.3)) / 0.01) +
         0.05 * std::sin(3 * x) * std::cos(2 * y);
}

// ----------------------------------------------------------------------------------------------

template <typename Mesh>
void similarity_reproduced_on_flat_disk()
{
  Mesh m = pmm_test::make_flat_grid<Mesh>(24, 24, 1., 1., 0.3, 7);
  auto fs = disk_faces(m, 0.5, 0.5, 0.45);
  Similarity S(Eigen::Vector3d(1, 2, 3), 30., 1.7, Eigen::Vector3d(0.3, -1., 2.));
  auto res = deform(m, fs, S, PMM::parameters::scale(1.7));
  BOOST_TEST(res.second.size() == region_vertices(m, fs).size());
  const double err = max_error_to(m, res.second, S);
  BOOST_TEST_MESSAGE("flat disk, similarity (30 deg, 1.7): max error " << err << ", iterations "
                     << res.first.number_of_iterations << ", residual "
                     << res.first.relative_laplacian_residual);
  BOOST_TEST(err < 1e-8);
  BOOST_TEST(res.first.converged);
  BOOST_TEST(res.first.constraint_residual == 0.);
  BOOST_TEST(res.first.relative_laplacian_residual < 1e-9);
}

template <typename Mesh>
void rigid_keeps_bumpy_cap()
{
  Mesh m = pmm_test::make_grid<Mesh>(20, 20, 1., 1., bump, 0.2, 3);
  auto fs = all_faces(m);
  Similarity S(Eigen::Vector3d(0.2, -1, 0.5), 50., 1., Eigen::Vector3d(1., 2., -0.5));
  auto res = deform(m, fs, S);
  const double err = max_error_to(m, res.second, S) / size_of(m);
  BOOST_TEST_MESSAGE("bumpy cap, rigid: relative max error " << err);
  BOOST_TEST(err < 1e-6);
  BOOST_TEST(res.first.converged);
}

// 90 degrees about an axis in the plane of the cap; returns the relative error of both deformers
template <typename Mesh>
void large_rotation_no_shear()
{
  Mesh m = pmm_test::make_grid<Mesh>(20, 20, 1., 1., bump, 0.2, 5);
  auto fs = disk_faces(m, 0.5, 0.5, 0.48);
  Similarity S(Eigen::Vector3d(1, 1, 0), 90., 1., Eigen::Vector3d(0.2, 0.1, 0.3));
  for(PMM::Deformation d : {PMM::Deformation::DUAL_LAPLACIAN, PMM::Deformation::ARAP}) {
    auto res = deform(m, fs, S, PMM::parameters::deformation(d));
    const double err = max_error_to(m, res.second, S) / size_of(m);
    double worst_sv = 0.;
    for(auto f : fs) {
      auto h = halfedge(f, m);
      auto a = source(h, m), b = target(h, m), c = target(next(h, m), m);
      Eigen::Vector2d sv = triangle_singular_values(E(pt(m, a)), E(pt(m, b)), E(pt(m, c)),
                                                    E(res.second.at(a)), E(res.second.at(b)),
                                                    E(res.second.at(c)));
      worst_sv = (std::max)({worst_sv, std::abs(sv(0) - 1.), std::abs(sv(1) - 1.)});
    }
    BOOST_TEST_MESSAGE((d == PMM::Deformation::ARAP ? "ARAP" : "dual Laplacian")
                       << ", 90 deg in-plane axis: relative max error " << err
                       << ", max |sigma - 1| " << worst_sv << ", iterations "
                       << res.first.number_of_iterations);
    BOOST_TEST(err < 1e-6);
    BOOST_TEST(worst_sv < 1e-6);
  }
}

// the same from the rest pose (no pre-alignment): the iteration itself must recover the rotation;
// the raw CGAL SR-ARAP from the rest pose is reported as a baseline
template <typename Mesh>
void large_rotation_from_rest_pose()
{
  Mesh m = pmm_test::make_grid<Mesh>(16, 16, 1., 1., bump, 0.2, 5);
  auto fs = all_faces(m);
  Similarity S(Eigen::Vector3d(1, 1, 0), 90., 1., Eigen::Vector3d(0.2, 0.1, 0.3));
  std::map<vertex_t<Mesh>, std::size_t> id;
  std::vector<Eigen::Vector3d> rest;
  for(auto v : vertices(m)) { id[v] = rest.size(); rest.push_back(E(pt(m, v))); }
  std::vector<std::array<std::size_t, 3> > tris;
  for(auto f : fs) {
    std::array<std::size_t, 3> t; int k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) t[k++] = id[v];
    tris.push_back(t);
  }
  std::vector<bool> fixed(rest.size(), false);
  for(auto v : region_border(m, fs)) fixed[id[v]] = true;
  PMM::internal::Dual_laplacian_system sys(tris, fixed, rest);
  BOOST_TEST(sys.factorization_ok());
  BOOST_TEST(!sys.is_regularized());
  // the interior starts at the rest pose: 90 deg rigid, then 120 deg with scale 1.7
  const Similarity cases[2] = {S, Similarity(Eigen::Vector3d(0, 1, 0.3), 120., 1.7, Eigen::Vector3d(1, 0, 0))};
  for(const Similarity& T : cases) {
    std::vector<Eigen::Vector3d> x = rest;
    for(std::size_t i = 0; i < x.size(); ++i) if(fixed[i]) x[i] = T(rest[i]);
    auto rep = sys.iterate(x, T.s, 1000, 1e-12 * size_of(m));
    double err = 0.;
    for(std::size_t i = 0; i < x.size(); ++i) err = (std::max)(err, (x[i] - T(rest[i])).norm());
    err /= T.s * size_of(m);
    BOOST_TEST_MESSAGE("dual Laplacian from the rest pose, scale " << T.s << ": relative error " << err
                       << " after " << rep.iterations << " iterations");
    BOOST_TEST(err < 1e-6);
    BOOST_TEST(rep.converged);
  }

  // raw SR-ARAP from the rest pose, 50 iterations (baseline only: reported, not asserted)
  SM copy;
  CGAL::copy_face_graph(m, copy);
  CGAL::Surface_mesh_deformation<SM, CGAL::Default, CGAL::Default, CGAL::SRE_ARAP> arap(copy);
  std::vector<Eigen::Vector3d> rest_copy;
  for(auto v : vertices(copy)) rest_copy.push_back(E(copy.point(v)));
  std::set<Point> border_pts;
  for(auto v : region_border(m, fs)) border_pts.insert(pt(m, v));
  for(auto v : vertices(copy)) {
    if(border_pts.count(copy.point(v))) arap.insert_control_vertex(v);
    else arap.insert_roi_vertex(v);
  }
  for(auto v : vertices(copy))
    if(border_pts.count(copy.point(v))) arap.set_target_position(v, S(copy.point(v)));
  arap.deform(50, 0.);
  double aerr = 0.;
  std::size_t i = 0;
  for(auto v : vertices(copy)) aerr = (std::max)(aerr, (E(copy.point(v)) - S(rest_copy[i++])).norm());
  BOOST_TEST_MESSAGE("raw CGAL SR-ARAP from the rest pose, 90 deg, 50 iterations: relative error "
                     << aerr / size_of(m));
}

template <typename Mesh>
void non_rigid_border_gives_valid_surface()
{
  Mesh m = pmm_test::make_flat_grid<Mesh>(20, 20, 1., 1., 0.25, 11);
  auto fs = disk_faces(m, 0.5, 0.5, 0.45);
  // (a) onto an ellipse (planar), (b) onto a saddle
  auto ellipse = [](const Point& p) { return Point(0.5 + 1.5 * (p.x() - 0.5), 0.5 + 0.7 * (p.y() - 0.5), 0.); };
  auto saddle = [](const Point& p) {
    double x = p.x() - 0.5, y = p.y() - 0.5;
    return Point(p.x(), p.y(), 1.2 * (x * x - y * y));
  };
  for(int c = 0; c < 2; ++c)
    for(PMM::Deformation d : {PMM::Deformation::DUAL_LAPLACIAN, PMM::Deformation::ARAP}) {
      auto res = c == 0 ? deform(m, fs, ellipse, PMM::parameters::deformation(d))
                        : deform(m, fs, saddle, PMM::parameters::deformation(d));
      std::set<face_t<Mesh> > in(fs.begin(), fs.end());
      double min_nz = 1., max_dihedral = 0.;
      for(auto f : fs) {
        Eigen::Vector3d n = unit_normal(m, f, res.second);
        BOOST_TEST(n.allFinite());
        min_nz = (std::min)(min_nz, n.z());
        for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) {
          auto g = face(opposite(h, m), m);
          if(g != boost::graph_traits<Mesh>::null_face() && in.count(g))
            max_dihedral = (std::max)(max_dihedral,
              std::acos((std::min)(1., n.dot(unit_normal(m, g, res.second)))) * 180. / pi);
        }
      }
      double max_planar = 0.;
      if(c == 0)
        for(const auto& p : res.second) max_planar = (std::max)(max_planar, std::abs(p.second.z()));
      BOOST_TEST_MESSAGE((c == 0 ? "ellipse" : "saddle") << " border, "
                         << (d == PMM::Deformation::ARAP ? "ARAP" : "dual Laplacian")
                         << ": min normal z " << min_nz << ", max angle between adjacent normals "
                         << max_dihedral << " deg, iterations " << res.first.number_of_iterations
                         << (c == 0 ? ", max |z| " : "") << (c == 0 ? std::to_string(max_planar) : ""));
      BOOST_TEST(min_nz > 0.5);         // no flipped face, still a height field over the disk
      BOOST_TEST(max_dihedral < 25.);   // smooth: the grid cell is 1/20, the saddle curvature ~2.4
      if(c == 0) BOOST_TEST(max_planar < 1e-9);
    }
}

template <typename Mesh>
void scale_parameter_scales_the_interior()
{
  Mesh m = pmm_test::make_grid<Mesh>(20, 20, 1., 1., bump, 0.1, 9);
  auto fs = all_faces(m);
  Similarity S(Eigen::Vector3d(0, 0, 1), 20., 1.7, Eigen::Vector3d(0.5, 0., 0.));
  // height of the region above the plane z = 0 (the border's plane is not z = 0: use the image
  // of the bump's highest rest vertex relative to the similarity image of the border)
  auto bump_height = [&](const Out<Mesh>& out) {
    double h = 0.;
    for(const auto& p : out) {
      Eigen::Vector3d q = S.R.transpose() * (E(p.second) - S.t); // back to the rest frame, scaled
      h = (std::max)(h, q.z());
    }
    return h;
  };
  auto scaled = deform(m, fs, S, PMM::parameters::scale(1.7));
  auto unscaled = deform(m, fs, S);
  const double err = max_error_to(m, scaled.second, S);
  double rest_h = 0.;
  for(auto v : vertices(m)) rest_h = (std::max)(rest_h, pt(m, v).z());
  BOOST_TEST_MESSAGE("scale 1.7: max error to the similarity " << err << "; bump height rest "
                     << rest_h << ", with scale 1.7: " << bump_height(scaled.second)
                     << ", with scale 1: " << bump_height(unscaled.second));
  BOOST_TEST(err < 1e-8);
  BOOST_TEST(std::abs(bump_height(scaled.second) - 1.7 * rest_h) < 1e-8);
  BOOST_TEST(bump_height(unscaled.second) < 1.5 * rest_h);
}

template <typename Mesh>
void real_mesh_region()
{
  Mesh m = pmm_test::read_cgal_mesh<Mesh>("elephant.off");
  // faces within a ball around some vertex
  Eigen::Vector3d c = E(pt(m, *std::next(vertices(m).begin(), 100)));
  std::vector<face_t<Mesh> > fs;
  for(auto f : faces(m)) {
    bool inside = true;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
      inside = inside && (E(pt(m, v)) - c).norm() < 0.25;
    if(inside) fs.push_back(f);
  }
  BOOST_TEST(fs.size() > 100u);
  Similarity S(Eigen::Vector3d(1, 0, 1), 75., 0.6, Eigen::Vector3d(1., 0., 0.));
  auto res = deform(m, fs, S, PMM::parameters::scale(0.6));
  const double err = max_error_to(m, res.second, S) / size_of(m);
  BOOST_TEST_MESSAGE("elephant region (" << fs.size() << " faces), similarity: relative error " << err);
  BOOST_TEST(err < 1e-8);
}

template <typename Mesh>
void lone_valence_3_vertex()
{
  // a lone valence-3 vertex: its three faces are the whole region; D L x does not see it
  std::vector<Point> pts = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0.3, 0.3, 0.1)};
  std::vector<std::array<int, 3> > tris = {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  Mesh m;
  pmm_test::build_mesh(pts, tris, m);
  Similarity S(Eigen::Vector3d(0, 1, 1), 40., 2., Eigen::Vector3d(1, 1, 1));
  auto res = deform(m, all_faces(m), S, PMM::parameters::scale(2.));
  BOOST_TEST_MESSAGE("lone valence-3 vertex: regularized " << res.first.regularized << ", error "
                     << max_error_to(m, res.second, S));
  BOOST_TEST(max_error_to(m, res.second, S) < 1e-9);
}

template <typename Mesh>
void errors_leave_inputs_unchanged()
{
  using V = vertex_t<Mesh>;
  Mesh m = pmm_test::make_grid<Mesh>(6, 6, 1., 1., bump);
  std::vector<Point> before;
  for(auto v : vertices(m)) before.push_back(pt(m, v));
  auto fs = all_faces(m);
  auto border = region_border(m, fs);
  std::vector<std::pair<V, Point> > cons;
  for(auto v : border) cons.emplace_back(v, pt(m, v));
  std::map<V, Point> out;
  auto pm = boost::make_assoc_property_map(out);
  auto expect = [&](PMM::Error_code code, auto&& call) {
    bool thrown = false;
    try { call(); } catch(const PMM::Invalid_input& e) {
      thrown = true;
      BOOST_TEST(int(e.code()) == int(code));
      BOOST_TEST_MESSAGE("  thrown as expected: " << e.what());
    }
    BOOST_TEST(thrown);
    BOOST_TEST(out.empty());
    std::size_t i = 0;
    for(auto v : vertices(m)) BOOST_TEST(pt(m, v) == before[i++]);
  };
  // missing constraint
  auto missing = cons; missing.pop_back();
  expect(PMM::Error_code::MISSING_CORRESPONDENCE, [&] { PMM::deform_dual_laplacian(m, fs, missing, pm); });
  // empty region
  std::vector<face_t<Mesh> > none;
  expect(PMM::Error_code::EMPTY_REGION, [&] { PMM::deform_dual_laplacian(m, none, cons, pm); });
  // non-finite target
  auto nan = cons; nan[3].second = Point(std::nan(""), 0, 0);
  expect(PMM::Error_code::INVALID_CORRESPONDENCE, [&] { PMM::deform_dual_laplacian(m, fs, nan, pm); });
  auto inf = cons; inf[0].second = Point(0, std::numeric_limits<double>::infinity(), 0);
  expect(PMM::Error_code::INVALID_CORRESPONDENCE, [&] {
    PMM::deform_region(m, fs, inf, pm, PMM::parameters::deformation(PMM::Deformation::ARAP)); });
  // an interior vertex constrained
  std::set<V> bset(border.begin(), border.end());
  auto interior = cons;
  for(auto v : vertices(m)) if(!bset.count(v)) { interior.emplace_back(v, pt(m, v)); break; }
  expect(PMM::Error_code::INVALID_CORRESPONDENCE, [&] { PMM::deform_dual_laplacian(m, fs, interior, pm); });
  // the same vertex twice
  auto twice = cons; twice.push_back(cons.front());
  expect(PMM::Error_code::INVALID_CORRESPONDENCE, [&] { PMM::deform_dual_laplacian(m, fs, twice, pm); });
  // repeated face
  auto fs2 = fs; fs2.push_back(fs.front());
  expect(PMM::Error_code::INVALID_FACE, [&] { PMM::deform_dual_laplacian(m, fs2, cons, pm); });
  // bad parameters
  expect(PMM::Error_code::INVALID_PARAMETER, [&] {
    PMM::deform_dual_laplacian(m, fs, cons, pm, CGAL::parameters::number_of_iterations(0)); });
  expect(PMM::Error_code::INVALID_PARAMETER, [&] {
    PMM::deform_dual_laplacian(m, fs, cons, pm, PMM::parameters::scale(-1.)); });
  expect(PMM::Error_code::INVALID_PARAMETER, [&] {
    PMM::deform_dual_laplacian(m, fs, cons, pm, PMM::parameters::convergence_threshold(std::nan(""))); });
}


// regions with handles or holes: a plane with a handle (genus 1), a torus minus a patch, an annulus
template <typename Mesh>
void regions_with_handles_and_holes()
{
  Similarity S(Eigen::Vector3d(2, -1, 1), 65., 0.8, Eigen::Vector3d(-3., 1., 2.));
  {
    Mesh m = pmm_test::make_plane_with_handle<Mesh>(6);
    auto fs = all_faces(m);
    auto res = deform(m, fs, S, PMM::parameters::scale(0.8));
    const double err = max_error_to(m, res.second, S) / size_of(m);
    BOOST_TEST_MESSAGE("plane with a handle, similarity: relative error " << err);
    BOOST_TEST(err < 1e-8);
    BOOST_TEST(res.second.size() == num_vertices(m));
  }
  {
    Mesh m = pmm_test::make_torus<Mesh>(1., 0.35, 24, 12);
    std::vector<face_t<Mesh> > fs;
    std::size_t i = 0;
    for(auto f : faces(m)) { if(i >= 6) fs.push_back(f); ++i; } // a hole of 6 faces
    auto res = deform(m, fs, S, PMM::parameters::scale(0.8));
    const double err = max_error_to(m, res.second, S) / size_of(m);
    BOOST_TEST_MESSAGE("torus minus a patch, similarity: relative error " << err);
    BOOST_TEST(err < 1e-8);
  }
  {
    Mesh m = pmm_test::make_grid<Mesh>(20, 20, 1., 1., bump, 0.2);
    auto outer = disk_faces(m, 0.5, 0.5, 0.48), inner = disk_faces(m, 0.5, 0.5, 0.2);
    std::set<face_t<Mesh> > hole(inner.begin(), inner.end());
    std::vector<face_t<Mesh> > fs;
    for(auto f : outer) if(!hole.count(f)) fs.push_back(f);
    auto res = deform(m, fs, S, PMM::parameters::scale(0.8));
    const double err = max_error_to(m, res.second, S) / size_of(m);
    BOOST_TEST_MESSAGE("annulus, similarity: relative error " << err);
    BOOST_TEST(err < 1e-8);
  }
}

/// face_weight_map: a uniform weight changes nothing (the least squares' minimiser is the same);
/// heavier inner faces keep their shape better when the border bends the region (saddle); bad
/// weights are refused
void face_weights_make_faces_stiffer()
{
  const SM m = pmm_test::make_flat_grid<SM>(20, 20, 1., 1., 0.25, 11);
  const auto fs = disk_faces(m, 0.5, 0.5, 0.45);
  const auto inner = disk_faces(m, 0.5, 0.5, 0.2);
  const std::set<face_t<SM> > inner_set(inner.begin(), inner.end());
  auto saddle = [](const Point& p) {
    const double x = p.x() - 0.5, y = p.y() - 0.5;
    return Point(p.x(), p.y(), 2. * (x * x - y * y));
  };
  auto weights = [&](double w_inner, double w_outer) {
    return PMM::parameters::face_weight_map(boost::make_function_property_map<face_t<SM> >(
      [=, &inner_set](face_t<SM> f) { return inner_set.count(f) ? w_inner : w_outer; }));
  };
  auto inner_distortion = [&](const Out<SM>& out) {
    double sum = 0.;
    for(auto f : inner) {
      std::vector<Eigen::Vector3d> a, b;
      for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) { a.push_back(E(pt(m, v))); b.push_back(E(out.at(v))); }
      const Eigen::Vector2d sv = triangle_singular_values(a[0], a[1], a[2], b[0], b[1], b[2]);
      sum += sv[0] / sv[1];
    }
    return sum / double(inner.size());
  };
  const auto plain = deform(m, fs, saddle);
  const auto uniform = deform(m, fs, saddle, weights(7., 7.));
  double diff = 0.;
  for(const auto& p : plain.second) diff = (std::max)(diff, std::sqrt(CGAL::squared_distance(p.second, uniform.second.at(p.first))));
  const auto stiff = deform(m, fs, saddle, weights(100., 1.));
  const double d_plain = inner_distortion(plain.second), d_stiff = inner_distortion(stiff.second);
  BOOST_TEST_MESSAGE("saddle border: uniform weights move the result by " << diff << "; inner faces' mean sigma1/sigma2 "
                     << d_plain << " with weight 1, " << d_stiff << " with weight 100");
  BOOST_TEST(diff < 1e-9);
  BOOST_TEST(d_plain > 1.001); // the case bends the inner faces
  BOOST_TEST(d_stiff - 1. < 0.5 * (d_plain - 1.));
  for(double bad : {0., -1., std::numeric_limits<double>::quiet_NaN(), 1e7}) {
    Out<SM> out;
    std::vector<std::pair<vertex_t<SM>, Point> > cons;
    for(auto v : region_border(m, fs)) cons.emplace_back(v, saddle(pt(m, v)));
    try {
      PMM::deform_dual_laplacian(m, fs, cons, boost::make_assoc_property_map(out), weights(bad, 1.));
      BOOST_ERROR("weight " << bad << " accepted");
    } catch(const PMM::Invalid_input& e) {
      BOOST_CHECK(e.code() == PMM::Error_code::INVALID_PARAMETER);
      BOOST_TEST(std::string(e.what()).find("face_weight_map") != std::string::npos);
      BOOST_TEST(out.empty());
    }
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(flat_disk_similarity_sm) { similarity_reproduced_on_flat_disk<SM>(); }
BOOST_AUTO_TEST_CASE(flat_disk_similarity_poly) { similarity_reproduced_on_flat_disk<Poly>(); }
BOOST_AUTO_TEST_CASE(bumpy_cap_rigid_sm) { rigid_keeps_bumpy_cap<SM>(); }
BOOST_AUTO_TEST_CASE(bumpy_cap_rigid_poly) { rigid_keeps_bumpy_cap<Poly>(); }
BOOST_AUTO_TEST_CASE(large_rotation_sm) { large_rotation_no_shear<SM>(); }
BOOST_AUTO_TEST_CASE(large_rotation_poly) { large_rotation_no_shear<Poly>(); }
BOOST_AUTO_TEST_CASE(large_rotation_from_rest_pose_sm) { large_rotation_from_rest_pose<SM>(); }

// Spd_factorization::solve_into() (the dual Laplacian's iterations: cholmod_solve2() with its
// solution and workspace kept) gives solve()'s numbers, solve after solve, on the simplicial and on
// the supernodal factorisation (with SuiteSparse: CHOLMOD chooses supernodal at 40,000): a grid
// Laplacian plus the identity, of 2,500 and of 40,000 unknowns; and it solves the system (residual
// against A itself)
BOOST_AUTO_TEST_CASE(spd_solve_into_matches_solve)
{
  for(int side : {50, 200}) {
    const int n = side * side;
    std::vector<Eigen::Triplet<double> > t;
    for(int i = 0; i < side; ++i)
      for(int j = 0; j < side; ++j) {
        const int v = i * side + j;
        t.emplace_back(v, v, 1.);
        const int neighbors[] = {i > 0 ? v - side : -1, i + 1 < side ? v + side : -1,
                                 j > 0 ? v - 1 : -1, j + 1 < side ? v + 1 : -1};
        for(int w : neighbors)
          if(w >= 0) { t.emplace_back(v, v, 1.); t.emplace_back(v, w, -1.); }
      }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    PMM::internal::Spd_factorization f;
    BOOST_REQUIRE(f.compute(A));
    std::mt19937 rng(side);
    std::uniform_real_distribution<double> u(-1., 1.);
    Eigen::MatrixXd x;
    for(int k = 0; k < 3; ++k) {
      Eigen::MatrixXd b(n, 3);
      for(Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = u(rng);
      const Eigen::MatrixXd reference = f.solve(b);
      f.solve_into(b, x);
      BOOST_TEST((x - reference).cwiseAbs().maxCoeff() == 0.);
      BOOST_TEST((A * x - b).norm() < 1e-10 * b.norm());
    }
  }
}

// Anderson acceleration reaches the plain fixed-point iteration's fixed point, in fewer solves: a
// region of CGAL's elephant whose border is rotated and bent (not a similarity); then with its
// central faces 100 times stiffer, as the merge's feature, where the plain iteration creeps
// (20,000 solves do not reach the tolerance) and the accelerated one converges
BOOST_AUTO_TEST_CASE(anderson_acceleration_same_fixed_point)
{
  const SM m = pmm_test::read_cgal_mesh<SM>("elephant.off");
  const Eigen::Vector3d c = E(pt(m, *std::next(vertices(m).begin(), 100)));
  std::vector<face_t<SM> > fs;
  for(auto f : faces(m)) {
    bool inside = true;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) inside = inside && (E(pt(m, v)) - c).norm() < 0.3;
    if(inside) fs.push_back(f);
  }
  std::map<vertex_t<SM>, std::size_t> id;
  std::vector<Eigen::Vector3d> rest;
  std::vector<std::array<std::size_t, 3> > tris;
  std::vector<double> stiff;
  for(auto f : fs) {
    std::array<std::size_t, 3> t;
    int k = 0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) {
      if(!id.count(v)) { id[v] = rest.size(); rest.push_back(E(pt(m, v))); }
      t[k++] = id[v];
      centre += E(pt(m, v)) / 3.;
    }
    tris.push_back(t);
    stiff.push_back((centre - c).norm() < 0.15 ? 100. : 1.);
  }
  std::vector<bool> fixed(rest.size(), false);
  for(auto v : region_border(m, fs)) fixed[id[v]] = true;
  // the border rotated by 60 degrees, bent by a quadratic lift; the interior starts rotated
  const Similarity S(Eigen::Vector3d(0, 1, 1), 60., 1., Eigen::Vector3d(0.1, 0, 0));
  std::vector<Eigen::Vector3d> x0(rest.size());
  for(std::size_t i = 0; i < rest.size(); ++i) {
    x0[i] = S(rest[i]);
    if(fixed[i]) x0[i] += Eigen::Vector3d(0, 0, 0.2 * (rest[i] - c).squaredNorm());
  }
  const double size = size_of(m), tol = 1e-10 * size;
  {
    const PMM::internal::Dual_laplacian_system sys(tris, fixed, rest);
    BOOST_REQUIRE(sys.factorization_ok());
    std::vector<Eigen::Vector3d> plain = x0, accelerated = x0;
    const auto rp = sys.iterate(plain, 1., 20000, tol, 0);
    const auto ra = sys.iterate(accelerated, 1., 20000, tol);
    double diff = 0.;
    for(std::size_t i = 0; i < rest.size(); ++i) diff = (std::max)(diff, (plain[i] - accelerated[i]).norm());
    BOOST_TEST_MESSAGE("Anderson acceleration on " << fs.size() << " faces: " << ra.iterations << " solves against "
                       << rp.iterations << " plain, results " << diff / size << " of the size apart");
    BOOST_TEST(rp.converged);
    BOOST_TEST(ra.converged);
    BOOST_TEST(diff < 1e-7 * size);
    BOOST_TEST(2 * ra.iterations < rp.iterations);
  }
  {
    const PMM::internal::Dual_laplacian_system sys(tris, fixed, rest, {}, stiff);
    BOOST_REQUIRE(sys.factorization_ok());
    std::vector<Eigen::Vector3d> plain = x0, accelerated = x0;
    const auto rp = sys.iterate(plain, 1., 20000, tol, 0);
    const auto ra = sys.iterate(accelerated, 1., 20000, tol);
    // the accelerated result is a fixed point: a plain step from it moves it by at most tol
    std::vector<Eigen::Vector3d> again = accelerated;
    const auto r1 = sys.iterate(again, 1., 1, tol, 0);
    double diff = 0.;
    for(std::size_t i = 0; i < rest.size(); ++i) diff = (std::max)(diff, (plain[i] - accelerated[i]).norm());
    BOOST_TEST_MESSAGE("with a stiff centre: " << ra.iterations << " solves, plain not converged after "
                       << rp.iterations << " (last step " << rp.last_step / size << " of the size), results "
                       << diff / size << " apart; a plain step from the accelerated result: " << r1.last_step / size);
    BOOST_TEST(ra.converged);
    BOOST_TEST(r1.last_step <= tol);
    BOOST_TEST(ra.iterations < 2000u);
    BOOST_TEST(diff < 1e-4 * size); // the plain iteration on its way there
  }
}
// the face adjacency of the dual Laplacian system against a brute-force scan, on random triangle
// soups over few vertices: many non-manifold edges, faces repeated, faces with a vertex twice
BOOST_AUTO_TEST_CASE(faces_across_edges_brute_force)
{
  std::mt19937 rng(5);
  for(int trial = 0; trial < 200; ++trial) {
    const std::size_t nv = 3 + std::size_t(rng() % 8), nf = 1 + std::size_t(rng() % 40);
    std::vector<std::array<std::size_t, 3> > tris(nf);
    for(auto& t : tris)
      for(std::size_t& v : t) v = rng() % nv;
    std::vector<std::size_t> start, across;
    PMM::internal::faces_across_edges(tris, nv, start, across);
    BOOST_REQUIRE_EQUAL(start.size(), 3 * nf + 1);
    auto same_edge = [&](std::size_t f, std::size_t k, std::size_t g, std::size_t j) {
      const std::size_t a = tris[f][k], b = tris[f][(k + 1) % 3], c = tris[g][j], d = tris[g][(j + 1) % 3];
      return (a == c && b == d) || (a == d && b == c);
    };
    for(std::size_t f = 0; f < nf; ++f)
      for(std::size_t k = 0; k < 3; ++k) {
        std::vector<std::size_t> expected; // by increasing (face, edge), a face once per such edge
        for(std::size_t g = 0; g < nf; ++g)
          for(std::size_t j = 0; j < 3; ++j)
            if(g != f && same_edge(f, k, g, j)) expected.push_back(g);
        const std::vector<std::size_t> found(across.begin() + std::ptrdiff_t(start[3 * f + k]),
                                             across.begin() + std::ptrdiff_t(start[3 * f + k + 1]));
        BOOST_CHECK(found == expected);
      }
  }
}

// three fins on one spine edge (a non-manifold edge of three faces, whose slots are the mean of
// the two other faces' centroids): a similarity of the fixed vertices is reproduced exactly
BOOST_AUTO_TEST_CASE(non_manifold_edge_similarity)
{
  // spine 0 - 1; fin i: apex 2 + i (fixed), middle vertex 5 + i (free) off the fin's plane
  std::vector<Eigen::Vector3d> rest = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)};
  std::vector<std::array<std::size_t, 3> > tris;
  for(int i = 0; i < 3; ++i) {
    const double a = 2. * pi * i / 3.;
    rest.push_back(Eigen::Vector3d(0.5, std::cos(a), std::sin(a)));
  }
  for(int i = 0; i < 3; ++i) {
    const double a = 2. * pi * i / 3.;
    rest.push_back(Eigen::Vector3d(0.45, 0.4 * std::cos(a) - 0.05 * std::sin(a), 0.4 * std::sin(a) + 0.05 * std::cos(a)));
    const std::size_t apex = 2 + std::size_t(i), mid = 5 + std::size_t(i);
    tris.push_back({0, 1, mid});
    tris.push_back({1, apex, mid});
    tris.push_back({apex, 0, mid});
  }
  std::vector<bool> fixed(rest.size(), true);
  for(std::size_t i = 5; i < 8; ++i) fixed[i] = false;
  const Similarity S(Eigen::Vector3d(1, 2, 0.5), 70., 1.3, Eigen::Vector3d(0.2, -1, 3));
  std::vector<Eigen::Vector3d> x(rest.size());
  for(std::size_t i = 0; i < rest.size(); ++i) x[i] = fixed[i] ? S(rest[i]) : rest[i];
  const PMM::internal::Dual_laplacian_system sys(tris, fixed, rest);
  BOOST_REQUIRE(sys.factorization_ok());
  const auto rep = sys.iterate(x, 1.3, 200, 1e-13);
  BOOST_CHECK(rep.converged);
  for(std::size_t i = 5; i < 8; ++i) BOOST_CHECK_SMALL((x[i] - S(rest[i])).norm(), 1e-9);
}

BOOST_AUTO_TEST_CASE(non_rigid_sm) { non_rigid_border_gives_valid_surface<SM>(); }
BOOST_AUTO_TEST_CASE(non_rigid_poly) { non_rigid_border_gives_valid_surface<Poly>(); }
BOOST_AUTO_TEST_CASE(scale_sm) { scale_parameter_scales_the_interior<SM>(); }
BOOST_AUTO_TEST_CASE(scale_poly) { scale_parameter_scales_the_interior<Poly>(); }
BOOST_AUTO_TEST_CASE(elephant_sm) { real_mesh_region<SM>(); }
BOOST_AUTO_TEST_CASE(elephant_poly) { real_mesh_region<Poly>(); }
BOOST_AUTO_TEST_CASE(singular_sm) { lone_valence_3_vertex<SM>(); }
BOOST_AUTO_TEST_CASE(singular_poly) { lone_valence_3_vertex<Poly>(); }
BOOST_AUTO_TEST_CASE(handles_and_holes_sm) { regions_with_handles_and_holes<SM>(); }
BOOST_AUTO_TEST_CASE(handles_and_holes_poly) { regions_with_handles_and_holes<Poly>(); }
BOOST_AUTO_TEST_CASE(errors_sm) { errors_leave_inputs_unchanged<SM>(); }
BOOST_AUTO_TEST_CASE(errors_poly) { errors_leave_inputs_unchanged<Poly>(); }
BOOST_AUTO_TEST_CASE(face_weights) { face_weights_make_faces_stiffer(); }

// elimination_order_map: one nested-dissection order of a region (dual_laplacian_elimination_order())
// ranks each of its vertices once, and the regions inside it deformed with it (their free
// vertices eliminated in that order) come out as with AMD's order of each system, but for
// rounding; so do they with an arbitrary order (the vertices' indices reversed), which would
// expose a mix-up of the unknowns' numbering. The grid's region has more than 10,000 free
// vertices (CHOLMOD's supernodal factorisation) and the smaller ones fewer (its simplicial one).
// Without SuiteSparse there is no METIS order and the map is not read.
BOOST_AUTO_TEST_CASE(shared_elimination_order)
{
  const SM m = pmm_test::make_grid<SM>(130, 130, 1., 1., bump, 0.2, 5);
  const std::vector<face_t<SM> > outer = disk_faces(m, 0.5, 0.5, 0.48);
  const auto order = PMM::internal::dual_laplacian_elimination_order(m, outer);
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
  const std::set<vertex_t<SM> > outer_vertices = region_vertices(m, outer);
  BOOST_TEST(order.size() == outer_vertices.size());
  std::vector<int> seen(order.size(), 0);
  for(const auto& e : order) {
    BOOST_TEST(outer_vertices.count(e.first) == 1u);
    BOOST_REQUIRE(e.second < seen.size());
    ++seen[e.second];
  }
  BOOST_TEST(std::count(seen.begin(), seen.end(), 1) == std::ptrdiff_t(seen.size()));
#else
  BOOST_TEST(order.empty()); // no METIS: each system is ordered by AMD
#endif
  const auto bend = [](const Point& p) {
    return Point(p.x(), p.y() + 0.1 * p.x() * p.x(), p.z() + 0.15 * std::sin(3. * p.x()));
  };
  const std::vector<std::vector<face_t<SM> > > regions = {outer, disk_faces(m, 0.5, 0.5, 0.3),
                                                          disk_faces(m, 0.45, 0.55, 0.2)};
  std::decay_t<decltype(order)> reversed;
  for(auto v : vertices(m)) reversed.emplace(v, std::size_t(num_vertices(m) - std::size_t(v)));
  std::vector<const std::decay_t<decltype(order)>*> orders = {&reversed};
  if(!order.empty()) orders.push_back(&order);
  for(const std::vector<face_t<SM> >& fs : regions) {
    const auto amd = deform(m, fs, bend);
    BOOST_TEST(amd.first.converged);
    for(const auto* given : orders) {
      const auto ordered = deform(m, fs, bend, PMM::parameters::elimination_order_map(
        boost::const_associative_property_map<std::decay_t<decltype(order)> >(*given)));
      BOOST_REQUIRE(amd.second.size() == ordered.second.size());
      double diff = 0.;
      for(const auto& p : amd.second) diff = (std::max)(diff, (E(p.second) - E(ordered.second.at(p.first))).norm());
      BOOST_TEST_MESSAGE(fs.size() << " faces, " << (given == &order ? "METIS" : "reversed") << " order: "
                         << amd.first.number_of_iterations << " and " << ordered.first.number_of_iterations
                         << " iterations, largest difference " << diff);
      BOOST_TEST(ordered.first.converged);
      BOOST_TEST(diff < 1e-8);
    }
  }
}

BOOST_AUTO_TEST_CASE(epick_similarity)
{
  using KE = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SME = CGAL::Surface_mesh<KE::Point_3>;
  SME m = pmm_test::make_grid<SME>(10, 10, 1., 1., bump, 0.2);
  std::vector<std::pair<SME::Vertex_index, KE::Point_3> > cons;
  Similarity S(Eigen::Vector3d(1, 2, 3), 30., 1.7, Eigen::Vector3d(0.3, -1., 2.));
  std::vector<SME::Face_index> fs(faces(m).begin(), faces(m).end());
  for(auto h : halfedges(m))
    if(is_border(h, m)) {
      const KE::Point_3& p = pt(m, target(h, m));
      Eigen::Vector3d q = S(Eigen::Vector3d(p.x(), p.y(), p.z()));
      cons.emplace_back(target(h, m), KE::Point_3(q.x(), q.y(), q.z()));
    }
  auto out = m.add_property_map<SME::Vertex_index, KE::Point_3>("v:out").first;
  PMM::deform_dual_laplacian(m, fs, cons, out, PMM::parameters::scale(1.7));
  double err = 0.;
  for(auto v : vertices(m)) {
    const KE::Point_3& p = pt(m, v);
    Eigen::Vector3d q = S(Eigen::Vector3d(p.x(), p.y(), p.z()));
    err = (std::max)(err, (Eigen::Vector3d(out[v].x(), out[v].y(), out[v].z()) - q).norm());
  }
  BOOST_TEST(err < 1e-8);
}

// deform_dual_laplacian() runs dual Laplacian editing whatever `deformation` says; deform_region()
// runs the deformer asked for: on a bent border the two deformers give different surfaces
BOOST_AUTO_TEST_CASE(deform_dual_laplacian_is_dual_laplacian)
{
  SM m = pmm_test::make_grid<SM>(12, 12, 1., 1., bump, 0.2, 5);
  auto fs = disk_faces(m, 0.5, 0.5, 0.45);
  std::vector<std::pair<vertex_t<SM>, Point> > cons;
  for(auto v : region_border(m, fs)) {
    const Point p = pt(m, v);
    cons.emplace_back(v, Point(p.x(), p.y(), p.z() + 0.3 * (p.x() - 0.5) * (p.x() - 0.5)));
  }
  auto run = [&](bool region, PMM::Deformation d) {
    Out<SM> out;
    if(region) PMM::deform_region(m, fs, cons, boost::make_assoc_property_map(out), PMM::parameters::deformation(d));
    else PMM::deform_dual_laplacian(m, fs, cons, boost::make_assoc_property_map(out), PMM::parameters::deformation(d));
    return out;
  };
  const Out<SM> dl = run(true, PMM::Deformation::DUAL_LAPLACIAN), arap = run(true, PMM::Deformation::ARAP);
  BOOST_TEST((run(false, PMM::Deformation::ARAP) == dl));
  BOOST_TEST((run(false, PMM::Deformation::DUAL_LAPLACIAN) == dl));
  BOOST_TEST(!(arap == dl));
}
