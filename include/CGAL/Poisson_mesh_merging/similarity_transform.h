// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// The similarity transformation T(p) = s R p + t of "Optimal Boundaries for Poisson Mesh
// Merging" (Section 4): the rotation is Horn's 1987 closed-form absolute orientation with unit
// quaternions, the scale is the ratio of the lengths of the target and source loops (or given by
// the caller), the translation maps the source centroid onto the target centroid.
//
// CGAL 5.5 has no absolute-orientation fit (its Aff_transformation_3 only applies a given
// transformation), hence this file. The eigenproblem is solved with Eigen's
// SelfAdjointEigenSolver.

#ifndef CGAL_POISSON_MESH_MERGING_SIMILARITY_TRANSFORM_H
#define CGAL_POISSON_MESH_MERGING_SIMILARITY_TRANSFORM_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/parameters.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// A similarity transformation of 3D space, `T(p) = s R p + t`, with `R` a proper rotation
/// (`det R = +1`), `s > 0` a uniform scale and `t` a translation.
///
/// All arithmetic is done in `double` (the coordinates of the kernel are converted with
/// `CGAL::to_double()`); the results are converted back to `Kernel::Point_3` / `Kernel::Vector_3`.
///
/// \tparam Kernel a model of `Kernel` (for example `CGAL::Simple_cartesian<double>` or
///         `CGAL::Exact_predicates_inexact_constructions_kernel`).
template <typename Kernel>
class Similarity_transformation_3
{
public:
  typedef Kernel Geom_traits;
  typedef typename Kernel::FT FT;
  typedef typename Kernel::Point_3 Point_3;
  typedef typename Kernel::Vector_3 Vector_3;
  /// The rotation, row major: `rotation()[i][j]` is the entry of row `i`, column `j`, so that
  /// `(R v)[i] = sum_j rotation()[i][j] * v[j]`.
  typedef std::array<std::array<double, 3>, 3> Rotation_matrix;

  /// the identity
  Similarity_transformation_3()
    : m_R{{{1., 0., 0.}, {0., 1., 0.}, {0., 0., 1.}}}, m_s(1.), m_t{0., 0., 0.}
  {}

  /// builds `p -> scale * rotation * p + translation`.
  /// \pre `rotation` is a rotation matrix (orthonormal, determinant +1) and `scale > 0`
  Similarity_transformation_3(const Rotation_matrix& rotation, double scale,
                              const std::array<double, 3>& translation)
    : m_R(rotation), m_s(scale), m_t(translation)
  {}

  /// builds `p -> scale * rotation * p + translation`.
  /// \pre `rotation` is a rotation matrix (orthonormal, determinant +1) and `scale > 0`
  Similarity_transformation_3(const Rotation_matrix& rotation, double scale,
                              const Vector_3& translation)
    : m_R(rotation), m_s(scale),
      m_t{CGAL::to_double(translation.x()), CGAL::to_double(translation.y()),
          CGAL::to_double(translation.z())}
  {}

  /// returns the identity transformation
  static Similarity_transformation_3 identity() { return Similarity_transformation_3(); }

  /// returns the rotation `R` (row major, see `Rotation_matrix`)
  const Rotation_matrix& rotation() const { return m_R; }
  /// returns the scale `s`
  double scale() const { return m_s; }
  /// returns the translation `t`
  Vector_3 translation() const { return Vector_3(m_t[0], m_t[1], m_t[2]); }
  /// returns the translation `t` as three doubles
  const std::array<double, 3>& translation_array() const { return m_t; }

  /// returns `s R p + t`
  Point_3 operator()(const Point_3& p) const
  {
    const std::array<double, 3> v = apply_linear(CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                                 CGAL::to_double(p.z()));
    return Point_3(v[0] + m_t[0], v[1] + m_t[1], v[2] + m_t[2]);
  }

  /// returns `s R v` (vectors are not translated)
  Vector_3 operator()(const Vector_3& v) const
  {
    const std::array<double, 3> w = apply_linear(CGAL::to_double(v.x()), CGAL::to_double(v.y()),
                                                 CGAL::to_double(v.z()));
    return Vector_3(w[0], w[1], w[2]);
  }

  /// returns `|| s R e - e_star ||`, the deviation of the edge vector `e` from the edge vector
  /// `e_star` it should become: the per-edge term of the paper's energy (equation 2) before the
  /// multiplication by `length(e)`. The translation cancels for edge vectors.
  double edge_deviation(const Vector_3& e, const Vector_3& e_star) const
  {
    const std::array<double, 3> w = apply_linear(CGAL::to_double(e.x()), CGAL::to_double(e.y()),
                                                 CGAL::to_double(e.z()));
    const double dx = w[0] - CGAL::to_double(e_star.x());
    const double dy = w[1] - CGAL::to_double(e_star.y());
    const double dz = w[2] - CGAL::to_double(e_star.z());
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }

  /// returns the inverse transformation `q -> (1/s) R^T (q - t)`
  Similarity_transformation_3 inverse() const
  {
    Rotation_matrix Rt;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j) Rt[i][j] = m_R[j][i];
    const double inv_s = 1. / m_s;
    std::array<double, 3> t;
    for(int i = 0; i < 3; ++i)
      t[i] = -inv_s * (Rt[i][0] * m_t[0] + Rt[i][1] * m_t[1] + Rt[i][2] * m_t[2]);
    return Similarity_transformation_3(Rt, inv_s, t);
  }

  /// returns the composition `this o other`: `p -> (*this)(other(p))`
  Similarity_transformation_3 operator*(const Similarity_transformation_3& other) const
  {
    Rotation_matrix R;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        R[i][j] = m_R[i][0] * other.m_R[0][j] + m_R[i][1] * other.m_R[1][j] +
                  m_R[i][2] * other.m_R[2][j];
    const std::array<double, 3> v = apply_linear(other.m_t[0], other.m_t[1], other.m_t[2]);
    std::array<double, 3> t = {v[0] + m_t[0], v[1] + m_t[1], v[2] + m_t[2]};
    return Similarity_transformation_3(R, m_s * other.m_s, t);
  }

  /// returns the same transformation as a `Kernel::Aff_transformation_3`
  typename Kernel::Aff_transformation_3 to_aff_transformation_3() const
  {
    return typename Kernel::Aff_transformation_3(
      m_s * m_R[0][0], m_s * m_R[0][1], m_s * m_R[0][2], m_t[0],
      m_s * m_R[1][0], m_s * m_R[1][1], m_s * m_R[1][2], m_t[1],
      m_s * m_R[2][0], m_s * m_R[2][1], m_s * m_R[2][2], m_t[2], 1.);
  }

private:
  std::array<double, 3> apply_linear(double x, double y, double z) const
  {
    return {m_s * (m_R[0][0] * x + m_R[0][1] * y + m_R[0][2] * z),
            m_s * (m_R[1][0] * x + m_R[1][1] * y + m_R[1][2] * z),
            m_s * (m_R[2][0] * x + m_R[2][1] * y + m_R[2][2] * z)};
  }

  Rotation_matrix m_R;
  double m_s;
  std::array<double, 3> m_t;
};

#ifndef DOXYGEN_RUNNING
namespace internal {

template <typename PointRange>
void read_points_as_double(const PointRange& points, std::vector<Eigen::Vector3d>& out,
                           const char* which)
{
  out.clear();
  std::size_t index = 0;
  for(const auto& p : points) {
    Eigen::Vector3d v(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    if(!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      throw Invalid_input(Error_code::DEGENERATE_INPUT,
                          std::string("fit_similarity_transformation(): the ") + which +
                            " point " + std::to_string(index) +
                            " has a non-finite coordinate; pass finite points",
                          index);
    out.push_back(v);
    ++index;
  }
}

// Horn 1987, "Closed-form solution of absolute orientation using unit quaternions": the
// rotation maximising sum_i q'_i . R p'_i (p', q' centred) is given by the unit eigenvector of
// the largest eigenvalue of the symmetric 4x4 matrix N built from M = sum_i p'_i q'_i^T.
// A unit quaternion always gives a proper rotation, so no reflection can come out.
inline Eigen::Matrix3d horn_rotation(const Eigen::Matrix3d& M)
{
  const double Sxx = M(0, 0), Sxy = M(0, 1), Sxz = M(0, 2);
  const double Syx = M(1, 0), Syy = M(1, 1), Syz = M(1, 2);
  const double Szx = M(2, 0), Szy = M(2, 1), Szz = M(2, 2);
  Eigen::Matrix4d N;
  N << Sxx + Syy + Szz, Syz - Szy,        Szx - Sxz,        Sxy - Syx,
       Syz - Szy,       Sxx - Syy - Szz,  Sxy + Syx,        Szx + Sxz,
       Szx - Sxz,       Sxy + Syx,       -Sxx + Syy - Szz,  Syz + Szy,
       Sxy - Syx,       Szx + Sxz,        Syz + Szy,       -Sxx - Syy + Szz;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(N);
  // eigenvalues are sorted in increasing order: the last column is the maximiser
  Eigen::Vector4d q = solver.eigenvectors().col(3);
  q.normalize();
  const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]); // (w, x, y, z)
  return quat.toRotationMatrix();
}

} // namespace internal
#endif

/// \ingroup PkgPoissonMeshMergingRef
/// computes the similarity transformation `T(p) = s R p + t` that best maps `source_points`
/// onto `target_points` (`target_points[i] ≈ T(source_points[i])`), as in Section 4 of the paper:
///
/// - `R` is Horn's (1987) closed-form least-squares rotation computed with unit quaternions
///   about the centroids (unweighted): it maximises `sum_i (q_i - c_q) . R (p_i - c_p)`, hence
///   minimises `sum_i || s R (p_i - c_p) - (q_i - c_q) ||^2` for any fixed `s > 0`. It is always a
///   proper rotation (`det R = +1`), never a reflection, even for mirrored inputs.
/// - `s` is the named parameter `scale` if given; otherwise the paper's rule: the points are the
///   consecutive vertices of a *closed* loop (the last point is joined to the first), and
///   `s = sum |e*| / sum |e|` over the loop's edges (`e` source edge vectors, `e*` target ones).
/// - `t = c_q - s R c_p` (`c_p`, `c_q` the centroids), so that the centroids correspond exactly.
///
/// Degenerate configurations:
/// - if all source points coincide or all target points coincide (in particular for a single
///   point), every rotation is optimal and `R` is the identity; if all target points coincide
///   and no `scale` is given, the loop rule would give `s = 0`, which is not a similarity: `s = 1`
///   is returned instead (then `T` maps the source centroid onto the common target point);
/// - if the source points are collinear (in particular for two points) along a unit direction
///   `d` (`p_i - c_p = a_i d`), the rotation about `d` is not determined. The returned `R` is one
///   of the optimal ones: it maps `d` onto the direction of `m = sum_i a_i (q_i - c_q)`
///   (`R d = m / |m|`; for two points, `R (p_1 - p_0)` points along `q_1 - q_0`) and the residual
///   `sum_i || s R (p_i - c_p) - (q_i - c_q) ||^2` is minimal over all rotations.
///
/// \tparam PointRange1 a model of `ConstRange` whose value type is a point type of a CGAL kernel
/// \tparam PointRange2 same as `PointRange1`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param source_points the points `p_i` (if no `scale` is given: the consecutive vertices of a
///        closed loop, the first point not repeated at the end)
/// \param target_points the points `q_i`, in the same order and of the same number
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{scale}
///     \cgalParamDescription{the scale `s`, in `CGAL::Poisson_mesh_merging::parameters`}
///     \cgalParamType{`double`, finite and positive}
///     \cgalParamDefault{the loop-length ratio `sum |e*| / sum |e|`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class; only its type is used}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{`CGAL::Kernel_traits<value type of PointRange1>::Kernel`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the transformation, a `Similarity_transformation_3<GT>`
///
/// \throws Invalid_input with `Error_code::DEGENERATE_INPUT` if the ranges are empty or of
///         different sizes (index: the smaller size), if a coordinate is not finite (index: that
///         point), or if no `scale` is given and all source points coincide (the loop rule
///         divides by zero: pass `scale`);
///         with `Error_code::INVALID_PARAMETER` if the given `scale` is not finite and positive.
template <typename PointRange1, typename PointRange2,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
Similarity_transformation_3<GT>
#else
Similarity_transformation_3<typename CGAL::internal_np::Lookup_named_param_def<
  CGAL::internal_np::geom_traits_t, NamedParameters,
  typename CGAL::Kernel_traits<typename std::iterator_traits<
    decltype(std::begin(std::declval<const PointRange1&>()))>::value_type>::Kernel>::type>
#endif
fit_similarity_transformation(const PointRange1& source_points,
                              const PointRange2& target_points,
                              const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename std::iterator_traits<
    decltype(std::begin(std::declval<const PointRange1&>()))>::value_type Point;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::geom_traits_t, NamedParameters,
    typename CGAL::Kernel_traits<Point>::Kernel>::type GT;
  typedef Similarity_transformation_3<GT> Result;

  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;

  std::vector<Eigen::Vector3d> P, Q;
  internal::read_points_as_double(source_points, P, "source");
  internal::read_points_as_double(target_points, Q, "target");
  if(P.empty() || Q.empty())
    throw Invalid_input(Error_code::DEGENERATE_INPUT,
                        "fit_similarity_transformation(): the point ranges are empty; pass at "
                        "least one pair of corresponding points", 0);
  if(P.size() != Q.size())
    throw Invalid_input(Error_code::DEGENERATE_INPUT,
                        "fit_similarity_transformation(): " + std::to_string(P.size()) +
                          " source points but " + std::to_string(Q.size()) +
                          " target points; pass ranges of equal size",
                        (std::min)(P.size(), Q.size()));
  const std::size_t n = P.size();

  // scale
  double s = 1.;
  const bool scale_given =
    !is_default_parameter<NamedParameters, internal_np::scale_t>::value;
  if(scale_given) {
    s = static_cast<double>(choose_parameter(get_parameter(np, internal_np::scale), 1.));
    if(!std::isfinite(s) || !(s > 0.))
      throw Invalid_input(Error_code::INVALID_PARAMETER,
                          "fit_similarity_transformation(): the named parameter scale is " +
                            std::to_string(s) + "; pass a finite positive scale");
  }
  else {
    double len = 0., len_star = 0.;
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1 == n) ? 0 : i + 1;
      len += (P[j] - P[i]).norm();
      len_star += (Q[j] - Q[i]).norm();
    }
    if(!(len > 0.))
      throw Invalid_input(Error_code::DEGENERATE_INPUT,
                          "fit_similarity_transformation(): all source points coincide, so the "
                          "loop-length scale rule sum|e*|/sum|e| is undefined; pass "
                          "PMM::parameters::scale(s)");
    s = len_star / len;
    if(!std::isfinite(s))
      throw Invalid_input(Error_code::DEGENERATE_INPUT,
                          "fit_similarity_transformation(): the loop-length scale overflows; "
                          "rescale the input or pass PMM::parameters::scale(s)");
    if(!(s > 0.)) s = 1.; // all target points coincide: any scale is as good; keep 1
  }

  // centroids and cross-covariance
  Eigen::Vector3d cp = Eigen::Vector3d::Zero(), cq = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < n; ++i) { cp += P[i]; cq += Q[i]; }
  cp /= double(n);
  cq /= double(n);

  double max_abs_p = 0., max_abs_q = 0., spread_p = 0., spread_q = 0.;
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a = P[i] - cp, b = Q[i] - cq;
    M += a * b.transpose();
    max_abs_p = (std::max)(max_abs_p, P[i].cwiseAbs().maxCoeff());
    max_abs_q = (std::max)(max_abs_q, Q[i].cwiseAbs().maxCoeff());
    spread_p = (std::max)(spread_p, a.cwiseAbs().maxCoeff());
    spread_q = (std::max)(spread_q, b.cwiseAbs().maxCoeff());
  }

  // coincident points (up to the rounding of the centroid): every rotation is optimal
  const double tiny = 64. * std::numeric_limits<double>::epsilon();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if(spread_p > tiny * max_abs_p && spread_q > tiny * max_abs_q)
    R = internal::horn_rotation(M);

  const Eigen::Vector3d t = cq - s * (R * cp);
  typename Result::Rotation_matrix Ra;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) Ra[i][j] = R(i, j);
  return Result(Ra, s, std::array<double, 3>{t[0], t[1], t[2]});
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_SIMILARITY_TRANSFORM_H
