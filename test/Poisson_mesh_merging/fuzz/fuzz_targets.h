// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fuzz targets: each reads one input the way a user's file or command line reaches the
// package, and checks what the readers promise (every accepted input is valid; every refused one
// is an `Invalid_input` or a usage error; nothing else may come out: no crash, no other
// exception, no hang). Compiled with libFuzzer by scripts/fuzz.sh (fuzz_target.cpp), and run on
// the corpus by the test suite (test_fuzz_corpus.cpp), so that every input that once failed stays
// a regression test.

#ifndef PMM_TEST_FUZZ_TARGETS_H
#define PMM_TEST_FUZZ_TARGETS_H

#include "../../../examples/Poisson_mesh_merging/cli/boundary.h"
#include "../../../examples/Poisson_mesh_merging/cli/merge.h"
#include "../pmm_test_mesh_description.h"

#include <CGAL/Poisson_mesh_merging/IO/mesh_file.h>
#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace pmm_fuzz {

namespace PMM = CGAL::Poisson_mesh_merging;

/// aborts (a finding for the fuzzer) with a message
[[noreturn]] inline void fail(const char* what)
{
  std::fprintf(stderr, "fuzz target: %s\n", what);
  std::abort();
}

/// The first byte chooses the format (OFF, OBJ, PLY), the rest is the file. An accepted soup
/// must be a valid triangle mesh by CGAL's own check, and become a valid Surface_mesh, the same
/// through the reader's own conversion as through CGAL's.
inline int fuzz_mesh_file(const std::uint8_t* data, std::size_t size)
{
  if(size == 0) return 0;
  static const char* const formats[] = {"off", "obj", "ply"};
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  PMM::IO::internal::Triangle_soup soup;
  try {
    PMM::IO::internal::read_triangle_soup_from_text(text, formats[data[0] % 3], soup,
                                                    PMM::IO::internal::Mesh_file_context("fuzz"));
  } catch(const PMM::Invalid_input&) {
    return 0;
  }
  for(const auto& t : soup.triangles)
    for(std::size_t v : t)
      if(v >= soup.points.size()) fail("an accepted triangle has an index out of range");
  for(const auto& p : soup.points)
    for(double x : p)
      if(!std::isfinite(x) || std::abs(x) > PMM::internal::max_abs_coordinate) fail("an accepted point is out of bounds");
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.triangles))
    fail("an accepted soup is not a polygon mesh for CGAL");
  std::vector<pmm_cli::Point_3> points;
  for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
  pmm_cli::Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.triangles, m);
  // (Surface_mesh's own check: CGAL::is_valid_polygon_mesh() refuses isolated vertices, which
  // the readers keep so that indices stay the file's)
  if(!m.is_valid(false) || num_faces(m) != soup.triangles.size() || num_vertices(m) != soup.points.size())
    fail("the mesh built is not valid");
  // the reader's own conversion (IO::read_triangle_mesh()) gives CGAL's mesh, index for index
  pmm_cli::Mesh ours;
  PMM::IO::internal::build_checked_triangle_mesh(points, soup.triangles, ours, get(CGAL::vertex_point, ours));
  if(pmm_test::mesh_description(ours) != pmm_test::mesh_description(m)) fail("the reader's conversion differs from CGAL's");
  return 0;
}

/// a closed tetrahedron (4 vertices, 4 faces), for the index conversions
inline const pmm_cli::Mesh& small_mesh()
{
  static const pmm_cli::Mesh m = [] {
    pmm_cli::Mesh t;
    CGAL::make_tetrahedron(pmm_cli::Point_3(0, 0, 0), pmm_cli::Point_3(1, 0, 0), pmm_cli::Point_3(0, 1, 0),
                           pmm_cli::Point_3(0, 0, 1), t);
    return t;
  }();
  return m;
}

/// a selection file, then its indices on the tetrahedron
inline int fuzz_selection_file(const std::uint8_t* data, std::size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const PMM::IO::Selection s = PMM::IO::internal::read_selection(in, "fuzz");
    const auto faces = PMM::IO::faces_from_indices(small_mesh(), s.faces);
    const auto vertices = PMM::IO::vertices_from_indices(small_mesh(), s.vertices);
    if(faces.size() != s.faces.size() || vertices.size() != s.vertices.size()) fail("indices lost");
    if(PMM::IO::face_indices(small_mesh(), faces) != s.faces) fail("face indices do not round-trip");
  } catch(const PMM::Invalid_input&) {
  }
  return 0;
}

/// a correspondence file for the tetrahedron
inline int fuzz_correspondence_file(const std::uint8_t* data, std::size_t size)
{
  pmm_cli::Mesh m = small_mesh();
  auto q = m.add_property_map<pmm_cli::Mesh::Vertex_index, pmm_cli::Point_3>("v:q").first;
  try {
    pmm_cli::read_correspondence_text(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz", m, q);
    for(auto v : vertices(m)) {
      const auto& p = q[v];
      const bool missing = std::isnan(p.x()) && std::isnan(p.y()) && std::isnan(p.z());
      if(!missing && !(std::abs(p.x()) <= PMM::internal::max_abs_coordinate &&
                       std::abs(p.y()) <= PMM::internal::max_abs_coordinate &&
                       std::abs(p.z()) <= PMM::internal::max_abs_coordinate))
        fail("an accepted corresponding point is out of bounds");
    }
  } catch(const PMM::Invalid_input&) {
  }
  return 0;
}

/// A command line: the first byte chooses the subcommand, the rest are its arguments separated
/// by zero bytes; the options are parsed as the subcommand parses them.
inline int fuzz_options(const std::uint8_t* data, std::size_t size)
{
  if(size == 0) return 0;
  static const char* const subcommands[] = {"select", "correspondence", "boundary", "merge"};
  const char* sub = subcommands[data[0] % 4];
  std::vector<std::string> words = {"poisson_mesh_merge", sub};
  std::string word;
  for(std::size_t i = 1; i < size; ++i) {
    if(data[i] == 0) { words.push_back(word); word.clear(); }
    else word += static_cast<char>(data[i]);
    if(words.size() > 40) break;
  }
  if(!word.empty()) words.push_back(word);
  std::vector<char*> argv;
  for(std::string& w : words) argv.push_back(&w[0]);
  argv.push_back(nullptr);
  try {
    const pmm_cli::Arguments args(static_cast<int>(words.size()), argv.data(), 2);
    if(args.wants_help()) return 0;
    switch(data[0] % 4) {
    case 0: {
      args.get_integer("--center", 0, 0, std::numeric_limits<long>::max());
      const double r = args.get_number("--radius", 1., 0., pmm_cli::max_option_magnitude, true);
      if(!(r > 0. && r <= pmm_cli::max_option_magnitude)) fail("--radius out of range accepted");
      break;
    }
    case 1: {
      const PMM::Chart_alignment a = pmm_cli::parse_alignment(args.get("--alignment", "auto"));
      PMM::Correspondence<pmm_cli::Mesh, pmm_cli::Mesh>::check_alignment(a);
      break;
    }
    case 2: {
      pmm_cli::parse_loop_search(args);
      args.get_integer("--max-iterations", 50, 0, pmm_cli::max_iterations_bound);
      const double a = pmm_cli::get_proximity(args, 0.);
      if(!(a >= 0. && a <= PMM::max_feature_proximity)) fail("--feature-proximity out of range accepted");
      break;
    }
    default: {
      const pmm_cli::Merge_options o = pmm_cli::parse_merge_options(args);
      PMM::Correspondence<pmm_cli::Mesh, pmm_cli::Mesh>::check_alignment(o.alignment);
      if(args.has("-o")) pmm_cli::check_mesh_extension("-o", args.get("-o"), {"off", "obj", "ply"});
    }
    }
  } catch(const pmm_cli::Usage_error&) {
  } catch(const PMM::Invalid_input&) {
  }
  return 0;
}

} // namespace pmm_fuzz

#endif // PMM_TEST_FUZZ_TARGETS_H
