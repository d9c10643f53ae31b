// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of IO::read_triangle_mesh() step by step: the file's bytes, the parsing, the checks
// (the extent and the manifold check), CGAL's polygon_soup_to_polygon_mesh() (conv_ms) against the
// reader's own conversion of the checked soup, the same mesh (build_ms), and the whole read;
// the baseline is CGAL's own CGAL::IO::read_polygon_mesh() of the same file (parsing and
// conversion, none of our checks), timed in the same run. Each step is run `repeat` times in
// this process: the first run (the steps' columns are then what a merge's reading pays, its
// arrays faulted in for the first time; the whole reads follow them) and the fastest of the others
// are printed. The allocator is set as poisson_mesh_merge sets
// it (run with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 to have its huge pages too).
//
// Usage: bench_read_mesh [FILE.off ...] (default: CGAL's elephant.off and bunny00.off)
//        [--repeat N (default 5)]

#include "../../examples/Poisson_mesh_merging/cli/solver_threads.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Poisson_mesh_merging/IO/mesh_file.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// the first and the fastest other of the times of each step
struct Step
{
  double first = -1., best = (std::numeric_limits<double>::max)();
  void add(double ms)
  {
    if(first < 0.) first = ms;
    else best = (std::min)(best, ms);
  }
  double fastest() const { return best == (std::numeric_limits<double>::max)() ? first : best; }
};

} // namespace

int main(int argc, char** argv)
{
  pmm_cli::keep_freed_memory(); // as poisson_mesh_merge does
  std::vector<std::string> files;
  int repeat = 5;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = (std::max)(1, std::atoi(argv[++i]));
    else files.push_back(argv[i]);
  }
  if(files.empty())
    for(const char* name : {"elephant.off", "bunny00.off"}) files.push_back(std::string(CGAL_DATA_DIR) + "/meshes/" + name);
  std::printf("%10s %6s %8s %8s %8s %8s %8s %8s %8s %8s  %s\n", "faces", "run", "bytes_ms", "parse_ms", "check_ms",
              "conv_ms", "build_ms", "ours_ms", "cgal_ms", "ratio", "file");
  for(const std::string& file : files) {
    if(PMM::IO::internal::extension(file) != "off") {
      std::fprintf(stderr, "bench_read_mesh: %s: only OFF files are timed step by step\n", file.c_str());
      return 2;
    }
    Step bytes, parse, check, convert, build, ours, cgal;
    std::size_t nf = 0;
    for(int r = 0; r < repeat; ++r) {
      Clock::time_point t = Clock::now();
      const std::string text = PMM::IO::internal::read_file_content(file);
      bytes.add(ms_since(t));
      const PMM::IO::internal::Mesh_file_context context(file);
      PMM::internal::Triangle_soup soup;
      t = Clock::now();
      PMM::internal::parse_off(text, soup, context);
      parse.add(ms_since(t));
      t = Clock::now();
      PMM::IO::internal::check_triangle_soup(soup, context);
      check.add(ms_since(t));
      std::vector<K::Point_3> points;
      for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
      t = Clock::now();
      Mesh converted;
      CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.triangles, converted);
      convert.add(ms_since(t));
      nf = num_faces(converted);
      t = Clock::now();
      Mesh built;
      PMM::IO::internal::build_checked_triangle_mesh(points, soup.triangles, built, get(CGAL::vertex_point, built));
      build.add(ms_since(t));
      t = Clock::now();
      Mesh read;
      PMM::IO::read_triangle_mesh(file, read);
      ours.add(ms_since(t));
      t = Clock::now();
      Mesh baseline;
      if(!CGAL::IO::read_polygon_mesh(file, baseline)) {
        std::fprintf(stderr, "CGAL cannot read %s\n", file.c_str());
        return 1;
      }
      cgal.add(ms_since(t));
    }
    auto row = [&](const char* run, double b, double p, double c, double v, double u, double o, double g) {
      std::printf("%10zu %6s %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f  %s\n", nf, run, b, p, c, v, u, o, g,
                  o / g, file.c_str());
    };
    row("first", bytes.first, parse.first, check.first, convert.first, build.first, ours.first, cgal.first);
    row("best", bytes.fastest(), parse.fastest(), check.fastest(), convert.fastest(), build.fastest(), ours.fastest(),
        cgal.fastest());
  }
  return 0;
}
