// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of IO/selection_file.h: round trip, the demo's layout (trailing spaces, missing lines),
// malformed files, index conversion, and file order = the OFF file's order on Surface_mesh and
// Polyhedron_3 (checked against an independent OFF parser).

#define BOOST_TEST_MODULE test_selection_file
#include <boost/test/unit_test.hpp>

#include <array>

#include "pmm_test_meshes.h"

#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <boost/mpl/list.hpp>

#include <cstdio>
#include <fstream>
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
