// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of similarity_transform.h: recovery of known similarities, comparison of Horn's
// quaternion rotation with an independent SVD (Kabsch) solution, local optimality, no
// reflections, degenerate inputs and error paths. Run with Simple_cartesian<double> and EPICK.

#define BOOST_TEST_MODULE test_similarity_transform
#include <boost/test/unit_test.hpp>
#include <boost/mpl/list.hpp>

#include <CGAL/Poisson_mesh_merging/similarity_transform.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Dense>
#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;

typedef boost::mpl::list<CGAL::Simple_cartesian<double>,
                         CGAL::Exact_predicates_inexact_constructions_kernel>
  Kernels;

namespace {

Eigen::Matrix3d random_rotation(std::mt19937& rng)
{
  std::normal_distribution<double> g(0., 1.);
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q.toRotationMatrix();
}

template <typename K>
typename K::Point_3 to_point(const Eigen::Vector3d& v)
{
  return typename K::Point_3(v[0], v[1], v[2]);
}

Eigen::Vector3d to_eigen(double x, double y, double z) { return Eigen::Vector3d(x, y, z); }

template <typename P>
Eigen::Vector3d to_eigen(const P& p)
{
  return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

template <typename T>
Eigen::Matrix3d rotation_of(const T& tr)
{
  Eigen::Matrix3d R;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) R(i, j) = tr.rotation()[i][j];
  return R;
}

std::vector<Eigen::Vector3d> random_points(std::mt19937& rng, int n, double extent = 1.)
{
  std::uniform_real_distribution<double> u(-extent, extent);
  std::vector<Eigen::Vector3d> pts;
  for(int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  return pts;
}

// independent solution: Kabsch with SVD and determinant correction
Eigen::Matrix3d kabsch(const std::vector<Eigen::Vector3d>& P, const std::vector<Eigen::Vector3d>& Q)
{
  Eigen::Vector3d cp = Eigen::Vector3d::Zero(), cq = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < P.size(); ++i) { cp += P[i]; cq += Q[i]; }
  cp /= double(P.size());
  cq /= double(P.size());
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < P.size(); ++i) H += (P[i] - cp) * (Q[i] - cq).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (V * U.transpose()).determinant() > 0 ? 1. : -1.;
  return V * D * U.transpose();
}

// least-squares residual sum_i |s R (p_i - c_p) - (q_i - c_q)|^2 (optimal translation for R)
double residual(const Eigen::Matrix3d& R, double s, const std::vector<Eigen::Vector3d>& P,
                const std::vector<Eigen::Vector3d>& Q)
{
  Eigen::Vector3d cp = Eigen::Vector3d::Zero(), cq = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < P.size(); ++i) { cp += P[i]; cq += Q[i]; }
  cp /= double(P.size());
  cq /= double(P.size());
  double r = 0.;
  for(std::size_t i = 0; i < P.size(); ++i) r += (s * R * (P[i] - cp) - (Q[i] - cq)).squaredNorm();
  return r;
}

template <typename K>
std::vector<typename K::Point_3> to_points(const std::vector<Eigen::Vector3d>& v)
{
  std::vector<typename K::Point_3> out;
  for(const auto& p : v) out.push_back(to_point<K>(p));
  return out;
}

Eigen::Matrix3d axis_angle(const Eigen::Vector3d& axis, double angle)
{
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

} // namespace

BOOST_AUTO_TEST_CASE_TEMPLATE(recovers_noiseless_similarity, K, Kernels)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> log_scale(std::log(0.1), std::log(10.)), ut(-10., 10.);
  double worst_R = 0., worst_s = 0., worst_t = 0., worst_R_loop = 0., worst_s_loop = 0.;
  for(int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d R = random_rotation(rng);
    const double s = std::exp(log_scale(rng));
    const Eigen::Vector3d t(ut(rng), ut(rng), ut(rng));
    const int n = 3 + trial % 30;
    const std::vector<Eigen::Vector3d> P = random_points(rng, n);
    std::vector<Eigen::Vector3d> Q;
    for(const auto& p : P) Q.push_back(s * R * p + t);
    const auto sp = to_points<K>(P), tp = to_points<K>(Q);

    // scale given by the caller
    const auto T = PMM::fit_similarity_transformation(sp, tp, PMM::parameters::scale(s));
    worst_R = (std::max)(worst_R, (rotation_of(T) - R).cwiseAbs().maxCoeff());
    worst_s = (std::max)(worst_s, std::abs(T.scale() - s) / s);
    worst_t = (std::max)(worst_t, (to_eigen(T.translation()) - t).norm() / (1. + t.norm()));
    for(int i = 0; i < n; ++i)
      BOOST_TEST((to_eigen(T(sp[i])) - Q[i]).norm() <= 1e-10 * (1. + Q[i].norm()));

    // the paper's loop rule: target edges are exactly scaled, so the rule gives s too
    const auto T2 = PMM::fit_similarity_transformation(sp, tp);
    worst_R_loop = (std::max)(worst_R_loop, (rotation_of(T2) - R).cwiseAbs().maxCoeff());
    worst_s_loop = (std::max)(worst_s_loop, std::abs(T2.scale() - s) / s);
    BOOST_TEST((to_eigen(T2.translation()) - t).norm() <= 1e-10 * (1. + t.norm()));
  }
  BOOST_TEST_MESSAGE("noiseless recovery: max |R-R0| " << worst_R << ", scale rel " << worst_s
                     << ", translation rel " << worst_t << "; loop rule: |R-R0| "
                     << worst_R_loop << ", scale rel " << worst_s_loop);
  BOOST_TEST(worst_R <= 1e-10);
  BOOST_TEST(worst_s <= 1e-10);
  BOOST_TEST(worst_t <= 1e-10);
  BOOST_TEST(worst_R_loop <= 1e-10);
  BOOST_TEST(worst_s_loop <= 1e-10);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(loop_scale_rule_is_length_ratio, K, Kernels)
{
  // the loop rule on a non-similar deformation: sum |e*| / sum |e| over the closed loop
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  const std::vector<Eigen::Vector3d> P = random_points(rng, 11);
  std::vector<Eigen::Vector3d> Q;
  for(const auto& p : P) Q.push_back(Eigen::Vector3d(2. * p[0], p[1] + u(rng), 0.5 * p[2]));
  double len = 0., len_star = 0.;
  for(std::size_t i = 0; i < P.size(); ++i) {
    const std::size_t j = (i + 1) % P.size();
    len += (P[j] - P[i]).norm();
    len_star += (Q[j] - Q[i]).norm();
  }
  const auto T = PMM::fit_similarity_transformation(to_points<K>(P), to_points<K>(Q));
  BOOST_TEST(std::abs(T.scale() - len_star / len) <= 1e-14 * len_star / len);
  // the centroid of the source is mapped onto the centroid of the target
  Eigen::Vector3d cp = Eigen::Vector3d::Zero(), cq = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < P.size(); ++i) { cp += P[i]; cq += Q[i]; }
  cp /= double(P.size());
  cq /= double(P.size());
  BOOST_TEST((to_eigen(T(to_point<K>(cp))) - cq).norm() <= 1e-13);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(noisy_matches_kabsch_and_is_locally_optimal, K, Kernels)
{
  std::mt19937 rng(99);
  std::normal_distribution<double> noise(0., 0.05);
  std::uniform_real_distribution<double> u(-1., 1.), small(-0.2, 0.2);
  double worst_kabsch = 0.;
  int violations = 0, n_checks = 0;
  for(int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d R0 = random_rotation(rng);
    const double s0 = 0.5 + trial * 0.2;
    const std::vector<Eigen::Vector3d> P = random_points(rng, 25);
    std::vector<Eigen::Vector3d> Q;
    for(const auto& p : P)
      Q.push_back(s0 * R0 * p + Eigen::Vector3d(1, 2, 3) +
                  s0 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    const auto T = PMM::fit_similarity_transformation(to_points<K>(P), to_points<K>(Q));
    const Eigen::Matrix3d R = rotation_of(T);
    worst_kabsch = (std::max)(worst_kabsch, (R - kabsch(P, Q)).cwiseAbs().maxCoeff());
    BOOST_TEST(std::abs(R.determinant() - 1.) <= 1e-12);

    // 1000 random perturbations (of 50 trials' worth of angles from 1e-4 to 0.2 rad)
    const double r = residual(R, T.scale(), P, Q);
    for(int k = 0; k < 50; ++k) {
      const Eigen::Vector3d axis(u(rng), u(rng), u(rng));
      const double angle = (k % 2 == 0) ? small(rng) : 1e-3 * small(rng);
      const Eigen::Matrix3d Rp = axis_angle(axis, angle) * R;
      ++n_checks;
      if(residual(Rp, T.scale(), P, Q) < r - 1e-12 * r) ++violations;
    }
  }
  BOOST_TEST_MESSAGE("noisy: max |R_horn - R_kabsch| = " << worst_kabsch << "; "
                     << violations << " of " << n_checks << " perturbed rotations were better");
  BOOST_TEST(worst_kabsch <= 1e-9);
  BOOST_TEST(n_checks == 1000);
  BOOST_TEST(violations == 0);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(never_returns_a_reflection, K, Kernels)
{
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0., 0.01);
  for(int trial = 0; trial < 20; ++trial) {
    const std::vector<Eigen::Vector3d> P = random_points(rng, 10 + trial);
    const Eigen::Matrix3d R0 = random_rotation(rng);
    Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
    mirror(trial % 3, trial % 3) = -1.;
    std::vector<Eigen::Vector3d> Q;
    for(const auto& p : P)
      Q.push_back(R0 * mirror * p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    const auto T = PMM::fit_similarity_transformation(to_points<K>(P), to_points<K>(Q));
    const Eigen::Matrix3d R = rotation_of(T);
    BOOST_TEST(std::abs(R.determinant() - 1.) <= 1e-12);
    BOOST_TEST((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-12);
    // the best proper rotation (det-corrected Kabsch), not the mirror
    BOOST_TEST((R - kabsch(P, Q)).cwiseAbs().maxCoeff() <= 1e-9);
    BOOST_TEST(residual(R, T.scale(), P, Q) <= residual(R0, T.scale(), P, Q) * (1. + 1e-12));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(degenerate_configurations, K, Kernels)
{
  typedef typename K::Point_3 Point;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1., 1.);

  // one point: identity rotation, the point is mapped exactly (scale given)
  {
    std::vector<Point> p = {Point(1, 2, 3)}, q = {Point(-4, 5, 0.5)};
    const auto T = PMM::fit_similarity_transformation(p, q, PMM::parameters::scale(2.5));
    BOOST_TEST((rotation_of(T) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.);
    BOOST_TEST(T.scale() == 2.5);
    BOOST_TEST((to_eigen(T(p[0])) - to_eigen(q[0])).norm() <= 1e-14);
    // without scale, the loop rule divides by zero
    BOOST_CHECK_THROW(PMM::fit_similarity_transformation(p, q), PMM::Invalid_input);
  }
  // coincident source points (3 copies): identity rotation
  {
    std::vector<Point> p(3, Point(0.1, 0.7, 0.3)), q = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
    const auto T = PMM::fit_similarity_transformation(p, q, PMM::parameters::scale(1.));
    BOOST_TEST((rotation_of(T) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.);
  }
  // coincident target points: identity rotation, scale 1 from the loop rule
  {
    std::vector<Point> p = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)}, q(3, Point(4, 4, 4));
    const auto T = PMM::fit_similarity_transformation(p, q);
    BOOST_TEST((rotation_of(T) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.);
    BOOST_TEST(T.scale() == 1.);
    BOOST_TEST((to_eigen(T(Point(1. / 3, 1. / 3, 0))) - Eigen::Vector3d(4, 4, 4)).norm() <= 1e-14);
  }
  // two points: R maps p1 - p0 onto the direction of q1 - q0; both points are mapped exactly
  for(int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng));
    const Eigen::Vector3d q0(u(rng), u(rng), u(rng)), q1(u(rng), u(rng), u(rng));
    const std::vector<Point> p = {to_point<K>(p0), to_point<K>(p1)};
    const std::vector<Point> q = {to_point<K>(q0), to_point<K>(q1)};
    const auto T = PMM::fit_similarity_transformation(p, q);
    const Eigen::Matrix3d R = rotation_of(T);
    BOOST_TEST(std::abs(R.determinant() - 1.) <= 1e-12);
    BOOST_TEST(((R * (p1 - p0)).normalized() - (q1 - q0).normalized()).norm() <= 1e-10);
    BOOST_TEST(std::abs(T.scale() - (q1 - q0).norm() / (p1 - p0).norm()) <= 1e-12 * T.scale());
    BOOST_TEST((to_eigen(T(p[0])) - q0).norm() <= 1e-10);
    BOOST_TEST((to_eigen(T(p[1])) - q1).norm() <= 1e-10);
  }
  // collinear source, noisy non-collinear target: R d is along m = sum a_i (q_i - c_q), and no
  // rotation has a smaller residual
  for(int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng)), d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    std::vector<Eigen::Vector3d> P, Q;
    const Eigen::Matrix3d R0 = random_rotation(rng);
    for(int i = 0; i < 8; ++i) {
      P.push_back(c + (i - 3.3) * 0.2 * d);
      Q.push_back(R0 * P.back() + 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
    }
    const auto T = PMM::fit_similarity_transformation(to_points<K>(P), to_points<K>(Q));
    const Eigen::Matrix3d R = rotation_of(T);
    Eigen::Vector3d cp = Eigen::Vector3d::Zero(), cq = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < P.size(); ++i) { cp += P[i]; cq += Q[i]; }
    cp /= double(P.size());
    cq /= double(P.size());
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < P.size(); ++i) m += (P[i] - cp).dot(d) * (Q[i] - cq);
    BOOST_TEST(std::abs(R.determinant() - 1.) <= 1e-12);
    BOOST_TEST(((R * d) - m.normalized()).norm() <= 1e-8);
    const double r = residual(R, T.scale(), P, Q);
    for(int k = 0; k < 100; ++k) {
      const Eigen::Matrix3d Rk = random_rotation(rng);
      BOOST_TEST(r <= residual(Rk, T.scale(), P, Q) * (1. + 1e-12) + 1e-15);
    }
    // noiseless collinear target: every point is mapped exactly
    std::vector<Eigen::Vector3d> Q2;
    for(const auto& p : P) Q2.push_back(1.7 * R0 * p + Eigen::Vector3d(1, -1, 2));
    const auto T2 = PMM::fit_similarity_transformation(to_points<K>(P), to_points<K>(Q2));
    for(std::size_t i = 0; i < P.size(); ++i)
      BOOST_TEST((to_eigen(T2(to_point<K>(P[i]))) - Q2[i]).norm() <= 1e-10);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(error_paths, K, Kernels)
{
  typedef typename K::Point_3 Point;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Point> three = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0)};
  const std::vector<Point> two = {Point(0, 0, 0), Point(1, 0, 0)};
  const std::vector<Point> none;

  auto code_of = [](auto&& f) {
    try { f(); } catch(const PMM::Invalid_input& e) { return static_cast<int>(e.code()); }
    return -1;
  };
  const int degenerate = static_cast<int>(PMM::Error_code::DEGENERATE_INPUT);
  const int invalid_param = static_cast<int>(PMM::Error_code::INVALID_PARAMETER);

  BOOST_TEST(code_of([&] { PMM::fit_similarity_transformation(none, none); }) == degenerate);
  BOOST_TEST(code_of([&] { PMM::fit_similarity_transformation(three, two); }) == degenerate);
  BOOST_TEST(code_of([&] { PMM::fit_similarity_transformation(two, three); }) == degenerate);
  std::vector<Point> bad = three;
  bad[1] = Point(1, nan, 0);
  BOOST_TEST(code_of([&] { PMM::fit_similarity_transformation(bad, three); }) == degenerate);
  BOOST_TEST(code_of([&] { PMM::fit_similarity_transformation(three, bad); }) == degenerate);
  try {
    PMM::fit_similarity_transformation(three, bad);
  } catch(const PMM::Invalid_input& e) {
    BOOST_TEST(e.index() == 1u);
  }
  bad[1] = Point(inf, 0, 0);
  BOOST_TEST(code_of([&] { PMM::fit_similarity_transformation(bad, three); }) == degenerate);
  BOOST_TEST(code_of([&] {
               PMM::fit_similarity_transformation(three, three, PMM::parameters::scale(0.));
             }) == invalid_param);
  BOOST_TEST(code_of([&] {
               PMM::fit_similarity_transformation(three, three, PMM::parameters::scale(-2.));
             }) == invalid_param);
  BOOST_TEST(code_of([&] {
               PMM::fit_similarity_transformation(three, three, PMM::parameters::scale(nan));
             }) == invalid_param);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(transformation_algebra, K, Kernels)
{
  typedef typename K::Point_3 Point;
  typedef typename K::Vector_3 Vector;
  typedef PMM::Similarity_transformation_3<K> T3;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1., 1.);
  auto random_similarity = [&]() {
    const Eigen::Matrix3d R = random_rotation(rng);
    typename T3::Rotation_matrix Ra;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) Ra[i][j] = R(i, j);
    return T3(Ra, 0.5 + u(rng) * 0.4 + 1., Vector(u(rng), u(rng), u(rng)));
  };
  const T3 A = random_similarity(), B = random_similarity();
  const Point p(u(rng), u(rng), u(rng));
  const Vector v(u(rng), u(rng), u(rng)), w(u(rng), u(rng), u(rng));

  BOOST_TEST((to_eigen(T3::identity()(p)) - to_eigen(p)).norm() == 0.);
  BOOST_TEST((to_eigen(A.inverse()(A(p))) - to_eigen(p)).norm() <= 1e-14);
  BOOST_TEST((to_eigen((A * B)(p)) - to_eigen(A(B(p)))).norm() <= 1e-14);
  BOOST_TEST((to_eigen((A * A.inverse())(p)) - to_eigen(p)).norm() <= 1e-14);
  // vectors are not translated
  BOOST_TEST((to_eigen(A(v)) - (to_eigen(A(p + v)) - to_eigen(A(p)))).norm() <= 1e-14);
  // edge deviation is || s R e - e* ||
  BOOST_TEST(std::abs(A.edge_deviation(v, w) - (to_eigen(A(v)) - to_eigen(w)).norm()) <= 1e-15);
  BOOST_TEST(A.edge_deviation(v, A(v)) <= 1e-15);
  // the CGAL affine transformation is the same map
  BOOST_TEST((to_eigen(A.to_aff_transformation_3().transform(p)) - to_eigen(A(p))).norm() <= 1e-14);

  // geom_traits named parameter, alone and combined with scale
  const std::vector<Point> P = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1)};
  std::vector<Point> Q;
  for(const Point& q : P) Q.push_back(A(q));
  const auto T1 = PMM::fit_similarity_transformation(P, Q, CGAL::parameters::geom_traits(K()));
  const auto T2 = PMM::fit_similarity_transformation(
    P, Q, PMM::parameters::scale(A.scale(), CGAL::parameters::geom_traits(K())));
  static_assert(std::is_same<typename std::decay<decltype(T1)>::type, T3>::value, "kernel");
  for(const Point& q : P) {
    BOOST_TEST((to_eigen(T2(q)) - to_eigen(A(q))).norm() <= 1e-12);
    BOOST_TEST(std::abs(T1.scale() - A.scale()) <= 1e-12);
  }
}
