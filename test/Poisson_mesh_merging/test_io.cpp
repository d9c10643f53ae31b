// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of IO/selection_file.h: round trip, the demo's layout (trailing spaces, missing lines),
// malformed files, index conversion, and file order = the OFF file's order on Surface_mesh and
// Polyhedron_3 (checked against an independent OFF parser).
// Tests of IO/mesh_file.h: every mesh of CGAL's data read as CGAL's own reader reads it, the
// formats' variants (OFF keywords and comments, OBJ references, PLY ASCII and both binaries),
// each defect with its code, element and line, and the manifold check against CGAL's
// `is_polygon_soup_a_polygon_mesh()` on random soups.

#define BOOST_TEST_MODULE test_io
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "pmm_test_mesh_description.h"
#include "pmm_test_meshes.h"

#include <CGAL/Poisson_mesh_merging/IO/mesh_file.h>
#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Random.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <boost/mpl/list.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace PMM = CGAL::Poisson_mesh_merging;
namespace PIO = CGAL::Poisson_mesh_merging::IO;
using K = CGAL::Simple_cartesian<double>;
using SM = CGAL::Surface_mesh<K::Point_3>;
using PH = CGAL::Polyhedron_3<K>;
using Mesh_types = boost::mpl::list<SM, PH>;

namespace {

/// removes the files the tests wrote, at exit
struct Temp_files
{
  std::vector<std::string> paths;
  ~Temp_files()
  {
    for(const std::string& p : paths) std::remove(p.c_str());
  }
} temp_files;

std::string temp_file(const std::string& name, const std::string& content)
{
  const std::string path = "pmm_test_selection_" + name + ".selection.txt";
  temp_files.paths.push_back(path);
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

bool same(const PIO::Selection& a, const PIO::Selection& b)
{
  return a.vertices == b.vertices && a.faces == b.faces && a.edges == b.edges;
}

/// expects IO_ERROR and that the message contains all of `parts`
void expect_io_error(const std::string& path, const std::vector<std::string>& parts)
{
  bool thrown = false;
  try {
    PIO::read_selection_file(path);
  } catch(const PMM::Invalid_input& e) {
    thrown = true;
    BOOST_TEST_MESSAGE("expected error: " << e.what());
    BOOST_CHECK(e.code() == PMM::Error_code::IO_ERROR);
    const std::string what = e.what();
    for(const std::string& p : parts) {
      BOOST_CHECK_MESSAGE(what.find(p) != std::string::npos, "'" << p << "' not in: " << what);
    }
  }
  BOOST_CHECK(thrown);
}

/// an independent OFF reader (no comments, no colors): vertices and faces in file order
struct Off
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::vector<std::size_t> > faces;
};

Off parse_off(const std::string& path)
{
  std::ifstream in(path);
  std::string header;
  in >> header;
  BOOST_REQUIRE(header == "OFF");
  std::size_t nv, nf, ne;
  in >> nv >> nf >> ne;
  Off off;
  for(std::size_t i = 0; i < nv; ++i) {
    std::array<double, 3> p;
    in >> p[0] >> p[1] >> p[2];
    off.points.push_back(p);
  }
  for(std::size_t i = 0; i < nf; ++i) {
    std::size_t d;
    in >> d;
    std::vector<std::size_t> f(d);
    for(auto& v : f) in >> v;
    off.faces.push_back(f);
  }
  BOOST_REQUIRE(bool(in));
  return off;
}

/// equal as cyclic sequences
bool same_cycle(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b)
{
  if(a.size() != b.size()) return false;
  for(std::size_t s = 0; s < a.size(); ++s) {
    bool ok = true;
    for(std::size_t i = 0; i < a.size() && ok; ++i) ok = a[i] == b[(i + s) % b.size()];
    if(ok) return true;
  }
  return a.empty();
}

} // namespace

BOOST_AUTO_TEST_CASE(round_trip)
{
  PIO::Selection s;
  s.vertices = {5, 0, 17, 3};
  s.faces = {2, 9, 1000000000000ull, 0};
  s.edges = {{1, 2}, {7, 3}};
  const std::string path = temp_file("round_trip", "");
  PIO::write_selection_file(path, s);
  BOOST_CHECK(same(PIO::read_selection_file(path), s));
  // the layout: three lines
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  BOOST_CHECK_EQUAL(ss.str(), "5 0 17 3\n2 9 1000000000000 0\n1 2 7 3\n");

  PIO::Selection empty;
  PIO::write_selection_file(path, empty);
  BOOST_CHECK(same(PIO::read_selection_file(path), empty));
  std::remove(path.c_str());
}

BOOST_AUTO_TEST_CASE(demo_layout_and_empty_lines)
{
  // as the Polyhedron demo writes them: trailing spaces
  PIO::Selection s = PIO::read_selection_file(temp_file("demo", "3 5 \n1 2 \n0 1 1 2 \n"));
  BOOST_CHECK((s.vertices == std::vector<std::size_t>{3, 5}));
  BOOST_CHECK((s.faces == std::vector<std::size_t>{1, 2}));
  BOOST_CHECK_EQUAL(s.edges.size(), 2u);
  BOOST_CHECK(s.edges[1] == std::make_pair(std::size_t(1), std::size_t(2)));
  // only faces, empty first line, missing third line
  s = PIO::read_selection_file(temp_file("faces_only", "\n4\t7  8\n"));
  BOOST_CHECK(s.vertices.empty());
  BOOST_CHECK((s.faces == std::vector<std::size_t>{4, 7, 8}));
  BOOST_CHECK(s.edges.empty());
  // an empty file, a file without final newline, CRLF line ends, a '+' sign
  BOOST_CHECK(same(PIO::read_selection_file(temp_file("empty", "")), PIO::Selection()));
  s = PIO::read_selection_file(temp_file("no_newline", "1 2"));
  BOOST_CHECK((s.vertices == std::vector<std::size_t>{1, 2}));
  s = PIO::read_selection_file(temp_file("crlf", "1\r\n2 +3\r\n\r\n"));
  BOOST_CHECK((s.vertices == std::vector<std::size_t>{1}));
  BOOST_CHECK((s.faces == std::vector<std::size_t>{2, 3}));
  // lines after the third are ignored, as in the demo
  s = PIO::read_selection_file(temp_file("extra", "\n1\n\nwhatever\n"));
  BOOST_CHECK((s.faces == std::vector<std::size_t>{1}));
  // repeated indices are kept (faces_from_indices reports them)
  s = PIO::read_selection_file(temp_file("repeated", "\n1 1\n"));
  BOOST_CHECK((s.faces == std::vector<std::size_t>{1, 1}));
}

BOOST_AUTO_TEST_CASE(malformed_files)
{
  expect_io_error("/nonexistent/pmm.selection.txt", {"/nonexistent/pmm.selection.txt", "cannot open"});
  std::string p = temp_file("letters", "1 2\n3 x4 5\n");
  expect_io_error(p, {p, "line 2", "token 2", "x4"});
  p = temp_file("negative", "\n3 -1\n");
  expect_io_error(p, {p, "line 2", "negative"});
  p = temp_file("float", "1.5\n");
  expect_io_error(p, {p, "line 1", "1.5"});
  p = temp_file("overflow", "\n99999999999999999999999999\n");
  expect_io_error(p, {p, "too large"});
  p = temp_file("odd_edges", "\n\n1 2 3\n");
  expect_io_error(p, {p, "line 3", "even"});
  p = temp_file("off", "OFF\n3 1 0\n");
  expect_io_error(p, {p, "line 1", "OFF"});

  bool thrown = false;
  try {
    PIO::write_selection_file("/nonexistent/dir/out.selection.txt", PIO::Selection());
  } catch(const PMM::Invalid_input& e) {
    thrown = e.code() == PMM::Error_code::IO_ERROR;
  }
  BOOST_CHECK(thrown);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(index_conversion, Mesh, Mesh_types)
{
  Mesh m = pmm_test::make_flat_grid<Mesh>(4, 4, 1., 1.); // 25 vertices, 32 faces
  std::vector<std::size_t> ids = {31, 0, 7};
  auto fs = PIO::faces_from_indices(m, ids);
  BOOST_CHECK(PIO::face_indices(m, fs) == ids);
  std::vector<typename boost::graph_traits<Mesh>::face_descriptor> all(faces(m).begin(), faces(m).end());
  BOOST_CHECK(fs[0] == all[31] && fs[1] == all[0] && fs[2] == all[7]);
  auto vs = PIO::vertices_from_indices(m, {24, 3});
  BOOST_CHECK((PIO::vertex_indices(m, vs) == std::vector<std::size_t>{24, 3}));
  auto vmap = PIO::vertex_file_order_map(m);
  BOOST_CHECK_EQUAL(get(vmap, vs[0]), 24u);
  auto fmap = PIO::face_file_order_map(m);
  BOOST_CHECK_EQUAL(get(fmap, fs[0]), 31u);

  auto expect = [](PMM::Error_code code, std::size_t index, auto f) {
    bool thrown = false;
    try { f(); } catch(const PMM::Invalid_input& e) {
      thrown = true;
      BOOST_TEST_MESSAGE("expected error: " << e.what());
      BOOST_CHECK(e.code() == code);
      BOOST_CHECK_EQUAL(e.index(), index);
    }
    BOOST_CHECK(thrown);
  };
  expect(PMM::Error_code::INVALID_FACE, 32, [&] { PIO::faces_from_indices(m, {1, 32}); });
  expect(PMM::Error_code::INVALID_FACE, 5, [&] { PIO::faces_from_indices(m, {5, 2, 5}); });
  expect(PMM::Error_code::INVALID_PARAMETER, 25, [&] { PIO::vertices_from_indices(m, {25}); });
  expect(PMM::Error_code::INVALID_PARAMETER, 1, [&] { PIO::vertices_from_indices(m, {1, 1}); });
  // a face of another mesh
  Mesh other = pmm_test::make_flat_grid<Mesh>(2, 2, 1., 1.);
  if(std::is_same<Mesh, PH>::value) {
    std::vector<typename boost::graph_traits<Mesh>::face_descriptor> foreign = {all[0], *faces(other).begin()};
    expect(PMM::Error_code::INVALID_FACE, 1, [&] { PIO::face_indices(m, foreign); });
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(file_order_is_off_order, Mesh, Mesh_types)
{
  for(const std::string name : {"elephant.off", "cube.off"}) {
    const std::string path = pmm_test::cgal_mesh_path(name);
    const Off off = parse_off(path);
    Mesh m;
    BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(path, m));
    BOOST_REQUIRE_EQUAL(num_vertices(m), off.points.size());
    BOOST_REQUIRE_EQUAL(num_faces(m), off.faces.size());
    std::vector<std::size_t> all_v(off.points.size()), all_f(off.faces.size());
    for(std::size_t i = 0; i < all_v.size(); ++i) all_v[i] = i;
    for(std::size_t i = 0; i < all_f.size(); ++i) all_f[i] = i;
    const auto vs = PIO::vertices_from_indices(m, all_v);
    const auto fs = PIO::faces_from_indices(m, all_f);
    std::size_t bad_points = 0, bad_faces = 0;
    for(std::size_t i = 0; i < vs.size(); ++i) {
      const auto& p = get(CGAL::vertex_point, m, vs[i]);
      if(p.x() != off.points[i][0] || p.y() != off.points[i][1] || p.z() != off.points[i][2]) ++bad_points;
    }
    for(std::size_t i = 0; i < fs.size(); ++i) {
      std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> fv;
      for(auto h : halfedges_around_face(halfedge(fs[i], m), m)) fv.push_back(source(h, m));
      if(!same_cycle(PIO::vertex_indices(m, fv), off.faces[i])) ++bad_faces;
    }
    BOOST_TEST_MESSAGE(name << ": " << vs.size() << " vertices, " << fs.size() << " faces checked");
    BOOST_CHECK_EQUAL(bad_points, 0u);
    BOOST_CHECK_EQUAL(bad_faces, 0u);
    // a selection written and read back selects the same faces
    PIO::Selection s;
    s.faces = {3, 1, off.faces.size() - 1};
    const std::string sel = temp_file("order_" + name, "");
    PIO::write_selection_file(sel, s);
    const auto back = PIO::faces_from_indices(m, PIO::read_selection_file(sel).faces);
    BOOST_CHECK(back[0] == fs[3] && back[1] == fs[1] && back[2] == fs.back());
    std::remove(sel.c_str());
  }
}

// ---------------------------------------------------------------------------------------------
// IO/mesh_file.h

namespace {

using Soup_points = std::vector<K::Point_3>;
using Soup_triangles = std::vector<std::array<std::size_t, 3> >;

std::string mesh_file(const std::string& name, const std::string& content)
{
  const std::string path = "pmm_test_mesh_" + name;
  temp_files.paths.push_back(path);
  std::ofstream out(path, std::ios::binary);
  out << content;
  return path;
}

/// reads `path` and expects `code`, `index` (unless no_index is given as any) and the parts
void expect_mesh_error(const std::string& path, PMM::Error_code code, std::size_t index,
                       const std::vector<std::string>& parts)
{
  Soup_points points = {K::Point_3(7, 7, 7)};
  Soup_triangles triangles = {{{0, 0, 0}}};
  bool thrown = false;
  try {
    PIO::read_triangle_soup(path, points, triangles);
  } catch(const PMM::Invalid_input& e) {
    thrown = true;
    BOOST_TEST_MESSAGE("expected error: " << e.what());
    BOOST_CHECK_MESSAGE(e.code() == code, path << ": code " << int(e.code()) << " instead of " << int(code));
    if(index != PMM::Invalid_input::no_index) BOOST_CHECK_EQUAL(e.index(), index);
    const std::string what = e.what();
    for(const std::string& p : parts)
      BOOST_CHECK_MESSAGE(what.find(p) != std::string::npos, "'" << p << "' not in: " << what);
  }
  BOOST_CHECK_MESSAGE(thrown, path << " was accepted");
  // the outputs are untouched on failure
  BOOST_CHECK(points.size() == 1 && points[0] == K::Point_3(7, 7, 7) && triangles.size() == 1);
}

const char* const tetra_faces = "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n";

std::string off_tetra(const std::string& v3 = "0 0 1")
{
  return "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n" + v3 + "\n" + tetra_faces;
}

/// the bytes of `x` in little (or big) endian order
template <typename T>
std::string bytes(T x, bool big = false)
{
  std::string b(sizeof(T), '\0');
  std::memcpy(&b[0], &x, sizeof(T));
  if(big) std::reverse(b.begin(), b.end()); // the test machine is little endian (checked below)
  return b;
}

std::string ply_tetra_binary(bool big, float z3)
{
  std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\ncomment made by hand\nelement vertex 4\nproperty float x\nproperty float y\n"
                  "property double z\nproperty uchar red\nelement face 4\n"
                  "property list uchar int vertex_indices\nproperty short flags\nend_header\n";
  const float xy[4][2] = {{0, 0}, {1, 0}, {0, 1}, {0, 0}};
  const double z[4] = {0, 0, 0, z3};
  for(int i = 0; i < 4; ++i)
    s += bytes(xy[i][0], big) + bytes(xy[i][1], big) + bytes(z[i], big) + bytes(std::uint8_t(200), big);
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  for(int i = 0; i < 4; ++i) {
    s += bytes(std::uint8_t(3), big);
    for(int j = 0; j < 3; ++j) s += bytes(std::int32_t(f[i][j]), big);
    s += bytes(std::int16_t(-5), big);
  }
  return s;
}

void check_tetra(const std::string& path, double z3 = 1.)
{
  Soup_points p;
  Soup_triangles t;
  PIO::read_triangle_soup(path, p, t);
  BOOST_REQUIRE_EQUAL(p.size(), 4u);
  BOOST_REQUIRE_EQUAL(t.size(), 4u);
  BOOST_CHECK(p[1] == K::Point_3(1, 0, 0) && p[3] == K::Point_3(0, 0, z3));
  BOOST_CHECK((t[0] == std::array<std::size_t, 3>{{0, 2, 1}}) && (t[3] == std::array<std::size_t, 3>{{2, 0, 3}}));
}

// builds the soup into a `Mesh` with CGAL's polygon_soup_to_polygon_mesh() and with the reader's
// own build_checked_triangle_mesh(), and compares them element by element
// (`pmm_test::mesh_description()`); true if all are the same and both meshes are valid or not
template <typename Mesh>
bool builds_as_cgal_does(const Soup_points& points, const Soup_triangles& triangles)
{
  Mesh cgal, ours;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, cgal);
  PIO::internal::build_checked_triangle_mesh(points, triangles, ours, get(CGAL::vertex_point, ours));
  // (a mesh with an isolated vertex is not valid for CGAL)
  return pmm_test::mesh_description(cgal) == pmm_test::mesh_description(ours) &&
         CGAL::is_valid_polygon_mesh(ours) == CGAL::is_valid_polygon_mesh(cgal);
}

} // namespace

BOOST_AUTO_TEST_CASE(cgal_meshes_read_as_cgal_reads_them)
{
  // every OFF and PLY of CGAL's data: where CGAL reads a valid triangle mesh, the same points (bit
  // for bit) and triangles; where ours refuses, CGAL's reader fails or the soup is not a valid
  // triangle mesh by CGAL's own check
  std::size_t same = 0, both_refuse = 0, built = 0;
  for(const auto& entry : std::filesystem::directory_iterator(std::string(CGAL_DATA_DIR) + "/meshes")) {
    const std::string path = entry.path().string(), ext = entry.path().extension().string();
    if(ext != ".off" && ext != ".ply") continue;
    std::vector<K::Point_3> cgal_points;
    std::vector<std::vector<std::size_t> > cgal_polygons;
    const bool cgal_ok = CGAL::IO::read_polygon_soup(path, cgal_points, cgal_polygons);
    bool cgal_valid = cgal_ok && !cgal_polygons.empty();
    for(const auto& f : cgal_polygons) cgal_valid = cgal_valid && f.size() == 3;
    cgal_valid = cgal_valid && CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(cgal_polygons);
    Soup_points points;
    Soup_triangles triangles;
    std::string error;
    try {
      PIO::read_triangle_soup(path, points, triangles);
    } catch(const PMM::Invalid_input& e) {
      error = e.what();
    }
    if(!error.empty()) {
      BOOST_CHECK_MESSAGE(!cgal_valid, path << " refused but CGAL reads a valid triangle mesh: " << error);
      BOOST_TEST_MESSAGE(entry.path().filename().string() << ": refused (" << error << ")");
      ++both_refuse;
      continue;
    }
    BOOST_CHECK_MESSAGE(cgal_valid, path << " accepted but CGAL does not read a valid triangle mesh");
    BOOST_REQUIRE_EQUAL(points.size(), cgal_points.size());
    BOOST_REQUIRE_EQUAL(triangles.size(), cgal_polygons.size());
    std::size_t bad = 0;
    for(std::size_t i = 0; i < points.size(); ++i) bad += points[i] != cgal_points[i];
    for(std::size_t f = 0; f < triangles.size(); ++f)
      bad += !same_cycle(std::vector<std::size_t>(triangles[f].begin(), triangles[f].end()), cgal_polygons[f]);
    BOOST_CHECK_MESSAGE(bad == 0, path << ": " << bad << " elements differ from CGAL's reading");
    // built as CGAL builds it, in the file's order and in a shuffled one (faces joining patches
    // that other faces do not link yet: Euler::add_face()'s re-linking)
    if(triangles.size() <= 50000) {
      BOOST_CHECK_MESSAGE(builds_as_cgal_does<SM>(points, triangles) && builds_as_cgal_does<PH>(points, triangles),
                          path << " is not built as CGAL builds it");
      std::mt19937 shuffler(std::uint32_t(triangles.size()));
      std::shuffle(triangles.begin(), triangles.end(), shuffler);
      BOOST_CHECK_MESSAGE(builds_as_cgal_does<SM>(points, triangles) && builds_as_cgal_does<PH>(points, triangles),
                          path << ", its faces shuffled, is not built as CGAL builds it");
      ++built;
    }
    ++same;
  }
  BOOST_TEST_MESSAGE(same << " meshes read as CGAL reads them, " << both_refuse << " refused by both, "
                          << built << " built as CGAL builds them");
  BOOST_CHECK_GE(same, 100u);
  BOOST_CHECK_GE(built, 90u);
}

BOOST_AUTO_TEST_CASE(mesh_formats)
{
  BOOST_REQUIRE_EQUAL(bytes(std::int16_t(1))[0], '\1'); // a little-endian machine
  // OFF: keyword variants, counts on the keyword line, comments, blank lines, CRLF, colours
  check_tetra(mesh_file("plain.off", off_tetra()));
  check_tetra(mesh_file("inline.off", "OFF 4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + std::string(tetra_faces)));
  check_tetra(mesh_file("comments.off", "# made by hand\nCOFF\n\n4 4 0 # counts\n0 0 0 255 0 0\n1 0 0 0 255 0\n"
                        "0 1 0 1 1 1\n0 0 1 0 0 0\n3 0 2 1 255 0 0\n3 0 1 3\n3 1 2 3\n3 2 0 3\n"));
  check_tetra(mesh_file("crlf.off", "OFF\r\n4 4 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\n3 0 2 1\r\n3 0 1 3\r\n"
                        "3 1 2 3\r\n3 2 0 3\r\n"));
  check_tetra(mesh_file("nokeyword.off", "4 4 0\n0 0 0\n1 0 0\n0 1 0\n+0 0 1e0\n" + std::string(tetra_faces)));
  // OBJ: v/vt/vn references, negative (relative) references, statements ignored, upper case
  check_tetra(mesh_file("plain.OBJ", "# obj\no tetra\nv 0 0 0\nv 1 0 0\nv 0 1 0 1.0\nv 0 0 1\nvt 0 0\n"
                        "vn 0 0 1\nusemtl a\nf 1/1/1 3//1 2\nf 1 2 4\nf -3 -2 -1\nf 3/1 1 4\n"));
  // OBJ: a face before the vertices it names
  check_tetra(mesh_file("later.obj", "f 1 3 2\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 4\nf 2 3 4\nf 3 1 4\n"));
  // PLY: ASCII with extra properties and elements, both binaries
  check_tetra(mesh_file("ascii.ply", "ply\nformat ascii 1.0\nobj_info x\nelement vertex 4\nproperty double x\n"
                        "property double y\nproperty double z\nproperty list uchar float extra\n"
                        "element face 4\nproperty list uchar uint vertex_index\nelement edge 1\n"
                        "property int vertex1\nproperty int vertex2\nend_header\n0 0 0 0\n1 0 0 2 1.5 2.5\n"
                        "0 1 0 0\n0 0 1 1 7\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n0 1\n"));
  check_tetra(mesh_file("little.ply", ply_tetra_binary(false, 1.f)));
  check_tetra(mesh_file("big.ply", ply_tetra_binary(true, 1.f)));
  // through read_triangle_mesh, into both mesh types, in file order
  SM sm;
  PIO::read_triangle_mesh(mesh_file("m.off", off_tetra()), sm);
  BOOST_CHECK(num_vertices(sm) == 4 && num_faces(sm) == 4 && sm.point(SM::Vertex_index(3)) == K::Point_3(0, 0, 1));
  PH ph;
  PIO::read_triangle_mesh(mesh_file("m.ply", ply_tetra_binary(true, 1.f)), ph);
  BOOST_CHECK(num_vertices(ph) == 4 && num_faces(ph) == 4 && std::next(ph.points_begin(), 3)->z() == 1.);
  // a mesh is untouched when the file is refused
  BOOST_CHECK_THROW(PIO::read_triangle_mesh(mesh_file("bad.off", off_tetra("0 0 nan")), sm), PMM::Invalid_input);
  BOOST_CHECK(num_vertices(sm) == 4 && sm.point(SM::Vertex_index(3)) == K::Point_3(0, 0, 1));
  // isolated vertices are kept, at their file position
  Soup_points p;
  Soup_triangles t;
  PIO::read_triangle_soup(mesh_file("isolated.off", "OFF\n5 1 0\n0 0 0\n9 9 9\n1 0 0\n0 1 0\n8 8 8\n3 0 2 3\n"), p, t);
  BOOST_CHECK(p.size() == 5 && p[4] == K::Point_3(8, 8, 8) && t.size() == 1);
}

BOOST_AUTO_TEST_CASE(mesh_defects)
{
  using E = PMM::Error_code;
  const std::size_t any = PMM::Invalid_input::no_index;
  expect_mesh_error("none.off", E::IO_ERROR, any, {"'none.off' does not exist"});
  std::filesystem::create_directories("pmm_test_dir.off");
  expect_mesh_error("pmm_test_dir.off", E::IO_ERROR, any, {"is a directory"});
  std::filesystem::remove("pmm_test_dir.off");
  expect_mesh_error(mesh_file("empty.off", ""), E::IO_ERROR, any, {"is empty"});
  expect_mesh_error(mesh_file("t.stl", off_tetra()), E::IO_ERROR, any, {"unknown format '.stl'"});
  expect_mesh_error(mesh_file("noext", off_tetra()), E::IO_ERROR, any, {"(no extension)"});
  // coordinates: the vertex, its line, what is wrong
  expect_mesh_error(mesh_file("nan.off", off_tetra("0 nan 1")), E::INVALID_MESH, 3, {"line 6: vertex 3: its y coordinate is not a number"});
  expect_mesh_error(mesh_file("inf.off", off_tetra("0 0 -inf")), E::INVALID_MESH, 3, {"its z coordinate is infinite"});
  expect_mesh_error(mesh_file("ovf.off", off_tetra("1e400 0 1")), E::INVALID_MESH, 3, {"x coordinate is infinite"});
  expect_mesh_error(mesh_file("big.off", off_tetra("1e51 0 1")), E::INVALID_MESH, 3, {"beyond the accepted magnitude 1e+50"});
  BOOST_CHECK_NO_THROW(check_tetra(mesh_file("tiny.off", off_tetra("0 0 1e-400")), 0.)); // underflow is 0
  expect_mesh_error(mesh_file("word.off", off_tetra("0 0 x1")), E::IO_ERROR, 3, {"vertex 3: 'x1' is not a number"});
  expect_mesh_error(mesh_file("two.off", off_tetra("0 1       ")), E::IO_ERROR, 3, {"vertex 3 has 2 coordinates"});
  expect_mesh_error(mesh_file("equal.off", "OFF\n4 4 0\n1 1 1\n1 1 1\n1 1 1\n1 1 1\n" + std::string(tetra_faces)),
                    E::DEGENERATE_INPUT, any, {"all the vertices coincide"});
  expect_mesh_error(mesh_file("far.off", "OFF\n4 4 0\n1e9 0 0\n1e9 1e-2 0\n1e9 0 1e-2\n1e9 0 1e-2\n" +
                    std::string(tetra_faces)), E::DEGENERATE_INPUT, any, {"too few significant digits"});
  expect_mesh_error(mesh_file("small.off", "OFF\n4 4 0\n0 0 0\n1e-60 0 0\n0 1e-60 0\n0 0 1e-60\n" + std::string(tetra_faces)),
                    E::DEGENERATE_INPUT, any, {"below the accepted 1e-50"});
  // headers and counts
  expect_mesh_error(mesh_file("billion.off", "OFF\n1000000000 1 0\n0 0 0\n"), E::IO_ERROR, any,
                    {"line 2: the header promises 1000000000 vertices and 1 faces", "cannot hold them"});
  expect_mesh_error(mesh_file("huge.off", "OFF 18446744073709551615 1 0\n"), E::IO_ERROR, any, {"vertex count"});
  expect_mesh_error(mesh_file("negcount.off", "OFF\n-4 4 0\n"), E::IO_ERROR, any, {"not a non-negative integer"});
  expect_mesh_error(mesh_file("nocount.off", "OFF\n"), E::IO_ERROR, any, {"has no vertex and face counts"});
  expect_mesh_error(mesh_file("binary.off", "OFF BINARY\n"), E::IO_ERROR, any, {"binary OFF is not supported"});
  expect_mesh_error(mesh_file("4off.off", "4OFF\n"), E::IO_ERROR, any, {"not supported"});
  expect_mesh_error(mesh_file("xoff.off", "XOFF\n"), E::IO_ERROR, any, {"unknown OFF header keyword 'XOFF'"});
  expect_mesh_error(mesh_file("trunc.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3 # two faces missing\n"),
                    E::IO_ERROR, any, {"ends after 2 of the 4 faces"});
  // faces
  expect_mesh_error(mesh_file("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"), E::NOT_A_TRIANGLE_MESH,
                    0, {"line 7: face 0 has 4 vertices", "triangulate"});
  expect_mesh_error(mesh_file("edge.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1       \n"), E::INVALID_MESH, 0,
                    {"face 0 has 2 vertices; a face needs 3"});
  expect_mesh_error(mesh_file("few.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1   \n"), E::IO_ERROR, 0, {"lists 2 of its 3"});
  expect_mesh_error(mesh_file("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"), E::INVALID_MESH, 0,
                    {"vertex index 3 is out of range: the file has 3 vertices (0 to 2)"});
  expect_mesh_error(mesh_file("neg.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), E::INVALID_MESH, 0, {"vertex index -1 is negative"});
  expect_mesh_error(mesh_file("rep.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 2 2\n"), E::INVALID_MESH, 0, {"uses vertex 2 twice"});
  expect_mesh_error(mesh_file("cloud.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), E::INVALID_MESH, any, {"no faces"});
  // manifold and orientation
  expect_mesh_error(mesh_file("fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n"),
                    E::INVALID_MESH, 2, {"faces 0 and 2 both run through edge 0 -> 1", "not manifold"});
  expect_mesh_error(mesh_file("flip.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n"),
                    E::INVALID_MESH, 1, {"line 8", "orientations disagree"});
  expect_mesh_error(mesh_file("bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n"),
                    E::INVALID_MESH, 0, {"line 3: vertex 0 is not manifold", "faces 0 and 1"});
  // OBJ
  expect_mesh_error(mesh_file("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), E::IO_ERROR, 0, {"line 4", "OBJ indices start at 1"});
  expect_mesh_error(mesh_file("rel.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"), E::INVALID_MESH, 0, {"goes before the first vertex"});
  expect_mesh_error(mesh_file("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), E::INVALID_MESH, 0, {"reference 4 is out of range"});
  expect_mesh_error(mesh_file("quad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n"), E::NOT_A_TRIANGLE_MESH, 0, {"has 4 vertices"});
  expect_mesh_error(mesh_file("nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n"), E::INVALID_MESH, 1, {"line 2: vertex 1: its y"});
  // PLY
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  expect_mesh_error(mesh_file("nan.ply", head + "0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n"), E::INVALID_MESH, 2, {"line 12: vertex 2: its y"});
  expect_mesh_error(mesh_file("short.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n"), E::IO_ERROR, any, {"the file ends before value 2 of list 'vertex_indices' of face 0"});
  expect_mesh_error(mesh_file("quad.ply", head + "0 0 0\n1 0 0\n0 1 0\n4 0 1 2 0\n"), E::NOT_A_TRIANGLE_MESH, 0, {"face 0 has 4 vertices"});
  expect_mesh_error(mesh_file("range.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"), E::INVALID_MESH, 0, {"line 13: face 0: vertex index 5 is out of range"});
  expect_mesh_error(mesh_file("neg.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"), E::INVALID_MESH, 0, {"vertex index -1 is negative"});
  expect_mesh_error(mesh_file("word.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 a 2\n"), E::IO_ERROR, any, {"'a' is not an integer"});
  expect_mesh_error(mesh_file("count.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nproperty float y\n"
                              "property float z\nend_header\n0 0 0\n"), E::IO_ERROR, any, {"line 3: the header promises 99999999999 'vertex' elements"});
  // found by fuzzing: an element without properties took no bytes, so any count passed and the
  // reader looped over 6e17 empty elements
  expect_mesh_error(mesh_file("noprop.ply", "ply\nformat ascii 1.0\nelement vertex 666111111111111111\nend_header\n0\n"),
                    E::IO_ERROR, any, {"line 3: the element 'vertex' has 666111111111111111 instances but no property"});
  expect_mesh_error(mesh_file("nox.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float y\nend_header\n0\n"), E::IO_ERROR, any, {"x, y and z"});
  expect_mesh_error(mesh_file("noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"), E::IO_ERROR, any, {"no 'end_header'"});
  expect_mesh_error(mesh_file("noformat.ply", "ply\nelement vertex 0\nend_header\n"), E::IO_ERROR, any, {"no 'format' line"});
  expect_mesh_error(mesh_file("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n"), E::IO_ERROR, any, {"unknown PLY type 'quad'"});
  expect_mesh_error(mesh_file("notply.ply", "PLY\n"), E::IO_ERROR, any, {"does not start with the line 'ply'"});
  std::string b = ply_tetra_binary(false, 1.f);
  expect_mesh_error(mesh_file("cut.ply", b.substr(0, b.size() - 7)), E::IO_ERROR, any, {"face 3 is 3, more values than", "truncated"});
  expect_mesh_error(mesh_file("binnan.ply", ply_tetra_binary(true, std::numeric_limits<float>::quiet_NaN())),
                    E::INVALID_MESH, 3, {"vertex 3: its z coordinate is not a number"});
  // a binary list count beyond the file
  std::string big_list = b.substr(0, b.find("end_header\n") + 11) + b.substr(b.find("end_header\n") + 11, 4 * 17);
  big_list += bytes(std::uint8_t(3)) + bytes(std::int32_t(0)) + bytes(std::int32_t(1));
  expect_mesh_error(mesh_file("biglist.ply", big_list), E::IO_ERROR, any, {"need more bytes than the file has"});
}

// whether read_triangle_soup() accepts the OFF text `off` (written to `name`); checks that it
// refuses with INVALID_MESH, and that it accepts exactly when CGAL's
// is_polygon_soup_a_polygon_mesh() accepts `polygons`, the same triangles
bool accepts_as_cgal_does(const std::string& name, const std::string& off,
                          const std::vector<std::vector<std::size_t> >& polygons)
{
  const bool cgal = CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons);
  Soup_points p;
  Soup_triangles t;
  bool ours = true;
  try {
    PIO::read_triangle_soup(mesh_file(name, off), p, t);
  } catch(const PMM::Invalid_input& e) {
    ours = false;
    BOOST_CHECK(e.code() == PMM::Error_code::INVALID_MESH);
  }
  BOOST_CHECK_MESSAGE(ours == cgal, "disagreement on\n" << off);
  if(ours)
    BOOST_CHECK_MESSAGE(builds_as_cgal_does<SM>(p, t) && builds_as_cgal_does<PH>(p, t),
                        "not built as CGAL builds\n" << off);
  return ours;
}

BOOST_AUTO_TEST_CASE(manifold_check_against_cgal)
{
  // random small soups: our check accepts exactly the soups that CGAL's
  // is_polygon_soup_a_polygon_mesh() accepts (both refuse a triangle with a repeated vertex)
  CGAL::Random rng(12345);
  std::size_t accepted = 0, refused = 0;
  for(int trial = 0; trial < 4000; ++trial) {
    const int nv = 4 + rng.get_int(0, 4), nf = 1 + rng.get_int(0, 8);
    std::ostringstream off;
    off << "OFF\n" << nv << ' ' << nf << " 0\n";
    for(int i = 0; i < nv; ++i) off << i << ' ' << (i * i) % 7 << ' ' << (i * 3) % 5 << '\n';
    std::vector<std::vector<std::size_t> > polygons;
    for(int f = 0; f < nf; ++f) {
      std::vector<std::size_t> t(3);
      for(auto& x : t) x = static_cast<std::size_t>(rng.get_int(0, nv));
      polygons.push_back(t);
      off << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    }
    const bool ours = accepts_as_cgal_does("random.off", off.str(), polygons);
    (ours ? accepted : refused)++;
  }
  BOOST_TEST_MESSAGE(accepted << " random soups accepted, " << refused << " refused, as CGAL does");
  BOOST_CHECK_GE(accepted, 300u);
  BOOST_CHECK_GE(refused, 300u);
}

BOOST_AUTO_TEST_CASE(manifold_check_of_high_valence_fans)
{
  // fans of 17 to 40 triangles around vertex 0 (beyond 16 corners the check binary-searches a
  // vertex's corners and finds a fan's start at its neighbours), open or closed, one or two of
  // them, as they are or with one face flipped, removed or written twice, the faces shuffled: the
  // same verdict as CGAL's is_polygon_soup_a_polygon_mesh()
  std::mt19937 rng(4321);
  auto below = [&](std::size_t n) { return std::size_t(rng() % n); };
  std::size_t accepted = 0, refused = 0;
  for(int trial = 0; trial < 400; ++trial) {
    const std::size_t k = 17 + below(24), fans = 1 + below(2);
    const bool closed = below(2) == 0;
    std::vector<std::vector<std::size_t> > polygons;
    for(std::size_t fan = 0; fan < fans; ++fan)
      for(std::size_t i = 0; i + (closed ? 0 : 1) < k; ++i)
        polygons.push_back({0, 1 + fan * k + i, 1 + fan * k + (i + 1) % k});
    const std::size_t change = below(4);
    if(change == 1) {
      std::vector<std::size_t>& flipped = polygons[below(polygons.size())];
      std::swap(flipped[1], flipped[2]);
    }
    if(change == 2) polygons.erase(polygons.begin() + std::ptrdiff_t(below(polygons.size())));
    if(change == 3) polygons.push_back(polygons[below(polygons.size())]);
    std::shuffle(polygons.begin(), polygons.end(), rng);
    const std::size_t nv = 1 + fans * k;
    std::ostringstream off;
    off << "OFF\n" << nv << ' ' << polygons.size() << " 0\n0 0 0\n";
    for(std::size_t v = 1; v < nv; ++v)
      off << std::cos(double(v)) << ' ' << std::sin(double(v)) << ' ' << double((v - 1) / k) << '\n';
    for(const auto& t : polygons) off << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
    const bool ours = accepts_as_cgal_does("fan.off", off.str(), polygons);
    (ours ? accepted : refused)++;
  }
  BOOST_TEST_MESSAGE(accepted << " fans accepted, " << refused << " refused, as CGAL does");
  BOOST_CHECK_GE(accepted, 50u);
  BOOST_CHECK_GE(refused, 50u);
}
