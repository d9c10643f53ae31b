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
#include <string>
#include <vector>

namespace pmm_cli {

/// parses `auto` or `TX,TY,ANGLE_DEG,SCALE`; throws `Usage_error` otherwise
inline CGAL::Poisson_mesh_merging::Chart_alignment parse_alignment(const std::string& s)
{
  using CGAL::Poisson_mesh_merging::Chart_alignment;
  if(s == "auto") return Chart_alignment();
  std::vector<double> v;
  std::string::size_type start = 0;
  while(true) {
    const std::string::size_type comma = s.find(',', start);
    const std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if(item.empty() || *end != '\0' || !std::isfinite(x))
      throw Usage_error("--alignment needs 'auto' or TX,TY,ANGLE_DEG,SCALE (four numbers), not '" + s + "'");
    v.push_back(x);
    if(comma == std::string::npos) break;
    start = comma + 1;
  }
  if(v.size() != 4)
    throw Usage_error("--alignment needs 'auto' or TX,TY,ANGLE_DEG,SCALE (four numbers), not '" + s + "'");
  if(!(v[3] > 0)) throw Usage_error("--alignment: SCALE must be > 0, not '" + s + "'");
  return Chart_alignment::fixed(v[0], v[1], v[2], v[3]);
}

inline const char* correspondence_usage()
{
  return "poisson_mesh_merge correspondence --source S --source-roi SEL --feature SEL --target T\n"
         "                            --target-roi SEL [--alignment auto|TX,TY,ANGLE_DEG,SCALE] -o C.txt\n"
         "  the point on the target region of every vertex of the band SEL(roi) minus SEL(feature),\n"
         "  through LSCM charts of the band (its hole filled) and of the target region; writes one\n"
         "  'vertex_index x y z' line per band vertex";
}

/// `poisson_mesh_merge correspondence --source S --source-roi SEL --feature SEL --target T
/// --target-roi SEL [--alignment auto|TX,TY,ANGLE_DEG,SCALE] -o C.txt`.
/// Returns 0 on success, 1 on an input error (message on stderr); throws `Usage_error`.
inline int run_correspondence(const Arguments& args)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  using clock = std::chrono::steady_clock;
  args.check_known({"--source", "--source-roi", "--feature", "--target", "--target-roi", "--alignment", "-o"});
  const std::string source_file = args.get("--source"), target_file = args.get("--target");
  const std::string roi_file = args.get("--source-roi"), feature_file = args.get("--feature"),
                    troi_file = args.get("--target-roi"), out_file = args.get("-o");
  const PMM::Chart_alignment alignment = parse_alignment(args.get("--alignment", "auto"));

  bool output_opened = false;
  try {
    auto t0 = clock::now();
    auto ms = [](clock::time_point a, clock::time_point b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    // open the output first, so that an unwritable path fails before the work
    std::ofstream out(out_file);
    if(!out) throw PMM::Invalid_input(PMM::Error_code::IO_ERROR, "cannot write '" + out_file + "'");
    output_opened = true;
    const Mesh source = read_mesh(source_file);
    const Mesh target = read_mesh(target_file);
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
    std::cerr << "correspondence: alignment " << r.alignment.tx << "," << r.alignment.ty << ","
              << r.alignment.angle_degrees << "," << r.alignment.scale
              << (alignment.automatic ? " (auto)" : "") << "; located " << r.vertices.size()
              << " band vertices in " << ms(t2, t3) << " ms\n";

    out.precision(17);
    for(const auto& e : r.vertices)
      out << c.source_index(e.source_vertex) << ' ' << e.point.x() << ' ' << e.point.y() << ' '
          << e.point.z() << '\n';
    out.close();
    if(!out) throw PMM::Invalid_input(PMM::Error_code::IO_ERROR, "error while writing '" + out_file + "'");
    std::cerr << "correspondence: wrote " << r.vertices.size() << " lines to " << out_file << " (total "
              << ms(t0, clock::now()) << " ms)\n";
    return 0;
  } catch(const PMM::Invalid_input& e) {
    std::cerr << "error: " << e.what();
    if(e.index() != PMM::Invalid_input::no_index) std::cerr << " [index " << e.index() << "]";
    std::cerr << '\n';
    if(output_opened) std::remove(out_file.c_str()); // no partial or empty C.txt on failure
    return 1;
  }
}

} // namespace pmm_cli

#endif // PMM_CLI_CORRESPONDENCE_H
