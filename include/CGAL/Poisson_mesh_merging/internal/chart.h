// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// A chart of a region of a triangle mesh: a Surface_mesh copy of the region (with the maps back
// to the input), an LSCM parameterization of it with pin retries and a one-to-one check, and the
// canonical frame of the user manual's section "Correspondence" (best-fit plane, basis from the
// world axis least aligned with the normal, centred at the area centroid). Used by correspondence.h.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_CHART_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_CHART_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/internal/lscm.h>
#include <CGAL/Poisson_mesh_merging/internal/parallel.h>
#include <CGAL/Poisson_mesh_merging/internal/sparse_solver.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <boost/property_map/property_map.hpp>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/MVC_post_processor_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Two_vertices_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/internal/validity.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// A 2D similarity `x -> s R(angle) x + t` in double precision.
struct Similarity_2
{
  double c = 1., s = 0., tx = 0., ty = 0.; // c = scale*cos, s = scale*sin

  std::array<double, 2> operator()(double x, double y) const
  {
    return {{c * x - s * y + tx, s * x + c * y + ty}};
  }
};

/// A chart of a region of `InputMesh`: a `Surface_mesh` copy whose vertex `i` / face `j` come from
/// `to_input_vertex[i]` / `to_input_face[j]` (null for faces added by hole filling), and its
/// parameterization `uv`, in the canonical frame once `canonicalize()` has run.
template <typename InputMesh, typename K>
class Chart
{
public:
  using Point_3 = typename K::Point_3;
  using Point_2 = typename K::Point_2;
  using Vector_3 = typename K::Vector_3;
  using Mesh = CGAL::Surface_mesh<Point_3>;
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<Mesh>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  using input_vertex = typename boost::graph_traits<InputMesh>::vertex_descriptor;
  using input_halfedge = typename boost::graph_traits<InputMesh>::halfedge_descriptor;
  using input_face = typename boost::graph_traits<InputMesh>::face_descriptor;
  using UV_map = typename Mesh::template Property_map<vertex_descriptor, Point_2>;

  Mesh mesh;
  UV_map uv;
  std::vector<input_vertex> to_input_vertex; // by chart vertex index
  std::vector<input_face> to_input_face;     // by chart face index; null for filled faces
  std::unordered_map<input_halfedge, halfedge_descriptor> from_input_halfedge;
  std::vector<face_descriptor> filled_faces;
  double area_3 = 0.;                        // 3D area of the chart mesh (region + filled part)
  Vector_3 normal = Vector_3(0, 0, 0);       // unit area-weighted normal of the chart mesh
  std::array<Vector_3, 2> basis;             // e1, e2 of the canonical frame
  bool mirrored = false;                     // LSCM returned a reflected chart
  std::size_t lscm_attempts = 0;
  std::string method;                        // the parameterization taken, see `parameterize()`
  std::size_t number_of_degenerate_faces = 0; // region faces of nearly zero area in the chart

  /// copies the faces `faces` of `tm` (a `Face_filtered_graph` through `copy_face_graph`)
  template <typename FaceRange, typename VertexPointMap>
  void copy_region(const InputMesh& tm, const FaceRange& faces, VertexPointMap vpm, Error_code code,
                   const std::string& region_name)
  {
    CGAL::Face_filtered_graph<InputMesh> ffg(tm, faces);
    if(!ffg.is_selection_valid())
      throw Invalid_input(code, region_name + " is not a manifold surface (a vertex is shared by "
                                "faces that are not edge-connected around it); select a cleaner region");
    std::vector<std::pair<input_vertex, vertex_descriptor> > v2v;
    std::vector<std::pair<input_halfedge, halfedge_descriptor> > h2h;
    std::vector<std::pair<input_face, face_descriptor> > f2f;
    CGAL::copy_face_graph(ffg, mesh,
                          CGAL::parameters::vertex_point_map(vpm)
                            .vertex_to_vertex_output_iterator(std::back_inserter(v2v))
                            .halfedge_to_halfedge_output_iterator(std::back_inserter(h2h))
                            .face_to_face_output_iterator(std::back_inserter(f2f)));
    to_input_vertex.assign(num_vertices(mesh), boost::graph_traits<InputMesh>::null_vertex());
    for(const auto& p : v2v) to_input_vertex[static_cast<std::size_t>(p.second)] = p.first;
    to_input_face.assign(num_faces(mesh), boost::graph_traits<InputMesh>::null_face());
    for(const auto& p : f2f) to_input_face[static_cast<std::size_t>(p.second)] = p.first;
    from_input_halfedge.reserve(h2h.size());
    for(const auto& p : h2h) from_input_halfedge.emplace(p.first, p.second);
    uv = mesh.template add_property_map<vertex_descriptor, Point_2>("v:pmm_uv", Point_2(0, 0)).first;
  }

  /// records the faces added to the copy by hole filling (they have no input face)
  void add_filled_faces(const std::vector<face_descriptor>& faces)
  {
    to_input_face.resize(num_faces(mesh), boost::graph_traits<InputMesh>::null_face());
    filled_faces.insert(filled_faces.end(), faces.begin(), faces.end());
  }

  bool is_filled(face_descriptor f) const
  {
    return to_input_face[static_cast<std::size_t>(f)] == boost::graph_traits<InputMesh>::null_face();
  }

  std::array<vertex_descriptor, 3> face_vertices(face_descriptor f) const
  {
    halfedge_descriptor h = halfedge(f, mesh);
    return {{source(h, mesh), target(h, mesh), target(next(h, mesh), mesh)}};
  }

  double signed_uv_area(face_descriptor f) const { return signed_area(uv, f); }

  /// the signed area of `f` in the chart `map` (a property map from vertices to `Point_2`)
  template <typename Map>
  double signed_area(const Map& map, face_descriptor f) const
  {
    const auto v = face_vertices(f);
    const Point_2 &a = get(map, v[0]), &b = get(map, v[1]), &c = get(map, v[2]);
    return 0.5 * CGAL::to_double((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
  }

  /// computes `area_3`, `normal` and the plane basis of the canonical frame: e1 = n x a / |n x a|,
  /// e2 = n x e1, a the world axis least aligned with n (x before y before z on ties)
  void compute_frame_basis(const std::string& region_name)
  {
    Vector_3 n(0, 0, 0);
    area_3 = 0.;
    for(face_descriptor f : faces(mesh)) {
      const auto v = face_vertices(f);
      const Vector_3 cr = CGAL::cross_product(mesh.point(v[1]) - mesh.point(v[0]),
                                              mesh.point(v[2]) - mesh.point(v[0]));
      n = n + cr / 2;
      area_3 += 0.5 * std::sqrt(CGAL::to_double(cr.squared_length()));
    }
    const double nl = std::sqrt(CGAL::to_double(n.squared_length()));
    if(!(area_3 > 0.) || !std::isfinite(area_3))
      throw Invalid_input(Error_code::DEGENERATE_INPUT,
                          region_name + " has zero 3D area; select faces of positive area");
    if(!(nl > flat_normal_fraction * area_3))
      throw Invalid_input(Error_code::DEGENERATE_INPUT,
                          region_name + " has a zero area-weighted normal (it folds onto itself); "
                          "select a flatter, disk-like region");
    normal = n / nl;
    const double an[3] = {std::abs(CGAL::to_double(normal.x())), std::abs(CGAL::to_double(normal.y())),
                          std::abs(CGAL::to_double(normal.z()))};
    int axis = 0;
    for(int i = 1; i < 3; ++i)
      if(an[i] < an[axis]) axis = i;
    const Vector_3 a(axis == 0 ? 1 : 0, axis == 1 ? 1 : 0, axis == 2 ? 1 : 0);
    Vector_3 e1 = CGAL::cross_product(normal, a);
    e1 = e1 / std::sqrt(CGAL::to_double(e1.squared_length()));
    basis[0] = e1;
    basis[1] = CGAL::cross_product(normal, e1);
  }

  /// the two pin choices tried after the default: index `k` >= 1 of a list of pin pairs on the
  /// border cycle `border` (vertices of the chart mesh); returns false when `k` is past the list
  bool pins(std::size_t k, const std::vector<vertex_descriptor>& border,
            std::pair<vertex_descriptor, vertex_descriptor>& out) const
  {
    if(k == 1) {
      // the two most distant border vertices (diameter of the border), by hand: O(b^2)
      double best = -1.;
      for(std::size_t i = 0; i < border.size(); ++i)
        for(std::size_t j = i + 1; j < border.size(); ++j) {
          const double d = CGAL::to_double(CGAL::squared_distance(mesh.point(border[i]), mesh.point(border[j])));
          if(d > best) { best = d; out = std::make_pair(border[i], border[j]); }
        }
      return best > 0.;
    }
    // extreme border vertices along directions at angles (k-2) * 45 + 22.5 degrees in the plane basis
    if(k > 5) return false;
    const double pi = std::acos(-1.);
    const double ang = pi / 8. + (k - 2) * pi / 4.;
    const Vector_3 d = std::cos(ang) * basis[0] + std::sin(ang) * basis[1];
    double lo = (std::numeric_limits<double>::max)(), hi = -lo;
    for(vertex_descriptor v : border) {
      const double x = CGAL::to_double((mesh.point(v) - CGAL::ORIGIN) * d);
      if(x < lo) { lo = x; out.first = v; }
      if(x > hi) { hi = x; out.second = v; }
    }
    return out.first != out.second;
  }

  /// a chart face whose |area| is below this fraction of the mean face area is degenerate (an
  /// input sliver, which LSCM maps to nearly zero area with either sign), not flipped
  static constexpr double sliver_area_fraction = 1e-4;
  /// a region whose area-weighted normal is shorter than this fraction of its area folds onto
  /// itself (no plane to project it on): the rounding of the sum, far below any real region
  static constexpr double flat_normal_fraction = 1e-12;

  /// classifies the faces of the region (filled faces are not counted: they are only there to
  /// lower the distortion, and no point is ever located in them) by their orientation in the chart
  /// `map` against the chart's total signed area: `flipped` (opposite orientation), `degenerate`
  /// (|area| below `sliver_area_fraction` times the mean face area), the others are appended to
  /// `good` if given.
  template <typename Map>
  void classify_faces(const Map& map, std::size_t& flipped, std::size_t& degenerate,
                      std::vector<face_descriptor>* good = nullptr) const
  {
    double total = 0.;
    std::size_t n = 0;
    for(face_descriptor f : faces(mesh)) {
      total += signed_area(map, f);
      ++n;
    }
    const double tol = sliver_area_fraction * std::abs(total) / static_cast<double>(n == 0 ? 1 : n);
    flipped = degenerate = 0;
    for(face_descriptor f : faces(mesh)) {
      if(is_filled(f)) continue;
      const double a = (total < 0 ? -1. : 1.) * signed_area(map, f);
      if(!(std::abs(a) > tol)) ++degenerate;
      else if(a < 0) ++flipped;
      else if(good) good->push_back(f);
    }
  }

  /// parameterizes the chart mesh (a topological disk) one-to-one on the region's faces (the
  /// filled faces may fold: the minimal-area triangulation often has slivers, and they only serve
  /// to lower the band's distortion). First LSCM, as the paper does, with other pins when the
  /// result is not one-to-one; then, as CGAL offers them for exactly this, the LSCM chart with its
  /// interior redone by `MVC_post_processor_3` (one-to-one whenever the LSCM border is simple),
  /// mean value coordinates and finally Tutte's barycentric map with the border on a circle (both
  /// one-to-one by construction, further from conformal). `method` tells which one was taken.
  /// With `strict`, every face must also be positively oriented (exactly), flat images of input
  /// slivers included: the stitching traces segments through the target chart.
  /// The first LSCM pin choice is factored and the others are solved through its factorisation
  /// (`LSCM_system::solve_with()`); with `threads` (0: all cores) of two or more, the mean value
  /// coordinates are computed meanwhile on another thread. The choices are taken in the same order
  /// either way: the chart does not depend on `threads`.
  /// Throws `PARAMETERIZATION_FAILED` when none gives a one-to-one map.
  void parameterize(const std::string& region_name, bool strict, unsigned threads = 1)
  {
    namespace SMP = CGAL::Surface_mesh_parameterization;
    using Two_pins = SMP::Two_vertices_parameterizer_3<Mesh>;
    using LSCM = SMP::LSCM_parameterizer_3<Mesh, Two_pins>;
    using Circle = SMP::Circular_border_arc_length_parameterizer_3<Mesh>;

    halfedge_descriptor bh = boost::graph_traits<Mesh>::null_halfedge();
    for(halfedge_descriptor h : halfedges(mesh))
      if(is_border(h, mesh)) { bh = h; break; }
    if(bh == boost::graph_traits<Mesh>::null_halfedge())
      throw Invalid_input(Error_code::REGION_NOT_A_DISK, region_name + " has no border");
    std::vector<vertex_descriptor> border;
    for(halfedge_descriptor h : halfedges_around_face(bh, mesh)) border.push_back(target(h, mesh));

    auto vimap = get(CGAL::vertex_index, mesh);
    auto pinned = mesh.template add_property_map<vertex_descriptor, bool>("v:pmm_pinned", false).first;
    std::size_t best_flipped = (std::numeric_limits<std::size_t>::max)();
    SMP::Error_code last_status = SMP::OK;
    auto reset = [&]() {
      for(vertex_descriptor v : vertices(mesh)) { put(pinned, v, false); put(uv, v, Point_2(0, 0)); }
    };
    // The check of a chart `map` solved with `status`: solved (and finite), its flipped and
    // degenerate region faces, and whether it is one-to-one: no flipped face, and no two
    // non-degenerate region faces overlap (CGAL's exact check; the near-zero-area images of input
    // slivers are left out of it). It only reads the mesh and `map`: the charts computed on the
    // other thread are checked there (`Check`), and taken in their order by `take()`.
    struct Check
    {
      SMP::Error_code status = SMP::OK;
      bool solved = false, one_to_one = false;
      std::size_t flipped = 0, degenerate = 0;
    };
    auto check = [&](SMP::Error_code status, const auto& map) {
      Check c;
      c.status = status;
      if(status != SMP::OK) return c;
      for(vertex_descriptor v : vertices(mesh))
        if(!std::isfinite(CGAL::to_double(get(map, v).x())) || !std::isfinite(CGAL::to_double(get(map, v).y()))) {
          c.status = SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
          return c;
        }
      c.solved = true;
      std::vector<face_descriptor> good_faces;
      classify_faces(map, c.flipped, c.degenerate, &good_faces);
      if(c.flipped == 0 && strict) {
        double total = 0.;
        for(face_descriptor f : faces(mesh)) total += signed_area(map, f);
        for(face_descriptor f : faces(mesh)) {
          const auto v = face_vertices(f);
          if(!is_filled(f) && CGAL::orientation(get(map, v[0]), get(map, v[1]), get(map, v[2])) !=
                                (total < 0. ? CGAL::NEGATIVE : CGAL::POSITIVE))
            ++c.flipped;
        }
      }
      c.one_to_one = c.flipped == 0 && SMP::internal::is_one_to_one_mapping(mesh, good_faces, map);
      return c;
    };
    // takes a check into the chart's state (the last status, the degenerate faces, the fewest
    // flipped faces so far), the choices in their order; true if the chart is one-to-one
    auto take = [&](const Check& c) {
      if(!c.solved) { last_status = c.status; return false; }
      number_of_degenerate_faces = c.degenerate;
      if(c.one_to_one) return true;
      if(c.flipped < best_flipped) best_flipped = c.flipped; // solved, but not one-to-one
      return false;
    };
    // true if the solve succeeded and `uv` is one-to-one
    auto accept = [&](SMP::Error_code status) { return take(check(status, uv)); };
    auto done = [&](const char* name) {
      method = name;
      mesh.remove_property_map(pinned);
    };

    // our LSCM (internal/lscm.h: CGAL's system, assembled once for all the pin choices, factored
    // by CHOLMOD or Eigen); CGAL's own LSCM only if ours cannot solve it
    const LSCM_system<Mesh, decltype(vimap)> lscm_system(mesh, bh, vimap);

    // the pin choices, in the order tried: first the border's diameter (LSCM's chart depends on
    // its two pins, and these two depend only on the region's shape, whereas CGAL's default pins
    // are extremes along a world axis), so that the chart, and the merge, do not depend on where
    // the mesh sits in space; then CGAL's default (`Two_pins()`) and the others, each pair once
    std::vector<Two_pins> choices;
    {
      std::vector<std::pair<vertex_descriptor, vertex_descriptor> > tried;
      for(std::size_t k : {1, 0, 2, 3, 4, 5}) {
        std::pair<vertex_descriptor, vertex_descriptor> p;
        if(k == 0) { choices.emplace_back(); continue; }
        if(!pins(k, border, p)) continue;
        bool seen = false;
        for(const auto& q : tried)
          if((q.first == p.first && q.second == p.second) || (q.first == p.second && q.second == p.first))
            seen = true;
        if(seen) continue;
        tried.push_back(p);
        choices.emplace_back(p.first, p.second);
      }
    }
    // the pin choices in their order: the first one's free block is factored, and the others are
    // solved through that factorisation (`LSCM_system::solve_with()`, 0.14 s against 1.0 s at a
    // 96K-vertex chart)
    using Lscm_system = LSCM_system<Mesh, decltype(vimap)>;
    typename Lscm_system::Pinned_factorization first_factor;
    std::vector<Point_2> first_chart; // the first attempt's chart and status
    SMP::Error_code first_status = SMP::OK;
    bool lscm_accepted = false;
    auto try_lscm = [&]() {
      lscm_attempts = 0;
      const auto pin_candidates = lscm_system.pin_candidates(mesh);
      for(std::size_t k = 0; k < choices.size() && !lscm_accepted; ++k) {
        reset();
        SMP::Error_code status = pin_candidates.empty() ? choices[k].parameterize(mesh, bh, uv, vimap, pinned)
                                                        : choices[k].parameterize(mesh, pin_candidates, uv, vimap, pinned);
        if(status == SMP::OK) {
          const bool shared = k > 0 && first_factor.ok();
          status = shared ? lscm_system.solve_with(first_factor, uv, pinned)
                          : lscm_system.solve(uv, pinned, k == 0 ? &first_factor : nullptr);
          if(status != SMP::OK && shared) status = lscm_system.solve(uv, pinned); // its own factorisation
        }
        if(status != SMP::OK) { // CGAL's LSCM (it places the same pins itself)
          reset();
          status = LSCM(choices[k]).parameterize(mesh, bh, uv, vimap, pinned);
        }
        if(++lscm_attempts == 1) { // the diameter's chart (else the default pins'), kept for the MVC post-processing
          first_status = status;
          for(vertex_descriptor v : vertices(mesh)) first_chart.push_back(get(uv, v));
        }
        lscm_accepted = accept(status);
      }
    };
    // when no LSCM chart is one-to-one, the first one with its interior redone by the MVC
    // post-processing, into `uv`, checked (the loop always tries k = 0, so there was a first attempt)
    bool post_tried = false;
    Check post_check;
    auto lscm_then_post_processing = [&]() {
      try_lscm();
      if(lscm_accepted) return;
      reset();
      std::size_t i = 0;
      for(vertex_descriptor v : vertices(mesh)) put(uv, v, first_chart[i++]);
      if(first_status != SMP::OK) return;
      post_tried = true;
      post_check = check(SMP::MVC_post_processor_3<Mesh, Sparse_lu_traits>().parameterize(mesh, bh, uv, vimap), uv);
    };
    // With two threads, the mean value coordinates (the fallback when neither is one-to-one, as on
    // large scanned bands whose filled hole has slivers) are computed and checked meanwhile on the
    // other one, into their own maps, and taken in their turn: the chart does not depend on
    // `threads`. (Checking them there, and post-processing on the first thread meanwhile: the
    // source chart of a 491K-vertex band, where neither LSCM nor its post-processing is one-to-one,
    // waited 1.8 s for the two after both threads had finished, 0.5 s and 1.3 s.)
    const std::size_t n = num_vertices(mesh);
    std::vector<Point_2> mvc_uv;
    std::vector<char> mvc_pinned;
    Check mvc_check;
    auto mvc = [&]() {
      mvc_uv.assign(n, Point_2(0, 0));
      mvc_pinned.assign(n, 0);
      const auto map = boost::make_iterator_property_map(mvc_uv.begin(), vimap);
      mvc_check = check(SMP::Mean_value_coordinates_parameterizer_3<Mesh, Circle, Sparse_lu_traits>().parameterize(
                          mesh, bh, map, vimap, boost::make_iterator_property_map(mvc_pinned.begin(), vimap)),
                        map);
    };
    const bool speculate = resolve_threads(threads) >= 2;
    if(speculate) rethrow_first(run_jobs(2, 2, [&](std::size_t j) { j == 0 ? lscm_then_post_processing() : mvc(); }));
    else lscm_then_post_processing();
    if(lscm_accepted) return done("LSCM");
    if(post_tried && take(post_check)) return done("LSCM with MVC post-processing");
    reset();
    if(!speculate) mvc();
    for(vertex_descriptor v : vertices(mesh)) {
      put(uv, v, mvc_uv[get(vimap, v)]);
      put(pinned, v, mvc_pinned[get(vimap, v)] != 0);
    }
    if(take(mvc_check)) return done("mean value coordinates");
    reset();
    if(accept(SMP::Barycentric_mapping_parameterizer_3<Mesh, Circle, Sparse_lu_traits>().parameterize(mesh, bh, uv, vimap, pinned)))
      return done("Tutte barycentric mapping");
    mesh.remove_property_map(pinned);
    std::string why;
    if(best_flipped != (std::numeric_limits<std::size_t>::max)())
      why = "no parameterization is one-to-one (LSCM with " + std::to_string(lscm_attempts) +
            " pin choices, MVC post-processing, mean value coordinates, Tutte; at best " +
            std::to_string(best_flipped) + " flipped face(s)" +
            (best_flipped == 0 ? ", but overlapping triangles" : "") + ")";
    else
      why = std::string("the parameterization failed: ") + SMP::get_error_message(last_status);
    throw Invalid_input(Error_code::PARAMETERIZATION_FAILED,
                        region_name + ": " + why + "; choose a smaller or less curved region",
                        best_flipped == (std::numeric_limits<std::size_t>::max)() ? Invalid_input::no_index
                                                                                  : best_flipped);
  }

  /// puts `uv` in the canonical frame: mirrored if reflected, scaled to `area_3`, rotated (2D
  /// Procrustes, no reflection) onto the vertices projected in the plane basis, origin at the area
  /// centroid of the filled faces (or of all faces if `origin_on_filled` is false or none is filled)
  void canonicalize(bool origin_on_filled, const std::string& region_name)
  {
    double total = 0.;
    for(face_descriptor f : faces(mesh)) total += signed_uv_area(f);
    if(!(std::abs(total) > 0.) || !std::isfinite(total))
      throw Invalid_input(Error_code::DEGENERATE_INPUT, region_name + ": the chart has zero area");
    mirrored = total < 0.;
    const double s = std::sqrt(area_3 / std::abs(total));
    std::vector<std::array<double, 2> > x(num_vertices(mesh)), q(num_vertices(mesh));
    std::array<double, 2> xm = {{0., 0.}}, qm = {{0., 0.}};
    for(vertex_descriptor v : vertices(mesh)) {
      const std::size_t i = static_cast<std::size_t>(v);
      const Point_2& p = get(uv, v);
      x[i] = {{s * CGAL::to_double(p.x()), (mirrored ? -s : s) * CGAL::to_double(p.y())}};
      const Vector_3 d = mesh.point(v) - CGAL::ORIGIN;
      q[i] = {{CGAL::to_double(d * basis[0]), CGAL::to_double(d * basis[1])}};
      for(int c = 0; c < 2; ++c) { xm[c] += x[i][c]; qm[c] += q[i][c]; }
    }
    const double nv = static_cast<double>(x.size());
    for(int c = 0; c < 2; ++c) { xm[c] /= nv; qm[c] /= nv; }
    // 2D Procrustes (rotation only): angle = atan2(sum x ^ q, sum x . q) on centred coordinates
    double dot = 0., crs = 0.;
    for(std::size_t i = 0; i < x.size(); ++i) {
      const double ax = x[i][0] - xm[0], ay = x[i][1] - xm[1];
      const double bx = q[i][0] - qm[0], by = q[i][1] - qm[1];
      dot += ax * bx + ay * by;
      crs += ax * by - ay * bx;
    }
    const double ang = (dot == 0. && crs == 0.) ? 0. : std::atan2(crs, dot);
    const double co = std::cos(ang), si = std::sin(ang);
    for(auto& p : x) p = {{co * p[0] - si * p[1], si * p[0] + co * p[1]}};
    // origin: area centroid (in the chart) of the filled part, or of the whole chart
    auto centroid = [&](bool only_filled, std::array<double, 2>& c) {
      double a = 0.;
      c = {{0., 0.}};
      for(face_descriptor f : faces(mesh)) {
        if(only_filled && !is_filled(f)) continue;
        const auto v = face_vertices(f);
        const auto &p0 = x[static_cast<std::size_t>(v[0])], &p1 = x[static_cast<std::size_t>(v[1])],
                   &p2 = x[static_cast<std::size_t>(v[2])];
        const double fa = 0.5 * ((p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]));
        a += fa;
        for(int k = 0; k < 2; ++k) c[k] += fa * (p0[k] + p1[k] + p2[k]) / 3.;
      }
      if(!(a > 0.)) return false;
      c[0] /= a; c[1] /= a;
      return true;
    };
    std::array<double, 2> c;
    if(!(origin_on_filled && !filled_faces.empty() && centroid(true, c)))
      if(!centroid(false, c))
        throw Invalid_input(Error_code::DEGENERATE_INPUT, region_name + ": the chart has zero area");
    for(vertex_descriptor v : vertices(mesh)) {
      const auto& p = x[static_cast<std::size_t>(v)];
      put(uv, v, Point_2(p[0] - c[0], p[1] - c[1]));
    }
  }

  /// the direction, in degrees within (-90, 90], of the principal axis of `uv` (the eigenvector
  /// of the largest eigenvalue of the area-weighted second moments of the face centroids about
  /// their centre): it turns with the chart, so it does not depend on where the region sits in
  /// space; 0 for a chart without a preferred direction
  double principal_axis_degrees() const
  {
    double a = 0., mx = 0., my = 0.;
    std::vector<std::array<double, 3> > centroids; // x, y, area
    for(face_descriptor f : faces(mesh)) {
      const auto v = face_vertices(f);
      double cx = 0., cy = 0.;
      for(int k = 0; k < 3; ++k) {
        cx += CGAL::to_double(get(uv, v[k]).x()) / 3.;
        cy += CGAL::to_double(get(uv, v[k]).y()) / 3.;
      }
      const double fa = std::abs(signed_uv_area(f));
      centroids.push_back({{cx, cy, fa}});
      a += fa; mx += fa * cx; my += fa * cy;
    }
    if(!(a > 0.)) return 0.;
    mx /= a; my /= a;
    double sxx = 0., syy = 0., sxy = 0.;
    for(const auto& c : centroids) {
      sxx += c[2] * (c[0] - mx) * (c[0] - mx);
      syy += c[2] * (c[1] - my) * (c[1] - my);
      sxy += c[2] * (c[0] - mx) * (c[1] - my);
    }
    return (sxy == 0. && sxx == syy) ? 0. : 0.5 * std::atan2(2. * sxy, sxx - syy) * 180. / std::acos(-1.);
  }
};

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_CHART_H
