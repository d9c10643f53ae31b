// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// The sparse factorisations that the package's linear systems use. Symmetric positive definite
// ones (the dual Laplacian's normal matrix, the LSCM normal equations, the fairing's
// bi-Laplacian): CHOLMOD's Cholesky,
// simplicial below 10,000 unknowns, above simplicial or supernodal as it chooses (SuiteSparse,
// through Eigen's CholmodSupport) when
// CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE is defined (the CMake target defines it when it finds
// SuiteSparse), else Eigen's SimplicialLDLT; general ones (the mean value coordinates and Tutte
// charts, the MVC post-processing, through CGAL's parameterizers, whose default is an iterative
// BiCGSTAB: 2.9 s against 1.4 s at a 96K-vertex chart): UMFPACK, else Eigen's SparseLU. With an
// optimised BLAS (OpenBLAS) the SuiteSparse factorisations are several times faster on the
// package's mesh systems (benchmark/README.md: how to compare the two builds).

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_SPARSE_SOLVER_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_SPARSE_SOLVER_H

#include <Eigen/Sparse>
#include <CGAL/Eigen_solver_traits.h>

#include <Eigen/SparseLU>
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#endif

#include <algorithm>
#include <limits>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// A factorisation of a sparse symmetric positive definite matrix (see the file's comment for which
/// one). `compute()` analyses and factors; `reciprocal_condition()` is the rough estimate
/// `min(d)/max(d)` of the diagonal `d` of the factorisation's `D` (LDLT) or of `L`'s diagonal
/// squared (LLT): the same number in both, 0 if the factorisation failed.
class Spd_factorization
{
public:
  using Matrix = Eigen::SparseMatrix<double>;

  /// factors `A` (its lower triangle is read); false if it is not numerically positive definite.
  /// With `given_order`, the unknowns are eliminated in their order (CHOLMOD, then postordered by
  /// its elimination tree: the same fill; e.g. a nested-dissection order of a larger system
  /// restricted to these unknowns, `nested_dissection_ranks()`); else CHOLMOD's AMD ordering.
  /// Eigen's SimplicialLDLT (no SuiteSparse) always orders by AMD.
  bool compute(const Matrix& A, bool given_order = false)
  {
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
    m_solver.setMode(A.rows() < simplicial_below ? Eigen::CholmodLDLt : Eigen::CholmodAuto);
    // AMD's ordering only. CHOLMOD's default also runs METIS when AMD's factor would be dense
    // enough (flops / nonzeros of L >= 500), and keeps the sparser factor: on the regions of a few
    // 100K vertices, where that happens, the METIS run costs more than its sparser factor saves
    // (CLI merge of a 501K-vertex region: 113.6 -> 105.1 s, of a 126K-vertex one 22.6 -> 21.5 s;
    // peak memory 5.03 -> 5.59 and 1.37 -> 1.42 GB, in units of 2^20 bytes as scale_cli.sh prints).
    // METIS alone, against AMD alone (CLI merges of scale_cli.sh's meshes, 2026-12-24): at the
    // 501K-vertex region the largest deformation's factor holds 31% fewer entries (80M against
    // 117M) for 63% fewer flops, but each analysis takes 4.4 s instead of 0.6 s: 99.1 s against
    // 90.0 s, for a peak of 3872 MB against 4239; at 126K, 27% and 55%, analyses of 1.0 s instead
    // of 0.12 s: 21.1 s against 18.3 s, 1024 MB against 1073. So the candidates' deformations of
    // `merge_meshes()`, whose regions all lie in Omega_0, share one METIS order of Omega_0
    // instead (`given_order`; `dual_laplacian_elimination_order()`).)
    m_solver.cholmod().nmethods = 1;
    m_solver.cholmod().method[0].ordering = given_order ? CHOLMOD_NATURAL : CHOLMOD_AMD;
#else
    (void)given_order;
#endif
    m_solver.compute(A);
    m_ok = m_solver.info() == Eigen::Success;
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
    m_rcond = m_ok ? m_solver.reciprocal_condition() : 0.;
#endif
    return m_ok;
  }

  bool ok() const { return m_ok; }

  double reciprocal_condition() const
  {
    if(!m_ok) return 0.;
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
    return m_rcond;
#else
    const Eigen::VectorXd d = m_solver.vectorD();
    if(d.size() == 0) return 1.;
    const double lo = d.minCoeff(), hi = d.maxCoeff();
    return hi > 0. ? (std::max)(lo, 0.) / hi : 0.;
#endif
  }

  template <typename Rhs>
  Eigen::MatrixXd solve(const Rhs& b) const
  {
    return m_solver.solve(b);
  }

  /// solves into `x` (of `b`'s size), for a factorisation solved many times: no array is
  /// allocated after the first solve (CHOLMOD's `cholmod_solve2()` keeps its solution and
  /// workspace, where `solve()` allocates and frees them each time; Eigen solves into `x`). The
  /// same numbers as `solve()`. Not for two threads at once.
  void solve_into(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const
  {
    x.resize(b.rows(), b.cols());
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
    m_solver.solve_into(b, x);
#else
    x = m_solver.solve(b);
#endif
  }

  static const char* name()
  {
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
    return "CHOLMOD (simplicial LDLT or supernodal LLT)";
#else
    return "Eigen SimplicialLDLT";
#endif
  }

private:
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
  // CHOLMOD's own choice between its simplicial LDLT and its supernodal LLT (by the flops per
  // nonzero of the factor), but simplicial below `simplicial_below` unknowns: CHOLMOD picks
  // supernodal for the normal matrices of regions of a few thousand vertices already, whose
  // supernodes are too small for the BLAS calls to pay (CHANGELOG: a merge of a 4K-face region
  // 0.50 -> 0.41 s)
  static constexpr Eigen::Index simplicial_below = 10000;
  struct Cholmod : Eigen::CholmodDecomposition<Matrix>
  {
    ~Cholmod() // before the base's cholmod_finish()
    {
      for(cholmod_dense** d : {&m_x, &m_y, &m_e}) cholmod_free_dense(d, &this->cholmod());
    }
    // cholmod_rcond: min |D| / max |D| for an LDLT factor, (min diag(L) / max diag(L))^2 for LLT
    double reciprocal_condition() { return cholmod_rcond(this->m_cholmodFactor, &this->cholmod()); }
    // x = A^-1 b through cholmod_solve2(), its solution m_x and workspace m_y, m_e kept (it
    // reallocates them only if the size changes); x is NaN if the solve fails
    void solve_into(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) const
    {
      cholmod_common& c = const_cast<Cholmod*>(this)->cholmod();
      cholmod_dense bv = Eigen::viewAsCholmod(const_cast<Eigen::MatrixXd&>(b));
      if(!this->m_cholmodFactor ||
         !cholmod_solve2(CHOLMOD_A, this->m_cholmodFactor, &bv, nullptr, &m_x, nullptr, &m_y, &m_e,
                         &c)) {
        x.setConstant(std::numeric_limits<double>::quiet_NaN());
        return;
      }
      x = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(m_x->x), b.rows(), b.cols());
    }
    mutable cholmod_dense *m_x = nullptr, *m_y = nullptr, *m_e = nullptr;
  };
  Cholmod m_solver;
  double m_rcond = 0.;
#else
  Eigen::SimplicialLDLT<Matrix> m_solver;
#endif
  bool m_ok = false;
};

/// the lower triangle of `A`, the part that `Spd_factorization::compute()` reads, without spare
/// capacity: a sparse product as Eigen leaves it keeps the room it reserved (its estimate, doubled
/// when exceeded), and the whole of it would be kept beside the factor while that is computed (the
/// dual Laplacian's normal matrix of a 126K-vertex region: 48 MB, room for 3.9M entries)
inline Spd_factorization::Matrix lower_triangle(const Spd_factorization::Matrix& A)
{
  Spd_factorization::Matrix lower(A.triangularView<Eigen::Lower>());
  lower.data().squeeze();
  return lower;
}

/// A fill-reducing elimination order of the `n` unknowns of the normal matrix `B B^T`, `B` the
/// `n` x `m` pattern whose column `j` holds the rows `rows[start[j]] .. rows[start[j + 1] - 1]`
/// (sorted, distinct): METIS's nested dissection through CHOLMOD (`cholmod_metis()`), followed by
/// its elimination tree's postorder; `rank[i]` is the position of unknown `i`. Empty without
/// SuiteSparse or when METIS fails (then each system is ordered by AMD).
inline std::vector<std::size_t> nested_dissection_ranks(std::size_t n, const std::vector<int>& start,
                                                        const std::vector<int>& rows)
{
  std::vector<std::size_t> rank;
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
  if(n == 0 || start.empty()) return rank;
  cholmod_common c;
  cholmod_start(&c);
  cholmod_sparse* B =
    cholmod_allocate_sparse(n, start.size() - 1, rows.size(), 1, 1, 0, CHOLMOD_PATTERN, &c);
  if(B) {
    std::copy(start.begin(), start.end(), static_cast<int*>(B->p));
    std::copy(rows.begin(), rows.end(), static_cast<int*>(B->i));
    std::vector<int> perm(n);
    if(cholmod_metis(B, nullptr, 0, 1, perm.data(), &c)) {
      rank.assign(n, 0);
      for(std::size_t k = 0; k < n; ++k) rank[std::size_t(perm[k])] = k;
    }
    cholmod_free_sparse(&B, &c);
  }
  cholmod_finish(&c);
#else
  (void)n;
  (void)start;
  (void)rows;
#endif
  return rank;
}

/// the solver traits for CGAL's fixed-border parameterizers and `MVC_post_processor_3`
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
using Sparse_lu_traits = CGAL::Eigen_solver_traits<Eigen::UmfPackLU<Eigen::SparseMatrix<double> > >;
#else
using Sparse_lu_traits =
  CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int> > >;
#endif

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_SPARSE_SOLVER_H
