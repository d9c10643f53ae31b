// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// The mesh-independent core of dual Laplacian editing (Au, Tai, Liu, Fu, TVCG 2006) on an
// indexed triangle set: the sparse least-squares system, its one-time factorisation and the
// fixed-point iteration that rotates the dual Laplacian coordinates with the surface. Also a
// small absolute-orientation fit (Horn 1987 / Umeyama 1991) used for the initial guess.
//
// Written by hand because no library has it: CGAL's Surface_mesh_deformation is a primal
// (SR-)ARAP deformer; Eigen supplies the sparse algebra, `Spd_factorization` (CHOLMOD or Eigen)
// the factorisation.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_DUAL_LAPLACIAN_SOLVER_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_DUAL_LAPLACIAN_SOLVER_H

#include <CGAL/Poisson_mesh_merging/internal/geometry.h>
#include <CGAL/Poisson_mesh_merging/internal/sparse_solver.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

struct Dual_laplacian_iteration_report
{
  std::size_t iterations = 0;
  double last_step = 0.;          // absolute: max vertex displacement of the last iteration
  bool converged = false;
  double relative_residual = 0.;  // ||L D x - s R delta|| / ||s delta|| at the end
  double solve_seconds = 0.;
};

// The faces across each edge of each triangle of `faces` (vertex indices below `nv`): for slot
// 3f + k (the edge from faces[f][k] to faces[f][(k + 1) % 3]), the other faces with an edge
// between the same two vertices, in across[start[3f + k] .. start[3f + k + 1]), by increasing
// (face, edge): one on a manifold edge, none on a border edge, several on a non-manifold one
// (a face is named once per such edge it has). The edges' corners (f, k) are bucketed by their
// smaller vertex (a counting sort), then sorted in each bucket by (larger vertex, f, k): the
// order of one sort of all the corners, without sorting them all (a bucket holds a few corners)
// nor keeping a list per slot.
inline void faces_across_edges(const std::vector<std::array<std::size_t, 3> >& faces, std::size_t nv,
                               std::vector<std::size_t>& start, std::vector<std::size_t>& across)
{
  const std::size_t nf = faces.size();
  auto ends = [&](std::size_t f, std::size_t k) {
    const std::size_t a = faces[f][k], b = faces[f][(k + 1) % 3];
    return std::make_pair((std::min)(a, b), (std::max)(a, b));
  };
  std::vector<std::size_t> first(nv + 1, 0);
  for(std::size_t f = 0; f < nf; ++f)
    for(std::size_t k = 0; k < 3; ++k) ++first[ends(f, k).first + 1];
  for(std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  struct Corner { std::size_t low, high, slot; };
  std::vector<Corner> corners(3 * nf);
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for(std::size_t f = 0; f < nf; ++f)
      for(std::size_t k = 0; k < 3; ++k) {
        const auto e = ends(f, k);
        corners[fill[e.first]++] = Corner{e.first, e.second, 3 * f + k};
      }
  }
  for(std::size_t v = 0; v < nv; ++v)
    std::sort(corners.begin() + std::ptrdiff_t(first[v]), corners.begin() + std::ptrdiff_t(first[v + 1]),
              [](const Corner& x, const Corner& y) { return x.high < y.high || (x.high == y.high && x.slot < y.slot); });
  // the corners of one edge are consecutive: each names the faces of the others
  start.assign(3 * nf + 1, 0);
  auto for_each_pair = [&](auto&& visit) {
    for(std::size_t i = 0; i < corners.size();) {
      std::size_t j = i;
      while(j < corners.size() && corners[j].low == corners[i].low && corners[j].high == corners[i].high) ++j;
      for(std::size_t a = i; a < j; ++a)
        for(std::size_t b = i; b < j; ++b)
          if(a != b && corners[a].slot / 3 != corners[b].slot / 3) visit(corners[a].slot, corners[b].slot / 3);
      i = j;
    }
  };
  for_each_pair([&](std::size_t slot, std::size_t) { ++start[slot + 1]; });
  for(std::size_t i = 0; i < 3 * nf; ++i) start[i + 1] += start[i];
  across.assign(start.back(), 0);
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for_each_pair([&](std::size_t slot, std::size_t face) { across[next[slot]++] = face; });
}

/// The dual Laplacian system of a triangle set with fixed (hard-constrained) vertices.
///
/// Unknowns: the free vertices. One row per face `f` (dual vertex `c_f = D_f x`, its centroid).
/// Each dual vertex has three neighbour slots, one per edge (the centroid of the face across the
/// edge, or the edge midpoint on a border edge of the set: see the constructor); the dual Laplacian
/// coordinate `c_f - mean(slots)` is encoded as in Au et al. 2006: barycentric weights `w_fk` of the
/// projection of `c_f` on the plane of its slots (rotation invariant) and the height `h_f` along the
/// unit normal `n_f` of that plane. The rows `(D_f - sum_k w_fk slot_k) x = s h_f n_f(x)` have a fixed
/// matrix; each iteration recomputes the normals `n_f` from the current surface (so the coordinates
/// rotate with it, and only their normal part is scaled by `s`) and solves the least-squares system.
/// For a similarity of scale `s` the image of the rest surface is an exact fixed point.
/// The normal matrix `A = M_U^T M_U` is factored once (`Spd_factorization`: CHOLMOD or Eigen); each
/// iteration is a back-substitution with three right-hand sides. If `A` is numerically singular
/// (connectivity that leaves some free vertex undetermined), a proximal term `mu ||x - x_prev||^2`
/// with a tiny `mu` is added: the fixed points are the same least-squares solutions, and the
/// undetermined directions keep their initial values.
class Dual_laplacian_system
{
public:
  using Vec3 = Eigen::Vector3d;
  using SpMat = Eigen::SparseMatrix<double>;

  /// below this reciprocal condition number the normal matrix is taken as singular (its
  /// factorisation would amplify rounding by more than 1e10) and regularised
  static constexpr double min_reciprocal_condition = 1e-10;
  /// `mu` relative to the largest diagonal entry: far above rounding, far below the entries
  static constexpr double regularization = 1e-6;

  /// `faces`: vertex index triples (indices in [0, n)); `fixed[v]`: whether vertex v is constrained;
  /// `rest[v]`: rest positions; `outside[{a, b}]`: for a border edge run from `a` to `b` by its
  /// face, a fixed point of the surface that goes on beyond it (see the constructor's comments);
  /// `row_weight[f]` (empty: all 1): the weight of face f's coordinate in the least squares;
  /// `elimination_rank[v]` (empty: CHOLMOD's AMD ordering): the free vertices are eliminated by
  /// increasing rank (`Spd_factorization::compute()`).
  Dual_laplacian_system(const std::vector<std::array<std::size_t, 3> >& faces,
                        const std::vector<bool>& fixed,
                        const std::vector<Vec3>& rest,
                        const std::map<std::pair<std::size_t, std::size_t>, Vec3>& outside = {},
                        const std::vector<double>& row_weight = {},
                        const std::vector<std::size_t>& elimination_rank = {})
    : m_faces(faces), m_fixed(fixed)
  {
    CGAL_precondition(row_weight.empty() || row_weight.size() == faces.size());
    CGAL_precondition(elimination_rank.empty() || elimination_rank.size() == rest.size());
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t nv = rest.size(), nf = faces.size();
    m_col.assign(nv, 0);
    std::vector<std::size_t> free_vertices;
    for(std::size_t v = 0; v < nv; ++v) {
      if(fixed[v]) m_col[v] = m_nc++;
      else free_vertices.push_back(v);
    }
    // the unknowns in the order given (the factorisation then keeps it), else by vertex index
    if(!elimination_rank.empty())
      std::stable_sort(free_vertices.begin(), free_vertices.end(),
                       [&](std::size_t a, std::size_t b) { return elimination_rank[a] < elimination_rank[b]; });
    for(std::size_t v : free_vertices) m_col[v] = m_nu++;

    // face adjacency through shared edges: for each face and each of its edges (slot 3f + k), the
    // other faces of the set on that edge (one on a manifold edge, none on a border edge), in
    // across_face[across_start[3f + k] .. across_start[3f + k + 1]) (faces_across_edges())
    std::vector<std::size_t> across_start, across_face;
    faces_across_edges(faces, nv, across_start, across_face);

    // Neighbour slots of each dual vertex (face), one per edge: the centroid of the face across
    // the edge (the mean of them on a non-manifold edge) or, on a border edge of the set, the edge
    // midpoint (a "ghost" dual vertex, fixed by the hard constraints). Without the ghosts, L_dual
    // annihilates a translation of the dual mesh, and on connectivities where a vertex set meets
    // every triangle exactly once (e.g. the valence-4 vertices of a grid with alternating
    // diagonals) that translation is a primal motion which leaves the border in place: the system
    // would be singular. A slot is a linear combination of vertices.
    // A border edge with a point `outside` it instead has a constant slot: that point when
    // deforming, and at rest the reflection of the face's centroid across the edge, in the face's
    // plane. So the rest coordinate says "the surface goes on flat across this edge", and the
    // deformed face is pulled into the plane of its neighbours and of the surface beyond the edge:
    // the region leaves its border tangent to that surface, not only through its positions.
    m_slot_start.assign(1, 0);
    m_constant_slots.assign(nf, -1);
    m_slot_face.assign(3 * nf, -1);
    for(std::size_t f = 0; f < nf; ++f)
      for(std::size_t k = 0; k < 3; ++k) {
        const auto g = boost::make_iterator_range(across_face.data() + across_start[3 * f + k],
                                                  across_face.data() + across_start[3 * f + k + 1]);
        const std::size_t a = faces[f][k], b = faces[f][(k + 1) % 3];
        const auto out = g.empty() ? outside.find({a, b}) : outside.end();
        if(out != outside.end()) {
          if(m_constant_slots[f] < 0) {
            m_constant_slots[f] = int(m_constant.size());
            m_constant_rest.push_back({Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
            m_constant.push_back({Vec3::Zero(), Vec3::Zero(), Vec3::Zero()});
          }
          const std::size_t cf = std::size_t(m_constant_slots[f]);
          const Vec3 c = (rest[faces[f][0]] + rest[faces[f][1]] + rest[faces[f][2]]) / 3.;
          const Vec3 e = rest[b] - rest[a];
          const double l2 = e.squaredNorm();
          const Vec3 foot = rest[a] + (l2 > 0. ? (c - rest[a]).dot(e) / l2 : 0.5) * e;
          m_constant_rest[cf][k] = 2. * foot - c;
          m_constant[cf][k] = out->second;
        } else if(g.size() == 1) {
          m_slot_face[3 * f + k] = int(*g.begin());
          continue; // its terms are the face's vertices (slot_terms())
        } else if(g.empty()) {
          m_slot_terms.emplace_back(a, 0.5);
          m_slot_terms.emplace_back(b, 0.5);
        } else {
          const double w = 1. / (3. * double(g.size()));
          for(std::size_t h : g)
            for(int l = 0; l < 3; ++l) m_slot_terms.emplace_back(faces[h][l], w);
        }
        m_slot_face[3 * f + k] = -1 - int(m_slot_start.size() - 1);
        m_slot_start.push_back(m_slot_terms.size());
      }

    // Au et al.'s encoding of the dual Laplacian coordinate: the rest centroid c_f is written as
    // its projection on the plane of its three slots, in barycentric coordinates w_fk of the slots
    // (rotation invariant, linear in x), plus h_f times the unit normal n_f of that plane. So the
    // rows are (D_f - sum_k w_fk slot_k) x = s h_f n_f(x): only the normals depend on the current
    // surface; the matrix is fixed. For a similarity of scale s the rest solution maps exactly.
    std::vector<Eigen::Triplet<double> > tu, tc;
    tu.reserve(12 * nf);
    m_height.assign(nf, 0.);
    double rest_delta2 = 0.;
    m_row_weight = row_weight.empty() ? std::vector<double>(nf, 1.) : row_weight;
    for(std::size_t f = 0; f < nf; ++f) {
      const std::size_t row = f;
      const double rw = m_row_weight[f]; // the row and its right-hand side are scaled by it
      auto add = [&](std::size_t v, double w) {
        if(fixed[v]) tc.emplace_back(int(row), int(m_col[v]), rw * w);
        else tu.emplace_back(int(row), int(m_col[v]), rw * w);
      };
      const Vec3 c = (rest[faces[f][0]] + rest[faces[f][1]] + rest[faces[f][2]]) / 3.;
      std::array<Vec3, 3> p = slot_positions(rest, f, m_constant_rest);
      rest_delta2 += rw * rw * (c - (p[0] + p[1] + p[2]) / 3.).squaredNorm();
      const Vec3 cr = (p[1] - p[0]).cross(p[2] - p[0]);
      const double l2 = (std::max)({(p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(),
                                    (p[0] - p[2]).squaredNorm()});
      std::array<double, 3> w = {1. / 3., 1. / 3., 1. / 3.};
      if(cr.norm() > degenerate_triangle_ratio * l2) {
        const Vec3 n = cr.normalized();
        m_height[f] = (c - p[0]).dot(n);
        const Vec3 q = c - m_height[f] * n; // projection on the plane of the slots
        const double area2 = cr.norm();
        w[0] = (p[1] - q).cross(p[2] - q).dot(n) / area2;
        w[1] = (p[2] - q).cross(p[0] - q).dot(n) / area2;
        w[2] = 1. - w[0] - w[1];
      } // else: collinear slots, the coordinate is dropped (height 0, centroid weights)
      for(int k = 0; k < 3; ++k) add(faces[f][k], 1. / 3.);
      for(std::size_t k = 0; k < 3; ++k)
        slot_terms(f, k, [&](std::size_t v, double weight) { add(v, -w[k] * weight); });
      // the constant slots move to the right-hand side: (D_f - sum_k w_k slot_k) x = s h n + sum_k w_k g_k
      const std::array<Vec3, 3>& g = constants(m_constant, f);
      m_row_constant.push_back(rw * (w[0] * g[0] + w[1] * g[1] + w[2] * g[2]));
    }
    decltype(across_face)().swap(across_face);
    decltype(across_start)().swap(across_start);
    m_rest_delta_norm = std::sqrt(rest_delta2);
    const int nr = int(nf);
    m_MU.resize(nr, int(m_nu));
    m_MU.setFromTriplets(tu.begin(), tu.end()); // duplicates are summed
    decltype(tu)().swap(tu);
    m_MC.resize(nr, int(m_nc));
    m_MC.setFromTriplets(tc.begin(), tc.end());
    decltype(tc)().swap(tc);
    m_normal.resize(nf);
    for(std::size_t f = 0; f < nf; ++f) m_normal[f] = current_normal(rest, f, Vec3::Zero(), m_constant_rest);

    // normal matrix, factored once
    if(m_nu > 0) {
      SpMat A = lower_triangle(SpMat(m_MU.transpose()) * m_MU);
      double max_diag = 0.;
      for(int i = 0; i < A.rows(); ++i) max_diag = (std::max)(max_diag, A.coeff(i, i));
      const bool given_order = !elimination_rank.empty();
      bool ok = m_factorization.compute(A, given_order) && max_diag > 0. &&
                m_factorization.reciprocal_condition() > min_reciprocal_condition;
      if(!ok) {
        m_mu = regularization * (max_diag > 0. ? max_diag : 1.);
        SpMat I(A.rows(), A.cols());
        I.setIdentity();
        SpMat Ar = A + m_mu * I;
        m_factorization.compute(Ar, given_order);
      }
      m_factorization_ok = m_factorization.ok();
    }
    m_factorization_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  bool factorization_ok() const { return m_factorization_ok; }
  bool is_regularized() const { return m_mu > 0.; }
  double factorization_seconds() const { return m_factorization_seconds; }

  /// how many previous steps the Anderson acceleration of `iterate()` combines (0: the plain
  /// fixed-point iteration)
  static constexpr std::size_t anderson_depth = 10;

  /// iterates from `x` (fixed vertices already at their targets, others at the initial guess) with
  /// the Laplacian coordinates scaled by `s`, until the largest vertex displacement of a plain step
  /// (one solve from the current iterate: its distance to the fixed point, to first order) is at
  /// most `tol` or `max_iterations` solves were done. `x` holds the result: the last plain step.
  ///
  /// The fixed-point map `G` (normals of the current surface, then the solve) converges linearly
  /// and slowly (a 126K-vertex region still moves by 8e-5 of its size at the 50th step). With
  /// `depth` > 0, each next iterate is Anderson's extrapolation (type II, as Walker & Ni 2011)
  /// of the last `depth + 1` steps: `G(x_k) - dG gamma`, `gamma` minimising `|F_k - dF gamma|`
  /// over the differences of the previous residuals `F = G(x) - x` and images; the same fixed
  /// point (the test compares it to the plain iteration's), in several times fewer solves. When
  /// a residual grows past twice the smallest one seen, the history is dropped and the plain
  /// step taken (the extrapolation left the basin where the map is nearly linear).
  /// Written by hand: Eigen has no fixed-point accelerator.
  Dual_laplacian_iteration_report iterate(std::vector<Vec3>& x, double s,
                                          std::size_t max_iterations, double tol,
                                          std::size_t depth = anderson_depth) const
  {
    Dual_laplacian_iteration_report rep;
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t nv = x.size();
    Eigen::MatrixXd XC(m_nc, 3), XU(m_nu, 3);
    for(std::size_t v = 0; v < nv; ++v) {
      if(m_fixed[v]) XC.row(m_col[v]) = x[v].transpose();
      else XU.row(m_col[v]) = x[v].transpose();
    }
    const Fixed_rows fixed_part = fixed_rows(XC); // constant over the iterations
    std::vector<Vec3> normal = m_normal, targets; // (the centroids first: normal_targets())
    if(m_nu == 0) {
      rep.converged = true;
    }
    const Eigen::Index n = Eigen::Index(3 * m_nu);
    // The ring buffers of the differences, in single precision: they only steer the
    // extrapolation (the result is a plain step, and the test is on that step), so rounding them
    // to 7 digits changes the path a little, not the fixed point; at depth 10 they were the
    // iteration's largest arrays (480 bytes a free vertex in double, 60 MB for a 126K-vertex
    // region). The Gram matrix of dF is summed in double, each entry once (when its newer
    // column is written), the extrapolation's correction dG gamma in single precision.
    Eigen::MatrixXf dF(n, Eigen::Index(depth)), dG(n, Eigen::Index(depth));
    Eigen::MatrixXd gram_all = Eigen::MatrixXd::Zero(Eigen::Index(depth), Eigen::Index(depth));
    Eigen::VectorXf correction(depth > 0 ? n : 0);
    // the iterations' arrays, allocated once (and the solve's, `solve_into()`): a 126K-vertex
    // region's take 3 MB each, and with glibc's default allocator settings fresh ones each solve
    // were faulted in and zeroed page by page again (CLI merge of that region, MALLOC_TOP_PAD_ set
    // so that `keep_freed_memory()` is not applied: 1.35M page faults, 0.99M now; 27.4 -> 24.0 s).
    // The residual F = G - X goes into the right-hand side's array, free once it is solved.
    Eigen::MatrixXd rhs(m_nu, 3), G(m_nu, 3), F_prev, G_prev;
    Eigen::MatrixXd& F = rhs;
    std::size_t stored = 0, next = 0; // columns filled, column written next
    double smallest = (std::numeric_limits<double>::infinity)();
    auto write_back = [&] {
      for(std::size_t v = 0; v < nv; ++v)
        if(!m_fixed[v]) x[v] = XU.row(m_col[v]).transpose();
    };
    auto flat = [n](const Eigen::MatrixXd& M) { return Eigen::Map<const Eigen::VectorXd>(M.data(), n); };
    while(m_nu > 0 && rep.iterations < max_iterations) {
      rows_transposed_times(x, s, fixed_part, normal, targets, rhs);
      if(m_mu > 0.) rhs += m_mu * XU;
      m_factorization.solve_into(rhs, G);
      if(!G.allFinite()) break;
      ++rep.iterations;
      F = G - XU;
      rep.last_step = std::sqrt(F.rowwise().squaredNorm().maxCoeff());
      if(rep.last_step <= tol || rep.iterations == max_iterations || depth == 0) {
        XU = G; // the plain step
        write_back();
        if(rep.last_step <= tol) { rep.converged = true; break; }
        continue;
      }
      const double size = F.norm();
      const bool restart = size > 2. * smallest;
      if(restart) stored = next = 0; // from the plain step
      smallest = (std::min)(smallest, size);
      if(F_prev.size() != 0 && !restart) {
        const Eigen::Index c = Eigen::Index(next);
        dF.col(c) = (flat(F) - flat(F_prev)).cast<float>();
        dG.col(c) = (flat(G) - flat(G_prev)).cast<float>();
        next = (next + 1) % depth;
        stored = (std::min)(stored + 1, depth);
        for(Eigen::Index j = 0; j < Eigen::Index(stored); ++j) // the columns filled
          gram_all(c, j) = gram_all(j, c) = dF.col(c).cast<double>().dot(dF.col(j).cast<double>());
      }
      F_prev = F;
      G_prev = G;
      if(stored == 0) XU = G;
      else {
        const Eigen::Index m = Eigen::Index(stored);
        // gamma from the normal equations (m x m), scaled to a unit diagonal: on the merges
        // measured, the same numbers of solves as a QR of dF, at a fraction of its cost
        const Eigen::MatrixXd gram = gram_all.topLeftCorner(m, m);
        Eigen::VectorXd rhs_gamma(m);
        for(Eigen::Index i = 0; i < m; ++i) rhs_gamma(i) = dF.col(i).cast<double>().dot(flat(F));
        const Eigen::VectorXd d = gram.diagonal().cwiseSqrt().cwiseMax(1e-300).cwiseInverse();
        const Eigen::MatrixXd scaled = d.asDiagonal() * gram * d.asDiagonal();
        const Eigen::VectorXd gamma =
          d.asDiagonal() * scaled.completeOrthogonalDecomposition().solve(d.asDiagonal() * rhs_gamma);
        // into XU's own array (no temporary of the region's size)
        correction.noalias() = dG.leftCols(m) * gamma.cast<float>();
        Eigen::Map<Eigen::VectorXd>(XU.data(), n) = flat(G) - correction.cast<double>();
      }
      write_back();
    }
    // residual at the end
    dF = Eigen::MatrixXf();
    dG = Eigen::MatrixXf();
    correction = Eigen::VectorXf();
    Eigen::MatrixXd target(m_faces.size(), 3);
    normal_targets(x, s, normal, targets);
    for(std::size_t f = 0; f < m_faces.size(); ++f) target.row(Eigen::Index(f)) = targets[f].transpose();
    Eigen::MatrixXd Xall(nv, 3);
    for(std::size_t v = 0; v < nv; ++v) Xall.row(v) = x[v].transpose();
    const double num = (full_product(Xall) - target).norm();
    const double den = s * m_rest_delta_norm;
    rep.relative_residual = den > 0. ? num / den : num;
    rep.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
  }

private:
  // the rows of M_C X_C (the fixed vertices' part of the rows) that M_C has entries in, by
  // increasing face (the others are zero: most faces do not touch the border)
  using Fixed_rows = std::vector<std::pair<std::size_t, Vec3> >;
  Fixed_rows fixed_rows(const Eigen::MatrixXd& XC) const
  {
    const Eigen::MatrixXd product = m_MC * XC;
    std::vector<char> touched(m_faces.size(), 0);
    for(Eigen::Index c = 0; c < m_MC.outerSize(); ++c)
      for(SpMat::InnerIterator it(m_MC, c); it; ++it) touched[std::size_t(it.index())] = 1;
    Fixed_rows rows;
    for(std::size_t f = 0; f < touched.size(); ++f)
      if(touched[f]) rows.emplace_back(f, product.row(Eigen::Index(f)).transpose());
    return rows;
  }

  // M_U^T (target - M_C X_C) at x (the normals into `normal`; `work` is overwritten with the
  // targets minus the fixed part): each entry of `r` (m_nu x 3) is summed in registers down M_U's
  // column of its vertex, the three coordinates at once. The terms are those of Eigen's sparse *
  // dense product in its order (by increasing face, from zero), as when each face's terms were
  // scattered into r's three columns (the same numbers), without reading and writing r at each
  // term. A row that M_C has no entries in loses nothing to the difference (t - (+0) is t).
  void rows_transposed_times(const std::vector<Vec3>& x, double s, const Fixed_rows& fixed,
                             std::vector<Vec3>& normal, std::vector<Vec3>& work,
                             Eigen::MatrixXd& r) const
  {
    normal_targets(x, s, normal, work);
    for(const auto& row : fixed) work[row.first] -= row.second;
    double* r0 = r.col(0).data();
    double* r1 = r.col(1).data();
    double* r2 = r.col(2).data();
    for(Eigen::Index i = 0; i < m_MU.outerSize(); ++i) {
      double a0 = 0., a1 = 0., a2 = 0.;
      for(SpMat::InnerIterator it(m_MU, i); it; ++it) {
        const Vec3& t = work[std::size_t(it.index())];
        const double v = it.value();
        a0 += v * t[0];
        a1 += v * t[1];
        a2 += v * t[2];
      }
      r0[i] = a0;
      r1[i] = a1;
      r2[i] = a2;
    }
  }

  Eigen::MatrixXd full_product(const Eigen::MatrixXd& X) const
  {
    Eigen::MatrixXd XC(m_nc, 3), XU(m_nu, 3);
    for(std::size_t v = 0; v < m_fixed.size(); ++v) {
      if(m_fixed[v]) XC.row(m_col[v]) = X.row(v);
      else XU.row(m_col[v]) = X.row(v);
    }
    return m_MU * XU + m_MC * XC;
  }

  using Constants = std::vector<std::array<Vec3, 3> >;

  // the constants of f's slots in `constant` (m_constant_rest or m_constant): zero but on the
  // constant slots
  const std::array<Vec3, 3>& constants(const Constants& constant, std::size_t f) const
  {
    static const std::array<Vec3, 3> zero = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
    return m_constant_slots[f] < 0 ? zero : constant[std::size_t(m_constant_slots[f])];
  }

  // slot k of f at x: its constant plus its terms, in their order
  Vec3 slot_position(const std::vector<Vec3>& x, std::size_t f, std::size_t k, const std::array<Vec3, 3>& constant) const
  {
    Vec3 p = constant[k];
    slot_terms(f, k, [&](std::size_t v, double weight) { p += weight * x[v]; });
    return p;
  }

  // the slots of f at x, with the constants of the constant slots
  std::array<Vec3, 3> slot_positions(const std::vector<Vec3>& x, std::size_t f, const Constants& constant) const
  {
    const std::array<Vec3, 3>& c = constants(constant, f);
    return {slot_position(x, f, 0, c), slot_position(x, f, 1, c), slot_position(x, f, 2, c)};
  }

  // calls visit(vertex, weight) for the terms of slot k of f, in their order: a third of each
  // vertex of the face across a manifold edge, in the face's order, else the slot's stored terms
  template <typename Visit>
  void slot_terms(std::size_t f, std::size_t k, Visit&& visit) const
  {
    const int h = m_slot_face[3 * f + k];
    if(h >= 0) {
      const double third = 1. / 3.;
      for(std::size_t l = 0; l < 3; ++l) visit(m_faces[std::size_t(h)][l], third);
      return;
    }
    const std::size_t j = std::size_t(-1 - h);
    for(std::size_t t = m_slot_start[j]; t < m_slot_start[j + 1]; ++t) visit(m_slot_terms[t].first, m_slot_terms[t].second);
  }

  // unit normal of the plane of the slots `p`; `fallback` if degenerate
  static Vec3 unit_normal(const std::array<Vec3, 3>& p, const Vec3& fallback)
  {
    const Vec3 cr = (p[1] - p[0]).cross(p[2] - p[0]);
    // cr.norm() is sqrt(squaredNorm()), positive exactly when its square is: testing the square
    // lets the branch go ahead without waiting for the root (the same normals)
    const double l2 = cr.squaredNorm();
    return l2 > 0. ? Vec3(cr / std::sqrt(l2)) : fallback;
  }

  // unit normal of the plane of the slots of f at x; `fallback` if degenerate
  Vec3 current_normal(const std::vector<Vec3>& x, std::size_t f, const Vec3& fallback, const Constants& constant) const
  {
    return unit_normal(slot_positions(x, f, constant), fallback);
  }

  // the normals of the slots' planes at x into `normal`, and the rows' right-hand sides into
  // `work` (by face). A slot across a manifold edge is the centroid of the face there, summed as
  // its terms are (a third of each vertex, in the face's order, from zero): each face's centroid
  // is summed once, into `work`, and its neighbours' slots read it (a third of the reads of x; the
  // same sums); the targets then take the centroids' place.
  void normal_targets(const std::vector<Vec3>& x, double s, std::vector<Vec3>& normal,
                      std::vector<Vec3>& work) const
  {
    const std::size_t nf = m_faces.size();
    const double third = 1. / 3.;
    work.resize(nf);
    for(std::size_t f = 0; f < nf; ++f) {
      Vec3 c = Vec3::Zero();
      for(std::size_t l = 0; l < 3; ++l) c += third * x[m_faces[f][l]];
      work[f] = c;
    }
    for(std::size_t f = 0; f < nf; ++f) {
      const std::array<Vec3, 3>& c = constants(m_constant, f);
      std::array<Vec3, 3> p;
      for(std::size_t k = 0; k < 3; ++k) {
        const int h = m_slot_face[3 * f + k];
        p[k] = h >= 0 ? work[std::size_t(h)] : slot_position(x, f, k, c);
      }
      normal[f] = unit_normal(p, normal[f]);
    }
    for(std::size_t f = 0; f < nf; ++f) work[f] = m_row_weight[f] * s * m_height[f] * normal[f] + m_row_constant[f];
  }

  std::vector<std::array<std::size_t, 3> > m_faces;
  std::vector<bool> m_fixed;
  std::vector<std::size_t> m_col;
  std::size_t m_nu = 0, m_nc = 0;
  SpMat m_MU, m_MC; // the free and the fixed vertices' columns of the rows
  // by slot 3f + k (slot k of face f): the one face across its edge (a manifold edge: the slot's
  // terms are a third of each of its vertices), else -1 - j: its terms (vertex, weight) are
  // m_slot_terms[m_slot_start[j] .. m_slot_start[j + 1]) (a border edge's midpoint, a non-manifold
  // edge's faces, none for a constant slot). Only the slots at the region's border and at
  // non-manifold edges store terms (the others would be 9 per face, 144 bytes).
  std::vector<int> m_slot_face;
  std::vector<std::size_t> m_slot_start;
  std::vector<std::pair<std::size_t, double> > m_slot_terms;
  std::vector<double> m_height;    // h_f
  // the constant slots, at rest and when deforming, of the faces that have one (the others' are
  // zero): face f's at m_constant_slots[f] (-1: none)
  std::vector<int> m_constant_slots;
  Constants m_constant_rest, m_constant;
  std::vector<Vec3> m_row_constant; // sum_k w_fk g_fk, the constant part of row f (times its weight)
  std::vector<double> m_row_weight; // the weight of each face's row
  std::vector<Vec3> m_normal;      // rest normals n_f
  double m_rest_delta_norm = 0.;
  Spd_factorization m_factorization;
  double m_mu = 0.;
  bool m_factorization_ok = true;
  double m_factorization_seconds = 0.;
};

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_DUAL_LAPLACIAN_SOLVER_H
