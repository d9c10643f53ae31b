// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One Laplace solve of a region, the unit the benchmarks measure the whole merge against: the
// cotangent Laplacian of the region with its border fixed, one Eigen SimplicialLDLT
// factorisation, three solves (x, y, z). Shared by bench_laplace_baseline and bench_merge_meshes.

#ifndef PMM_BENCH_LAPLACE_BASELINE_H
#define PMM_BENCH_LAPLACE_BASELINE_H

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace pmm_bench {

/// the seconds one Laplace solve of the faces `roi` of `mesh` takes (building included); throws
/// if the system cannot be factored
template <typename Mesh, typename FaceRange>
double laplace_solve_seconds(const Mesh& mesh, const FaceRange& roi, std::size_t* free_count = nullptr)
{
  using V = typename Mesh::Vertex_index;
  using F = typename Mesh::Face_index;
  using H = typename Mesh::Halfedge_index;
  auto cotangent = [&](V a, V b, V c) { // at a
    const auto u = mesh.point(b) - mesh.point(a), v = mesh.point(c) - mesh.point(a);
    const double s = std::sqrt(CGAL::to_double(CGAL::cross_product(u, v).squared_length()));
    return s > 0. ? CGAL::to_double(u * v) / s : 0.;
  };
  const auto t0 = std::chrono::steady_clock::now();
  const std::unordered_set<F> in(roi.begin(), roi.end());
  // the region's vertices; those on its border (an edge with one side outside) are fixed
  std::unordered_set<V> border;
  for(F f : roi)
    for(H h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      const H o = opposite(h, mesh);
      if(is_border(o, mesh) || !in.count(face(o, mesh))) {
        border.insert(mesh.source(h));
        border.insert(mesh.target(h));
      }
    }
  std::unordered_map<V, int> col;
  for(F f : roi)
    for(V v : vertices_around_face(halfedge(f, mesh), mesh))
      if(!border.count(v)) col.emplace(v, int(col.size()));
  const int n = int(col.size());
  std::vector<Eigen::Triplet<double> > triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3);
  for(F f : roi) {
    const H h = halfedge(f, mesh);
    const V v[3] = {mesh.target(h), mesh.target(next(h, mesh)), mesh.source(h)};
    for(int k = 0; k < 3; ++k) {
      const V a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3]; // edge a-b, opposite c
      const double w = 0.5 * cotangent(c, a, b);
      for(int side = 0; side < 2; ++side) {
        const V from = side ? b : a, to = side ? a : b;
        const auto i = col.find(from), j = col.find(to);
        if(i == col.end()) continue;
        triplets.emplace_back(i->second, i->second, w);
        if(j != col.end()) triplets.emplace_back(i->second, j->second, -w);
        else {
          const auto& p = mesh.point(to);
          rhs.row(i->second) += w * Eigen::RowVector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                                       CGAL::to_double(p.z()));
        }
      }
    }
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > ldlt(L);
  const Eigen::MatrixXd x = ldlt.solve(rhs);
  if(ldlt.info() != Eigen::Success || !x.allFinite())
    throw std::runtime_error("the region's Laplacian could not be factored");
  if(free_count) *free_count = std::size_t(n);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace pmm_bench

#endif // PMM_BENCH_LAPLACE_BASELINE_H
