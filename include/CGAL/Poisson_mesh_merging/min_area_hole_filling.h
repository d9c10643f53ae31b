// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// Minimum-area triangulation of a closed 3D polyline (Barequet and Sharir 1995, the dynamic
// program over sub-polygons (i..k) with split vertex j), and the hole filling of a triangle mesh
// built on it. The paper fills the hole of the feature region with it before parameterizing the
// band (Section 3, step 2).
//
// Written by hand because CGAL 5.5's `Polygon_mesh_processing::triangulate_hole()` and
// `triangulate_hole_polyline()` have no area-only weight: they minimise the worst dihedral angle
// first and use the area only as a tie-breaker (`Weight_min_max_dihedral_and_area`), and their
// `weight_calculator` named parameter is read by the fairing step only. The validity rules of
// the mesh version follow CGAL's (`Is_valid_existing_edges_and_degenerate_triangle`): no
// diagonal that already is an edge of the mesh, no degenerate triangle (here: if avoidable).

#ifndef CGAL_POISSON_MESH_MERGING_MIN_AREA_HOLE_FILLING_H
#define CGAL_POISSON_MESH_MERGING_MIN_AREA_HOLE_FILLING_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/internal/parallel.h>
#include <CGAL/Poisson_mesh_merging/parameters.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/number_utils.h>
#include <CGAL/value_type_traits.h>

#include <boost/graph/graph_traits.hpp>

#include <Eigen/Core>

#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <thread>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

#ifndef DOXYGEN_RUNNING
namespace internal {

// The Barequet-Sharir dynamic program. Vertices 0..n-1 of a closed polygon; W(i,k) is the best
// triangulation of the sub-polygon i, i+1, ..., k closed by the chord (i,k):
//   W(i,i+1) = 0,   W(i,k) = min_{i<j<k} W(i,j) + W(j,k) + cost(i,j,k).
// O(n^3) time, O(n^2) memory: W is stored in a full n x n array whose two triangles hold the same
// values (W[i][k] = W[k][i]), so that both W(i,j) (row i) and W(j,k) (row k) are read
// contiguously in the inner loop over j. The argmin lives in an n x n int array.
//
// AvoidDegenerate == false: cost = area, pure minimum area; ties go to the smallest j.
// AvoidDegenerate == true : cost = (number of degenerate triangles, area) compared
//   lexicographically, and chords with forbidden(i,k) are not used (cost +infinity).
//   A triangle is degenerate if `collinear(i,j,k)` (an exact predicate is expected); it is only
//   called when the floating-point cross product is too small to decide.
class Min_area_triangulator
{
public:
  struct Result
  {
    bool valid = false;         // false: every triangulation uses a forbidden chord
    double area = 0.;           // total area (accumulated in double)
    std::size_t degenerate = 0; // number of degenerate triangles (AvoidDegenerate only)
  };

  Min_area_triangulator(const std::vector<double>& x, const std::vector<double>& y,
                        const std::vector<double>& z)
    : m_x(x), m_y(y), m_z(z), m_n(static_cast<int>(x.size()))
  {}

  /// the polygons of fewer vertices are triangulated on one thread (the threads' start costs
  /// more than their share of the work)
  static constexpr int parallel_from = 128;

  /// `threads` (0: all cores): see the blocks' schedule below; the result does not depend on it
  template <bool AvoidDegenerate, typename Forbidden, typename Collinear>
  Result run(const Forbidden& forbidden, const Collinear& collinear,
             std::vector<std::array<int, 3> >& triangles, unsigned threads = 1)
  {
    const int n = m_n;
    const std::size_t N = static_cast<std::size_t>(n);
    const double inf = std::numeric_limits<double>::infinity();
    static const int FORBIDDEN = 1 << 29;
    // The degeneracy filter: a triangle whose squared cross product is above `filter_ratio` times
    // the product of its squared edges (plus the rounding of the coordinates, `rounding`) is not
    // collinear; below, the exact predicate decides. 1e-20 is a sine of 1e-10, far above rounding.
    constexpr double filter_ratio = 1e-20, rounding = 1e-13;
    triangles.clear();
    std::vector<double> W(N * N, 0.);
    std::vector<int> arg(N * N, -1);
    std::vector<int> D(AvoidDegenerate ? N * N : 0, 0);

    double max_abs = 0.;
    for(int i = 0; i < n; ++i)
      max_abs = (std::max)(max_abs, (std::max)(std::abs(m_x[i]),
                                               (std::max)(std::abs(m_y[i]), std::abs(m_z[i]))));
    const double delta2 = (rounding * max_abs) * (rounding * max_abs);

    // The costs of all splits j of (i,k) are evaluated with Eigen array expressions (explicitly
    // vectorized: sqrt included), then scanned for the argmin.
    typedef Eigen::Map<const Eigen::ArrayXd> CMap;
    const CMap X(m_x.data(), n), Y(m_y.data(), n), Z(m_z.data(), n);
    auto compute = [&](const int i, const int k, Eigen::ArrayXd& buffer, Eigen::ArrayXd& c2buffer) {
      const double xi = X[i], yi = Y[i], zi = Z[i];
      const double* Wi = W.data() + std::size_t(i) * N;
      const std::size_t ik = std::size_t(i) * N + k, ki = std::size_t(k) * N + i;
      if(AvoidDegenerate && !(i == 0 && k == n - 1) && forbidden(i, k)) {
        W[ik] = W[ki] = inf;
        D[ik] = D[ki] = FORBIDDEN;
        return;
      }
      const double* Wk = W.data() + std::size_t(k) * N;
      const double bx = X[k] - xi, by = Y[k] - yi, bz = Z[k] - zi;
      const int len = k - i - 1; // j = i+1 .. k-1
      const auto ax = X.segment(i + 1, len) - xi;
      const auto ay = Y.segment(i + 1, len) - yi;
      const auto az = Z.segment(i + 1, len) - zi;
      const auto c2 = (ay * bz - az * by).square() + (az * bx - ax * bz).square() +
                      (ax * by - ay * bx).square();
      const CMap wi(Wi + i + 1, len), wk(Wk + i + 1, len);
      double best = inf;
      int best_j = -1;
      if(!AvoidDegenerate) {
        buffer.head(len) = wi + wk + 0.5 * c2.sqrt();
        const double* v = buffer.data();
        for(int t = 0; t < len; ++t)
          if(v[t] < best) { best = v[t]; best_j = t; }
        if(best_j >= 0) best_j += i + 1;
      }
      else {
        c2buffer.head(len) = c2;
        buffer.head(len) = wi + wk + 0.5 * c2buffer.head(len).sqrt();
        const double* v = buffer.data();
        const double* cc = c2buffer.data();
        const int* Di = D.data() + std::size_t(i) * N;
        const int* Dk = D.data() + std::size_t(k) * N;
        const double b2 = bx * bx + by * by + bz * bz;
        int best_d = FORBIDDEN;
        for(int t = 0; t < len; ++t) {
          const int j = i + 1 + t;
          int d = Di[j] + Dk[j];
          if(d >= FORBIDDEN || d > best_d) continue;
          // floating-point filter; the exact predicate decides the doubtful cases
          const double ajx = X[j] - xi, ajy = Y[j] - yi, ajz = Z[j] - zi;
          const double a2 = ajx * ajx + ajy * ajy + ajz * ajz;
          if(cc[t] <= filter_ratio * (a2 + delta2) * (b2 + delta2) && collinear(i, j, k)) ++d;
          if(d > best_d) continue;
          if(d < best_d || v[t] < best) { best_d = d; best = v[t]; best_j = j; }
        }
        D[ik] = D[ki] = best_d;
        if(best_d >= FORBIDDEN) best = inf;
      }
      W[ik] = W[ki] = best;
      arg[ik] = best_j;
    };
    // Blocks of B consecutive rows i share each row segment W[k][.] while it is in cache:
    // for a fixed k, W(i,k) is computed for i descending in the block, which respects the
    // dependencies (W(i,j), j < k, from earlier k; W(j,k), j > i, from this k or earlier blocks).
    // Block b (rows n-3-bB down) needs of the earlier blocks only their column k, and block b-1
    // has finished it only once every earlier block has: so on several threads, thread t takes
    // blocks t, t + T, ..., and each block goes on to column k once the block before it has
    // passed k (`done`: the first column it has not finished; none is needed below its first
    // column + 1, where W(j,k) is the base case). Each entry is computed as on one thread: the
    // same triangulation (bench_min_area_hole_filling's hole of 1658 edges: 3.99 s, 1.93 s on
    // two threads). A thread whose job throws sets `failed`, which stops the others' waits.
    const int B = 8;
    const int blocks = n >= 3 ? (n - 3) / B + 1 : 0;
    auto rows = [&](int b, int& lo, int& hi) {
      hi = n - 3 - b * B;
      lo = (std::max)(0, hi - B + 1);
    };
    std::vector<std::atomic<int> > done(static_cast<std::size_t>(blocks));
    for(int b = 0; b < blocks; ++b) {
      int lo, hi;
      rows(b, lo, hi);
      done[std::size_t(b)].store(lo + 2, std::memory_order_relaxed);
    }
    std::atomic<bool> failed(false);
    const std::size_t T = n >= parallel_from ? (std::min)(std::size_t(resolve_threads(threads)), std::size_t(blocks)) : 1;
    auto job = [&](std::size_t t) {
      try {
        Eigen::ArrayXd buffer(n), c2buffer(n);
        for(int b = int(t); b < blocks; b += int(T)) {
          int lo, hi;
          rows(b, lo, hi);
          for(int k = lo + 2; k < n; ++k) {
            if(b > 0)
              while(done[std::size_t(b - 1)].load(std::memory_order_acquire) <= k) {
                if(failed.load(std::memory_order_relaxed)) return;
                std::this_thread::yield();
              }
            for(int i = (std::min)(hi, k - 2); i >= lo; --i) compute(i, k, buffer, c2buffer);
            done[std::size_t(b)].store(k + 1, std::memory_order_release);
          }
        }
      } catch(...) {
        failed.store(true);
        throw;
      }
    };
    if(T > 1) rethrow_first(run_jobs(T, unsigned(T), job));
    else job(0);

    Result result;
    const std::size_t root = std::size_t(n - 1); // (0, n-1)
    if(arg[root] < 0) return result;              // no valid triangulation
    result.valid = true;
    result.area = W[root];
    if(AvoidDegenerate) result.degenerate = static_cast<std::size_t>(D[root]);

    // iterative reconstruction (no recursion: holes of many thousands of edges)
    triangles.reserve(N - 2);
    std::vector<std::pair<int, int> > stack;
    stack.emplace_back(0, n - 1);
    while(!stack.empty()) {
      const std::pair<int, int> ik = stack.back();
      stack.pop_back();
      if(ik.second - ik.first < 2) continue;
      const int j = arg[std::size_t(ik.first) * N + ik.second];
      triangles.push_back({ik.first, j, ik.second});
      stack.emplace_back(ik.first, j);
      stack.emplace_back(j, ik.second);
    }
    return result;
  }

private:
  const std::vector<double>& m_x;
  const std::vector<double>& m_y;
  const std::vector<double>& m_z;
  int m_n;
};

template <typename T>
struct Is_array_of_3 : std::false_type {};
template <typename T>
struct Is_array_of_3<std::array<T, 3> > : std::true_type {};

// writes (i,j,k) into an output iterator whose value type is constructible from three ints, is a
// std::array<T,3>, or is unknown (`void`, e.g. a function output iterator: a std::tuple is written)
template <typename OutputIterator>
void write_index_triple(OutputIterator& out, int i, int j, int k)
{
  typedef typename CGAL::value_type_traits<OutputIterator>::type Value;
  if constexpr(std::is_constructible<Value, int, int, int>::value) {
    *out++ = Value(i, j, k);
  }
  else if constexpr(Is_array_of_3<Value>::value) {
    typedef typename Value::value_type T;
    *out++ = Value{{static_cast<T>(i), static_cast<T>(j), static_cast<T>(k)}};
  }
  else {
    *out++ = std::make_tuple(i, j, k);
  }
}

inline void check_finite(double x, double y, double z, std::size_t index, const char* function)
{
  if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    throw Invalid_input(Error_code::DEGENERATE_INPUT,
                        std::string(function) + ": point " + std::to_string(index) +
                          " has a non-finite coordinate; pass finite points",
                        index);
}

} // namespace internal
#endif // DOXYGEN_RUNNING

/// \ingroup PkgPoissonMeshMergingRef
/// triangulates the closed polygonal line `points` with triangles whose vertices are points of
/// the line (no Steiner points) and whose total area is minimal, with the dynamic program of
/// Barequet and Sharir (1995). The triangles may be degenerate (zero area) when that is what the
/// minimum needs; among equal areas, the split with the smallest middle index is taken.
///
/// Time `O(n^3)`, memory `O(n^2)` (12 n^2 bytes: about 12 MB for `n = 1000`, 48 MB for 2000).
///
/// \tparam PointRange a model of `ConstRange` whose value type is `Point_3` of a CGAL kernel
/// \tparam OutputIterator an output iterator. What is written: if its value type (for
///         `std::back_insert_iterator<Container>` and the other insert iterators:
///         `Container::value_type`, see `CGAL::value_type_traits`) is constructible from three
///         `int` (`std::tuple<int,int,int>`, `CGAL::Triple<int,int,int>`, a struct with such a
///         constructor), that type; if it is `std::array<T,3>`, that array (so
///         `std::back_inserter(std::vector<std::array<int,3>>&)` works); otherwise (value type
///         `void`) a `std::tuple<int,int,int>`.
///
/// \param points the `n >= 3` vertices of the polyline in order; the line is closed from the last
///        point back to the first, which must not be repeated at the end
/// \param out receives exactly `n - 2` index triples `(i, j, k)` with `i < j < k` (indices into
///        `points`): each triangle is oriented like the polyline (for a counterclockwise planar
///        polygon, counterclockwise), and the triangles are consistently oriented
///
/// \returns `out` after the last triangle
///
/// \throws Invalid_input with `Error_code::DEGENERATE_INPUT` if there are fewer than 3 points,
///         if a coordinate is not finite (index: that point), or if the last point equals the
///         first (index: `n - 1`; do not repeat the first point).
///
/// \sa `triangulate_hole_min_area()`
template <typename PointRange, typename OutputIterator>
OutputIterator triangulate_hole_polyline_min_area(const PointRange& points, OutputIterator out)
{
  std::vector<double> x, y, z;
  std::size_t index = 0;
  for(const auto& p : points) {
    x.push_back(CGAL::to_double(p.x()));
    y.push_back(CGAL::to_double(p.y()));
    z.push_back(CGAL::to_double(p.z()));
    internal::check_finite(x.back(), y.back(), z.back(), index++,
                           "triangulate_hole_polyline_min_area()");
  }
  const std::size_t n = x.size();
  if(n < 3)
    throw Invalid_input(Error_code::DEGENERATE_INPUT,
                        "triangulate_hole_polyline_min_area(): " + std::to_string(n) +
                          " points; a closed polyline to triangulate needs at least 3");
  if(x[0] == x[n - 1] && y[0] == y[n - 1] && z[0] == z[n - 1])
    throw Invalid_input(Error_code::DEGENERATE_INPUT,
                        "triangulate_hole_polyline_min_area(): the last point equals the first; "
                        "the polyline is closed implicitly, do not repeat the first point",
                        n - 1);
  std::vector<std::array<int, 3> > triangles;
  internal::Min_area_triangulator dp(x, y, z);
  dp.template run<false>([](int, int) { return false; }, [](int, int, int) { return false; },
                         triangles);
  for(const auto& t : triangles) internal::write_index_triple(out, t[0], t[1], t[2]);
  return out;
}

/// \ingroup PkgPoissonMeshMergingRef
/// same as `triangulate_hole_polyline_min_area(points, out)`, with named parameters.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class, whose
///                           `Compute_x_3`, `Compute_y_3`, `Compute_z_3` read the coordinates}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{`CGAL::Kernel_traits<value type of PointRange>::Kernel`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename PointRange, typename OutputIterator, typename NamedParameters>
OutputIterator triangulate_hole_polyline_min_area(const PointRange& points, OutputIterator out,
                                                  const NamedParameters& np)
{
  typedef typename std::iterator_traits<
    decltype(std::begin(std::declval<const PointRange&>()))>::value_type Point;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::geom_traits_t, NamedParameters,
    typename CGAL::Kernel_traits<Point>::Kernel>::type GT;
  const GT gt = CGAL::parameters::choose_parameter<GT>(
    CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits));
  typedef typename GT::Point_3 GT_point;
  std::vector<GT_point> pts;
  for(const auto& p : points) pts.push_back(p);
  // coordinates are read through the traits
  typename GT::Compute_x_3 cx = gt.compute_x_3_object();
  typename GT::Compute_y_3 cy = gt.compute_y_3_object();
  typename GT::Compute_z_3 cz = gt.compute_z_3_object();
  struct Xyz
  {
    double a, b, c;
    double x() const { return a; }
    double y() const { return b; }
    double z() const { return c; }
  };
  std::vector<Xyz> d;
  for(const GT_point& p : pts)
    d.push_back(Xyz{CGAL::to_double(cx(p)), CGAL::to_double(cy(p)), CGAL::to_double(cz(p))});
  return triangulate_hole_polyline_min_area(d, out);
}

/// \ingroup PkgPoissonMeshMergingRef
/// fills the hole of `tm` bounded by the border cycle of `border_halfedge` with triangles whose
/// vertices are the hole's vertices (no new vertex) and whose total area is minimal, among the
/// triangulations that are valid in `tm`:
/// - no new edge joins two hole vertices that are already joined by an edge of `tm` (such a
///   diagonal is forbidden, as in CGAL's `triangulate_hole()`);
/// - degenerate triangles (three collinear vertices, decided by `Collinear_3` of the traits) are
///   avoided when possible: the triangulation minimises first the number of degenerate
///   triangles, then the total area.
///
/// The new faces are consistently oriented with the rest of the mesh, and `tm` stays a valid
/// polygon mesh. See `triangulate_hole_polyline_min_area()` for the dynamic program; the
/// hole is filled with `CGAL::Euler::fill_hole()` followed by `n - 3` `CGAL::Euler::split_face()`
/// along the chosen diagonals. Time `O(n^3)`, memory about `17 n^2` bytes for a hole of `n` edges.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph`
/// \tparam FaceOutputIterator an output iterator accepting
///         `boost::graph_traits<TriangleMesh>::face_descriptor`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the mesh with the hole
/// \param border_halfedge a border halfedge (`is_border(border_halfedge, tm)`) of the hole
/// \param face_out receives the `n - 2` new faces
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with
///                    `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and
///                    `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a geometric traits class}
///     \cgalParamType{a model of `Kernel`}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{how many threads the dynamic program may use (0: all cores); holes
///                           of fewer than 128 edges are triangulated on one thread. The
///                           triangulation does not depend on it.}
///     \cgalParamType{`unsigned int`}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns `face_out` after the last face
///
/// \pre `tm` is a valid polygon mesh
///
/// \throws Invalid_input (and `tm` is unchanged) with
///   - `Error_code::INVALID_PARAMETER` if `border_halfedge` is the null halfedge or is not a
///     border halfedge;
///   - `Error_code::DEGENERATE_INPUT` if the hole has fewer than 3 edges (index: its number of
///     edges), if a vertex occurs twice on the hole's cycle (a non-simple hole, pinched at that
///     vertex; index: the position of the second occurrence, counting from
///     `source(border_halfedge)` at 0 along `next()`), if a hole point is not finite (index: its
///     position), or if every triangulation of the hole uses an edge that already exists in
///     `tm`.
template <typename TriangleMesh, typename FaceOutputIterator,
          typename NamedParameters = parameters::Default_named_parameters>
FaceOutputIterator triangulate_hole_min_area(
  TriangleMesh& tm,
  typename boost::graph_traits<TriangleMesh>::halfedge_descriptor border_halfedge,
  FaceOutputIterator face_out, const NamedParameters& np = parameters::default_values())
{
  typedef boost::graph_traits<TriangleMesh> GTraits;
  typedef typename GTraits::halfedge_descriptor halfedge_descriptor;
  typedef typename GTraits::vertex_descriptor vertex_descriptor;
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  typedef typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef typename GT::Point_3 Point_3;

  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, tm));
  const GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  const char* fname = "triangulate_hole_min_area()";

  if(border_halfedge == GTraits::null_halfedge())
    throw Invalid_input(Error_code::INVALID_PARAMETER,
                        std::string(fname) + ": the halfedge is the null halfedge; pass a "
                                             "border halfedge of the hole");
  if(!is_border(border_halfedge, tm))
    throw Invalid_input(Error_code::INVALID_PARAMETER,
                        std::string(fname) + ": the halfedge is not a border halfedge (it has "
                                             "an incident face); pass a halfedge h of the hole, "
                                             "with is_border(h, tm)");

  // the hole's cycle: hedges[p] goes from verts[p] to verts[p+1]
  std::vector<halfedge_descriptor> hedges;
  std::vector<vertex_descriptor> verts;
  {
    const std::size_t max_steps = static_cast<std::size_t>(num_halfedges(tm)) + 1;
    halfedge_descriptor h = border_halfedge;
    do {
      hedges.push_back(h);
      verts.push_back(source(h, tm));
      h = next(h, tm);
      if(hedges.size() > max_steps)
        throw Invalid_input(Error_code::DEGENERATE_INPUT,
                            std::string(fname) + ": the border cycle does not close; the mesh "
                                                 "is not a valid polygon mesh");
    } while(h != border_halfedge);
  }
  const int n = static_cast<int>(verts.size());
  if(n < 3)
    throw Invalid_input(Error_code::DEGENERATE_INPUT,
                        std::string(fname) + ": the hole has " + std::to_string(n) +
                          " edges; a hole to triangulate needs at least 3",
                        std::size_t(n));

  std::map<vertex_descriptor, int> position;
  for(int p = 0; p < n; ++p) {
    auto ins = position.insert(std::make_pair(verts[p], p));
    if(!ins.second)
      throw Invalid_input(Error_code::DEGENERATE_INPUT,
                          std::string(fname) + ": the hole is not simple: the vertex at "
                            "positions " + std::to_string(ins.first->second) + " and " +
                            std::to_string(p) + " of its border cycle is the same (a pinched "
                            "hole); split the vertex or fill the two sub-holes separately",
                          std::size_t(p));
  }

  // diagonals that already are edges of the mesh
  const std::size_t N = std::size_t(n);
  std::vector<char> forbidden(N * N, 0);
  for(int p = 0; p < n; ++p)
    for(halfedge_descriptor h : halfedges_around_target(verts[p], tm)) {
      auto it = position.find(source(h, tm));
      if(it == position.end()) continue;
      const int q = it->second;
      if(q == (p + 1) % n || p == (q + 1) % n) continue;
      forbidden[std::size_t(p) * N + q] = forbidden[std::size_t(q) * N + p] = 1;
    }

  std::vector<Point_3> pts;
  std::vector<double> x, y, z;
  for(int p = 0; p < n; ++p) {
    pts.push_back(get(vpm, verts[p]));
    x.push_back(CGAL::to_double(pts.back().x()));
    y.push_back(CGAL::to_double(pts.back().y()));
    z.push_back(CGAL::to_double(pts.back().z()));
    internal::check_finite(x.back(), y.back(), z.back(), std::size_t(p), fname);
  }

  const typename GT::Collinear_3 collinear = gt.collinear_3_object();
  std::vector<std::array<int, 3> > triangles;
  internal::Min_area_triangulator dp(x, y, z);
  const internal::Min_area_triangulator::Result res = dp.template run<true>(
    [&](int i, int k) { return forbidden[std::size_t(i) * N + k] != 0; },
    [&](int i, int j, int k) { return collinear(pts[i], pts[j], pts[k]); }, triangles,
    choose_parameter(get_parameter(np, internal_np::number_of_threads), 1u));
  if(!res.valid)
    throw Invalid_input(Error_code::DEGENERATE_INPUT,
                        std::string(fname) + ": every triangulation of the hole (" +
                          std::to_string(n) + " edges) would add an edge that already exists "
                                              "in the mesh");

  // Modify the mesh: one n-gon, then split along the chosen diagonals. Sub-polygon (i..k) is a
  // face bounded by hedges[i..k-1] and by the halfedge g from verts[k] to verts[i].
  Euler::fill_hole(border_halfedge, tm);
  struct Item
  {
    int i, k;
    halfedge_descriptor g;
  };
  std::vector<Item> stack;
  stack.push_back(Item{0, n - 1, hedges[n - 1]});
  // the triangle (i, j, k) of each sub-polygon is the DP's argmin: recover it from `triangles`
  std::map<std::pair<int, int>, int> split;
  for(const auto& t : triangles) split[std::make_pair(t[0], t[2])] = t[1];
  while(!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const int i = it.i, k = it.k;
    const int j = split[std::make_pair(i, k)];
    halfedge_descriptor e_ij = hedges[i];
    if(j > i + 1) {
      e_ij = Euler::split_face(it.g, hedges[j - 1], tm); // i -> j; (i..j) gets opposite(e_ij)
      stack.push_back(Item{i, j, opposite(e_ij, tm)});
    }
    if(j < k - 1) {
      const halfedge_descriptor e_jk = Euler::split_face(e_ij, hedges[k - 1], tm); // j -> k
      stack.push_back(Item{j, k, opposite(e_jk, tm)});
    }
    *face_out++ = face(it.g, tm);
  }
  return face_out;
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_MIN_AREA_HOLE_FILLING_H
