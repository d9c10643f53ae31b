// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// `poisson_mesh_merge merge` (the whole pipeline on user inputs) and `poisson_mesh_merge demo`
// (optimal against unoptimized boundary on CGAL's meshes, with heat maps and pictures).

#ifndef PMM_CLI_MERGE_H
#define PMM_CLI_MERGE_H

#include "common.h"
#include "boundary.h"
#include "correspondence.h"

#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>
#include <CGAL/Poisson_mesh_merging/merge_meshes.h>
#include <CGAL/Poisson_mesh_merging/regions.h>

#include <boost/property_map/property_map.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace pmm_cli {

inline const char* merge_usage()
{
  return "poisson_mesh_merge merge    --source S --target T --source-roi SEL --feature SEL --target-roi SEL\n"
         "                            -o OUT [--report R.json] [--boundary optimal|unoptimized]\n"
         "                            [--loop-search exact|paper] [--max-iterations N] [--feature-proximity auto|A]\n"
         "                            [--alignment auto|keep|TX,TY,ANGLE_DEG,SCALE] [--deformation dual-laplacian|arap]\n"
         "                            [--seam remeshed|embedded] [--seam-continuity position|tangent]\n"
         "                            [--feature-stiffness W] [--seam-fairing across|region|none]\n"
         "                            [--distortion-ply D.ply] [--threads N] [--quiet]\n"
         "  pastes the feature SEL(feature) of S, cut along the optimal boundary inside SEL(roi), onto\n"
         "  the region SEL(target-roi) of T, and writes the merged mesh OUT;\n"
         "  --alignment auto (default) centres the feature on the target region, scales the source region\n"
         "  to fill it and searches the rotation; keep keeps the source's size; TX,TY (target units from\n"
         "  the target region's centre), ANGLE_DEG and SCALE (3D: 2 doubles the feature) may each be auto;\n"
         "  with A >= 0 the loop search weighs deviations near the feature ((1.1 / (t + 0.1))^A at\n"
         "  relative position t across the band); auto (default) tries A = 0, 0.5, 1, 2, 4, 8 and the\n"
         "  unoptimized boundary, and keeps the one whose feature is the least distorted among those\n"
         "  whose output neither intersects itself nor folds beyond 120 degrees at the seam (if all do:\n"
         "  the same loops with a softer feature, then two other angles of the rotation search, else the\n"
         "  fewest intersections, with a warning);\n"
         "  --seam embedded splits the target faces along the loop instead of remeshing the strip;\n"
         "  --seam-continuity tangent (default) keeps the target's tangent plane across the seam in the\n"
         "  deformation, position only the positions (the paper's);\n"
         "  --feature-stiffness W (0 < W <= 1e6, default 100) weighs the feature's faces W times in the\n"
         "  deformation: larger keeps the feature's shape and bends the rest of the region (1: the paper's);\n"
         "  --seam-fairing across (default) fairs the band between the feature and the target, the seam\n"
         "  and its strip after stitching (C1 with the target and the feature), region the same but the\n"
         "  seam stays on its target points, none leaves the deformed region as it is (the paper's);\n"
         "  --threads N (default 0: all cores) runs the rotation search and the candidates in parallel\n"
         "  (same result); the steps that take long are shown on stderr with the time, unless --quiet";
}

inline const char* demo_usage()
{
  return "poisson_mesh_merge demo     [-o DIR]\n"
         "  merges a feature of a CGAL example mesh onto another one with the optimal and with the\n"
         "  unoptimized boundary; writes both meshes, heat maps, reports and pictures to DIR (default\n"
         "  pmm_demo) and prints a table";
}

// the library's defaults, but for the alignment: automatic (the library's `Chart_alignment()`)
struct Merge_options
{
  using Merge = CGAL::Poisson_mesh_merging::Merge_defaults;
  CGAL::Poisson_mesh_merging::Boundary_choice boundary = Merge::boundary;
  CGAL::Poisson_mesh_merging::Loop_search loop_search = CGAL::Poisson_mesh_merging::Enclosing_loop_defaults::loop_search;
  std::size_t max_iterations = CGAL::Poisson_mesh_merging::Optimal_boundary_defaults::number_of_iterations;
  double feature_proximity = Merge::feature_proximity;
  CGAL::Poisson_mesh_merging::Chart_alignment alignment;
  CGAL::Poisson_mesh_merging::Deformation deformation = CGAL::Poisson_mesh_merging::Deformation_defaults::deformation;
  CGAL::Poisson_mesh_merging::Seam_triangulation seam = CGAL::Poisson_mesh_merging::Stitch_defaults::seam_triangulation;
  CGAL::Poisson_mesh_merging::Seam_continuity continuity = Merge::seam_continuity;
  double feature_stiffness = Merge::feature_stiffness;
  CGAL::Poisson_mesh_merging::Seam_fairing fairing = Merge::seam_fairing;
  unsigned threads = Merge::number_of_threads;
};

using Merger = CGAL::Poisson_mesh_merging::Mesh_merger<Mesh, Mesh>;

inline std::string distortion_json(const CGAL::Poisson_mesh_merging::Distortion_statistics& d)
{
  std::ostringstream os;
  os << "{\"mean_conformal\": " << json_number(d.mean_conformal)
     << ", \"max_conformal\": " << json_number(d.max_conformal)
     << ", \"mean_area\": " << json_number(d.mean_area) << ", \"min_area\": " << json_number(d.min_area)
     << ", \"max_area\": " << json_number(d.max_area)
     << ", \"mean_similarity_deviation\": " << json_number(d.mean_similarity_deviation)
     << ", \"max_similarity_deviation\": " << json_number(d.max_similarity_deviation)
     << ", \"faces\": " << d.number_of_faces << "}";
  return os.str();
}

inline std::string boundary_candidates_json(const Merger::Result& r)
{
  std::ostringstream os;
  for(std::size_t i = 0; i < r.boundary_candidates.size(); ++i) {
    const auto& c = r.boundary_candidates[i];
    os << (i ? ", " : "") << "{\"boundary\": \"" << (c.unoptimized ? "unoptimized" : "optimal")
       << "\", \"feature_proximity\": " << json_number(c.feature_proximity)
       << ", \"energy\": " << json_number(c.energy) << ", \"loop_size\": " << c.loop_size
       << ", \"feature_stiffness\": " << json_number(c.feature_stiffness)
       << ", \"feature_mean_conformal\": " << json_number(c.feature_mean_conformal)
       << ", \"self_intersections\": " << (c.self_intersections < 0 ? std::string("null") : std::to_string(c.self_intersections))
       << ", \"max_seam_dihedral\": " << (c.max_seam_dihedral < 0. ? std::string("null") : json_number(c.max_seam_dihedral)) << "}";
  }
  return os.str();
}

/// the resolved alignment's parts that were automatic, its chart scale, the feature's scale and
/// the angles tried: `{"automatic": {...}, "chart_scale": c, "feature_scale": s, "trials": [...]}`
inline std::string alignment_search_json(const Merger::Result& r)
{
  auto flag = [](bool b) { return b ? "true" : "false"; };
  const auto& a = r.alignment;
  std::ostringstream os;
  os << "{\"automatic\": {\"translation\": " << flag(a.automatic_translation) << ", \"angle\": "
     << flag(a.automatic_angle) << ", \"scale\": " << flag(a.automatic_scale) << "}, \"chart_scale\": "
     << json_number(a.chart_scale) << ", \"feature_scale\": " << json_number(r.feature_scale) << ", \"trials\": [";
  for(std::size_t i = 0; i < r.alignment_trials.size(); ++i) {
    const auto& t = r.alignment_trials[i];
    os << (i ? ", " : "") << "{\"angle\": " << json_number(t.angle_degrees) << ", \"scale\": "
       << (t.fits ? json_number(t.scale) : std::string("null")) << ", \"energy\": "
       << (t.fits ? json_number(t.energy) : std::string("null")) << "}";
  }
  os << "]}";
  return os.str();
}

inline const char* fairing_name(CGAL::Poisson_mesh_merging::Seam_fairing f)
{
  using F = CGAL::Poisson_mesh_merging::Seam_fairing;
  return f == F::ACROSS_SEAM ? "across" : f == F::REGION_SIDE ? "region" : "none";
}

inline const char* fairing_weights_name(CGAL::Poisson_mesh_merging::Seam_fairing_weights w)
{
  using W = CGAL::Poisson_mesh_merging::Seam_fairing_weights;
  return w == W::SOURCE ? "source" : w == W::OUTPUT ? "output" : "uniform";
}

inline std::string face_pairs_json(const std::vector<std::pair<std::size_t, std::size_t> >& pairs)
{
  std::ostringstream os;
  os << '[';
  for(std::size_t i = 0; i < pairs.size(); ++i)
    os << (i ? ", " : "") << '[' << pairs[i].first << ", " << pairs[i].second << ']';
  os << ']';
  return os.str();
}

/// writes the pasted region at its deformed positions as a legacy VTK file with the face values
/// (cell scalars `sigma1_over_sigma2`), which f3d colours with a scalar bar (the PLY heat map's
/// `quality` properties are not read by VTK's PLY reader)
template <typename Positions, typename Values>
void write_heat_map_vtk(const std::string& file, const Mesh& source, const std::vector<Mesh::Face_index>& faces,
                        const Positions& positions, const Values& values)
{
  std::ofstream os(file);
  std::unordered_map<Mesh::Vertex_index, std::size_t> id;
  std::vector<Mesh::Vertex_index> order;
  for(auto f : faces)
    for(auto v : vertices_around_face(halfedge(f, source), source))
      if(id.emplace(v, order.size()).second) order.push_back(v);
  os.precision(10);
  os << "# vtk DataFile Version 3.0\nsigma1/sigma2 of the pasted region\nASCII\nDATASET POLYDATA\nPOINTS "
     << order.size() << " double\n";
  for(auto v : order) {
    const auto& p = positions.at(v);
    os << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  os << "POLYGONS " << faces.size() << ' ' << 4 * faces.size() << '\n';
  for(auto f : faces) {
    os << 3;
    for(auto v : vertices_around_face(halfedge(f, source), source)) os << ' ' << id.at(v);
    os << '\n';
  }
  os << "CELL_DATA " << faces.size() << "\nSCALARS sigma1_over_sigma2 double 1\nLOOKUP_TABLE default\n";
  for(auto f : faces) os << json_number(values.at(f)) << '\n';
  os.close();
  if(!os) throw CGAL::Poisson_mesh_merging::Invalid_input(CGAL::Poisson_mesh_merging::Error_code::IO_ERROR,
                                                         "cannot write '" + file + "'");
}

/// runs one merge and writes the mesh, and on request the report and the heat map (empty names:
/// not written), to the files named (the temporary files of an `Output_files`)
inline Merger::Result merge_and_write(const Merger& merger, const Mesh& source, const Merge_options& o,
                                      const std::string& out_file, const std::string& report_file,
                                      const std::string& ply_file, const std::string& vtk_file = "")
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  Mesh out;
  const Merger::Result r = merger.merge(
    out, PMM::parameters::boundary(o.boundary,
           PMM::parameters::loop_search(o.loop_search,
             PMM::parameters::deformation(o.deformation,
               PMM::parameters::parameterization_alignment(o.alignment,
                 PMM::parameters::feature_proximity(o.feature_proximity,
                   PMM::parameters::seam_triangulation(o.seam, PMM::parameters::seam_continuity(o.continuity,
                    PMM::parameters::feature_stiffness(o.feature_stiffness, PMM::parameters::seam_fairing(o.fairing,
                     PMM::parameters::number_of_threads(o.threads, PMM::parameters::progress(Progress_to_log(),
                      CGAL::parameters::number_of_iterations(o.max_iterations)))))))))))));
  Progress_log::instance().step("writing " + out_file);
  if(!ply_file.empty() || !vtk_file.empty()) {
    std::unordered_map<Mesh::Face_index, PMM::Face_distortion> per_face;
    PMM::measure_face_distortions(source, r.boundary.enclosed_faces,
                                  boost::make_assoc_property_map(r.deformed_positions),
                                  r.feature_scale, boost::make_assoc_property_map(per_face));
    std::unordered_map<Mesh::Face_index, double> conformal;
    for(const auto& kv : per_face) conformal[kv.first] = kv.second.conformal;
    // red at sigma1/sigma2 = 1.5 in every heat map, so that two of them compare side by side
    if(!ply_file.empty())
      PMM::write_distortion_ply(ply_file, source, r.boundary.enclosed_faces,
                                boost::make_assoc_property_map(r.deformed_positions),
                                boost::make_assoc_property_map(conformal),
                                PMM::parameters::heat_map_maximum(1.5));
    if(!vtk_file.empty()) write_heat_map_vtk(vtk_file, source, r.boundary.enclosed_faces, r.deformed_positions, conformal);
  }
  if(!report_file.empty()) {
    std::ofstream rep(report_file);
    rep << "{\n" << boundary_report_fields(r.boundary, o.loop_search) << ",\n"
        << "  \"boundary_choice\": \""
        << (o.boundary == PMM::Boundary_choice::OPTIMAL ? "optimal" : "unoptimized") << "\",\n"
        << "  \"alignment\": [" << json_number(r.alignment.tx) << ", " << json_number(r.alignment.ty)
        << ", " << json_number(r.alignment.angle_degrees) << ", " << json_number(r.alignment.scale) << "],\n"
        << "  \"alignment_search\": " << alignment_search_json(r) << ",\n"
        << "  \"parameterization\": {\"source\": \"" << r.source_parameterization << "\", \"target\": \""
        << r.target_parameterization << "\"},\n"
        << "  \"seam\": {\"triangulation\": \""
        << (o.seam == PMM::Seam_triangulation::REMESHED ? "remeshed" : "embedded")
        << "\", \"vertices\": " << r.stitch.number_of_seam_vertices
        << ", \"steiner_vertices\": " << (r.stitch.number_of_region_steiner_vertices + r.stitch.remeshed.number_of_steiner_vertices)
        << ", \"removed_target_faces\": " << r.stitch.number_of_removed_target_faces
        << ", \"relaxed_strip_vertices\": " << r.stitch.remeshed.number_of_relaxed_steiner_vertices
        << ", \"relaxed_region_vertices\": " << r.stitch.region_relaxation.number_of_moved_vertices
        << ", \"region_flips\": " << r.stitch.region_relaxation.number_of_flips
        << ", \"edges\": " << r.seam.number_of_seam_edges
        << ", \"dihedral_degrees\": {\"median\": " << json_number(r.seam.median_dihedral)
        << ", \"p90\": " << json_number(r.seam.p90_dihedral) << ", \"max\": " << json_number(r.seam.max_dihedral)
        << ", \"pasted_region_median\": " << json_number(r.seam.pasted_region_median_dihedral)
        << ", \"target_region_median\": " << json_number(r.seam.target_region_median_dihedral) << "}"
        << ", \"smallest_angle_degrees\": " << json_number(r.seam.smallest_angle)
        << ", \"self_intersections\": " << r.seam.number_of_self_intersections
        << ", \"inherited_self_intersections\": " << r.seam.number_of_inherited_self_intersections
        << ", \"self_intersection_location\": " << (r.seam.number_of_self_intersections ? json_array(r.seam.self_intersection_location) : std::string("null"))
        << ", \"self_intersecting_faces\": " << face_pairs_json(r.seam.self_intersecting_faces)
        << ", \"fairing\": {\"mode\": \"" << fairing_name(o.fairing) << "\", \"faired\": "
        << (r.fairing.faired ? "true" : "false") << ", \"vertices\": " << r.fairing.number_of_faired_vertices
        << ", \"target_vertices\": " << r.fairing.number_of_faired_target_vertices
        << ", \"weights\": \"" << fairing_weights_name(r.fairing.weights) << "\""
        << ", \"max_seam_displacement\": " << json_number(r.fairing.max_seam_displacement) << "}"
        << "},\n"
        << "  \"boundary_candidates\": [" << boundary_candidates_json(r) << "],\n"
        << "  \"chosen_candidate\": " << r.chosen_candidate << ",\n"
        << "  \"timings_ms\": {\"charts\": " << json_number(r.timings_ms.charts)
        << ", \"correspondence\": " << json_number(r.timings_ms.correspondence)
        << ", \"boundary\": " << json_number(r.timings_ms.boundary)
        << ", \"deformation\": " << json_number(r.timings_ms.deformation)
        << ", \"stitching\": " << json_number(r.timings_ms.stitching)
        << ", \"fairing\": " << json_number(r.timings_ms.fairing)
        << ", \"seam\": " << json_number(r.timings_ms.seam)
        << ", \"distortion\": " << json_number(r.timings_ms.distortion) << "},\n"
        << "  \"deformation\": {\"iterations\": " << r.deformation.number_of_iterations
        << ", \"converged\": " << (r.deformation.converged ? "true" : "false")
        << ", \"last_step\": " << json_number(r.deformation.last_step)
        << ", \"factorization_s\": " << json_number(r.deformation.preprocessing_seconds)
        << ", \"iterations_s\": " << json_number(r.deformation.iteration_seconds) << "},\n"
        << "  \"source_to_output\": " << json_array(r.stitch.source_to_output) << ",\n"
        << "  \"target_to_output\": " << json_array(r.stitch.target_to_output) << ",\n"
        << "  \"distortion\": " << distortion_json(r.region_distortion) << ",\n"
        << "  \"feature_distortion\": " << distortion_json(r.feature_distortion) << "\n}\n";
    rep.close();
    if(!rep) throw PMM::Invalid_input(PMM::Error_code::IO_ERROR, "cannot write report '" + report_file + "'");
  }
  // the mesh last: a failure above leaves no merged mesh behind
  if(!CGAL::IO::write_polygon_mesh(out_file, out, CGAL::parameters::stream_precision(17)))
    throw PMM::Invalid_input(PMM::Error_code::IO_ERROR, "cannot write mesh '" + out_file + "'");
  return r;
}

inline Merge_options parse_merge_options(const Arguments& args)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  Merge_options o;
  o.boundary = args.get_choice("--boundary", o.boundary,
                               {{"optimal", PMM::Boundary_choice::OPTIMAL}, {"unoptimized", PMM::Boundary_choice::UNOPTIMIZED}});
  o.loop_search = parse_loop_search(args);
  o.max_iterations = std::size_t(args.get_integer("--max-iterations", long(o.max_iterations), 0, max_iterations_bound));
  if(args.get("--feature-proximity", "auto") != "auto") o.feature_proximity = get_proximity(args, 0.);
  o.alignment = parse_alignment(args.get("--alignment", "auto"));
  o.deformation = args.get_choice("--deformation", o.deformation,
                                  {{"dual-laplacian", PMM::Deformation::DUAL_LAPLACIAN}, {"arap", PMM::Deformation::ARAP}});
  o.seam = args.get_choice("--seam", o.seam, {{"remeshed", PMM::Seam_triangulation::REMESHED},
                                              {"embedded", PMM::Seam_triangulation::EMBEDDED}});
  o.continuity = args.get_choice("--seam-continuity", o.continuity, {{"tangent", PMM::Seam_continuity::TANGENT},
                                                                     {"position", PMM::Seam_continuity::POSITION}});
  o.feature_stiffness = args.get_number("--feature-stiffness", o.feature_stiffness, 0., 1e6, true);
  o.fairing = args.get_choice("--seam-fairing", o.fairing, {{"across", PMM::Seam_fairing::ACROSS_SEAM},
                                                            {"region", PMM::Seam_fairing::REGION_SIDE},
                                                            {"none", PMM::Seam_fairing::NONE}});
  o.threads = unsigned(args.get_integer("--threads", long(o.threads), 0, 1024));
  return o;
}

/// prints on stderr how many face pairs of the merged mesh intersect and where, if any do, and
/// how far the seam folds, if it folds beyond `Merger::max_seam_fold_degrees`
inline void warn_seam(const Merger::Result& r)
{
  const char* advice = "try a larger target region, another alignment or --boundary unoptimized";
  if(r.seam.number_of_self_intersections > 0) {
    const auto& p = r.seam.self_intersection_location;
    std::cerr << "warning: the merged mesh intersects itself: " << r.seam.number_of_self_intersections
              << " pairs of faces (the first near " << p[0] << ", " << p[1] << ", " << p[2]
              << "); no boundary candidate was free of them (" << advice << ")\n";
  }
  if(r.seam.is_creased())
    std::cerr << "warning: the seam is a crease: its median dihedral angle is " << r.seam.median_dihedral
              << " degrees, the regions' own " << r.seam.pasted_region_median_dihedral << " (pasted) and "
              << r.seam.target_region_median_dihedral << " (target); the band between the feature and the border"
                 " of the source region is too thin for the feature to turn (grow --source-roi)\n";
  if(r.seam.max_dihedral > Merger::max_seam_fold_degrees)
    std::cerr << "warning: the seam folds: " << r.seam.max_dihedral << " degrees between the faces of a seam edge"
              << " (more than " << Merger::max_seam_fold_degrees << "; " << advice << ")\n";
}

inline int run_merge(const Arguments& args)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  args.check_known({"--source", "--target", "--source-roi", "--feature", "--target-roi", "-o", "--report",
                    "--boundary", "--loop-search", "--max-iterations", "--feature-proximity", "--alignment", "--deformation",
                    "--seam", "--seam-continuity", "--feature-stiffness", "--seam-fairing", "--distortion-ply",
                    "--threads"});
  const Merge_options o = parse_merge_options(args);
  const std::string out_file = args.get("-o"), report_file = args.get("--report", ""),
                    ply_file = args.get("--distortion-ply", "");
  check_mesh_extension("-o", out_file, {"off", "obj", "ply"});
  if(!ply_file.empty()) check_mesh_extension("--distortion-ply", ply_file, {"ply"});
  const std::string inputs[] = {"--source", "--target", "--source-roi", "--feature", "--target-roi"};
  std::vector<Named_path> input_files;
  for(const std::string& key : inputs) input_files.emplace_back(key, args.get(key));
  Output_files files(input_files, {{"-o", out_file}, {"--report", report_file}, {"--distortion-ply", ply_file}});
  {
    const auto meshes = read_meshes(args.get("--source"), args.get("--target"), o.threads);
    const Mesh &source = meshes.first, &target = meshes.second;
    const auto roi = PMM::IO::faces_from_indices(source, PMM::IO::read_selection_file(args.get("--source-roi")).faces);
    const auto feature = PMM::IO::faces_from_indices(source, PMM::IO::read_selection_file(args.get("--feature")).faces);
    const auto target_roi =
      PMM::IO::faces_from_indices(target, PMM::IO::read_selection_file(args.get("--target-roi")).faces);
    Progress_log::instance().step("charts of the band and of the target region");
    const Merger merger(source, roi, feature, target, target_roi, o.threads);
    auto temporary = [&files](const std::string& f) { return f.empty() ? f : files.temporary(f); };
    const Merger::Result r = merge_and_write(merger, source, o, files.temporary(out_file), temporary(report_file),
                                             temporary(ply_file));
    files.commit();
    std::cerr << "merge: boundary of " << r.boundary.vertices.size() << " vertices, energy "
              << r.boundary.energy << "; alignment " << describe_alignment(r.alignment) << ", feature scale "
              << r.feature_scale << "; feature distortion (conformal) mean "
              << r.feature_distortion.mean_conformal << ", max " << r.feature_distortion.max_conformal
              << "; seam dihedral median " << r.seam.median_dihedral << ", max " << r.seam.max_dihedral
              << " degrees; " << r.timings_ms.total() << " ms; written to " << out_file << "\n";
    warn_seam(r);
  } // on an exception, `files` removes the temporary files: existing outputs stay as they were
  return 0;
}

/// renders a mesh to PNG with f3d under xvfb, if both are installed; returns false otherwise (never
/// throws). `camera`: f3d camera options (the demo case aims them at its pasted feature; the
/// merged meshes and the heat maps, written at the deformed positions, share the view).
/// `scalar_colors` colours a heat map's faces by their `sigma1_over_sigma2` (1 to 1.5) with a
/// scalar bar.
inline bool render_png(const std::string& mesh_file, const std::string& png_file, bool scalar_colors,
                       const std::string& camera)
{
  if(std::system("command -v f3d >/dev/null 2>&1 && command -v xvfb-run >/dev/null 2>&1") != 0) return false;
  const std::string cmd = "xvfb-run -a f3d " + shell_quoted(mesh_file) + " --output " + shell_quoted(png_file) +
                          " --resolution 900,700 -q " + camera +
                          (scalar_colors ? " --scalars=sigma1_over_sigma2 --cells --bar --range=1,1.5"
                                          " --colormap=0,0,0,1,0.25,0,1,1,0.5,0,1,0,0.75,1,1,0,1,1,0,0" : "") +
                          " >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

/// The demo's data: a feature of one CGAL mesh onto a smooth part of another.
struct Demo_case
{
  const char* source;
  std::size_t source_center;
  double feature_radius, roi_radius; // fractions of the source's bounding-box diagonal
  const char* target;
  std::size_t target_center;
  double target_radius;              // fraction of the target's bounding-box diagonal
  const char* camera;                // f3d camera options for the pictures
};

/// the default demo case (chosen by looking at the results: see doc/Poisson_mesh_merging): the
/// horn at +x of mannequin-devil.off (tip: vertex 11829; feature: 0.1 of the diagonal, about 5.8
/// units; Omega0: 0.2, about 11.6 units, so the band is wide) onto the top of sphere966.off
/// (radius 10, same scale; vertex 848 at (0, 0, 10); Omega1: 0.45 of the diagonal, about 15.6
/// units, nearly a hemisphere, enough for the band's chart). With the unoptimized boundary the
/// whole Omega0 (part of the devil's forehead) is bent onto the sphere and the horn's faces are
/// distorted (mean sigma1/sigma2 about 1.09); the optimal boundary hugs the horn's base (about 1.01).
/// (Feature 0.07 with Omega0 0.15 makes the LSCM chart of the band fold: PARAMETERIZATION_FAILED.)
inline Demo_case default_demo_case()
{
  return Demo_case{"mannequin-devil.off", 11829, 0.1, 0.2, "sphere966.off", 848, 0.45,
                   "--camera-focal-point 0,0,10.5 --camera-position 32,6,20 --camera-view-up 0,0,1"};
}

inline double bbox_diagonal(const Mesh& m)
{
  CGAL::Bbox_3 b;
  for(auto v : vertices(m)) b += m.point(v).bbox();
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

inline int run_demo(const Arguments& args)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  args.check_known({"-o"});
  const std::string dir = args.get("-o", "pmm_demo");
  const Demo_case c = default_demo_case();
  {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if(ec || !std::filesystem::is_directory(dir))
      throw PMM::Invalid_input(PMM::Error_code::IO_ERROR, "cannot create directory '" + dir + "'" +
                               (ec ? ": " + ec.message() : std::string()));
    const std::string data = std::string(CGAL_DATA_DIR) + "/meshes/";
    const auto meshes = read_meshes(data + c.source, data + c.target, 0);
    const Mesh &source = meshes.first, &target = meshes.second;
    const double ds = bbox_diagonal(source), dt = bbox_diagonal(target);
    auto disk = [](const Mesh& m, std::size_t center, double radius) {
      std::vector<Mesh::Face_index> f;
      PMM::select_geodesic_disk(m, Mesh::Vertex_index(Mesh::size_type(center)), radius, std::back_inserter(f));
      return f;
    };
    const auto roi = disk(source, c.source_center, c.roi_radius * ds);
    const auto feature = disk(source, c.source_center, c.feature_radius * ds);
    const auto target_roi = disk(target, c.target_center, c.target_radius * dt);
    std::cerr << "demo: source " << c.source << " (Omega0 " << roi.size() << " faces, feature "
              << feature.size() << "), target " << c.target << " (Omega1 " << target_roi.size() << " faces)\n";
    const Merger merger(source, roi, feature, target, target_roi);
    struct Row { const char* name; Merger::Result r; };
    std::vector<Row> rows;
    for(auto choice : {PMM::Boundary_choice::UNOPTIMIZED, PMM::Boundary_choice::OPTIMAL}) {
      Merge_options o;
      o.boundary = choice;
      const std::string name = choice == PMM::Boundary_choice::OPTIMAL ? "optimal" : "unoptimized";
      std::cerr << "demo: merging with the " << name << " boundary\n";
      const std::string mesh = dir + "/merged_" + name + ".off", report = dir + "/report_" + name + ".json",
                        ply = dir + "/distortion_" + name + ".ply", vtk = dir + "/distortion_" + name + ".vtk";
      Output_files files({}, {{"merged mesh", mesh}, {"report", report}, {"heat map", ply}, {"heat map", vtk}});
      rows.push_back({choice == PMM::Boundary_choice::OPTIMAL ? "optimal" : "unoptimized",
                      merge_and_write(merger, source, o, files.temporary(mesh), files.temporary(report),
                                      files.temporary(ply), files.temporary(vtk))});
      files.commit();
    }
    PMM::IO::Selection sel;
    sel.faces = PMM::IO::face_indices(source, roi);
    PMM::IO::write_selection_file(dir + "/source_roi.selection.txt", sel);
    sel.faces = PMM::IO::face_indices(source, feature);
    PMM::IO::write_selection_file(dir + "/feature.selection.txt", sel);
    sel.faces = PMM::IO::face_indices(target, target_roi);
    PMM::IO::write_selection_file(dir + "/target_roi.selection.txt", sel);

    std::printf("\n%-12s %5s %5s %9s %9s %8s %9s %7s %7s %7s %7s %5s %9s %7s %7s %7s %9s %8s\n", "boundary", "loop",
                "iters", "energy", "feat_conf", "feat_max", "feat_area", "sm_med", "sm_p90", "sm_max", "ref_med",
                "selfx", "charts_ms", "loc_ms", "bnd_ms", "def_ms", "stitch_ms", "total_ms");
    for(const Row& row : rows) {
      const auto& r = row.r;
      std::printf("%-12s %5zu %5zu %9.4g %9.4f %8.4f %9.4f %7.1f %7.1f %7.1f %7.1f %5zu %9.1f %7.1f %7.1f %7.1f %9.1f %8.1f\n",
                  row.name, r.boundary.vertices.size(), r.boundary.iterations, r.boundary.energy,
                  r.feature_distortion.mean_conformal, r.feature_distortion.max_conformal,
                  r.feature_distortion.mean_area, r.seam.median_dihedral, r.seam.p90_dihedral, r.seam.max_dihedral,
                  (std::max)(r.seam.pasted_region_median_dihedral, r.seam.target_region_median_dihedral),
                  r.seam.number_of_self_intersections, r.timings_ms.charts, r.timings_ms.correspondence,
                  r.timings_ms.boundary, r.timings_ms.deformation, r.timings_ms.stitching, r.timings_ms.total());
    }
    std::printf("(feat_*: distortion of the feature faces, sigma1/sigma2 and sigma1*sigma2 relative to the fitted scale;\n"
                " sm_*: dihedral angles across the seam in degrees, ref_med: the larger median of the target region and\n"
                " of the pasted region; selfx: intersecting face pairs; charts_ms: the two LSCM charts, once for both)\n");
    bool rendered = true;
    for(const char* name : {"unoptimized", "optimal"}) {
      rendered = render_png(dir + "/merged_" + std::string(name) + ".off", dir + "/merged_" + name + ".png", false, c.camera) && rendered;
      rendered = render_png(dir + "/distortion_" + std::string(name) + ".vtk", dir + "/distortion_" + name + ".png", true, c.camera) && rendered;
    }
    std::printf(rendered ? "pictures: %s/*.png\n"
                         : "notice: f3d or xvfb-run not available (or failed): no pictures written to %s\n",
                dir.c_str());
    std::printf("outputs: %s/merged_{optimal,unoptimized}.off, distortion_*.ply (and .vtk), report_*.json\n", dir.c_str());
  }
  return 0;
}

} // namespace pmm_cli

#endif // PMM_CLI_MERGE_H
