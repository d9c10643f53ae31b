// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// The fairing of `Polygon_mesh_processing::fair()` with `fairing_continuity` 1, solved as the
// symmetric positive definite system that it is.
//
// `fair()` moves the free vertices so that the bi-Laplacian vanishes at each of them:
// (W L W L x)_v = 0, with L the graph Laplacian of the weights `w_ij` ((L x)_u = sum_j w_ij
// (x_u - x_j)) and W = diag(w_i). Dividing row v by w_i(v) gives (L W L x)_v = 0, and L W L is
// symmetric when the weights are (the cotangent and uniform weights are): the free vertices F
// solve (L W L)_FF x_F = -(L W L)_FC x_C, C the fixed vertices within two edges of F, whose matrix
// is positive definite (positive w_i, a connected free set touching fixed vertices). The solution
// is `fair()`'s, to rounding.
//
// Written by hand because CGAL 5.5's `fair()` builds its rows by recursion over two rings with
// `std::map` lookups and factors the unsymmetric system with a general LU: on the seam's band of
// a 126K-vertex region (95K free vertices) that was about 3 s and 280 MB per fairing. Here the system
// is two sparse products, factored by Cholesky (`Spd_factorization`).

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_BILAPLACIAN_FAIRING_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_BILAPLACIAN_FAIRING_H

#include <CGAL/Poisson_mesh_merging/internal/sparse_solver.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>
#include <boost/graph/graph_traits.hpp>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <cmath>
#include <cstddef>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// `Polygon_mesh_processing::fair(tm, free_vertices, weight_calculator(weights),
/// fairing_continuity(1))` (see the file's comment): moves the vertices `free_vertices` of `tm`
/// (through its internal vertex point map). `weights` has `w_ij(halfedge)` and `w_i(vertex)`, as
/// `fair()`'s weight calculators; an edge's weight is the mean of its two halfedges' (the same
/// for symmetric weights). Returns false, moving nothing, for a repeated free vertex, a
/// non-positive or non-finite `w_i`, or a system that cannot be factored or gives a non-finite
/// solution; true with nothing to do for no free vertex.
template <typename TriangleMesh, typename VertexRange, typename WeightCalculator>
bool fair_bilaplacian(TriangleMesh& tm, const VertexRange& free_vertices, const WeightCalculator& weights)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using Matrix = Spd_factorization::Matrix;
  const auto vpm = get(CGAL::vertex_point, tm);
  using Point = typename boost::property_traits<decltype(vpm)>::value_type;

  // the free vertices first (0 .. nf-1), then their neighbours (.. nz-1: the vertices whose
  // Laplacian the bi-Laplacian of a free vertex reads), then theirs (.. ny-1)
  std::unordered_map<vertex_descriptor, int> id;
  std::vector<vertex_descriptor> verts;
  for(vertex_descriptor v : free_vertices) {
    if(!id.emplace(v, int(verts.size())).second) return false;
    verts.push_back(v);
  }
  const int nf = int(verts.size());
  if(nf == 0) return true;
  auto add_ring = [&](int from, int to) {
    for(int i = from; i < to; ++i)
      for(vertex_descriptor w : vertices_around_target(halfedge(verts[std::size_t(i)], tm), tm))
        if(id.emplace(w, int(verts.size())).second) verts.push_back(w);
  };
  add_ring(0, nf);
  const int nz = int(verts.size());
  add_ring(nf, nz);
  const int ny = int(verts.size());

  // the system A x_F = rhs (A's lower triangle); what builds it is freed before the
  // factorisation: the rows of L, its parts, the vertex ids. On the seam's band of a 126K-vertex
  // region (95K free vertices) they and the full product were kept, 86 MB per fairing beside its
  // 138 MB of CHOLMOD's (heaptrack, merge_meshes() factoring two candidates' fairings at once).
  Matrix A;
  Eigen::MatrixXd rhs;
  {
    // L over the rows 0 .. nz-1 (all the columns 0 .. ny-1 they touch), and W
    std::vector<Eigen::Triplet<double> > triplets;
    Eigen::VectorXd w(nz);
    for(int u = 0; u < nz; ++u) {
      const vertex_descriptor vu = verts[std::size_t(u)];
      w[u] = CGAL::to_double(weights.w_i(vu));
      if(!(w[u] > 0.) || !std::isfinite(w[u])) return false;
      double sum = 0.;
      for(halfedge_descriptor h : halfedges_around_target(halfedge(vu, tm), tm)) {
        const double wij = 0.5 * (CGAL::to_double(weights.w_ij(h)) + CGAL::to_double(weights.w_ij(opposite(h, tm))));
        triplets.emplace_back(u, id.at(source(h, tm)), -wij);
        sum += wij;
      }
      triplets.emplace_back(u, u, sum);
    }
    decltype(id)().swap(id);
    Matrix L(nz, ny);
    L.setFromTriplets(triplets.begin(), triplets.end());
    decltype(triplets)().swap(triplets);
    const Matrix L_free = L.leftCols(nf), L_fixed = L.rightCols(ny - nf);
    Matrix().swap(L); // (an assignment of an empty matrix would keep L's arrays)
    const Matrix WL_free = w.asDiagonal() * L_free;
    A = lower_triangle(Matrix(L_free.transpose()) * WL_free); // (L W L)_FF, by the symmetry of L

    Eigen::MatrixXd x_fixed(ny - nf, 3);
    for(int c = nf; c < ny; ++c) {
      const Point& p = get(vpm, verts[std::size_t(c)]);
      x_fixed.row(c - nf) << CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z());
    }
    rhs = -(WL_free.transpose() * (L_fixed * x_fixed));
  }

  Spd_factorization factorization;
  if(!factorization.compute(A)) return false;
  const Eigen::MatrixXd x = factorization.solve(rhs);
  if(x.rows() != nf || !x.allFinite()) return false;
  for(int i = 0; i < nf; ++i) put(vpm, verts[std::size_t(i)], Point(x(i, 0), x(i, 1), x(i, 2)));
  return true;
}

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_BILAPLACIAN_FAIRING_H
