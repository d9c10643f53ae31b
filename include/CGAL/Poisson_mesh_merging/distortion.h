// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// Local distortion of a deformed (pasted) region: per face, the singular values of the linear map
// from the original triangle to the deformed one, divided by the fitted scale, summarised as in
// the paper's evaluation (shearing: sigma1/sigma2, stretching: sigma1*sigma2), and a per-vertex
// colour PLY heat map.

#ifndef CGAL_POISSON_MESH_MERGING_DISTORTION_H
#define CGAL_POISSON_MESH_MERGING_DISTORTION_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/internal/face_set.h>
#include <CGAL/Poisson_mesh_merging/internal/geometry.h>
#include <CGAL/Poisson_mesh_merging/parameters.h>

#include <CGAL/IO/Color.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {

/// \ingroup PkgPoissonMeshMergingRef
/// The distortion of one face: the singular values `sigma1 >= sigma2` of the linear map from the
/// original triangle to the deformed triangle (each in its own 2D frame), divided by the scale.
struct Face_distortion
{
  double sigma1 = 1., sigma2 = 1.;
  /// `sigma1 / sigma2` (>= 1; `+infinity` if the deformed triangle is degenerate)
  double conformal = 1.;
  /// `sigma1 * sigma2`: the area ratio
  double area = 1.;
  /// `(sigma1 - 1)^2 + (sigma2 - 1)^2`: 0 for a similarity of the given scale
  double similarity_deviation = 0.;
  /// `true` if the original triangle has zero area: the other fields are meaningless and the face
  /// is not counted in the statistics
  bool degenerate = false;
};

/// \ingroup PkgPoissonMeshMergingRef
/// Statistics of `Face_distortion` over a region; means are weighted by the original face areas.
/// All are 0 when no face could be measured (`number_of_faces == 0`).
struct Distortion_statistics
{
  double mean_conformal = 0., max_conformal = 0.;
  double mean_area = 0., max_area = 0., min_area = 0.;
  double mean_similarity_deviation = 0., max_similarity_deviation = 0.;
  /// faces measured
  std::size_t number_of_faces = 0;
  /// faces skipped because their original triangle has zero area
  std::size_t number_of_degenerate_faces = 0;
};

namespace internal {

/// the distortion of the map from triangle p to triangle q, divided by `scale`; `area_out` gets the
/// original area
inline Face_distortion dist_face(const std::array<Vec3, 3>& p, const std::array<Vec3, 3>& q,
                                 double scale, double& area_out)
{
  Face_distortion fd;
  double a, b, d;
  if(!triangle_frame(p[0], p[1], p[2], a, b, d)) {
    fd.degenerate = true;
    area_out = 0.;
    return fd;
  }
  area_out = a * d / 2.;
  double A, B, D;
  if(!triangle_frame(q[0], q[1], q[2], A, B, D)) {
    // deformed triangle degenerate (no 2D frame): singular values of the 3x2 map
    // J = [q1 - q0, q2 - q0] * inverse([[a, b], [0, d]]) through its 2x2 Gram matrix
    const Vec3 u = sub(q[1], q[0]), v = sub(q[2], q[0]);
    const Vec3 c0 = {u[0] / a, u[1] / a, u[2] / a};
    const Vec3 c1 = {(v[0] - b * c0[0]) / d, (v[1] - b * c0[1]) / d, (v[2] - b * c0[2]) / d};
    const double g00 = dot(c0, c0), g01 = dot(c0, c1), g11 = dot(c1, c1);
    const double tr = g00 + g11, det = g00 * g11 - g01 * g01;
    const double l1 = (tr + std::sqrt((std::max)(0., tr * tr - 4. * det))) / 2.;
    fd.sigma1 = std::sqrt(l1) / scale;
    fd.sigma2 = l1 > 0. ? std::sqrt((std::max)(0., det / l1)) / scale : 0.;
  } else {
    // J = [[A, B], [0, D]] * inverse([[a, b], [0, d]]) = [[A/a, (B - A b/a)/d], [0, D/d]]
    frame_map_singular_values(a, b, d, A, B, D, fd.sigma1, fd.sigma2);
    fd.sigma1 /= scale;
    fd.sigma2 /= scale;
  }
  fd.conformal = fd.sigma2 > 0. ? fd.sigma1 / fd.sigma2 : std::numeric_limits<double>::infinity();
  fd.area = fd.sigma1 * fd.sigma2;
  fd.similarity_deviation = (fd.sigma1 - 1.) * (fd.sigma1 - 1.) + (fd.sigma2 - 1.) * (fd.sigma2 - 1.);
  return fd;
}

} // namespace internal

/// \ingroup PkgPoissonMeshMergingRef
///
/// measures, for every face of `region_faces`, the distortion of the map from its original
/// triangle (positions of the vertex point map) to its deformed triangle (positions of
/// `deformed_point_map`, on the same vertices), writes it to `face_distortion_map`, and returns
/// the statistics. Per face, `sigma1 >= sigma2` are the singular values of the linear map between
/// the two triangles, each expressed in its own orthonormal 2D frame, divided by `scale` (the
/// fitted scale of the merge, so that a similarity of that scale has no distortion). Faces whose
/// original triangle has zero area are marked `degenerate`, skipped and counted.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam FaceRange a range of `boost::graph_traits<TriangleMesh>::face_descriptor`
/// \tparam DeformedPointMap a model of `ReadablePropertyMap` from vertex descriptors to points
///         (the deformed positions of the vertices of the region, e.g. the output map of
///         `deform_region()`)
/// \tparam FaceDistortionMap a model of `WritablePropertyMap` from face descriptors to `Face_distortion`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the mesh holding the original positions (not modified)
/// \param region_faces the faces to measure
/// \param deformed_point_map the deformed position of each vertex of the region
/// \param scale the scale the deformation is divided by (finite, positive)
/// \param face_distortion_map receives the distortion of each face of the region
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the original positions of the vertices of `tm`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{used to validate faces and report an offending face}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the area-weighted means and the extremes of `conformal`, `area` and
///          `similarity_deviation` over the non-degenerate faces
///
/// \throws Invalid_input with `EMPTY_REGION`, `INVALID_FACE` (null or repeated face),
///         `NOT_A_TRIANGLE_MESH`, `INVALID_PARAMETER` (scale not finite and positive), or
///         `INVALID_CORRESPONDENCE` (a deformed position that is not finite); nothing is written then.
template <typename TriangleMesh, typename FaceRange, typename DeformedPointMap,
          typename FaceDistortionMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Distortion_statistics measure_face_distortions(const TriangleMesh& tm,
                                               const FaceRange& region_faces,
                                               DeformedPointMap deformed_point_map,
                                               double scale,
                                               FaceDistortionMap face_distortion_map,
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;

  if(!std::isfinite(scale) || scale <= 0.)
    throw Invalid_input(Error_code::INVALID_PARAMETER, "the scale must be finite and positive");
  const std::vector<face_descriptor> faces = internal::checked_region_faces(tm, region_faces, np, "the region whose distortion is measured");
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);

  std::vector<Face_distortion> values;
  values.reserve(faces.size());
  Distortion_statistics st;
  double total_area = 0.;
  st.min_area = std::numeric_limits<double>::infinity();
  for(face_descriptor f : faces) {
    std::array<internal::Vec3, 3> p, q;
    int k = 0;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      p[k] = internal::to_vec3(get(vpm, v));
      q[k] = internal::to_vec3(get(deformed_point_map, v));
      if(!std::isfinite(q[k][0]) || !std::isfinite(q[k][1]) || !std::isfinite(q[k][2]))
        throw Invalid_input(Error_code::INVALID_CORRESPONDENCE, "the deformed position of vertex " +
                            std::to_string(get(vim, v)) + " is not finite", std::size_t(get(vim, v)));
      ++k;
    }
    double area = 0.;
    const Face_distortion fd = internal::dist_face(p, q, scale, area);
    values.push_back(fd);
    if(fd.degenerate) { ++st.number_of_degenerate_faces; continue; }
    ++st.number_of_faces;
    total_area += area;
    st.mean_conformal += area * fd.conformal;
    st.mean_area += area * fd.area;
    st.mean_similarity_deviation += area * fd.similarity_deviation;
    st.max_conformal = (std::max)(st.max_conformal, fd.conformal);
    st.max_area = (std::max)(st.max_area, fd.area);
    st.min_area = (std::min)(st.min_area, fd.area);
    st.max_similarity_deviation = (std::max)(st.max_similarity_deviation, fd.similarity_deviation);
  }
  if(st.number_of_faces == 0) {
    st.min_area = 0.;
  } else {
    st.mean_conformal /= total_area;
    st.mean_area /= total_area;
    st.mean_similarity_deviation /= total_area;
  }
  for(std::size_t i = 0; i < faces.size(); ++i) put(face_distortion_map, faces[i], values[i]);
  return st;
}

/// \ingroup PkgPoissonMeshMergingRef
///
/// returns the distortion statistics of `measure_face_distortions()` without the per-face values.
/// Same parameters, preconditions and exceptions.
template <typename TriangleMesh, typename FaceRange, typename DeformedPointMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Distortion_statistics measure_distortion(const TriangleMesh& tm,
                                         const FaceRange& region_faces,
                                         DeformedPointMap deformed_point_map,
                                         double scale = 1.,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  // the per-face values into a map whose put() does nothing
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  return measure_face_distortions(tm, region_faces, deformed_point_map, scale,
                                  CGAL::Constant_property_map<face_descriptor, Face_distortion>(), np);
}

/// \ingroup PkgPoissonMeshMergingRef
///
/// writes the faces `region_faces` of `tm`, at the positions `point_map`, to the PLY file
/// `filename`, with a per-vertex colour heat map of `face_value_map` (typically the `conformal`
/// field of `Face_distortion`): the value of a vertex is the mean of the values of its incident
/// faces of the region; blue is 1 (no distortion), red the largest vertex value (or
/// `heat_map_maximum`), through cyan, green and yellow. Values below 1 are blue; values above the
/// maximum, and infinite values, are red.
/// The values themselves are written too, as the PLY properties `quality` of the faces (the
/// face's value) and of the vertices (the mean above), which MeshLab and f3d (`--scalars`) map to
/// colours with a scale of their own.
/// The region is copied into a `Surface_mesh` (`Face_filtered_graph` + `copy_face_graph`) and
/// written with `CGAL::IO::write_polygon_mesh(..., parameters::vertex_color_map(...))`.
///
/// \tparam PointMap a model of `ReadablePropertyMap` from vertex descriptors to points
/// \tparam FaceValueMap a model of `ReadablePropertyMap` from face descriptors to `double`
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{use_binary_mode}
///     \cgalParamDescription{binary (`true`) or ASCII PLY}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{Poisson_mesh_merging::parameters::heat_map_maximum}
///     \cgalParamDescription{the value shown in red (> 1), to compare several heat maps}
///     \cgalParamDefault{the largest vertex value}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map, vertex_index_map}
///     \cgalParamDescription{index maps of `tm`}
///     \cgalParamDefault{automatically indexed internal maps}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input with `EMPTY_REGION`, `INVALID_FACE`, `NOT_A_TRIANGLE_MESH`, or
///         `IO_ERROR` if the file cannot be written.
template <typename TriangleMesh, typename FaceRange, typename PointMap, typename FaceValueMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
void write_distortion_ply(const std::string& filename,
                          const TriangleMesh& tm,
                          const FaceRange& region_faces,
                          PointMap point_map,
                          FaceValueMap face_value_map,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  using Out_point = CGAL::Simple_cartesian<double>::Point_3;
  using Out_mesh = CGAL::Surface_mesh<Out_point>;
  using out_vertex = typename boost::graph_traits<Out_mesh>::vertex_descriptor;

  const std::vector<face_descriptor> faces = internal::checked_region_faces(tm, region_faces, np, "the region whose distortion is measured");
  const bool binary = choose_parameter(get_parameter(np, CGAL::internal_np::use_binary_mode), true);

  // per-vertex value: mean over incident region faces
  std::unordered_map<vertex_descriptor, std::pair<double, std::size_t> > acc;
  for(face_descriptor f : faces) {
    const double value = CGAL::to_double(get(face_value_map, f));
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      auto& a = acc[v];
      a.first += value;
      ++a.second;
    }
  }
  double worst = 1.;
  for(const auto& a : acc) {
    const double m = a.second.first / double(a.second.second);
    if(std::isfinite(m)) worst = (std::max)(worst, m);
  }
  // a common scale, so that two heat maps can be compared side by side
  const double given_maximum =
    choose_parameter(get_parameter(np, internal_np::heat_map_maximum), -1.);
  if(given_maximum > 1.) worst = given_maximum;

  // the region, at point_map
  std::unordered_map<vertex_descriptor, Out_point> pts;
  for(const auto& a : acc) {
    const auto p = get(point_map, a.first);
    pts.emplace(a.first, Out_point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
  }
  CGAL::Face_filtered_graph<TriangleMesh> ffg(tm, faces, np);
  Out_mesh out;
  std::vector<std::pair<vertex_descriptor, out_vertex> > v2v;
  std::vector<std::pair<face_descriptor, typename boost::graph_traits<Out_mesh>::face_descriptor> > f2f;
  CGAL::copy_face_graph(ffg, out,
                        CGAL::parameters::vertex_point_map(boost::make_assoc_property_map(pts))
                          .vertex_to_vertex_output_iterator(std::back_inserter(v2v))
                          .face_to_face_output_iterator(std::back_inserter(f2f)));
  // the values themselves, for viewers that map them to colours with a scale of their own
  // (PLY properties `quality` of the faces and of the vertices: MeshLab, f3d's --scalars)
  auto fquality = out.template add_property_map<typename boost::graph_traits<Out_mesh>::face_descriptor, double>("f:quality", 0.).first;
  for(const auto& p : f2f) put(fquality, p.second, CGAL::to_double(get(face_value_map, p.first)));
  auto vquality = out.template add_property_map<out_vertex, double>("v:quality", 0.).first;
  for(const auto& p : v2v) put(vquality, p.second, acc.at(p.first).first / double(acc.at(p.first).second));

  auto cmap = out.template add_property_map<out_vertex, CGAL::IO::Color>("v:color", CGAL::IO::Color(0, 0, 255)).first;
  for(const auto& p : v2v) {
    const auto& a = acc.at(p.first);
    const double m = a.first / double(a.second);
    double t = (worst > 1.) ? (m - 1.) / (worst - 1.) : 0.;
    if(!(t == t)) t = 1.;          // NaN
    t = (std::min)(1., (std::max)(0., t));
    if(!std::isfinite(m)) t = 1.;
    // blue -> cyan -> green -> yellow -> red
    static const double stops[5][3] = {{0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}};
    const double x = t * 4.;
    const int i = (std::min)(3, int(x));
    const double u = x - i;
    unsigned char rgb[3];
    for(int c = 0; c < 3; ++c)
      rgb[c] = static_cast<unsigned char>(std::lround(stops[i][c] * (1. - u) + stops[i + 1][c] * u));
    put(cmap, p.second, CGAL::IO::Color(rgb[0], rgb[1], rgb[2]));
  }
  if(!CGAL::IO::write_polygon_mesh(filename, out,
                                   CGAL::parameters::vertex_color_map(cmap).use_binary_mode(binary)))
    throw Invalid_input(Error_code::IO_ERROR, "cannot write the distortion heat map to " + filename);
}

} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_DISTORTION_H
