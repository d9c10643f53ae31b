// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// Deformation of the source region inside the merging boundary so that its border lands on the
// target points: dual Laplacian editing (Au, Tai, Liu, Fu, "Dual Laplacian Editing for Meshes",
// IEEE TVCG 12(3), 2006), as "Optimal Boundaries for Poisson Mesh Merging" uses it, or CGAL's
// Surface_mesh_deformation (SR-ARAP) applied to the residual of the best similarity.

#ifndef CGAL_POISSON_MESH_MERGING_DUAL_LAPLACIAN_DEFORMATION_H
#define CGAL_POISSON_MESH_MERGING_DUAL_LAPLACIAN_DEFORMATION_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/parameters.h>
#include <CGAL/Poisson_mesh_merging/internal/dual_laplacian_solver.h>
#include <CGAL/Poisson_mesh_merging/internal/face_set.h>
#include <CGAL/Poisson_mesh_merging/similarity_transform.h>

#include <CGAL/Simple_cartesian.h>

#include <functional>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <Eigen/Dense>

#include <chrono>
#include <cmath>
#include <limits>
#include <cstddef>
#include <iterator>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// What `deform_region()` (and `deform_dual_laplacian()`) did.
struct Deformation_result
{
  /// number of iterations done (linear solves for dual Laplacian editing, ARAP iterations for ARAP)
  std::size_t number_of_iterations = 0;
  /// largest vertex displacement during the last iteration, divided by the bounding-box diagonal
  /// of the region's initial guess
  double last_step = 0.;
  /// `true` if `last_step` reached the convergence threshold before the iteration cap
  bool converged = false;
  /// largest distance between a constrained vertex's new position and its target (the border is
  /// a hard constraint: 0 up to rounding)
  double constraint_residual = 0.;
  /// dual Laplacian editing only: `‖L D x − s R δ‖ / ‖s δ‖` at the end (0 when the border moves by
  /// a similarity of scale `s`); `-1` for ARAP
  double relative_laplacian_residual = -1.;
  /// `true` if the dual Laplacian normal matrix was singular and a tiny proximal term was added
  bool regularized = false;
  /// time spent building and factoring the system (seconds)
  double preprocessing_seconds = 0.;
  /// time spent iterating (seconds); divide by `number_of_iterations` for the time per iteration
  double iteration_seconds = 0.;
};

/// \ingroup PkgPoissonMeshMergingRef
/// The defaults of the named parameters of `deform_region()` and `deform_dual_laplacian()`.
struct Deformation_defaults
{
  /// `number_of_iterations`: the cap of the alternation of the linear solve and the rotations
  static constexpr unsigned int number_of_iterations = 50;
  /// `convergence_threshold`: the step, relative to the region's size, at which it has converged
  static constexpr double convergence_threshold = 1e-5;
  /// `scale`
  static constexpr double scale = 1.;
  /// `deformation`
  static constexpr Deformation deformation = Deformation::DUAL_LAPLACIAN;
};

namespace internal {

/// The region's linear system cannot be factored, or the deformer's result is not finite
/// (degenerate faces): a type of its own so that the automatic boundary choice can skip such a
/// candidate and no other failure.
struct Region_not_deformable : Invalid_input
{
  explicit Region_not_deformable(const std::string& what) : Invalid_input(Error_code::DEGENERATE_INPUT, what) {}
};


template <typename Point>
Eigen::Vector3d dl_to_eigen(const Point& p)
{
  return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// the border's best similarity at scale s (fit_similarity_transformation()), on Eigen vectors
inline std::function<Eigen::Vector3d(const Eigen::Vector3d&)>
dl_border_similarity(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& tgt, double s)
{
  using K = CGAL::Simple_cartesian<double>;
  std::vector<K::Point_3> p, q;
  for(const Eigen::Vector3d& a : src) p.emplace_back(a.x(), a.y(), a.z());
  for(const Eigen::Vector3d& b : tgt) q.emplace_back(b.x(), b.y(), b.z());
  const Similarity_transformation_3<K> T =
    p.empty() ? Similarity_transformation_3<K>()
                                            : fit_similarity_transformation(p, q, parameters::scale(s));
  return [T](const Eigen::Vector3d& a) {
    const K::Point_3 y = T(K::Point_3(a.x(), a.y(), a.z()));
    return Eigen::Vector3d(y.x(), y.y(), y.z());
  };
}

inline double dl_bbox_diagonal(const std::vector<Eigen::Vector3d>& x)
{
  if(x.empty()) return 0.;
  Eigen::Vector3d lo = x.front(), hi = x.front();
  for(const Eigen::Vector3d& p : x) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  return (hi - lo).norm();
}


// the region of `deform_region()` by local vertex index: its vertices, triangles and
// border, the rest positions, and in `x` the border vertices' targets (then the result)
template <typename TriangleMesh>
struct Deformation_region
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  std::unordered_map<vertex_descriptor, std::size_t> local; // vertex -> local index
  std::vector<vertex_descriptor> vertices;
  std::vector<std::array<std::size_t, 3> > tris;
  std::vector<bool> is_border;
  std::vector<Eigen::Vector3d> x, rest;
  // the border vertices' rest positions and targets, in local index order
  std::vector<Eigen::Vector3d> border_src, border_tgt;
};

// the vertices, triangles and border vertices of the region `faces` (`face_set` the same faces)
template <typename TriangleMesh>
void dl_index_region(const TriangleMesh& tm, const std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>& faces,
                     const Descriptor_set<typename boost::graph_traits<TriangleMesh>::face_descriptor>& face_set,
                     Deformation_region<TriangleMesh>& r)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  for(face_descriptor f : faces) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const vertex_descriptor v = target(h, tm);
      auto ins = r.local.emplace(v, r.vertices.size());
      if(ins.second) { r.vertices.push_back(v); r.is_border.push_back(false); }
      t[k++] = ins.first->second;
      const face_descriptor g = face(opposite(h, tm), tm);
      if(g == boost::graph_traits<TriangleMesh>::null_face() || !face_set.contains(g)) {
        r.is_border[r.local[v]] = true;
        auto ins2 = r.local.emplace(source(h, tm), r.vertices.size());
        if(ins2.second) { r.vertices.push_back(source(h, tm)); r.is_border.push_back(false); }
        r.is_border[ins2.first->second] = true;
      }
    }
    r.tris.push_back(t);
  }
}

// the targets of `constraints` into `r.x`, the rest positions, the border's sources and targets;
// throws for a constraint that is not on a border vertex, repeated or not finite, a non-finite
// rest position, a border vertex without target
template <typename TriangleMesh, typename ConstraintRange, typename VPM, typename VIM>
void dl_take_constraints(const ConstraintRange& constraints, const VPM& vpm, const VIM& vim,
                         Deformation_region<TriangleMesh>& r)
{
  using Vec3 = Eigen::Vector3d;
  const std::size_t nv = r.vertices.size();
  r.x.resize(nv);
  std::vector<bool> has_target(nv, false);
  for(const auto& c : constraints) {
    const typename Deformation_region<TriangleMesh>::vertex_descriptor v = c.first;
    auto it = r.local.find(v);
    const std::size_t vid = std::size_t(get(vim, v));
    if(it == r.local.end() || !r.is_border[it->second])
      throw Invalid_input(Error_code::INVALID_CORRESPONDENCE, "vertex " + std::to_string(vid) +
                          (it == r.local.end() ? " is not a vertex of the region"
                                               : " is inside the region; only its border vertices are constrained"),
                          vid);
    if(has_target[it->second])
      throw Invalid_input(Error_code::INVALID_CORRESPONDENCE, "vertex " + std::to_string(vid) +
                          " has two targets", vid);
    const Vec3 q = dl_to_eigen(c.second);
    if(!q.allFinite())
      throw Invalid_input(Error_code::INVALID_CORRESPONDENCE, "the target of vertex " +
                          std::to_string(vid) + " is not finite", vid);
    has_target[it->second] = true;
    r.x[it->second] = q;
  }
  r.rest.resize(nv);
  for(std::size_t i = 0; i < nv; ++i) {
    r.rest[i] = dl_to_eigen(get(vpm, r.vertices[i]));
    if(!r.rest[i].allFinite())
      throw Invalid_input(Error_code::DEGENERATE_INPUT, "vertex " +
                          std::to_string(get(vim, r.vertices[i])) + " has a non-finite position",
                          std::size_t(get(vim, r.vertices[i])));
    if(r.is_border[i]) {
      if(!has_target[i])
        throw Invalid_input(Error_code::MISSING_CORRESPONDENCE, "border vertex " +
                            std::to_string(get(vim, r.vertices[i])) + " of the region has no target",
                            std::size_t(get(vim, r.vertices[i])));
      r.border_src.push_back(r.rest[i]);
      r.border_tgt.push_back(r.x[i]);
    }
  }
}

// the surface beyond the border (`border_neighbors` of `np`): per border edge, as run by its
// face, by local indices; throws for a halfedge that is not a border halfedge of the region or a
// point that is not finite
template <typename TriangleMesh, typename Point_3, typename NamedParameters>
std::map<std::pair<std::size_t, std::size_t>, Eigen::Vector3d>
dl_border_neighbors(const TriangleMesh& tm, const NamedParameters& np,
                    const Descriptor_set<typename boost::graph_traits<TriangleMesh>::face_descriptor>& face_set,
                    const Deformation_region<TriangleMesh>& r)
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  std::map<std::pair<std::size_t, std::size_t>, Eigen::Vector3d> outside;
  // a copy: get_parameter() returns a temporary, which a range-for over a reference to it outlives
  const auto neighbors = choose_parameter(get_parameter(np, internal_np::border_neighbors),
                                          std::vector<std::pair<halfedge_descriptor, Point_3> >());
  for(const auto& n : neighbors) {
    const halfedge_descriptor h = n.first;
    const auto a = r.local.find(source(h, tm)), b = r.local.find(target(h, tm));
    const auto g = face(opposite(h, tm), tm);
    if(!face_set.contains(face(h, tm)) || a == r.local.end() || b == r.local.end() ||
       (g != boost::graph_traits<TriangleMesh>::null_face() && face_set.contains(g)))
      throw Invalid_input(Error_code::INVALID_PARAMETER, "border_neighbors: a halfedge is not a border halfedge "
                          "of the region (its face in the region, the opposite face outside)");
    const Eigen::Vector3d p = dl_to_eigen(n.second);
    if(!p.allFinite())
      throw Invalid_input(Error_code::INVALID_PARAMETER, "border_neighbors: a point is not finite");
    outside[{a->second, b->second}] = p;
  }
  return outside;
}

// the vertices' elimination ranks (`elimination_order_map` of `np`) by local index, empty if not
// given or without SuiteSparse (Eigen's factorisation orders by AMD: the map is not read)
template <typename TriangleMesh, typename NamedParameters>
std::vector<std::size_t> dl_elimination_ranks(const NamedParameters& np, const Deformation_region<TriangleMesh>& r)
{
  std::vector<std::size_t> rank;
#ifdef CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::elimination_order_map_t>::value) {
    const auto eom = CGAL::parameters::get_parameter(np, internal_np::elimination_order_map);
    rank.reserve(r.vertices.size());
    for(const auto& v : r.vertices) rank.push_back(std::size_t(get(eom, v)));
  }
#else
  (void)np;
  (void)r;
#endif
  return rank;
}

// An elimination order for the dual Laplacian systems of regions inside `faces` (a region and
// the smaller ones that it holds, e.g. `merge_meshes()`'s candidate regions inside `Ω0`), as
// `elimination_order_map` takes it: a rank per vertex of `faces`. METIS's nested dissection
// (`nested_dissection_ranks()`) of the pattern of the normal matrix of `faces`' own system: two
// vertices are coupled when a face of `faces`, or one across its edges, holds both. The system
// of a region inside `faces` couples only some of these pairs (its border's slots are fixed), so
// the order restricted to its free vertices still dissects it. (METIS's own order of each system
// gives factors with 27 to 31% fewer entries than AMD's at 126K and 501K region vertices, for
// 55 to 63% fewer flops, but each of its runs takes 8 times as long as AMD's: one run for all the
// regions keeps the sparser factors. CLI merges of `scale_cli.sh`'s level-3 meshes, in a row:
// the candidates' deformations 26.9 to 21.2 s, the largest one's factorisation 5.9 to 3.6 s; the
// boundaries with the METIS run beside them 7.1 to 9.7 s; the whole merge 87.3 to 85.1 s, its
// points moved by rounding: up to 1.4e-7 of the mesh's size.) Empty without SuiteSparse or when
// METIS fails.
template <typename TriangleMesh, typename FaceRange>
std::unordered_map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, std::size_t>
dual_laplacian_elimination_order(const TriangleMesh& tm, const FaceRange& faces)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  const Descriptor_set<face_descriptor> in(faces);
  std::unordered_map<vertex_descriptor, int> local;
  std::vector<vertex_descriptor> vertices;
  std::vector<int> start(1, 0), rows, row;
  auto add_face_vertices = [&](face_descriptor g) {
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(g, tm), tm)) {
      const auto ins = local.emplace(target(h, tm), int(vertices.size()));
      if(ins.second) vertices.push_back(target(h, tm));
      row.push_back(ins.first->second);
    }
  };
  for(face_descriptor f : faces) { // row f: f's vertices and those of the faces across its edges
    row.clear();
    add_face_vertices(f);
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const face_descriptor g = face(opposite(h, tm), tm);
      if(g != boost::graph_traits<TriangleMesh>::null_face() && in.contains(g)) add_face_vertices(g);
    }
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    rows.insert(rows.end(), row.begin(), row.end());
    if(rows.size() > std::size_t((std::numeric_limits<int>::max)())) return {}; // CHOLMOD's int indices
    start.push_back(int(rows.size()));
  }
  const std::vector<std::size_t> rank = nested_dissection_ranks(vertices.size(), start, rows);
  std::unordered_map<vertex_descriptor, std::size_t> order;
  for(std::size_t i = 0; i < rank.size(); ++i) order.emplace(vertices[i], rank[i]);
  return order;
}

// the faces' weights (`face_weight_map` of `np`, empty if not given): the stiffness of each
// face's coordinate; throws for a weight out of (0, 1e6]
template <typename NamedParameters, typename FaceDescriptor>
std::vector<double> dl_face_weights(const NamedParameters& np, const std::vector<FaceDescriptor>& faces)
{
  std::vector<double> row_weight;
  if constexpr(!CGAL::parameters::is_default_parameter<NamedParameters, internal_np::face_weight_map_t>::value) {
    const auto fwm = CGAL::parameters::get_parameter(np, internal_np::face_weight_map);
    for(FaceDescriptor f : faces) {
      const double w = double(get(fwm, f));
      if(!std::isfinite(w) || !(w > 0.) || w > 1e6)
        throw Invalid_input(Error_code::INVALID_PARAMETER, "face_weight_map: a weight is not in (0, 1e6]");
      row_weight.push_back(w);
    }
  }
  return row_weight;
}

// `Deformation::DUAL_LAPLACIAN`: dual Laplacian editing of the region from the border's best
// rotation and translation at scale s, the result into `r.x`
template <typename TriangleMesh>
void deform_region_by_dual_laplacian(Deformation_region<TriangleMesh>& r,
                                     const std::map<std::pair<std::size_t, std::size_t>, Eigen::Vector3d>& outside,
                                     const std::vector<double>& row_weight,
                                     const std::vector<std::size_t>& elimination_rank, double s,
                                     unsigned int max_iterations, double threshold, Deformation_result& result)
{
  // ---- initial guess: the border's best rotation and translation at scale s
  const auto T = dl_border_similarity(r.border_src, r.border_tgt, s);
  for(std::size_t i = 0; i < r.vertices.size(); ++i)
    if(!r.is_border[i]) r.x[i] = T(r.rest[i]);
  const double diag = dl_bbox_diagonal(r.x);

  Dual_laplacian_system system(r.tris, r.is_border, r.rest, outside, row_weight, elimination_rank);
  if(!system.factorization_ok())
    throw Region_not_deformable("the dual Laplacian system of the region could not be factored");
  const Dual_laplacian_iteration_report rep = system.iterate(r.x, s, max_iterations, threshold * diag);
  result.number_of_iterations = rep.iterations;
  result.last_step = diag > 0. ? rep.last_step / diag : rep.last_step;
  result.converged = rep.converged;
  result.relative_laplacian_residual = rep.relative_residual;
  result.regularized = system.is_regularized();
  result.preprocessing_seconds = system.factorization_seconds();
  result.iteration_seconds = rep.solve_seconds;
}

// `Deformation::ARAP`: CGAL's SR-ARAP on a `Surface_mesh` copy of the region `faces` of `tm`,
// after the similarity (scale s) of the border, the result into `r.x`
template <typename Point_3, typename TriangleMesh, typename FaceDescriptor, typename VPM, typename NamedParameters>
void deform_region_by_arap(const TriangleMesh& tm, const std::vector<FaceDescriptor>& faces, const VPM& vpm,
                           const NamedParameters& np, Deformation_region<TriangleMesh>& r, double s,
                           unsigned int max_iterations, double threshold, Deformation_result& result)
{
  using Vec3 = Eigen::Vector3d;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using Copy = CGAL::Surface_mesh<Point_3>;
  using copy_vertex = typename boost::graph_traits<Copy>::vertex_descriptor;
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t nv = r.vertices.size();
  const auto T = dl_border_similarity(r.border_src, r.border_tgt, s);
  CGAL::Face_filtered_graph<TriangleMesh> ffg(tm, faces, np);
  Copy copy;
  std::vector<std::pair<vertex_descriptor, copy_vertex> > v2v;
  CGAL::copy_face_graph(ffg, copy,
                        CGAL::parameters::vertex_point_map(vpm)
                          .vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
  std::vector<copy_vertex> to_copy(nv);
  for(const auto& p : v2v) to_copy[r.local.at(p.first)] = p.second;
  for(std::size_t i = 0; i < nv; ++i) {
    const Vec3 y = T(r.rest[i]);
    copy.point(to_copy[i]) = Point_3(y.x(), y.y(), y.z());
  }
  std::vector<Vec3> init(nv);
  for(std::size_t i = 0; i < nv; ++i) init[i] = r.is_border[i] ? r.x[i] : T(r.rest[i]);
  const double diag = dl_bbox_diagonal(init);

  CGAL::Surface_mesh_deformation<Copy, CGAL::Default, CGAL::Default, CGAL::SRE_ARAP> deformer(copy);
  for(std::size_t i = 0; i < nv; ++i) {
    if(r.is_border[i]) deformer.insert_control_vertex(to_copy[i]);
    else deformer.insert_roi_vertex(to_copy[i]);
  }
  for(std::size_t i = 0; i < nv; ++i)
    if(r.is_border[i]) deformer.set_target_position(to_copy[i], Point_3(r.x[i].x(), r.x[i].y(), r.x[i].z()));
  if(!deformer.preprocess())
    throw Region_not_deformable("CGAL's ARAP deformer could not factor its system on this region");
  const auto t1 = std::chrono::steady_clock::now();
  result.preprocessing_seconds = std::chrono::duration<double>(t1 - t0).count();
  std::vector<Vec3> prev(nv);
  for(std::size_t i = 0; i < nv; ++i) prev[i] = dl_to_eigen(copy.point(to_copy[i]));
  const double tol = threshold * diag;
  while(result.number_of_iterations < max_iterations) {
    deformer.deform(1, 0.);
    ++result.number_of_iterations;
    double step = 0.;
    for(std::size_t i = 0; i < nv; ++i) {
      const Vec3 y = dl_to_eigen(copy.point(to_copy[i]));
      step = (std::max)(step, (y - prev[i]).norm());
      prev[i] = y;
    }
    result.last_step = diag > 0. ? step / diag : step;
    if(step <= tol) { result.converged = true; break; }
  }
  result.iteration_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  for(std::size_t i = 0; i < nv; ++i)
    if(!r.is_border[i]) r.x[i] = prev[i];
  for(std::size_t i = 0; i < nv; ++i)
    if(!r.x[i].allFinite())
      throw Region_not_deformable("CGAL's ARAP deformer produced non-finite positions on this region");
}

} // namespace internal

/// \ingroup PkgPoissonMeshMergingRef
///
/// deforms the region `region_faces` of `tm` so that each of its border vertices lands on its
/// target point, and writes the new position of every vertex of the region to `new_positions`.
///
/// With `deformation = Deformation::DUAL_LAPLACIAN` (default) this is dual Laplacian editing
/// (Au et al. 2006): the dual vertices are the face centroids `c = D x`; each has three neighbour
/// slots, the centroids of the faces across its edges, or, across a border edge of the region, the
/// edge's midpoint (fixed by the constraints; with only the existing neighbours the system is
/// singular on some common connectivities, e.g. grids with alternating diagonals). Its dual
/// Laplacian coordinate is stored in its local frame as in the paper: the barycentric coordinates
/// of its projection on the plane of its slots (rotation invariant) and its height `h` along that
/// plane's normal `n`. Each iteration takes the normals of the current surface and solves
/// `min ‖(D − W S) x − s h n‖²` for the free vertices directly in least squares, the border
/// vertices being hard constraints eliminated from the unknowns; the iteration stops when the
/// largest vertex displacement of a step is small. It is Anderson-accelerated (each iterate
/// extrapolated from the last ten steps: the same fixed point in several times fewer solves; a
/// plain iteration that has a stiff part, a `face_weight_map` of 100, still creeps after 20,000
/// solves where the accelerated one has converged in 130). The sparse normal matrix does not change: it is factored
/// once (CHOLMOD's Cholesky when the package is built with it, else Eigen's
/// `SimplicialLDLT`) and each iteration is a back-substitution. The
/// initial guess is the region moved by the least-squares similarity of its border onto the
/// targets. When the border moves by a similarity of scale `s` and `scale(s)` is given, the result
/// is that similarity's image of the region (to rounding). A planar region with planar targets is
/// solved in one linear solve (all heights are 0).
///
/// With `deformation = Deformation::ARAP`, CGAL's `Surface_mesh_deformation<..., SRE_ARAP>` is run
/// on a `Surface_mesh` copy of the region (`Face_filtered_graph` + `copy_face_graph`, so `tm` stays
/// untouched), after moving the copy by the border's best rotation and translation with scale `s`
/// (SR-ARAP cannot absorb a scale change and converges slowly on large rotations): ARAP deforms
/// only the residual, the border vertices being its control vertices, placed on their targets.
///
/// The region may have any topology (handles, several components).
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam FaceRange a range of `boost::graph_traits<TriangleMesh>::face_descriptor`
/// \tparam ConstraintRange a range whose value type has `first` (a vertex descriptor) and `second`
///         (a point convertible to `double` coordinates), e.g. `std::vector<std::pair<vertex_descriptor, Point_3>>`
///         or `std::map<vertex_descriptor, Point_3>`
/// \tparam VertexPositionOutputMap a model of `WritablePropertyMap` with key `vertex_descriptor`
///         and value the point type of the vertex point map
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the mesh (not modified)
/// \param region_faces the faces of the region to deform
/// \param constraints one target point for each border vertex of the region (every border vertex
///        must appear once; no other vertex may appear)
/// \param new_positions receives the new position of every vertex of the region (border vertices:
///        exactly their targets); nothing is written if an exception is thrown
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class (its `Point_3` is written)}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{used only to report the index of an offending vertex}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_iterations}
///     \cgalParamDescription{the maximal number of iterations (at least 1)}
///     \cgalParamType{unsigned int}
///     \cgalParamDefault{50}
///   \cgalParamNEnd
///   \cgalParamNBegin{Poisson_mesh_merging::parameters::convergence_threshold}
///     \cgalParamDescription{stop when the largest vertex displacement of an iteration is at most
///                           this fraction of the bounding-box diagonal of the initial guess}
///     \cgalParamType{double}
///     \cgalParamDefault{1e-5}
///   \cgalParamNEnd
///   \cgalParamNBegin{Poisson_mesh_merging::parameters::scale}
///     \cgalParamDescription{the uniform scale `s` of the Laplacian coordinates (for ARAP: of the
///                           rest shape), e.g. the scale of the fitted similarity (paper, §5)}
///     \cgalParamType{double, finite and positive}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{Poisson_mesh_merging::parameters::border_neighbors}
///     \cgalParamDescription{for border edges of the region, a point of the surface that goes on
///       beyond the edge (e.g. the target just outside the seam): the dual Laplacian's slot across
///       that edge is the point, fixed, instead of the edge's midpoint, and at rest the reflection of
///       the face's centroid across the edge in the face's plane; so the region leaves its border
///       tangent to that surface. Ignored by ARAP (its energy has no slot across the border: it
///       keeps the positions only).}
///     \cgalParamType{a range of `std::pair<halfedge_descriptor, Point_3>`, each halfedge a border
///       halfedge of the region whose face is in the region}
///     \cgalParamDefault{empty: the midpoints, positions only}
///   \cgalParamNEnd
///   \cgalParamNBegin{Poisson_mesh_merging::parameters::face_weight_map}
///     \cgalParamDescription{a weight per face of the region: how strongly its dual Laplacian
///       coordinate is kept in the least squares (e.g. larger on a feature that must keep its
///       shape while the rest of the region bends). Ignored by ARAP.}
///     \cgalParamType{a readable property map with `face_descriptor` keys and `double` values in (0, 1e6]}
///     \cgalParamDefault{1 for every face}
///   \cgalParamNEnd
///   \cgalParamNBegin{Poisson_mesh_merging::parameters::elimination_order_map}
///     \cgalParamDescription{a rank per vertex of the region: the sparse Cholesky factorisation
///       of the dual Laplacian system (CHOLMOD) eliminates the free vertices by increasing rank,
///       instead of ordering each system by AMD. Several regions inside one larger region can
///       share one nested-dissection order of it, computed once (as `merge_meshes()` does for its
///       candidate regions inside `Ω0`): sparser factors, without a METIS run per region. It
///       changes only the rounding of the result. Ignored by ARAP and without SuiteSparse.}
///     \cgalParamType{a readable property map with `vertex_descriptor` keys and integral values,
///       defined on every vertex of the region (ties are broken by the region's own order)}
///     \cgalParamDefault{CHOLMOD's AMD ordering of each system}
///   \cgalParamNEnd
///   \cgalParamNBegin{Poisson_mesh_merging::parameters::deformation}
///     \cgalParamDescription{the deformer}
///     \cgalParamType{`Deformation`}
///     \cgalParamDefault{`Deformation::DUAL_LAPLACIAN`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the number of iterations, the last step, whether it converged, and the residuals
///
/// \throws Invalid_input with `EMPTY_REGION` if `region_faces` is empty; `INVALID_FACE` for a null
///         or repeated face; `NOT_A_TRIANGLE_MESH` for a face that is not a triangle;
///         `INVALID_CORRESPONDENCE` for a constraint on a vertex that is not a border vertex of
///         the region, a repeated constrained vertex, or a target that is not finite;
///         `MISSING_CORRESPONDENCE` for a border vertex without target; `INVALID_PARAMETER` for
///         `number_of_iterations` 0, a non-finite or non-positive `scale`, a negative or non-finite
///         `convergence_threshold`; `DEGENERATE_INPUT` if the linear system cannot be factored.
///         In every case nothing has been written to `new_positions`.
template <typename TriangleMesh, typename FaceRange, typename ConstraintRange,
          typename VertexPositionOutputMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Deformation_result deform_region(const TriangleMesh& tm,
                                 const FaceRange& region_faces,
                                 const ConstraintRange& constraints,
                                 VertexPositionOutputMap new_positions,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using VPM = typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  using GT = typename GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Point_3 = typename GT::Point_3;

  const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);

  // ---- options
  const unsigned int max_iterations =
    choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations),
                     Deformation_defaults::number_of_iterations);
  const double threshold = choose_parameter(get_parameter(np, internal_np::convergence_threshold),
                                            Deformation_defaults::convergence_threshold);
  const double s = choose_parameter(get_parameter(np, internal_np::scale), Deformation_defaults::scale);
  const Deformation method = choose_parameter(get_parameter(np, internal_np::deformation),
                                              Deformation_defaults::deformation);
  if(max_iterations == 0)
    throw Invalid_input(Error_code::INVALID_PARAMETER, "number_of_iterations must be at least 1");
  if(!std::isfinite(threshold) || threshold < 0.)
    throw Invalid_input(Error_code::INVALID_PARAMETER,
                        "convergence_threshold must be finite and non-negative");
  if(!std::isfinite(s) || s <= 0.)
    throw Invalid_input(Error_code::INVALID_PARAMETER, "scale must be finite and positive");

  // ---- region: faces, vertices, border; the constraints; the surface beyond the border; the
  // faces' weights
  const std::vector<face_descriptor> faces =
    internal::checked_region_faces(tm, region_faces, np, "the region to deform");
  const internal::Descriptor_set<face_descriptor> face_set(faces);
  internal::Deformation_region<TriangleMesh> r;
  internal::dl_index_region(tm, faces, face_set, r);
  internal::dl_take_constraints(constraints, vpm, vim, r);
  const std::map<std::pair<std::size_t, std::size_t>, Eigen::Vector3d> outside =
    internal::dl_border_neighbors<TriangleMesh, Point_3>(tm, np, face_set, r);
  const std::vector<double> row_weight = internal::dl_face_weights(np, faces);

  // ---- the deformer
  Deformation_result result;
  if(method == Deformation::DUAL_LAPLACIAN)
    internal::deform_region_by_dual_laplacian(r, outside, row_weight, internal::dl_elimination_ranks(np, r), s,
                                              max_iterations, threshold, result);
  else
    internal::deform_region_by_arap<Point_3>(tm, faces, vpm, np, r, s, max_iterations, threshold, result);

  // ---- output (border vertices: exactly their targets)
  for(std::size_t i = 0; i < r.vertices.size(); ++i) {
    const Point_3 p(r.x[i].x(), r.x[i].y(), r.x[i].z());
    put(new_positions, r.vertices[i], p);
    if(r.is_border[i]) // the hard constraint, measured on what is written
      result.constraint_residual = (std::max)(result.constraint_residual, (internal::dl_to_eigen(p) - r.x[i]).norm());
  }
  return result;
}

/// \ingroup PkgPoissonMeshMergingRef
///
/// dual Laplacian editing of the region `region_faces` of `tm` with its border vertices on their
/// target points: `deform_region()` with `deformation = Deformation::DUAL_LAPLACIAN` (a
/// `deformation` in `np` is overridden); the parameters, named parameters, result and exceptions
/// are those of `deform_region()`.
template <typename TriangleMesh, typename FaceRange, typename ConstraintRange,
          typename VertexPositionOutputMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Deformation_result deform_dual_laplacian(const TriangleMesh& tm,
                                         const FaceRange& region_faces,
                                         const ConstraintRange& constraints,
                                         VertexPositionOutputMap new_positions,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  return deform_region(tm, region_faces, constraints, new_positions,
                       parameters::deformation(Deformation::DUAL_LAPLACIAN, np));
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_DUAL_LAPLACIAN_DEFORMATION_H
