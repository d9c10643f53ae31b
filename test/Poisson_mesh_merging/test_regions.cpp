// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of regions.h: band extraction and validation (each error code on a crafted input, inputs
// untouched), a feature with a handle, correspondence check, geodesic disk selection (flat grid
// against the Euclidean disk, sphere caps, hole filling, a torus handle, real meshes).

#define BOOST_TEST_MODULE test_regions
#include <boost/test/unit_test.hpp>

#include <array>
#include <cstdint>

#include "pmm_test_meshes.h"

#include <CGAL/Poisson_mesh_merging/regions.h>
#include <CGAL/Poisson_mesh_merging/IO/selection_file.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <boost/mpl/list.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace PMM = CGAL::Poisson_mesh_merging;
using K = CGAL::Simple_cartesian<double>;
using SM = CGAL::Surface_mesh<K::Point_3>;
using PH = CGAL::Polyhedron_3<K>;
using SM_epick = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
using Mesh_types = boost::mpl::list<SM, PH>;

namespace {

using pmm_test::face_t;
using pmm_test::vertex_t;

/// all faces whose centroid satisfies pred
template <typename Mesh, typename Pred>
std::vector<face_t<Mesh> > faces_where(const Mesh& m, Pred pred)
{
  std::vector<face_t<Mesh> > out;
  for(auto f : faces(m)) {
    double x = 0, y = 0, z = 0;
    for(auto h : halfedges_around_face(halfedge(f, m), m)) {
      const auto& p = get(CGAL::vertex_point, m, target(h, m));
      x += p.x() / 3; y += p.y() / 3; z += p.z() / 3;
    }
    if(pred(x, y, z)) out.push_back(f);
  }
  return out;
}

/// faces of the grid cells [i0,i1)x[j0,j1) of a unit-cell grid
template <typename Mesh>
std::vector<face_t<Mesh> > cells(const Mesh& m, int i0, int i1, int j0, int j1)
{
  return faces_where(m, [=](double x, double y, double) {
    return x > i0 && x < i1 && y > j0 && y < j1;
  });
}

template <typename F>
std::vector<F> unite(std::vector<F> a, const std::vector<F>& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

template <typename Mesh>
std::vector<std::array<double, 3> > snapshot(const Mesh& m)
{
  std::vector<std::array<double, 3> > out;
  for(auto v : vertices(m)) {
    const auto& p = get(CGAL::vertex_point, m, v);
    out.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  out.push_back({double(num_vertices(m)), double(num_faces(m)), double(num_halfedges(m))});
  return out;
}

/// calls f, expects Invalid_input with `code`; returns the exception's index; checks that the
/// mesh and the ranges are unchanged
template <typename Mesh, typename F>
std::size_t expect_error(const Mesh& m, PMM::Error_code code, F f)
{
  const auto before = snapshot(m);
  std::size_t index = PMM::Invalid_input::no_index;
  bool thrown = false;
  try {
    f();
  } catch(const PMM::Invalid_input& e) {
    thrown = true;
    BOOST_TEST_MESSAGE("expected error: " << e.what());
    BOOST_CHECK(e.code() == code);
    if(e.code() != code) BOOST_TEST_MESSAGE("wrong code, message: " << e.what());
    index = e.index();
  }
  BOOST_CHECK(thrown);
  BOOST_CHECK(before == snapshot(m));
  return index;
}

/// directed border edges (vertex index pairs) of a face set, by brute force: a directed edge of
/// a face whose reverse is not a directed edge of another face of the set
template <typename Mesh, typename IndexMap>
std::set<std::pair<std::size_t, std::size_t> > brute_border(const Mesh& m, const std::vector<face_t<Mesh> >& fs,
                                                            const IndexMap& vid)
{
  std::set<std::pair<std::size_t, std::size_t> > directed, border;
  for(auto f : fs)
    for(auto h : halfedges_around_face(halfedge(f, m), m))
      directed.insert({get(vid, source(h, m)), get(vid, target(h, m))});
  for(const auto& e : directed)
    if(!directed.count({e.second, e.first})) border.insert(e);
  return border;
}

template <typename Mesh, typename IndexMap>
long brute_euler(const Mesh& m, const std::vector<face_t<Mesh> >& fs, const IndexMap& vid)
{
  std::set<std::size_t> vs;
  std::set<std::pair<std::size_t, std::size_t> > es;
  for(auto f : fs)
    for(auto h : halfedges_around_face(halfedge(f, m), m)) {
      std::size_t a = get(vid, source(h, m)), b = get(vid, target(h, m));
      vs.insert(a);
      es.insert({(std::min)(a, b), (std::max)(a, b)});
    }
  return long(vs.size()) - long(es.size()) + long(fs.size());
}

template <typename Mesh, typename Halfedges>
void check_cycle(const Mesh& m, const Halfedges& c)
{
  BOOST_REQUIRE(!c.empty());
  for(std::size_t i = 0; i < c.size(); ++i)
    BOOST_CHECK(target(c[i], m) == source(c[(i + 1) % c.size()], m));
}

/// checks a valid band against brute-force computations
template <typename Mesh>
void check_band(const Mesh& m, const std::vector<face_t<Mesh> >& roi,
                const std::vector<face_t<Mesh> >& feature, const PMM::Band<Mesh>& band)
{
  auto vid = PMM::IO::vertex_file_order_map(m);
  auto fid = PMM::IO::face_file_order_map(m);
  // faces = roi \ feature
  std::set<std::size_t> expected_faces, got_faces, feature_ids;
  for(auto f : feature) feature_ids.insert(get(fid, f));
  for(auto f : roi)
    if(!feature_ids.count(get(fid, f))) expected_faces.insert(get(fid, f));
  for(auto f : band.faces) got_faces.insert(get(fid, f));
  BOOST_CHECK(expected_faces == got_faces);
  BOOST_CHECK_EQUAL(band.faces.size(), got_faces.size());
  BOOST_CHECK_EQUAL(brute_euler(m, band.faces, vid), 0);
  // outer border = border of roi exactly, inner border = reversed border of the feature
  std::set<std::pair<std::size_t, std::size_t> > outer, inner, feature_border_reversed;
  for(auto h : band.outer_border) outer.insert({get(vid, source(h, m)), get(vid, target(h, m))});
  for(auto h : band.inner_border) inner.insert({get(vid, source(h, m)), get(vid, target(h, m))});
  for(const auto& e : brute_border(m, feature, vid)) feature_border_reversed.insert({e.second, e.first});
  BOOST_CHECK(outer == brute_border(m, roi, vid));
  BOOST_CHECK(inner == feature_border_reversed);
  BOOST_CHECK_EQUAL(outer.size(), band.outer_border.size());
  BOOST_CHECK_EQUAL(inner.size(), band.inner_border.size());
  // the band's border = outer + inner, exactly two cycles
  std::set<std::pair<std::size_t, std::size_t> > all = outer;
  all.insert(inner.begin(), inner.end());
  BOOST_CHECK(all == brute_border(m, band.faces, vid));
  check_cycle(m, band.outer_border);
  check_cycle(m, band.inner_border);
  // halfedges have band faces on their left
  std::set<std::size_t> band_ids = got_faces;
  for(auto h : band.outer_border) BOOST_CHECK(band_ids.count(get(fid, face(h, m))));
  for(auto h : band.inner_border) BOOST_CHECK(band_ids.count(get(fid, face(h, m))));
  // vertices: all band vertices, once
  std::set<std::size_t> expected_vertices, got_vertices;
  for(auto f : band.faces)
    for(auto h : halfedges_around_face(halfedge(f, m), m)) expected_vertices.insert(get(vid, target(h, m)));
  for(auto v : band.vertices) got_vertices.insert(get(vid, v));
  BOOST_CHECK(expected_vertices == got_vertices);
  BOOST_CHECK_EQUAL(band.vertices.size(), got_vertices.size());
}

template <typename Mesh>
double vertex_distance(const Mesh& m, vertex_t<Mesh> v, double x, double y, double z)
{
  const auto& p = get(CGAL::vertex_point, m, v);
  return std::sqrt(CGAL::square(p.x() - x) + CGAL::square(p.y() - y) + CGAL::square(p.z() - z));
}

template <typename Mesh>
vertex_t<Mesh> vertex_at(const Mesh& m, std::size_t index)
{
  return PMM::IO::vertices_from_indices(m, {index}).front();
}

} // namespace

// --------------------------------------------------------------------------------------------
// valid bands

// Descriptor_set's flags by Surface_mesh index against std::set, the null index included, and
// the hash set of the other graphs (Polyhedron_3 faces) likewise
BOOST_AUTO_TEST_CASE(descriptor_set_against_std_set)
{
  PMM::internal::Descriptor_set<CGAL::SM_Face_index> flags;
  PMM::internal::Descriptor_set<CGAL::SM_Edge_index> edge_flags;
  std::set<CGAL::SM_Face_index> reference;
  std::set<CGAL::SM_Edge_index> edge_reference;
  std::mt19937 rng(7);
  for(int i = 0; i < 2000; ++i) {
    const std::uint32_t r = rng() % 3000;
    const CGAL::SM_Face_index f = r < 50 ? CGAL::SM_Face_index() : CGAL::SM_Face_index(r);
    BOOST_CHECK_EQUAL(flags.contains(f), reference.count(f) != 0);
    BOOST_CHECK_EQUAL(flags.insert(f), reference.insert(f).second);
    const CGAL::SM_Edge_index e = r < 50 ? CGAL::SM_Edge_index() : CGAL::SM_Edge_index(r / 2);
    BOOST_CHECK_EQUAL(edge_flags.insert(e), edge_reference.insert(e).second);
  }
  BOOST_CHECK_EQUAL(flags.size(), reference.size());
  BOOST_CHECK_EQUAL(edge_flags.size(), edge_reference.size());
  BOOST_CHECK(flags.contains(CGAL::SM_Face_index()));
  BOOST_CHECK(!flags.contains(CGAL::SM_Face_index(1u << 30))); // beyond the flags: not a member

  using Polyhedron = CGAL::Polyhedron_3<CGAL::Exact_predicates_inexact_constructions_kernel>;
  Polyhedron p = pmm_test::make_flat_grid<Polyhedron>(3, 3, 1., 1.);
  PMM::internal::Descriptor_set<boost::graph_traits<Polyhedron>::face_descriptor> hashed;
  for(auto f : faces(p)) BOOST_CHECK(hashed.insert(f));
  for(auto f : faces(p)) BOOST_CHECK(!hashed.insert(f) && hashed.contains(f));
  BOOST_CHECK_EQUAL(hashed.size(), num_faces(p));
}

BOOST_AUTO_TEST_CASE_TEMPLATE(band_of_two_squares, Mesh, Mesh_types)
{
  Mesh m = pmm_test::make_flat_grid<Mesh>(20, 20, 20., 20.);
  auto roi = cells(m, 4, 16, 4, 16), feature = cells(m, 8, 12, 8, 12);
  PMM::Band<Mesh> band = PMM::extract_band(m, roi, feature);
  check_band(m, roi, feature, band);
  BOOST_CHECK_EQUAL(band.outer_border.size(), 48u);
  BOOST_CHECK_EQUAL(band.inner_border.size(), 16u);
  BOOST_CHECK_EQUAL(band.faces.size(), 2u * (144 - 16));
  BOOST_CHECK_EQUAL(band.vertices.size(), 169u - 9u);
  BOOST_CHECK(PMM::is_topological_disk(m, roi));
  BOOST_CHECK(PMM::is_topological_disk(m, feature));
  BOOST_CHECK(!PMM::is_topological_disk(m, band.faces));
  // the start of each cycle: the smallest source index
  auto vid = PMM::IO::vertex_file_order_map(m);
  for(auto h : band.outer_border) BOOST_CHECK(get(vid, source(band.outer_border.front(), m)) <= get(vid, source(h, m)));
  BOOST_CHECK_EQUAL(get(vid, source(band.outer_border.front(), m)), 4u * 21 + 4);
  BOOST_CHECK_EQUAL(get(vid, source(band.inner_border.front(), m)), 8u * 21 + 8);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(band_touching_the_mesh_border, Mesh, Mesh_types)
{
  // Omega0 reaches the mesh border: its border cycle contains mesh border edges
  Mesh m = pmm_test::make_flat_grid<Mesh>(12, 12, 12., 12.);
  auto roi = cells(m, 0, 10, 0, 10), feature = cells(m, 3, 6, 3, 6);
  PMM::Band<Mesh> band = PMM::extract_band(m, roi, feature);
  check_band(m, roi, feature, band);
  BOOST_CHECK_EQUAL(band.outer_border.size(), 40u);
  std::size_t on_mesh_border = 0;
  for(auto h : band.outer_border) on_mesh_border += is_border(opposite(h, m), m) ? 1 : 0;
  BOOST_CHECK_EQUAL(on_mesh_border, 20u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(band_from_concentric_geodesic_disks, Mesh, Mesh_types)
{
  Mesh m = pmm_test::make_grid<Mesh>(40, 40, 2., 2., [](double x, double y) {
    return 0.3 * std::sin(2 * x) * std::cos(3 * y);
  }, 0.3, 7);
  const vertex_t<Mesh> c = vertex_at(m, 20 * 41 + 20);
  std::vector<face_t<Mesh> > roi, feature;
  PMM::select_geodesic_disk(m, c, 0.7, std::back_inserter(roi));
  PMM::select_geodesic_disk(m, c, 0.3, std::back_inserter(feature));
  BOOST_TEST_MESSAGE("roi " << roi.size() << " faces, feature " << feature.size());
  BOOST_CHECK(PMM::is_topological_disk(m, roi));
  BOOST_CHECK(PMM::is_topological_disk(m, feature));
  PMM::Band<Mesh> band = PMM::extract_band(m, roi, feature);
  check_band(m, roi, feature, band);
}

BOOST_AUTO_TEST_CASE(band_on_real_meshes)
{
  for(const std::string name : {"elephant.off", "bunny00.off"}) {
    SM m = pmm_test::read_cgal_mesh<SM>(name);
    const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(m);
    const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                  CGAL::square(bb.zmax() - bb.zmin()));
    // elephant.off has genus 3: a geodesic ball may wrap a handle (then REGION_NOT_A_DISK is the
    // right answer); take the first of a few centres whose ball is a disk
    std::vector<face_t<SM> > roi, feature;
    std::size_t center_index = 0, refused = 0;
    for(; center_index < num_vertices(m); center_index += 97) {
      roi.clear();
      try {
        PMM::select_geodesic_disk(m, vertex_at(m, center_index), 0.12 * diag, std::back_inserter(roi));
        break;
      } catch(const PMM::Invalid_input& e) {
        BOOST_CHECK(e.code() == PMM::Error_code::REGION_NOT_A_DISK);
        ++refused;
      }
    }
    BOOST_REQUIRE(center_index < num_vertices(m));
    BOOST_TEST_MESSAGE(name << ": centre vertex " << center_index << " (" << refused << " centres refused)");
    const vertex_t<SM> c = vertex_at(m, center_index);
    PMM::select_geodesic_disk(m, c, 0.05 * diag, std::back_inserter(feature));
    BOOST_TEST_MESSAGE(name << ": roi " << roi.size() << " faces, feature " << feature.size());
    BOOST_CHECK(feature.size() > 10);
    BOOST_CHECK(roi.size() > feature.size() + 20);
    PMM::Band<SM> band = PMM::extract_band(m, roi, feature);
    check_band(m, roi, feature, band);
    PH p = pmm_test::read_cgal_mesh<PH>(name);
    // same selection by indices on Polyhedron_3
    auto roi_p = PMM::IO::faces_from_indices(p, PMM::IO::face_indices(m, roi));
    auto feature_p = PMM::IO::faces_from_indices(p, PMM::IO::face_indices(m, feature));
    PMM::Band<PH> band_p = PMM::extract_band(p, roi_p, feature_p);
    check_band(p, roi_p, feature_p, band_p);
    BOOST_CHECK_EQUAL(band_p.outer_border.size(), band.outer_border.size());
    BOOST_CHECK(PMM::IO::vertex_indices(p, band_p.vertices) == PMM::IO::vertex_indices(m, band.vertices));
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(feature_with_a_handle, Mesh, Mesh_types)
{
  Mesh m = pmm_test::make_plane_with_handle<Mesh>(6);
  BOOST_REQUIRE(CGAL::is_valid_polygon_mesh(m));
  auto is_tube = [](double, double, double z) { return z > 1e-9; };
  auto tube = faces_where(m, is_tube);
  auto plane_cells = [&m](int i0, int i1, int j0, int j1) {
    return faces_where(m, [=](double x, double y, double z) {
      return z < 1e-9 && x > i0 && x < i1 && y > j0 && y < j1;
    });
  };
  BOOST_CHECK_EQUAL(tube.size(), 2u * 8 * 6);
  auto roi = unite(plane_cells(1, 11, 1, 11), tube);
  auto feature = unite(plane_cells(2, 10, 4, 8), tube);
  auto vid = PMM::IO::vertex_file_order_map(m);
  BOOST_CHECK_EQUAL(brute_euler(m, feature, vid), -1); // genus 1, one border
  BOOST_CHECK(!PMM::is_topological_disk(m, feature));
  BOOST_CHECK(!PMM::is_topological_disk(m, roi));
  PMM::Band<Mesh> band = PMM::extract_band(m, roi, feature);
  check_band(m, roi, feature, band);
  BOOST_CHECK_EQUAL(band.outer_border.size(), 40u);
  BOOST_CHECK_EQUAL(band.inner_border.size(), 24u);

  // the handle in the band instead: Omega0 is not a disk
  auto small_feature = cells(m, 2, 3, 2, 3);
  std::size_t idx = expect_error(m, PMM::Error_code::REGION_NOT_A_DISK,
                                 [&] { PMM::extract_band(m, roi, small_feature); });
  BOOST_CHECK(idx != PMM::Invalid_input::no_index);
}

// --------------------------------------------------------------------------------------------
// errors

BOOST_AUTO_TEST_CASE_TEMPLATE(band_errors, Mesh, Mesh_types)
{
  using PMM::Error_code;
  Mesh m = pmm_test::make_flat_grid<Mesh>(20, 20, 20., 20.);
  auto vid = PMM::IO::vertex_file_order_map(m);
  auto fid = PMM::IO::face_file_order_map(m);
  auto vertex_ij = [&](std::size_t index) { return std::make_pair(int(index % 21), int(index / 21)); };
  const auto roi = cells(m, 4, 16, 4, 16);
  const auto feature = cells(m, 8, 12, 8, 12);
  const auto roi_copy = roi, feature_copy = feature;
  std::size_t idx;

  // empty regions
  expect_error(m, Error_code::EMPTY_REGION, [&] { PMM::extract_band(m, roi, std::vector<face_t<Mesh> >()); });
  expect_error(m, Error_code::EMPTY_REGION, [&] { PMM::extract_band(m, std::vector<face_t<Mesh> >(), feature); });

  // repeated face, null face
  {
    auto repeated = feature;
    repeated.push_back(feature[3]);
    idx = expect_error(m, Error_code::INVALID_FACE, [&] { PMM::extract_band(m, roi, repeated); });
    BOOST_CHECK_EQUAL(idx, get(fid, feature[3]));
    auto with_null = roi;
    with_null.insert(with_null.begin() + 5, boost::graph_traits<Mesh>::null_face());
    idx = expect_error(m, Error_code::INVALID_FACE, [&] { PMM::extract_band(m, with_null, feature); });
    BOOST_CHECK_EQUAL(idx, 5u);
  }

  // a removed face (Surface_mesh: by its removal flag, Polyhedron_3: not in faces(m)), given
  // where it was, at position 7 of Omega0
  {
    Mesh c = pmm_test::make_flat_grid<Mesh>(20, 20, 20., 20.);
    const auto croi = cells(c, 4, 16, 4, 16), cfeature = cells(c, 8, 12, 8, 12);
    CGAL::Euler::remove_face(halfedge(croi[7], c), c);
    idx = expect_error(c, Error_code::INVALID_FACE, [&] { PMM::extract_band(c, croi, cfeature); });
    BOOST_CHECK_EQUAL(idx, 7u);
  }

  // a feature face outside Omega0
  {
    auto outside = feature;
    const auto far_face = cells(m, 18, 19, 18, 19).front();
    outside.push_back(far_face);
    idx = expect_error(m, Error_code::FEATURE_NOT_INSIDE_ROI, [&] { PMM::extract_band(m, roi, outside); });
    BOOST_CHECK_EQUAL(idx, get(fid, far_face));
  }

  // the feature touches the border of Omega0 (along the side x = 4)
  idx = expect_error(m, Error_code::FEATURE_TOUCHES_ROI_BORDER,
                     [&] { PMM::extract_band(m, roi, cells(m, 4, 8, 8, 12)); });
  BOOST_CHECK_EQUAL(vertex_ij(idx).first, 4);
  // ... or only at a vertex: a triangle of the cell (15,14) whose only vertex on x = 16 is (16,14)
  {
    auto corner = unite(cells(m, 10, 15, 10, 15), faces_where(m, [](double x, double y, double) {
      return x > 15 && x < 15.5 && y > 14 && y < 14.5;
    }));
    BOOST_CHECK(PMM::is_topological_disk(m, corner));
    idx = expect_error(m, Error_code::FEATURE_TOUCHES_ROI_BORDER, [&] { PMM::extract_band(m, roi, corner); });
    BOOST_CHECK(vertex_ij(idx) == std::make_pair(16, 14));
  }

  // Omega0 with a hole (an annulus)
  {
    std::vector<face_t<Mesh> > holed;
    for(auto f : roi) {
      auto hole = cells(m, 12, 14, 12, 14);
      if(std::find(hole.begin(), hole.end(), f) == hole.end()) holed.push_back(f);
    }
    idx = expect_error(m, Error_code::REGION_NOT_A_DISK,
                       [&] { PMM::extract_band(m, holed, cells(m, 6, 9, 6, 9)); });
    auto ij = vertex_ij(idx);
    BOOST_CHECK(ij.first >= 12 && ij.first <= 14 && ij.second >= 12 && ij.second <= 14);
    BOOST_CHECK(!PMM::is_topological_disk(m, holed));
  }

  // Omega0 in two pieces
  {
    auto two = unite(cells(m, 2, 6, 2, 6), cells(m, 10, 14, 10, 14));
    idx = expect_error(m, Error_code::REGION_NOT_A_DISK, [&] { PMM::extract_band(m, two, cells(m, 3, 4, 3, 4)); });
    BOOST_CHECK(!PMM::is_topological_disk(m, two));
    // two squares sharing only a vertex: two pieces too
    auto corner = unite(cells(m, 4, 8, 4, 8), cells(m, 8, 12, 8, 12));
    expect_error(m, Error_code::REGION_NOT_A_DISK, [&] { PMM::extract_band(m, corner, cells(m, 5, 6, 5, 6)); });
    BOOST_CHECK(!PMM::is_topological_disk(m, corner));
  }

  // pinched Omega0: two squares sharing the vertex (8,8), joined far away by a strip
  {
    auto pinched = unite(cells(m, 4, 8, 4, 8), cells(m, 8, 12, 8, 12));
    pinched = unite(pinched, cells(m, 8, 14, 4, 6));
    pinched = unite(pinched, cells(m, 12, 14, 6, 12));
    BOOST_CHECK(!PMM::is_topological_disk(m, pinched));
    idx = expect_error(m, Error_code::REGION_NOT_A_DISK,
                       [&] { PMM::extract_band(m, pinched, cells(m, 5, 6, 5, 6)); });
    BOOST_CHECK_EQUAL(idx, 8u * 21 + 8);
  }

  // feature in two pieces, pinched feature
  {
    auto two = unite(cells(m, 6, 8, 6, 8), cells(m, 10, 12, 10, 12));
    expect_error(m, Error_code::REGION_NOT_A_DISK, [&] { PMM::extract_band(m, roi, two); });
    auto pinched = unite(cells(m, 6, 8, 6, 8), cells(m, 8, 10, 8, 10));
    pinched = unite(pinched, cells(m, 8, 11, 6, 7));
    pinched = unite(pinched, cells(m, 10, 11, 7, 10));
    idx = expect_error(m, Error_code::REGION_NOT_A_DISK, [&] { PMM::extract_band(m, roi, pinched); });
    BOOST_CHECK_EQUAL(idx, 8u * 21 + 8);
    // a feature with a hole: the band would have three borders
    std::vector<face_t<Mesh> > holed;
    auto hole = cells(m, 9, 11, 9, 11);
    for(auto f : cells(m, 7, 13, 7, 13))
      if(std::find(hole.begin(), hole.end(), f) == hole.end()) holed.push_back(f);
    expect_error(m, Error_code::REGION_NOT_A_DISK, [&] { PMM::extract_band(m, roi, holed); });
  }

  // Omega0 = the whole closed sphere: no border
  {
    Mesh s = pmm_test::make_uv_sphere<Mesh>(1., 8, 12);
    std::vector<face_t<Mesh> > all(faces(s).begin(), faces(s).end());
    std::vector<face_t<Mesh> > cap;
    for(auto h : halfedges_around_target(*vertices(s).begin(), s)) cap.push_back(face(h, s));
    expect_error(s, Error_code::REGION_NOT_A_DISK, [&] { PMM::extract_band(s, all, cap); });
    BOOST_CHECK(!PMM::is_topological_disk(s, all));
    BOOST_CHECK(PMM::is_topological_disk(s, cap));
  }

  // the inputs are untouched
  BOOST_CHECK(roi == roi_copy);
  BOOST_CHECK(feature == feature_copy);
  BOOST_CHECK(!PMM::is_topological_disk(m, std::vector<face_t<Mesh> >()));
  (void)vid;
}

BOOST_AUTO_TEST_CASE(non_triangle_face)
{
  SM m = pmm_test::make_flat_grid<SM>(10, 10, 10., 10.);
  auto roi = cells(m, 2, 8, 2, 8);
  // merge the two triangles of cell (5,5) into a quad
  auto cell = cells(m, 5, 6, 5, 6);
  BOOST_REQUIRE_EQUAL(cell.size(), 2u);
  auto h = halfedge(cell[0], m);
  while(face(opposite(h, m), m) != cell[1]) h = next(h, m);
  CGAL::Euler::join_face(h, m);
  roi = cells(m, 2, 8, 2, 8);
  auto feature = cells(m, 4, 7, 4, 7);
  SM::Face_index quad;
  for(auto f : roi) if(degree(f, m) == 4) quad = f;
  std::size_t idx = expect_error(m, PMM::Error_code::NOT_A_TRIANGLE_MESH, [&] { PMM::extract_band(m, roi, feature); });
  BOOST_CHECK_EQUAL(idx, std::size_t(quad));
}

BOOST_AUTO_TEST_CASE_TEMPLATE(correspondence_check, Mesh, Mesh_types)
{
  Mesh m = pmm_test::make_flat_grid<Mesh>(20, 20, 20., 20.);
  auto roi = cells(m, 4, 16, 4, 16), feature = cells(m, 8, 12, 8, 12);
  PMM::Band<Mesh> band = PMM::extract_band(m, roi, feature);
  using vd = vertex_t<Mesh>;
  std::unordered_map<vd, K::Point_3> corr;
  for(auto v : band.vertices) {
    const auto& p = get(CGAL::vertex_point, m, v);
    corr[v] = K::Point_3(p.x() + 1, p.y(), 2 * p.z());
  }
  auto map = boost::make_assoc_property_map(corr);
  PMM::check_correspondence(m, band, map); // complete: no throw
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const vd missing = band.vertices[band.vertices.size() / 2];
  corr[missing] = K::Point_3(nan, nan, nan);
  auto vid = PMM::IO::vertex_file_order_map(m);
  std::size_t idx = expect_error(m, PMM::Error_code::MISSING_CORRESPONDENCE,
                                 [&] { PMM::check_correspondence(m, band, map); });
  BOOST_CHECK_EQUAL(idx, get(vid, missing));
  corr[missing] = K::Point_3(0, std::numeric_limits<double>::infinity(), 0);
  idx = expect_error(m, PMM::Error_code::INVALID_CORRESPONDENCE, [&] { PMM::check_correspondence(m, band, map); });
  BOOST_CHECK_EQUAL(idx, get(vid, missing));
  corr[missing] = K::Point_3(0, 2e50, 0); // beyond the coordinate bound
  expect_error(m, PMM::Error_code::INVALID_CORRESPONDENCE, [&] { PMM::check_correspondence(m, band, map); });
  // all equal, or a million times larger or smaller than the band (a similarity of the band to
  // within the scale bounds passes)
  for(double scale : {0., 1e-7, 2e6, 2e-6, 5e5}) {
    for(auto v : band.vertices) {
      const auto& p = get(CGAL::vertex_point, m, v);
      corr[v] = K::Point_3(3 + scale * p.y(), 1 - scale * p.x(), scale * p.z());
    }
    if(scale > 1e-6 && scale < 1e6) PMM::check_correspondence(m, band, map);
    else expect_error(m, PMM::Error_code::DEGENERATE_INPUT, [&] { PMM::check_correspondence(m, band, map); });
  }
}

// --------------------------------------------------------------------------------------------
// geodesic disks

BOOST_AUTO_TEST_CASE_TEMPLATE(geodesic_disk_on_a_plane, Mesh, Mesh_types)
{
  // on a plane, geodesic distance = Euclidean distance; the heat method is approximate, so only
  // faces clearly inside (all vertices closer than r - tol) must be in, and faces with a vertex
  // farther than r + tol must be out
  const int n = 50;
  const double h = 1. / n, r = 0.3, tol = 2.5 * h;
  Mesh m = pmm_test::make_flat_grid<Mesh>(n, n, 1., 1., 0.25, 3);
  const vertex_t<Mesh> c = vertex_at(m, (n / 2) * (n + 1) + n / 2);
  const auto& pc = get(CGAL::vertex_point, m, c);
  std::vector<face_t<Mesh> > sel;
  PMM::select_geodesic_disk(m, c, r, std::back_inserter(sel));
  std::set<face_t<Mesh> > in(sel.begin(), sel.end());
  BOOST_CHECK_EQUAL(in.size(), sel.size());
  std::size_t must_in = 0, must_out = 0, wrong = 0;
  for(auto f : faces(m)) {
    double dmax = 0, dmin = 1e9;
    for(auto hh : halfedges_around_face(halfedge(f, m), m)) {
      double d = vertex_distance(m, target(hh, m), pc.x(), pc.y(), pc.z());
      dmax = (std::max)(dmax, d);
      dmin = (std::min)(dmin, d);
    }
    if(dmax < r - tol) { ++must_in; if(!in.count(f)) ++wrong; }
    if(dmax > r + tol) { ++must_out; if(in.count(f)) ++wrong; }
  }
  BOOST_TEST_MESSAGE("plane: " << sel.size() << " faces selected, " << must_in << " must be in, "
                               << must_out << " must be out, wrong: " << wrong);
  BOOST_CHECK_EQUAL(wrong, 0u);
  BOOST_CHECK(must_in > 500);
  BOOST_CHECK(PMM::is_topological_disk(m, sel));
  // selected area close to pi r^2 (within the tolerance band)
  double area = 0;
  for(auto f : sel) area += CGAL::Polygon_mesh_processing::face_area(f, m);
  BOOST_CHECK(area > M_PI * CGAL::square(r - tol) && area < M_PI * CGAL::square(r + tol));

  // output order: iteration order of faces(m)
  auto ids = PMM::IO::face_indices(m, sel);
  BOOST_CHECK(std::is_sorted(ids.begin(), ids.end()));

  // a disk cut by the mesh border (center at a corner) is still a disk
  std::vector<face_t<Mesh> > corner;
  PMM::select_geodesic_disk(m, vertex_at(m, 0), 0.4, std::back_inserter(corner));
  BOOST_CHECK(PMM::is_topological_disk(m, corner));
  BOOST_CHECK(corner.size() > 100);
  // the whole open square: a disk
  std::vector<face_t<Mesh> > everything;
  PMM::select_geodesic_disk(m, c, 10., std::back_inserter(everything));
  BOOST_CHECK_EQUAL(everything.size(), num_faces(m));
}

BOOST_AUTO_TEST_CASE_TEMPLATE(geodesic_disk_on_a_sphere, Mesh, Mesh_types)
{
  const double R = 2.;
  Mesh m = pmm_test::make_uv_sphere<Mesh>(R, 40, 80);
  const vertex_t<Mesh> pole = *vertices(m).begin(); // north pole (0,0,R)
  for(double angle : {0.6, 1.2, 1.5, 2.2}) {        // radius = R * angle; < pi/2 R and beyond
    std::vector<face_t<Mesh> > sel;
    PMM::select_geodesic_disk(m, pole, R * angle, std::back_inserter(sel));
    BOOST_CHECK(PMM::is_topological_disk(m, sel));
    std::set<face_t<Mesh> > in(sel.begin(), sel.end());
    const double tol = 0.06; // in angle; the latitude step is pi/40 = 0.079
    std::size_t wrong = 0;
    for(auto f : faces(m)) {
      double amax = 0;
      for(auto hh : halfedges_around_face(halfedge(f, m), m)) {
        const auto& p = get(CGAL::vertex_point, m, target(hh, m));
        amax = (std::max)(amax, std::acos((std::max)(-1., (std::min)(1., p.z() / R))));
      }
      if(amax < angle - tol && !in.count(f)) ++wrong;
      if(amax > angle + tol && in.count(f)) ++wrong;
    }
    BOOST_TEST_MESSAGE("sphere cap " << angle << ": " << sel.size() << " faces, wrong " << wrong);
    BOOST_CHECK_EQUAL(wrong, 0u);
  }
  // the whole sphere: not a disk
  expect_error(m, PMM::Error_code::REGION_NOT_A_DISK, [&] {
    std::vector<face_t<Mesh> > sel;
    PMM::select_geodesic_disk(m, pole, 4 * R, std::back_inserter(sel));
  });
}

BOOST_AUTO_TEST_CASE_TEMPLATE(geodesic_disk_hole_filling, Mesh, Mesh_types)
{
  // a tall narrow spike inside the disk: its top vertices are farther than the radius (their 3D
  // distance to the center is a lower bound of the geodesic one), so the geodesic ball has a hole
  // there, which must be filled
  const double x0 = 0.65, y0 = 0.5, H = 1.0;
  Mesh m = pmm_test::make_grid<Mesh>(50, 50, 1., 1., [=](double x, double y) {
    return H * std::exp(-(CGAL::square(x - x0) + CGAL::square(y - y0)) / CGAL::square(0.06));
  });
  const vertex_t<Mesh> c = vertex_at(m, 25 * 51 + 25); // (0.5, 0.5), on the plane
  const auto& pc = get(CGAL::vertex_point, m, c);
  const double r = 0.35;
  std::vector<face_t<Mesh> > sel;
  PMM::select_geodesic_disk(m, c, r, std::back_inserter(sel));
  BOOST_CHECK(PMM::is_topological_disk(m, sel));
  std::set<face_t<Mesh> > in(sel.begin(), sel.end());
  std::size_t far_top = 0, far_top_in = 0, planar_inside_missing = 0;
  for(auto f : faces(m)) {
    double dmin3 = 1e9, dmax_xy = 0;
    for(auto hh : halfedges_around_face(halfedge(f, m), m)) {
      const auto& p = get(CGAL::vertex_point, m, target(hh, m));
      dmin3 = (std::min)(dmin3, vertex_distance(m, target(hh, m), pc.x(), pc.y(), pc.z()));
      dmax_xy = (std::max)(dmax_xy, std::sqrt(CGAL::square(p.x() - pc.x()) + CGAL::square(p.y() - pc.y())));
    }
    if(dmin3 > r + 0.05 && dmax_xy < r) { ++far_top; far_top_in += in.count(f); }
    if(dmax_xy < r - 0.1 && !in.count(f)) ++planar_inside_missing;
  }
  BOOST_TEST_MESSAGE("spike: " << far_top << " faces certainly outside the ball, " << far_top_in << " filled in");
  BOOST_CHECK(far_top > 10);
  BOOST_CHECK_EQUAL(far_top_in, far_top);
  BOOST_CHECK_EQUAL(planar_inside_missing, 0u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(geodesic_disk_around_a_handle, Mesh, Mesh_types)
{
  Mesh m = pmm_test::make_torus<Mesh>(2., 0.5, 60, 24);
  const vertex_t<Mesh> v = *vertices(m).begin();
  std::vector<face_t<Mesh> > small;
  PMM::select_geodesic_disk(m, v, 0.6, std::back_inserter(small));
  BOOST_CHECK(PMM::is_topological_disk(m, small));
  // a radius larger than half the tube's circumference (pi * 0.5): the ball wraps the tube
  expect_error(m, PMM::Error_code::REGION_NOT_A_DISK, [&] {
    std::vector<face_t<Mesh> > sel;
    PMM::select_geodesic_disk(m, v, 2.2, std::back_inserter(sel));
  });
}

BOOST_AUTO_TEST_CASE_TEMPLATE(geodesic_disk_errors, Mesh, Mesh_types)
{
  using PMM::Error_code;
  Mesh m = pmm_test::make_flat_grid<Mesh>(10, 10, 1., 1.);
  const vertex_t<Mesh> c = vertex_at(m, 60);
  std::vector<face_t<Mesh> > sel;
  auto out = std::back_inserter(sel);
  expect_error(m, Error_code::INVALID_PARAMETER, [&] { PMM::select_geodesic_disk(m, c, 0., out); });
  expect_error(m, Error_code::INVALID_PARAMETER, [&] { PMM::select_geodesic_disk(m, c, -1., out); });
  expect_error(m, Error_code::INVALID_PARAMETER,
               [&] { PMM::select_geodesic_disk(m, c, std::numeric_limits<double>::quiet_NaN(), out); });
  expect_error(m, Error_code::INVALID_PARAMETER,
               [&] { PMM::select_geodesic_disk(m, c, std::numeric_limits<double>::infinity(), out); });
  expect_error(m, Error_code::INVALID_PARAMETER,
               [&] { PMM::select_geodesic_disk(m, boost::graph_traits<Mesh>::null_vertex(), 0.3, out); });
  // a radius smaller than the edges around the center
  std::size_t idx = expect_error(m, Error_code::EMPTY_REGION, [&] { PMM::select_geodesic_disk(m, c, 0.01, out); });
  BOOST_CHECK_EQUAL(idx, 60u);
  BOOST_CHECK(sel.empty());
  // an isolated vertex
  Mesh m2 = m;
  auto iso = add_vertex(m2);
  put(get(CGAL::vertex_point, m2), iso, K::Point_3(5, 5, 5));
  expect_error(m2, Error_code::INVALID_PARAMETER, [&] { PMM::select_geodesic_disk(m2, iso, 0.3, out); });
  BOOST_CHECK(sel.empty());
}

BOOST_AUTO_TEST_CASE(geodesic_disk_other_component_and_vertex_point_map)
{
  // two grids in one mesh: the distances are computed on the component of the center only;
  // a custom vertex point map (scaled by 2) changes the selection like a halved radius
  SM m = pmm_test::make_flat_grid<SM>(20, 20, 1., 1.);
  SM other = pmm_test::make_flat_grid<SM>(20, 20, 1., 1.);
  for(auto v : vertices(other)) other.point(v) = other.point(v) + K::Vector_3(0, 0, 0.1);
  m.join(other);
  const vertex_t<SM> c = vertex_at(m, 10 * 21 + 10);
  std::vector<face_t<SM> > sel, sel_scaled, sel_half;
  PMM::select_geodesic_disk(m, c, 0.3, std::back_inserter(sel));
  for(auto f : sel) BOOST_CHECK(std::size_t(f) < 800u); // first component only
  BOOST_CHECK(PMM::is_topological_disk(m, sel));
  auto scaled = boost::make_function_property_map<vertex_t<SM> >(
    [&m](vertex_t<SM> v) { return CGAL::ORIGIN + 2 * (m.point(v) - CGAL::ORIGIN); });
  PMM::select_geodesic_disk(m, c, 0.6, std::back_inserter(sel_scaled),
                            CGAL::parameters::vertex_point_map(scaled));
  BOOST_CHECK(sel == sel_scaled);
  PMM::select_geodesic_disk(m, c, 0.15, std::back_inserter(sel_half),
                            CGAL::parameters::vertex_point_map(scaled));
  BOOST_CHECK(sel_half.size() < sel.size() / 2);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(geodesic_disk_with_degenerate_faces, Mesh, Mesh_types)
{
  // a vertex moved onto its neighbour: zero-length edge, zero-area faces; the selection must
  // still work (heat method, or the Dijkstra fallback) and be a disk around the center
  Mesh m = pmm_test::make_flat_grid<Mesh>(20, 20, 1., 1.);
  const vertex_t<Mesh> a = vertex_at(m, 8 * 21 + 12), b = vertex_at(m, 8 * 21 + 13);
  put(get(CGAL::vertex_point, m), a, get(CGAL::vertex_point, m, b));
  const vertex_t<Mesh> c = vertex_at(m, 10 * 21 + 10);
  std::vector<face_t<Mesh> > sel;
  PMM::select_geodesic_disk(m, c, 0.3, std::back_inserter(sel));
  BOOST_CHECK(PMM::is_topological_disk(m, sel));
  std::set<face_t<Mesh> > in(sel.begin(), sel.end());
  std::size_t missing = 0;
  for(auto f : faces_where(m, [](double x, double y, double) {
        return CGAL::square(x - 0.5) + CGAL::square(y - 0.5) < CGAL::square(0.15);
      }))
    missing += in.count(f) ? 0 : 1;
  BOOST_CHECK_EQUAL(missing, 0u);
  BOOST_CHECK(sel.size() < 2 * 20 * 20 / 2);
}

BOOST_AUTO_TEST_CASE(epick_mesh)
{
  SM_epick m = pmm_test::make_flat_grid<SM_epick>(20, 20, 20., 20.);
  auto roi = cells(m, 4, 16, 4, 16), feature = cells(m, 8, 12, 8, 12);
  PMM::Band<SM_epick> band = PMM::extract_band(m, roi, feature);
  check_band(m, roi, feature, band);
  std::vector<face_t<SM_epick> > sel;
  PMM::select_geodesic_disk(m, vertex_at(m, 10 * 21 + 10), 5., std::back_inserter(sel));
  BOOST_CHECK(PMM::is_topological_disk(m, sel));
}

// --------------------------------------------------------------------------------------------
// the geodesic disk against the heat method on the whole mesh

namespace {

/// the heat method's distances from `center` on a copy of the whole mesh (what
/// select_geodesic_disk() computed before it worked on a ball around the center), by vertex index
template <typename Mesh>
std::vector<double> whole_mesh_heat_distances(const Mesh& m, vertex_t<Mesh> center)
{
  SM copy;
  std::vector<std::pair<vertex_t<Mesh>, vertex_t<SM> > > v2v;
  CGAL::copy_face_graph(m, copy, CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(v2v)));
  auto dist = copy.add_property_map<vertex_t<SM>, double>("v:d", 0.).first;
  vertex_t<SM> c;
  for(const auto& p : v2v)
    if(p.first == center) c = p.second;
  using Heat = CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<SM, CGAL::Heat_method_3::Intrinsic_Delaunay>;
  Heat heat(copy);
  heat.add_source(c);
  heat.estimate_geodesic_distances(dist);
  auto vid = PMM::IO::vertex_file_order_map(m);
  std::vector<double> out(num_vertices(m));
  for(const auto& p : v2v) out[get(vid, p.first)] = get(dist, p.second);
  return out;
}

/// the disk that select_geodesic_disk() made of the whole mesh's heat distances: the faces within
/// the radius, the piece of them around the center, its holes filled
template <typename Mesh>
std::set<face_t<Mesh> > whole_mesh_disk(const Mesh& m, vertex_t<Mesh> c, double radius,
                                        const std::vector<double>& d)
{
  auto vid = PMM::IO::vertex_file_order_map(m);
  PMM::internal::Face_set<Mesh> ball(m);
  for(auto f : faces(m)) {
    bool in = true;
    for(auto h : halfedges_around_face(halfedge(f, m), m)) in = in && d[get(vid, target(h, m))] <= radius;
    if(in) ball.insert(f);
  }
  std::vector<face_t<Mesh> > kept;
  std::unordered_set<face_t<Mesh> > seen;
  for(auto h : halfedges_around_target(c, m)) {
    const face_t<Mesh> f = face(h, m);
    if(f != boost::graph_traits<Mesh>::null_face() && ball.contains(f) && !seen.count(f)) {
      std::vector<face_t<Mesh> > piece = PMM::internal::edge_connected_component(ball, f, seen);
      if(piece.size() > kept.size()) kept.swap(piece);
    }
  }
  PMM::internal::Face_set<Mesh> disk(m, kept);
  PMM::internal::fill_holes_of_selection(disk, 0);
  return std::set<face_t<Mesh> >(disk.faces().begin(), disk.faces().end());
}

/// compares select_geodesic_disk() with the disk made of the whole mesh's heat distances: the faces
/// where they disagree must have their farthest vertex within `tol` radii of the radius (in the
/// whole mesh's distances), and be at most 3% of the selection (plus a few on small disks)
template <typename Mesh>
void check_against_whole_mesh(const Mesh& m, std::size_t center_index, const std::vector<double>& radii,
                              double tol, const std::string& name)
{
  const vertex_t<Mesh> c = vertex_at(m, center_index);
  const std::vector<double> d = whole_mesh_heat_distances(m, c);
  for(double radius : radii) {
    try {
      std::vector<face_t<Mesh> > sel;
      PMM::select_geodesic_disk(m, c, radius, std::back_inserter(sel));
      const std::set<face_t<Mesh> > reference = whole_mesh_disk(m, c, radius, d);
      auto vid = PMM::IO::vertex_file_order_map(m);
      std::set<face_t<Mesh> > in(sel.begin(), sel.end());
      std::size_t differ = 0, far = 0;
      double worst = 0.;
      for(auto f : faces(m))
        if(reference.count(f) != in.count(f)) {
          double dmax = 0.;
          for(auto h : halfedges_around_face(halfedge(f, m), m))
            dmax = (std::max)(dmax, d[get(vid, target(h, m))]);
          ++differ;
          worst = (std::max)(worst, std::abs(dmax - radius) / radius);
          if(std::abs(dmax - radius) > tol * radius) ++far;
        }
      BOOST_TEST_MESSAGE(name << ", radius " << radius << ": " << sel.size() << " faces selected, "
                              << reference.size() << " from the whole mesh's distances, " << differ
                              << " differ (their farthest vertex within " << worst
                              << " radii of the radius)");
      BOOST_CHECK_EQUAL(far, 0u);
      BOOST_CHECK(double(differ) <= 0.03 * double(sel.size()) + 6);
      BOOST_CHECK(sel.size() > 20);
    } catch(const PMM::Invalid_input& e) { // a ball around a handle
      BOOST_TEST_MESSAGE(name << ", radius " << radius << ": " << e.what());
      BOOST_CHECK(e.code() == PMM::Error_code::REGION_NOT_A_DISK);
    }
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(geodesic_disk_same_as_on_the_whole_mesh)
{
  // a bumpy jittered grid: the disk is a small part of the mesh, so the ball is too
  SM bumpy = pmm_test::make_grid<SM>(120, 120, 1., 1., [](double x, double y) {
    return 0.08 * std::sin(9 * x) * std::cos(7 * y);
  }, 0.3, 5);
  check_against_whole_mesh(bumpy, 60 * 121 + 60, {0.12}, 0.01, "bumpy grid");
  check_against_whole_mesh(bumpy, 30 * 121 + 90, {0.2}, 0.01, "bumpy grid, off centre");
  // the mesh border inside the ball
  check_against_whole_mesh(bumpy, 5 * 121 + 3, {0.15}, 0.01, "bumpy grid, at the border");
  // a sphere cap beyond the equator: the ball is the whole sphere
  SM sphere = pmm_test::make_uv_sphere<SM>(1., 30, 60);
  check_against_whole_mesh(sphere, 0, {2.}, 0.01, "sphere");
  // real meshes; the elephant has handles (a ball around one is refused, REGION_NOT_A_DISK)
  for(const std::string name : {"elephant.off", "bunny00.off"}) {
    SM m = pmm_test::read_cgal_mesh<SM>(name);
    const CGAL::Bbox_3 bb = CGAL::Polygon_mesh_processing::bbox(m);
    const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                  CGAL::square(bb.zmax() - bb.zmin()));
    check_against_whole_mesh(m, 0, {0.05 * diag, 0.12 * diag}, 0.02, name + " at vertex 0");
    if(name == "elephant.off")
      check_against_whole_mesh(m, num_vertices(m) / 3, {0.05 * diag, 0.12 * diag}, 0.02,
                               name + " at a third");
  }
}

BOOST_AUTO_TEST_CASE(geodesic_disk_of_many_edges)
{
  // A strip of 900 x 12 cells and a disk of 750 cells' radius from the middle of one end: the heat
  // of CGAL's time step (the mean edge length, squared) underflows to 0 before the end of the ball,
  // so that every heat distance is NaN or DBL_MAX (on the whole mesh, the selection was empty);
  // with the enlarged time step the heat method works, and on this plane its distances are the
  // Euclidean ones within a few cells.
  const int n = 900;
  SM m = pmm_test::make_flat_grid<SM>(n, 12, n, 12.);
  const vertex_t<SM> c = vertex_at(m, 6 * (n + 1)); // (0, 6)
  const double radius = 750.;
  std::unordered_map<vertex_t<SM>, double> graph, heat;
  const auto vpm = get(CGAL::vertex_point, m);
  const std::vector<face_t<SM> > ball = PMM::internal::graph_distance_ball(m, c, 1.2 * radius, vpm, graph);
  BOOST_CHECK(!PMM::internal::heat_distances_on_ball(m, ball, c, radius, vpm, graph, 1e300, heat,
                                                     CGAL::parameters::default_values()));
  BOOST_REQUIRE(PMM::internal::heat_distances_on_ball(m, ball, c, radius, vpm, graph,
                                                      PMM::internal::max_ball_radius_in_time_steps, heat,
                                                      CGAL::parameters::default_values()));
  double worst = 0.;
  for(const auto& p : heat) worst = (std::max)(worst, std::abs(p.second - std::sqrt(CGAL::squared_distance(
                                                                           m.point(p.first), m.point(c)))));
  BOOST_TEST_MESSAGE("strip: heat distances within " << worst << " cells of the Euclidean ones");
  BOOST_CHECK(worst < 5.);
  std::vector<face_t<SM> > sel;
  PMM::select_geodesic_disk(m, c, radius, std::back_inserter(sel));
  BOOST_CHECK(PMM::is_topological_disk(m, sel));
  BOOST_TEST_MESSAGE("strip: " << sel.size() << " faces selected");
  BOOST_CHECK(std::abs(double(sel.size()) - 2 * 12 * radius) < 2 * 12 * 6.);

  // the enlarged time step against CGAL's on a bumpy grid, where both work: the same disk up to
  // the faces at the radius
  SM bumpy = pmm_test::make_grid<SM>(80, 80, 1., 1., [](double x, double y) {
    return 0.08 * std::sin(9 * x) * std::cos(7 * y);
  }, 0.3, 5);
  const vertex_t<SM> cb = vertex_at(bumpy, 40 * 81 + 40);
  const auto vpm_b = get(CGAL::vertex_point, bumpy);
  std::unordered_map<vertex_t<SM>, double> graph_b, usual, enlarged;
  const std::vector<face_t<SM> > ball_b = PMM::internal::graph_distance_ball(bumpy, cb, 0.45, vpm_b, graph_b);
  BOOST_REQUIRE(PMM::internal::heat_distances_on_ball(bumpy, ball_b, cb, 0.3, vpm_b, graph_b, 1e300, usual,
                                                      CGAL::parameters::default_values()));
  BOOST_REQUIRE(PMM::internal::heat_distances_on_ball(bumpy, ball_b, cb, 0.3, vpm_b, graph_b, 12., enlarged,
                                                      CGAL::parameters::default_values()));
  double largest = 0.;
  for(const auto& p : usual)
    if(p.second < 0.3) largest = (std::max)(largest, std::abs(p.second - enlarged.at(p.first)));
  BOOST_TEST_MESSAGE("bumpy grid: a time step about 3 times CGAL's changes distances below 0.3 by at most "
                     << largest);
  BOOST_CHECK(largest < 0.3 * 0.03);
}
