// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// `poisson_mesh_merge correspondence`: computes the correspondence of the band of the source
// region on the target region and writes `C.txt` (one line per band vertex: `index x y z`).

#ifndef PMM_CLI_CORRESPONDENCE_H
#define PMM_CLI_CORRESPONDENCE_H

#include "common.h"

#include <CGAL/Poisson_mesh_merging/correspondence.h>
#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace pmm_cli {

/// The accepted range of the alignment's SCALE: beyond it the band's chart would be a million
/// times smaller or larger than its region, degenerate or far outside Ω1
constexpr double min_alignment_scale = 1e-6, max_alignment_scale = 1e6;

/// parses `auto`, `keep` or `TX,TY,ANGLE_DEG,SCALE`, each of the four a number or `auto` (TX,
/// TY both or neither; finite within the coordinate bound, ANGLE_DEG from -360 to 360, SCALE
/// from 1e-6 to 1e6, a 3D scale); throws `Usage_error` otherwise
inline CGAL::Poisson_mesh_merging::Chart_alignment parse_alignment(const std::string& s)
{
  using CGAL::Poisson_mesh_merging::Chart_alignment;
  if(s == "auto") return Chart_alignment::automatic();
  if(s == "keep") return Chart_alignment::keep_size();
  const std::vector<std::string> items = split_commas(s);
  if(items.size() != 4)
    throw Usage_error("--alignment needs 'auto', 'keep' or TX,TY,ANGLE_DEG,SCALE (four numbers, each may be "
                      "'auto'), not '" + s + "'");
  if((items[0] == "auto") != (items[1] == "auto"))
    throw Usage_error("--alignment's TX and TY are both given or both 'auto', not '" + s + "'");
  Chart_alignment a;
  a.automatic_translation = items[0] == "auto";
  a.automatic_angle = items[2] == "auto";
  a.automatic_scale = items[3] == "auto";
  if(!a.automatic_translation) {
    a.tx = Arguments::parse_number(items[0], "--alignment's TX", -max_option_magnitude, max_option_magnitude);
    a.ty = Arguments::parse_number(items[1], "--alignment's TY", -max_option_magnitude, max_option_magnitude);
  }
  if(!a.automatic_angle) a.angle_degrees = Arguments::parse_number(items[2], "--alignment's ANGLE_DEG", -360., 360.);
  if(!a.automatic_scale)
    a.scale = Arguments::parse_number(items[3], "--alignment's SCALE", min_alignment_scale, max_alignment_scale);
  return a;
}

/// `TX,TY,ANGLE_DEG,SCALE` of a resolved alignment, each part followed by ` (auto)` if it was
/// found automatically, for the success lines
inline std::string describe_alignment(const CGAL::Poisson_mesh_merging::Chart_alignment& a)
{
  std::ostringstream os;
  auto part = [&](double x, bool automatic) { os << x << (automatic ? " (auto)" : ""); };
  os << "translation " << a.tx << "," << a.ty << (a.automatic_translation ? " (auto)" : "") << ", angle ";
  part(a.angle_degrees, a.automatic_angle);
  os << " degrees, 3D scale ";
  part(a.scale, a.automatic_scale);
  return os.str();
}

inline const char* correspondence_usage()
{
  return "poisson_mesh_merge correspondence --source S --source-roi SEL --feature SEL --target T\n"
         "                            --target-roi SEL [--alignment auto|keep|TX,TY,ANGLE_DEG,SCALE] -o C.txt\n"
         "  the point on the target region of every vertex of the band SEL(roi) minus SEL(feature),\n"
         "  through LSCM charts of the band (its hole filled) and of the target region; writes one\n"
         "  'vertex_index x y z' line per band vertex";
}

/// `poisson_mesh_merge correspondence --source S --source-roi SEL --feature SEL --target T
/// --target-roi SEL [--alignment auto|keep|TX,TY,ANGLE_DEG,SCALE] -o C.txt`.
/// Returns 0 on success; throws `Usage_error` or `Invalid_input` (exit 2 or 1 in `main()`).
inline int run_correspondence(const Arguments& args)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  using clock = std::chrono::steady_clock;
  args.check_known({"--source", "--source-roi", "--feature", "--target", "--target-roi", "--alignment", "-o"});
  const std::string source_file = args.get("--source"), target_file = args.get("--target");
  const std::string roi_file = args.get("--source-roi"), feature_file = args.get("--feature"),
                    troi_file = args.get("--target-roi"), out_file = args.get("-o");
  const PMM::Chart_alignment alignment = parse_alignment(args.get("--alignment", "auto"));

  Output_files files({{"--source", source_file}, {"--target", target_file}, {"--source-roi", roi_file},
                      {"--feature", feature_file}, {"--target-roi", troi_file}},
                     {{"-o", out_file}});
  {
    auto t0 = clock::now();
    auto ms = [](clock::time_point a, clock::time_point b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    const auto meshes = read_meshes(source_file, target_file, 0);
    const Mesh &source = meshes.first, &target = meshes.second;
    const auto roi = PMM::IO::faces_from_indices(source, PMM::IO::read_selection_file(roi_file).faces);
    const auto feature = PMM::IO::faces_from_indices(source, PMM::IO::read_selection_file(feature_file).faces);
    const auto troi = PMM::IO::faces_from_indices(target, PMM::IO::read_selection_file(troi_file).faces);
    auto t1 = clock::now();
    std::cerr << "correspondence: source " << num_vertices(source) << " vertices, region of interest "
              << roi.size() << " faces, feature " << feature.size() << " faces; target "
              << num_vertices(target) << " vertices, region " << troi.size() << " faces (read "
              << ms(t0, t1) << " ms)\n";

    PMM::Correspondence<Mesh, Mesh> c(source, roi, feature, target, troi);
    const auto& tm = c.timings();
    std::cerr << "correspondence: copy + hole filling " << 1e3 * tm.copy_and_fill << " ms, source LSCM "
              << 1e3 * tm.source_lscm << " ms, target LSCM " << 1e3 * tm.target_lscm << " ms, frames "
              << 1e3 * tm.frames << " ms, AABB tree " << 1e3 * tm.aabb << " ms\n";
    auto t2 = clock::now();
    const auto r = c.locate(alignment);
    auto t3 = clock::now();
    std::cerr << "correspondence: alignment " << describe_alignment(r.alignment) << "; located " << r.vertices.size()
              << " band vertices in " << ms(t2, t3) << " ms\n";

    // the vertices' numbers in the file (`Correspondence::source_index()`, once for all)
    std::vector<std::size_t> number(source.number_of_vertices() + source.number_of_removed_vertices(), 0);
    {
      std::size_t i = 0;
      for(auto v : vertices(source)) number[std::size_t(v)] = i++;
    }
    std::ofstream out(files.temporary(out_file));
    out.precision(17);
    for(const auto& e : r.vertices)
      out << number[std::size_t(e.source_vertex)] << ' ' << e.point.x() << ' ' << e.point.y() << ' '
          << e.point.z() << '\n';
    out.close();
    if(!out) throw PMM::Invalid_input(PMM::Error_code::IO_ERROR, "error while writing '" + out_file + "'");
    files.commit();
    std::cerr << "correspondence: wrote " << r.vertices.size() << " lines to " << out_file << " (total "
              << ms(t0, clock::now()) << " ms)\n";
    return 0;
  } // on an exception, `files` removes the temporary file: an existing C.txt stays as it was
}

} // namespace pmm_cli

#endif // PMM_CLI_CORRESPONDENCE_H
