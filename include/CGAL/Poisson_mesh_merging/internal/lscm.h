// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// Least squares conformal maps (Lévy, Petitjean, Ray, Maillot, SIGGRAPH 2002) with two pinned
// vertices: the same least-squares problem as CGAL's `LSCM_parameterizer_3`, row for row, solved
// through the package's sparse factorisation.
//
// Written by hand because CGAL 5.5's `LSCM_parameterizer_3` ignores its solver traits: it always
// goes through `OpenNL::LinearSolver`, which forms the normal equations one coefficient product at
// a time and factors them with Eigen's SimplicialLDLT, several seconds at a 100K-vertex chart, and
// a chart may need several pin choices. Here the normal matrix over all the variables is assembled
// once, straight into its compressed lower triangle, and each pin choice only extracts its free
// block (the pins' rows and columns move to the right-hand side) and factors it with
// `Spd_factorization`. The factorisation is most of the time, so the gain over CGAL's comes mostly
// from CHOLMOD (`bench_correspondence --lscm-sizes` times both; benchmark/README.md). The result
// equals CGAL's up to rounding.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_LSCM_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_LSCM_H

#include <CGAL/Poisson_mesh_merging/internal/face_set.h>
#include <CGAL/Poisson_mesh_merging/internal/sparse_solver.h>

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/Two_vertices_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/internal/kernel_traits.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// The LSCM least-squares system of the connected component of a triangle mesh that lies on the
/// inner side of a border halfedge, as `CGAL::Surface_mesh_parameterization::LSCM_parameterizer_3`
/// builds it: two rows per face (the real and imaginary parts of
/// `(Z1 - Z0)(U2 - U0) - (Z2 - Z0)(U1 - U0)`, `Zk` the face's vertices in a local orthonormal frame
/// of its plane, `Uk = uk + i vk`), unweighted, on the variables `2i` (u) and `2i + 1` (v) of the
/// component's vertex `i`. The constructor assembles the normal matrix `A^T A` over all the
/// variables (its lower triangle); `solve()` locks the pinned vertices and solves the normal
/// equations of the free ones, `(A_f^T A_f) x_f = -A_f^T A_l x_l`, as OpenNL's least squares do.
/// The mesh must outlive the object and keep its geometry; `solve()` can be called for any number
/// of pin choices.
///
/// \tparam TriangleMesh a model of `FaceGraph` whose points have a CGAL kernel
/// \tparam VertexIndexMap a readable property map from the vertices to distinct non-negative
///         integers (they only order the variables)
template <typename TriangleMesh, typename VertexIndexMap>
class LSCM_system
{
public:
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using Error_code = CGAL::Surface_mesh_parameterization::Error_code;
  using Matrix = Spd_factorization::Matrix;

  /// assembles the normal matrix of the connected component of `face(opposite(bhd, tm), tm)`;
  /// `status()` is `ERROR_EMPTY_MESH` when that component has no face
  LSCM_system(const TriangleMesh& tm, halfedge_descriptor bhd, VertexIndexMap vimap)
  {
    const face_descriptor f0 = face(opposite(bhd, tm), tm);
    if(f0 != boost::graph_traits<TriangleMesh>::null_face()) m_faces = connected_component_faces(f0, tm);
    const std::vector<face_descriptor>& cc_faces = m_faces;
    if(cc_faces.empty()) {
      m_status = Error_code::ERROR_EMPTY_MESH;
      return;
    }
    // the component's vertices, numbered in the order of `vimap` (CGAL uses `vimap` itself as the
    // variable number, which is the same order on a mesh of a single component)
    std::vector<std::pair<std::size_t, vertex_descriptor> > by_index;
    std::size_t max_index = 0;
    for(face_descriptor f : cc_faces)
      for(vertex_descriptor v : vertices_around_face(halfedge(f, tm), tm)) {
        const std::size_t i = static_cast<std::size_t>(get(vimap, v));
        by_index.emplace_back(i, v);
        max_index = (std::max)(max_index, i);
      }
    std::sort(by_index.begin(), by_index.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    m_local.assign(max_index + 1, -1);
    for(const auto& p : by_index)
      if(m_local[p.first] < 0) {
        m_local[p.first] = static_cast<int>(m_vertices.size());
        m_vertices.push_back(p.second);
      }
    const int n = static_cast<int>(m_vertices.size());

    // the pattern: the 2x2 blocks of every vertex with itself and with its neighbours of higher
    // number (lower triangle, rows sorted within each column)
    std::vector<std::vector<int> > higher(static_cast<std::size_t>(n));
    std::vector<std::array<int, 3> > face_ids;
    face_ids.reserve(cc_faces.size());
    for(face_descriptor f : cc_faces) {
      const halfedge_descriptor h0 = halfedge(f, tm);
      const std::array<int, 3> id = {{local(vimap, target(h0, tm)), local(vimap, target(next(h0, tm), tm)),
                                      local(vimap, target(next(next(h0, tm), tm), tm))}};
      face_ids.push_back(id);
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b)
          if(id[b] > id[a]) higher[static_cast<std::size_t>(id[a])].push_back(id[b]);
    }
    std::size_t nnz = 0;
    for(auto& h : higher) {
      std::sort(h.begin(), h.end());
      h.erase(std::unique(h.begin(), h.end()), h.end());
      nnz += 3 + 4 * h.size();
    }
    m_matrix.resize(2 * n, 2 * n);
    m_matrix.resizeNonZeros(static_cast<Eigen::Index>(nnz));
    int* outer = m_matrix.outerIndexPtr();
    int* inner = m_matrix.innerIndexPtr();
    double* value = m_matrix.valuePtr();
    int k = 0;
    for(int i = 0; i < n; ++i)
      for(int s = 0; s < 2; ++s) {
        outer[2 * i + s] = k;
        if(s == 0) inner[k++] = 2 * i;
        inner[k++] = 2 * i + 1;
        for(int j : higher[static_cast<std::size_t>(i)]) { inner[k++] = 2 * j; inner[k++] = 2 * j + 1; }
      }
    outer[2 * n] = k;
    std::fill(value, value + nnz, 0.);

    // the rows, as `LSCM_parameterizer_3::setup_triangle_relations()` writes them (with its
    // `project_triangle()` frame: same kernel operations, so the same coefficients), and their
    // products into the normal matrix: entry (r, c), r >= c, gets the sum over the rows of a_r a_c
    const auto ppmap = get(CGAL::vertex_point, tm);
    for(std::size_t fi = 0; fi < cc_faces.size(); ++fi) {
      const halfedge_descriptor h0 = halfedge(cc_faces[fi], tm);
      const halfedge_descriptor h1 = next(h0, tm), h2 = next(h1, tm);
      double a, c, d;
      frame(get(ppmap, target(h0, tm)), get(ppmap, target(h1, tm)), get(ppmap, target(h2, tm)), a, c, d);
      const std::array<int, 3>& id = face_ids[fi];
      const int u0 = 2 * id[0], v0 = u0 + 1, u1 = 2 * id[1], v1 = u1 + 1, u2 = 2 * id[2], v2 = u2 + 1;
      // real part (b = 0 in the frame)
      const std::array<std::pair<int, double>, 5> re = {
        {{u0, -a + c}, {v0, -d}, {u1, -c}, {v1, d}, {u2, a}}};
      // imaginary part
      const std::array<std::pair<int, double>, 5> im = {
        {{u0, d}, {v0, -a + c}, {u1, -d}, {v1, -c}, {v2, a}}};
      add_row_products(re);
      add_row_products(im);
    }
    m_status = Error_code::OK;
  }

  /// `OK` once assembled, else why not
  Error_code status() const { return m_status; }

  /// the vertices of the component as `Two_vertices_parameterizer_3::parameterize(tm, bhd, ...)`
  /// collects them before it places its pins (face by face in the order of
  /// `Polygon_mesh_processing::connected_component()`, into an `unordered_set`), for its overload
  /// that takes them: the same pins (the default ones are the first extremes met in that set's
  /// order), without its traversal of the component per pin choice (see
  /// `connected_component_faces()`)
  std::unordered_set<vertex_descriptor> pin_candidates(const TriangleMesh& tm) const
  {
    std::unordered_set<vertex_descriptor> vertices;
    for(face_descriptor f : m_faces)
      for(vertex_descriptor v : vertices_around_face(halfedge(f, tm), tm)) vertices.insert(v);
    return vertices;
  }

  /// number of vertices (of the component)
  std::size_t number_of_vertices() const { return m_vertices.size(); }

  /// the normal matrix over all the variables (lower triangle): the same for every pin choice
  const Matrix& normal_matrix() const { return m_matrix; }

  /// The factorisation of the free block of one pin choice (`solve()` keeps it when asked), with
  /// which `solve_with()` solves other pin choices without factoring again.
  class Pinned_factorization
  {
  public:
    bool ok() const { return m_factorization != nullptr && m_factorization->ok(); }

  private:
    friend class LSCM_system;
    std::vector<int> m_free_index; // free number of each variable, -1 when locked
    std::unique_ptr<Spd_factorization> m_factorization;
  };

  /// solves for the vertices `v` of the component with `get(vpmap, v)` false, the others being
  /// locked at `get(uvmap, v)` (CGAL's `Two_vertices_parameterizer_3` marks and places two), and
  /// writes their `(u, v)` in `uvmap`. Returns `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM`, leaving `uvmap`
  /// untouched, when the free block cannot be factored or the solution is not finite. With `keep`,
  /// the factorisation is moved into it (for `solve_with()`).
  template <typename VertexUVMap, typename VertexParameterizedMap>
  Error_code solve(VertexUVMap uvmap, VertexParameterizedMap vpmap, Pinned_factorization* keep = nullptr) const
  {
    if(m_status != Error_code::OK) return m_status;
    std::vector<int> free_index;
    std::vector<double> x_locked;
    const int nf = locked_values(uvmap, vpmap, free_index, x_locked);
    if(nf == 0) return Error_code::OK; // everything is locked, and stays where it is

    // the free block (a principal submatrix: the numbering is monotone, so it stays lower and
    // sorted) and the right-hand side -A_f^T A_l x_l from the coupling entries
    const int nvar = static_cast<int>(m_matrix.cols());
    const int* outer = m_matrix.outerIndexPtr();
    const int* inner = m_matrix.innerIndexPtr();
    const double* value = m_matrix.valuePtr();
    Eigen::VectorXd b = Eigen::VectorXd::Zero(nf);
    std::size_t nnz = 0;
    for(int col = 0; col < nvar; ++col)
      for(int k = outer[col]; k < outer[col + 1]; ++k) {
        const int row = inner[k];
        const int fr = free_index[static_cast<std::size_t>(row)];
        const int fc = free_index[static_cast<std::size_t>(col)];
        if(fr >= 0 && fc >= 0) ++nnz;
        else if(fr >= 0) b[fr] -= value[k] * x_locked[static_cast<std::size_t>(col)];
        else if(fc >= 0) b[fc] -= value[k] * x_locked[static_cast<std::size_t>(row)];
      }
    Matrix K(nf, nf);
    K.resizeNonZeros(static_cast<Eigen::Index>(nnz));
    int* kouter = K.outerIndexPtr();
    int* kinner = K.innerIndexPtr();
    double* kvalue = K.valuePtr();
    int q = 0;
    for(int col = 0; col < nvar; ++col) {
      const int fc = free_index[static_cast<std::size_t>(col)];
      if(fc < 0) continue;
      kouter[fc] = q;
      for(int k = outer[col]; k < outer[col + 1]; ++k) {
        const int fr = free_index[static_cast<std::size_t>(inner[k])];
        if(fr < 0) continue;
        kinner[q] = fr;
        kvalue[q++] = value[k];
      }
    }
    kouter[nf] = q;

    auto factorization = std::make_unique<Spd_factorization>();
    if(!factorization->compute(K)) return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    const Eigen::VectorXd x = factorization->solve(b);
    if(x.size() != nf || !x.allFinite()) return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    write(free_index, uvmap, [&](int v) { return x[free_index[static_cast<std::size_t>(v)]]; });
    if(keep) {
      keep->m_free_index = std::move(free_index);
      keep->m_factorization = std::move(factorization);
    }
    return Error_code::OK;
  }

  /// `solve(uvmap, vpmap)` for another pin choice through the factorisation `f` of a first one,
  /// equal to it up to rounding (the test compares them). Written by hand: the minimiser of
  /// `x^T A x` with the new variables `L1` locked at `c1` solves the Lagrange system
  /// `A x + E^T l = 0, E x = c1` (`E` selects `L1`); with `A`'s rows and columns split into the first
  /// choice's free block `K0` (factored) and its locked variables `L0`, eliminating the free block
  /// leaves a dense system in the `|L0| + |L1|` values of `L0` and multipliers, for one solve with
  /// `K0` of `|L0| + |L1 \ L0|` right-hand sides instead of a factorisation (0.14 s against 1.0 s
  /// at a 96K-vertex chart).
  template <typename VertexUVMap, typename VertexParameterizedMap>
  Error_code solve_with(const Pinned_factorization& f, VertexUVMap uvmap, VertexParameterizedMap vpmap) const
  {
    if(m_status != Error_code::OK) return m_status;
    if(!f.ok()) return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    std::vector<int> free1;
    std::vector<double> c;
    if(locked_values(uvmap, vpmap, free1, c) == 0) return Error_code::OK;
    const std::vector<int>& fi = f.m_free_index;
    const int nvar = static_cast<int>(m_matrix.cols());
    std::vector<int> l0_position(static_cast<std::size_t>(nvar), -1); // of the first choice's locked variables
    int p0 = 0;
    for(int v = 0; v < nvar; ++v)
      if(fi[static_cast<std::size_t>(v)] < 0) l0_position[static_cast<std::size_t>(v)] = p0++;
    const int n0 = nvar - p0; // the size of K0
    std::vector<int> L1_free, L1_locked; // the new locked variables free in K0, and locked in it
    for(int v = 0; v < nvar; ++v)
      if(free1[static_cast<std::size_t>(v)] < 0) (fi[static_cast<std::size_t>(v)] >= 0 ? L1_free : L1_locked).push_back(v);
    const int q = static_cast<int>(L1_free.size()), p1 = q + static_cast<int>(L1_locked.size());

    // B = A[F0, L0] and A00 = A[L0, L0] from the lower triangle; R = [B, unit columns of L1_free]
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n0, p0 + q);
    Eigen::MatrixXd A00 = Eigen::MatrixXd::Zero(p0, p0);
    const int* outer = m_matrix.outerIndexPtr();
    const int* inner = m_matrix.innerIndexPtr();
    const double* value = m_matrix.valuePtr();
    for(int col = 0; col < nvar; ++col)
      for(int k = outer[col]; k < outer[col + 1]; ++k) {
        const int row = inner[k];
        const int pr = l0_position[static_cast<std::size_t>(row)], pc = l0_position[static_cast<std::size_t>(col)];
        if(pr >= 0 && pc >= 0) {
          A00(pr, pc) = value[k];
          A00(pc, pr) = value[k];
        } else if(pc >= 0) R(fi[static_cast<std::size_t>(row)], pc) = value[k];
        else if(pr >= 0) R(fi[static_cast<std::size_t>(col)], pr) = value[k];
      }
    for(int j = 0; j < q; ++j) R(fi[static_cast<std::size_t>(L1_free[static_cast<std::size_t>(j)])], p0 + j) = 1.;
    const Eigen::MatrixXd W = f.m_factorization->solve(R); // K0^-1 [B, C]
    if(W.rows() != n0 || !W.allFinite()) return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;

    // unknowns (z: the values of L0; l1: the multipliers of L1_free; l2: those of L1_locked), with
    // y = -(W_B z + W_C l1) the free block:
    //   (A00 - B^T W_B) z - B^T W_C l1 + E2^T l2 = 0   (the rows of L0)
    //   -(W_B z + W_C l1)[L1_free] = c[L1_free]        (the constraints on K0's variables)
    //   z[L1_locked] = c[L1_locked]                     (the constraints on L0's)
    const Eigen::MatrixXd BtW = R.leftCols(p0).transpose() * W; // p0 x (p0 + q)
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(p0 + p1, p0 + p1);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(p0 + p1);
    S.topLeftCorner(p0, p0) = A00 - BtW.leftCols(p0);
    S.block(0, p0, p0, q) = -BtW.rightCols(q);
    for(int j = 0; j < q; ++j) {
      const int r = fi[static_cast<std::size_t>(L1_free[static_cast<std::size_t>(j)])];
      S.block(p0 + j, 0, 1, p0 + q) = -W.row(r);
      rhs[p0 + j] = c[static_cast<std::size_t>(L1_free[static_cast<std::size_t>(j)])];
    }
    for(int j = q; j < p1; ++j) {
      const int z = l0_position[static_cast<std::size_t>(L1_locked[static_cast<std::size_t>(j - q)])];
      S(z, p0 + j) = 1.;
      S(p0 + j, z) = 1.;
      rhs[p0 + j] = c[static_cast<std::size_t>(L1_locked[static_cast<std::size_t>(j - q)])];
    }
    // its blocks differ in scale by the entries of A (the multipliers are forces, the values
    // lengths): it is equilibrated (Ruiz's scaling of the rows and columns to unit largest entries;
    // unscaled, its condition number is about 1e15 and the values of L0 come out wrong), and the
    // solution is checked by its residual
    Eigen::VectorXd dr = Eigen::VectorXd::Ones(p0 + p1), dc = Eigen::VectorXd::Ones(p0 + p1);
    for(int it = 0; it < 8; ++it) {
      const Eigen::MatrixXd T = dr.asDiagonal() * S * dc.asDiagonal();
      for(int i = 0; i < p0 + p1; ++i) {
        const double r = T.row(i).cwiseAbs().maxCoeff(), c = T.col(i).cwiseAbs().maxCoeff();
        if(r > 0.) dr[i] /= std::sqrt(r);
        if(c > 0.) dc[i] /= std::sqrt(c);
      }
    }
    const Eigen::MatrixXd T = dr.asDiagonal() * S * dc.asDiagonal();
    const Eigen::VectorXd scaled_rhs = dr.asDiagonal() * rhs;
    const Eigen::VectorXd w = Eigen::FullPivLU<Eigen::MatrixXd>(T).solve(scaled_rhs);
    if(!w.allFinite() || !((T * w - scaled_rhs).norm() <= 1e-10 * (T.norm() * w.norm() + scaled_rhs.norm())))
      return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    const Eigen::VectorXd zl = dc.asDiagonal() * w;
    const Eigen::VectorXd y = -(W * zl.head(p0 + q));
    if(!y.allFinite()) return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    write(free1, uvmap, [&](int v) {
      const int fv = fi[static_cast<std::size_t>(v)];
      return fv >= 0 ? y[fv] : zl[l0_position[static_cast<std::size_t>(v)]];
    });
    return Error_code::OK;
  }

private:
  // the free number of each variable (-1 when locked) into `free_index` and the locked values
  // into `x_locked` (0 elsewhere); returns the number of free variables
  template <typename VertexUVMap, typename VertexParameterizedMap>
  int locked_values(VertexUVMap uvmap, VertexParameterizedMap vpmap, std::vector<int>& free_index,
                    std::vector<double>& x_locked) const
  {
    using Point_2 = typename boost::property_traits<VertexUVMap>::value_type;
    const std::size_t nvar = static_cast<std::size_t>(m_matrix.cols());
    free_index.assign(nvar, -1);
    x_locked.assign(nvar, 0.);
    int nf = 0;
    for(std::size_t i = 0; i < m_vertices.size(); ++i) {
      if(get(vpmap, m_vertices[i])) {
        const Point_2 p = get(uvmap, m_vertices[i]);
        x_locked[2 * i] = CGAL::to_double(p.x());
        x_locked[2 * i + 1] = CGAL::to_double(p.y());
      } else {
        free_index[2 * i] = nf++;
        free_index[2 * i + 1] = nf++;
      }
    }
    return nf;
  }

  // writes into `uvmap` the values `value(variable)` of the free vertices (`free_index` >= 0)
  template <typename VertexUVMap, typename Value>
  void write(const std::vector<int>& free_index, VertexUVMap uvmap, const Value& value) const
  {
    using Point_2 = typename boost::property_traits<VertexUVMap>::value_type;
    for(std::size_t i = 0; i < m_vertices.size(); ++i)
      if(free_index[2 * i] >= 0) put(uvmap, m_vertices[i], Point_2(value(int(2 * i)), value(int(2 * i + 1))));
  }

  // the faces of the component of `seed`, in the order of CGAL 5.5's
  // `Polygon_mesh_processing::connected_component()` (depth first from a stack, a face output
  // when it is first popped), which the assembly's sums and the default pins follow. Written by
  // hand because that function keeps the faces it has seen in a `std::set` (0.9 s a call at the
  // band chart of `scale_cli.sh`'s level 3); here a `Descriptor_set`.
  static std::vector<face_descriptor> connected_component_faces(face_descriptor seed, const TriangleMesh& tm)
  {
    Descriptor_set<face_descriptor> seen;
    std::vector<face_descriptor> out, stack(1, seed);
    while(!stack.empty()) {
      const face_descriptor f = stack.back();
      stack.pop_back();
      if(!seen.insert(f)) continue;
      out.push_back(f);
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm)) {
        const face_descriptor g = face(opposite(h, tm), tm);
        if(g != boost::graph_traits<TriangleMesh>::null_face()) stack.push_back(g);
      }
    }
    return out;
  }

  int local(VertexIndexMap vimap, vertex_descriptor v) const
  {
    return m_local[static_cast<std::size_t>(get(vimap, v))];
  }

  /// `project_triangle()` of `LSCM_parameterizer_3`: the face in the orthonormal frame of origin
  /// `p0`, first axis along `p1 - p0`; `a` = x1, (`c`, `d`) = (x2, y2) (y1 is 0)
  template <typename Point_3>
  static void frame(const Point_3& p0, const Point_3& p1, const Point_3& p2, double& a, double& c, double& d)
  {
    using Kernel = typename CGAL::Kernel_traits<Point_3>::Kernel;
    using NT = typename Kernel::FT;
    using Vector_3 = typename Kernel::Vector_3;
    Vector_3 X = p1 - p0;
    const NT X_norm = std::sqrt(X * X);
    if(X_norm != 0.0) X = X / X_norm;
    Vector_3 Z = CGAL::cross_product(X, p2 - p0);
    const NT Z_norm = std::sqrt(Z * Z);
    if(Z_norm != 0.0) Z = Z / Z_norm;
    const Vector_3 Y = CGAL::cross_product(Z, X);
    // CGAL subtracts z0 = (0, 0) from z1 and z2: exact, so a, c, d are x1, x2, y2
    a = CGAL::to_double(std::sqrt((p1 - p0) * (p1 - p0)));
    c = CGAL::to_double((p2 - p0) * X);
    d = CGAL::to_double((p2 - p0) * Y);
  }

  /// adds the products of the coefficients of a row into the lower triangle
  void add_row_products(const std::array<std::pair<int, double>, 5>& row)
  {
    const int* outer = m_matrix.outerIndexPtr();
    const int* inner = m_matrix.innerIndexPtr();
    double* value = m_matrix.valuePtr();
    for(const auto& r : row)
      for(const auto& c : row) {
        if(r.first < c.first) continue;
        const int* first = inner + outer[c.first];
        const int* last = inner + outer[c.first + 1];
        const int* it = std::lower_bound(first, last, r.first);
        value[it - inner] += r.second * c.second;
      }
  }

  std::vector<face_descriptor> m_faces;      // the component, in `connected_component_faces()` order
  std::vector<vertex_descriptor> m_vertices; // by local number
  std::vector<int> m_local;                  // local number by vimap value, -1 if not in the component
  Matrix m_matrix;                           // 2n x 2n, lower triangle
  Error_code m_status = Error_code::ERROR_EMPTY_MESH;
};

/// LSCM of the connected component inside the border halfedge `bhd` of `tm`, like
/// `LSCM_parameterizer_3<TriangleMesh, BorderParameterizer>(border).parameterize(tm, bhd, uvmap,
/// vimap, vpmap)`: `border` places and marks (in `vpmap`) the pinned vertices, then the system is
/// assembled and solved (see `LSCM_system`). Returns the border parameterizer's error, or
/// `ERROR_EMPTY_MESH` / `ERROR_CANNOT_SOLVE_LINEAR_SYSTEM`, instead of asserting or writing NaNs.
template <typename TriangleMesh, typename VertexUVMap, typename VertexIndexMap, typename VertexParameterizedMap,
          typename BorderParameterizer =
            CGAL::Surface_mesh_parameterization::Two_vertices_parameterizer_3<TriangleMesh> >
CGAL::Surface_mesh_parameterization::Error_code
lscm_parameterize(const TriangleMesh& tm, typename boost::graph_traits<TriangleMesh>::halfedge_descriptor bhd,
                  VertexUVMap uvmap, VertexIndexMap vimap, VertexParameterizedMap vpmap,
                  BorderParameterizer border = BorderParameterizer())
{
  const LSCM_system<TriangleMesh, VertexIndexMap> system(tm, bhd, vimap);
  if(system.status() != CGAL::Surface_mesh_parameterization::OK) return system.status();
  const CGAL::Surface_mesh_parameterization::Error_code status =
    border.parameterize(tm, bhd, uvmap, vimap, vpmap);
  if(status != CGAL::Surface_mesh_parameterization::OK) return status;
  return system.solve(uvmap, vpmap);
}

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_LSCM_H
