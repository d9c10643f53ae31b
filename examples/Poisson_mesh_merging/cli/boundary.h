// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// `poisson_mesh_merge boundary`: the optimal boundary of a source region for a given
// correspondence file, written as a JSON report.

#ifndef PMM_CLI_BOUNDARY_H
#define PMM_CLI_BOUNDARY_H

#include "common.h"

#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>
#include <CGAL/Poisson_mesh_merging/optimal_boundary.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace pmm_cli {

inline const char* boundary_usage()
{
  return "poisson_mesh_merge boundary --mesh S --source-roi SEL --feature SEL --correspondence C.txt\n"
         "                            --report R.json [--loop-search exact|paper] [--max-iterations N]\n"
         "                            [--feature-proximity A]\n"
         "  the optimal merging boundary of the band SEL(roi) minus SEL(feature) of mesh S, for the\n"
         "  corresponding points of C.txt (one band vertex a line: 'vertex_index x y z'); with A > 0\n"
         "  the loop's costs weigh more near the feature, by (1.1 / (t + 0.1))^A at relative position t\n"
         "  across the band (default 0: the paper's energy)";
}

/// `--feature-proximity A`: a number from 0 to `max_feature_proximity`
inline double get_proximity(const Arguments& args, double fallback)
{
  return args.get_number("--feature-proximity", fallback, 0., CGAL::Poisson_mesh_merging::max_feature_proximity);
}

inline CGAL::Poisson_mesh_merging::Loop_search parse_loop_search(const Arguments& args)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  return args.get_choice("--loop-search", PMM::Enclosing_loop_defaults::loop_search,
                         {{"exact", PMM::Loop_search::EXACT}, {"paper", PMM::Loop_search::PAPER}});
}

/// reads the `vertex_index x y z` lines of `text` (blank lines and `#` comments skipped), the
/// content of the correspondence file `filename`: every vertex not listed gets NaN (missing).
/// Throws `Invalid_input` naming the line for a malformed line, an index out of range or
/// repeated, or a coordinate that is not finite or beyond the package's bound.
template <typename PointMap>
void read_correspondence_text(std::string_view text, const std::string& filename, const Mesh& mesh, PointMap q)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  namespace PI = CGAL::Poisson_mesh_merging::internal;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for(Mesh::Vertex_index v : vertices(mesh)) put(q, v, Point_3(nan, nan, nan));
  std::vector<bool> seen(num_vertices(mesh), false);
  PI::Line_reader lines(text, true);
  std::string_view line;
  std::vector<std::string_view> t;
  while(lines.next_significant(line, t)) {
    const std::string where = "correspondence file '" + filename + "', line " + std::to_string(lines.number());
    long long index = -1;
    double p[3];
    bool ok = t.size() == 4 && PI::parse_integer(t[0], index) && index >= 0;
    for(int i = 0; ok && i < 3; ++i) ok = PI::parse_double(t[1 + i], p[i]);
    if(!ok)
      throw PMM::Invalid_input(PMM::Error_code::IO_ERROR, where + ": expected 'vertex_index x y z', got " +
                               PI::quoted(line));
    if(static_cast<unsigned long long>(index) >= num_vertices(mesh))
      throw PMM::Invalid_input(PMM::Error_code::INVALID_CORRESPONDENCE,
                               where + ": vertex " + std::to_string(index) + " does not exist (the mesh has " +
                                 std::to_string(num_vertices(mesh)) + " vertices)", std::size_t(index));
    for(int i = 0; i < 3; ++i) {
      const std::string d = PI::coordinate_defect(p[i]);
      if(!d.empty())
        throw PMM::Invalid_input(PMM::Error_code::INVALID_CORRESPONDENCE, where + ": the " +
                                 std::string(1, "xyz"[i]) + " coordinate of vertex " + std::to_string(index) +
                                 " " + d, std::size_t(index));
    }
    if(seen[static_cast<std::size_t>(index)])
      throw PMM::Invalid_input(PMM::Error_code::INVALID_CORRESPONDENCE,
                               where + ": vertex " + std::to_string(index) + " listed twice", std::size_t(index));
    seen[static_cast<std::size_t>(index)] = true;
    put(q, Mesh::Vertex_index(static_cast<Mesh::size_type>(index)), Point_3(p[0], p[1], p[2]));
  }
}

/// reads the correspondence file `filename` with `read_correspondence_text()`
template <typename PointMap>
void read_correspondence_file(const std::string& filename, const Mesh& mesh, PointMap q)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  std::error_code ec;
  if(std::filesystem::is_directory(filename, ec))
    throw PMM::Invalid_input(PMM::Error_code::IO_ERROR, "'" + filename + "' is a directory, not a correspondence file");
  std::ifstream in(filename, std::ios::binary);
  if(!in)
    throw PMM::Invalid_input(PMM::Error_code::IO_ERROR, "cannot open correspondence file '" + filename + "'");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  read_correspondence_text(text, filename, mesh, q);
}

/// the JSON fields common to `boundary` and `merge` (no braces)
template <typename Result>
std::string boundary_report_fields(const Result& r, CGAL::Poisson_mesh_merging::Loop_search mode)
{
  std::ostringstream os;
  std::vector<std::size_t> boundary, fitted_on;
  for(auto v : r.vertices) boundary.push_back(std::size_t(v));
  for(auto v : r.fitted_on) fitted_on.push_back(std::size_t(v));
  std::vector<std::string> history;
  for(double e : r.energy_history) history.push_back(json_number(e));
  const auto& R = r.transform.rotation();
  const auto& t = r.transform.translation_array();
  os << "  \"boundary\": " << json_array(boundary) << ",\n"
     << "  \"energy\": " << json_number(r.energy) << ",\n"
     << "  \"transform\": {\"rotation\": [";
  for(int i = 0; i < 3; ++i)
    os << (i ? ", " : "") << "[" << json_number(R[i][0]) << ", " << json_number(R[i][1]) << ", "
       << json_number(R[i][2]) << "]";
  os << "], \"scale\": " << json_number(r.transform.scale()) << ", \"translation\": ["
     << json_number(t[0]) << ", " << json_number(t[1]) << ", " << json_number(t[2]) << "]},\n"
     << "  \"fitted_on\": " << json_array(fitted_on) << ",\n"
     << "  \"iterations\": " << r.iterations << ",\n"
     << "  \"converged\": " << (r.converged ? "true" : "false") << ",\n"
     << "  \"cycle_detected\": " << (r.cycle_detected ? "true" : "false") << ",\n"
     << "  \"energy_history\": " << json_array(history) << ",\n"
     << "  \"loop_search\": \""
     << (mode == CGAL::Poisson_mesh_merging::Loop_search::EXACT ? "exact" : "paper") << "\"";
  return os.str();
}

/// prints the progress of the alternation on stderr (each iteration's energy) and records when
/// each iteration ended (into `ends`)
struct Progress_printer
{
  std::vector<std::chrono::steady_clock::time_point>* ends;
  void operator()(std::size_t iteration, double energy) const
  {
    ends->push_back(std::chrono::steady_clock::now());
    Progress_log::instance().step("boundary: iteration " + std::to_string(iteration) + ": energy " +
                                  json_number(energy));
  }
};

/// runs `boundary`; returns 0 on success, 1 on an input error (message on stderr); throws
/// `Usage_error` for a usage error
inline int run_boundary(const Arguments& args)
{
  namespace PMM = CGAL::Poisson_mesh_merging;
  args.check_known({"--mesh", "--source-roi", "--feature", "--correspondence", "--report",
                    "--loop-search", "--max-iterations", "--feature-proximity"});
  const std::string mesh_file = args.get("--mesh"), roi_file = args.get("--source-roi"),
                    feature_file = args.get("--feature"), corr_file = args.get("--correspondence"),
                    report_file = args.get("--report");
  const PMM::Loop_search mode = parse_loop_search(args);
  const long max_iterations = args.get_integer(
    "--max-iterations", long(PMM::Optimal_boundary_defaults::number_of_iterations), 0, max_iterations_bound);
  const double proximity = get_proximity(args, PMM::Optimal_boundary_defaults::feature_proximity);
  Output_files files({{"--mesh", mesh_file}, {"--source-roi", roi_file}, {"--feature", feature_file},
                      {"--correspondence", corr_file}},
                     {{"--report", report_file}});
  try {
    const auto t0 = std::chrono::steady_clock::now();
    Mesh mesh = read_mesh(mesh_file); // not modified, but holds the correspondence property
    const auto roi = PMM::IO::faces_from_indices(mesh, PMM::IO::read_selection_file(roi_file).faces);
    const auto feature = PMM::IO::faces_from_indices(mesh, PMM::IO::read_selection_file(feature_file).faces);
    auto q = mesh.add_property_map<Mesh::Vertex_index, Point_3>("v:pmm_correspondence").first;
    read_correspondence_file(corr_file, mesh, q);
    std::vector<std::chrono::steady_clock::time_point> ends; // of the iterations
    const auto t1 = std::chrono::steady_clock::now();
    const auto r = PMM::compute_optimal_boundary(
      mesh, roi, feature, q,
      PMM::parameters::loop_search(mode, PMM::parameters::feature_proximity(proximity,
        CGAL::parameters::number_of_iterations(std::size_t(max_iterations)).visitor(Progress_printer{&ends}))));
    const auto t2 = std::chrono::steady_clock::now();
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    // each iteration's time (a similarity fit and a loop search); the first one's includes the
    // checks of the band and the setup of its searcher
    std::string iteration_ms;
    for(std::size_t i = 0; i < ends.size(); ++i)
      iteration_ms += (i ? ", " : "") + json_number(ms(i ? ends[i - 1] : t1, ends[i]));
    std::ofstream out(files.temporary(report_file));
    out << "{\n" << boundary_report_fields(r, mode) << ",\n"
        << "  \"timings_ms\": {\"read\": " << json_number(ms(t0, t1)) << ", \"boundary\": "
        << json_number(ms(t1, t2)) << ", \"iterations\": [" << iteration_ms << "]}\n}\n";
    out.close();
    if(!out)
      throw PMM::Invalid_input(PMM::Error_code::IO_ERROR, "cannot write report '" + report_file + "'");
    files.commit();
    std::cerr << "boundary: " << r.vertices.size() << " vertices, energy " << json_number(r.energy)
              << ", " << r.iterations << " iterations, "
              << (r.converged ? "fixed point reached" : r.cycle_detected ? "cycle detected, best pair kept"
                                                                          : "iteration limit reached")
              << ", " << ms(t1, t2) << " ms; report written to " << report_file << "\n";
  } catch(const PMM::Invalid_input& e) {
    if(e.code() == PMM::Error_code::MISSING_CORRESPONDENCE)
      std::cerr << "poisson_mesh_merge boundary: error: band vertex " << e.index() << " has no line in '"
                << corr_file << "' (every band vertex needs one: 'vertex_index x y z')\n";
    else
      std::cerr << "poisson_mesh_merge boundary: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

} // namespace pmm_cli

#endif // PMM_CLI_BOUNDARY_H
