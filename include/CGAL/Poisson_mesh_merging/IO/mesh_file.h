// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// Reading a triangle mesh from a file that the user gives, with every check the package needs
// before it trusts the mesh: the syntax of the file, finite and bounded coordinates, indices in
// range, triangles, a 2-manifold with a consistent orientation. A failure names the file, the
// element (vertex or face number) and its line, and says what to change.

#ifndef CGAL_POISSON_MESH_MERGING_IO_MESH_FILE_H
#define CGAL_POISSON_MESH_MERGING_IO_MESH_FILE_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/internal/input_checks.h>
#include <CGAL/Poisson_mesh_merging/internal/mesh_file_parsers.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/internal/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace IO {

#ifndef DOXYGEN_RUNNING
namespace internal {

using namespace CGAL::Poisson_mesh_merging::internal;

/// the whole content of `filename`, after the checks that need no parsing
inline std::string read_file_content(const std::string& filename)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(filename, ec);
  if(ec || !fs::exists(st))
    throw Invalid_input(Error_code::IO_ERROR, "mesh file '" + filename + "' does not exist");
  if(fs::is_directory(st))
    throw Invalid_input(Error_code::IO_ERROR, "'" + filename + "' is a directory, not a mesh file");
  std::ifstream in(filename, std::ios::binary);
  if(!in) throw Invalid_input(Error_code::IO_ERROR, "cannot open mesh file '" + filename + "' for reading");
  std::string content;
  if(fs::is_regular_file(st)) { // the size is known: one read
    const std::uintmax_t size = fs::file_size(filename, ec);
    if(!ec) {
      content.resize(static_cast<std::size_t>(size));
      in.read(&content[0], static_cast<std::streamsize>(size));
      content.resize(static_cast<std::size_t>(in.gcount()));
    }
  }
  if(content.empty()) // not a regular file (a pipe), or the size was not available
    content.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if(in.bad()) throw Invalid_input(Error_code::IO_ERROR, "error while reading mesh file '" + filename + "'");
  if(content.empty()) throw Invalid_input(Error_code::IO_ERROR, "mesh file '" + filename + "' is empty");
  return content;
}

/// the lower-case extension of `filename` without the dot
inline std::string extension(const std::string& filename)
{
  std::string ext = std::filesystem::path(filename).extension().string();
  if(!ext.empty()) ext.erase(0, 1);
  for(char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// check_manifold() with the corner lists' indices (vertices, faces, positions) of type `Index`
template <typename Index>
void check_manifold_with(const Triangle_soup& soup, const Mesh_file_context& file)
{
  const std::size_t nv = soup.points.size(), nf = soup.triangles.size();
  auto face_line = [&](std::size_t f) { return soup.triangle_line[f]; };
  for(std::size_t f = 0; f < nf; ++f) {
    const auto& t = soup.triangles[f];
    for(int j = 0; j < 3; ++j)
      if(t[j] == t[(j + 1) % 3])
        file.fail(Error_code::INVALID_MESH, face_line(f), "face " + std::to_string(f) + " uses vertex " +
                  std::to_string(t[j]) + " twice (a degenerate face): remove it", f);
  }
  // corners by vertex: for the corner of face f at vertex a = t[j], the edge a -> t[j+1]
  std::vector<Index> first(nv + 1, 0);
  for(const auto& t : soup.triangles)
    for(std::size_t a : t) ++first[a + 1];
  for(std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  struct Corner { Index next, prev, face; };
  std::vector<Corner> corners(3 * nf);
  {
    std::vector<Index> fill(first.begin(), first.end() - 1);
    for(std::size_t f = 0; f < nf; ++f)
      for(int j = 0; j < 3; ++j) {
        const auto& t = soup.triangles[f];
        corners[fill[t[j]]++] = Corner{Index(t[(j + 1) % 3]), Index(t[(j + 2) % 3]), Index(f)};
      }
  }
  auto by_next = [](const Corner& a, const Corner& b) { return a.next < b.next; };
  for(std::size_t v = 0; v < nv; ++v)
    std::sort(corners.begin() + first[v], corners.begin() + first[v + 1], by_next);
  // the corner of vertex a whose edge goes to b (the first one), or nullptr: a scan of a's few
  // corners (a binary search's branches are mispredicted at most vertices), a binary search
  // beyond 16
  auto find = [&](std::size_t a, std::size_t b) -> const Corner* {
    const Corner *begin = corners.data() + first[a], *end = corners.data() + first[a + 1];
    if(end - begin > 16) begin = std::lower_bound(begin, end, Corner{Index(b), 0, 0}, by_next);
    for(; begin != end && begin->next <= b; ++begin)
      if(begin->next == b) return begin;
    return nullptr;
  };
  for(std::size_t a = 0; a < nv; ++a) {
    for(std::size_t i = first[a]; i < first[a + 1]; ++i) {
      const Corner& c = corners[i];
      if(i + 1 < first[a + 1] && corners[i + 1].next == c.next) {
        // two faces run through a -> b in the same direction
        const std::size_t g = corners[i + 1].face;
        const bool third = find(c.next, a) != nullptr;
        file.fail(Error_code::INVALID_MESH, face_line(g), "faces " + std::to_string(c.face) + " and " +
                  std::to_string(g) + " both run through edge " + std::to_string(a) + " -> " +
                  std::to_string(c.next) + (third ? " (and a third face through its opposite): the edge is not "
                                                    "manifold; remove the extra faces"
                                                  : ": their orientations disagree; orient the mesh "
                                                    "consistently (e.g. CGAL::Polygon_mesh_processing::"
                                                    "orient_polygon_soup())"), g);
      }
    }
  }
  // one fan a vertex: the link edges next -> prev form one path or one cycle
  std::vector<char> visited;
  for(std::size_t a = 0; a < nv; ++a) {
    const std::size_t n = first[a + 1] - first[a];
    if(n < 2) continue;
    visited.assign(n, 0);
    std::size_t start = first[a]; // a corner that no other corner precedes, if any (a path's start)
    for(std::size_t i = first[a]; i < first[a + 1]; ++i) {
      // corner i's edge a -> next is preceded by the corner whose prev is next, the corner of a in
      // the face that runs through next -> a (the opposite face): the fan goes on across edge
      // a - next. Up to 16 corners, a's own are scanned; beyond, that face is found at next's
      // edge next -> a.
      bool preceded = false;
      if(n > 16) preceded = find(corners[i].next, a) != nullptr;
      else
        for(std::size_t k = first[a]; k < first[a + 1] && !preceded; ++k) preceded = corners[k].prev == corners[i].next;
      if(!preceded) { start = i; break; }
    }
    std::size_t count = 0;
    for(std::size_t i = start;;) {
      visited[i - first[a]] = 1;
      ++count;
      // across the edge a - prev: the corner of a whose next is prev
      const Corner* o = find(a, corners[i].prev);
      if(!o) break;
      const std::size_t j = static_cast<std::size_t>(o - corners.data());
      if(visited[j - first[a]]) break;
      i = j;
    }
    if(count != n) {
      std::size_t other = 0;
      for(std::size_t i = 0; i < n; ++i)
        if(!visited[i]) { other = corners[first[a] + i].face; break; }
      file.fail(Error_code::INVALID_MESH, soup.point_line[a], "vertex " + std::to_string(a) +
                " is not manifold: its faces form separate fans (faces " +
                std::to_string(corners[start].face) + " and " + std::to_string(other) +
                " are in different ones); split the vertex or remove faces", a);
    }
  }
}

/// Checks that the triangles form an oriented 2-manifold: no triangle uses a vertex twice, an edge
/// has at most two triangles, run in opposite directions, and the triangles around each vertex form
/// one fan. Each vertex's outgoing edges are gathered once (compressed rows), so the check is
/// linear in the size of the soup. The lists' indices are 32-bit where they fit (the corners are
/// written in random order: 12 bytes each instead of 24), and a vertex's few corners are scanned
/// rather than binary-searched, its own rather than its neighbours' when the fan's start is
/// looked for: 4.8M faces (the level-3 bunny of `scale_cli.sh`) 0.77 to 1.25 s before, 0.25 s
/// after, 75K faces 10.4 to 6.6 ms (`bench_read_mesh`, the first run in its process).
inline void check_manifold(const Triangle_soup& soup, const Mesh_file_context& file)
{
  constexpr std::size_t max32 = (std::numeric_limits<std::uint32_t>::max)();
  if(soup.points.size() < max32 && soup.triangles.size() < max32 / 3)
    check_manifold_with<std::uint32_t>(soup, file);
  else
    check_manifold_with<std::size_t>(soup, file);
}

/// checks the soup as a whole: faces present, the extent of the points, the manifold
inline void check_triangle_soup(const Triangle_soup& soup, const Mesh_file_context& file)
{
  if(soup.points.empty()) file.fail(Error_code::INVALID_MESH, 0, "the file has no vertices");
  if(soup.triangles.empty())
    file.fail(Error_code::INVALID_MESH, 0, "the file has " + std::to_string(soup.points.size()) +
              " vertices but no faces (a point cloud?); a triangle mesh is needed");
  Extent_check extent;
  for(const auto& p : soup.points) extent.add(p[0], p[1], p[2]);
  const std::string d = extent.defect("the vertices");
  if(!d.empty()) file.fail(Error_code::DEGENERATE_INPUT, 0, d);
  check_manifold(soup, file);
}

/// parses and checks the content of a mesh file of format `ext` ("off", "obj" or "ply")
inline void read_triangle_soup_from_text(std::string_view text, const std::string& ext, Triangle_soup& soup,
                                         const Mesh_file_context& file)
{
  if(ext == "off") parse_off(text, soup, file);
  else if(ext == "obj") parse_obj(text, soup, file);
  else if(ext == "ply") parse_ply(text, soup, file);
  else
    throw Invalid_input(Error_code::IO_ERROR, "mesh file '" + file.filename() + "': unknown format '" +
                        (ext.empty() ? std::string("(no extension)") : "." + ext) +
                        "'; OFF, OBJ or PLY files (.off, .obj, .ply) are read");
  check_triangle_soup(soup, file);
}

/// For the corners 3f + j of `triangles` (the edge from triangles[f][j] to triangles[f][(j + 1) % 3]),
/// the corner of the other triangle on the same edge, or `none` on a border edge: the corners are
/// bucketed by their edge's smaller vertex (a counting sort), and sorted in each bucket by the larger
/// one, so that the (at most two, check_manifold()) corners of an edge are next to each other.
template <typename Index>
std::vector<Index> corners_across(const std::vector<std::array<std::size_t, 3> >& triangles, std::size_t nv)
{
  constexpr Index none = (std::numeric_limits<Index>::max)();
  const std::size_t nf = triangles.size();
  auto ends = [&](std::size_t c) {
    const std::size_t a = triangles[c / 3][c % 3], b = triangles[c / 3][(c + 1) % 3];
    return std::make_pair((std::min)(a, b), (std::max)(a, b));
  };
  std::vector<Index> first(nv + 1, 0);
  for(std::size_t c = 0; c < 3 * nf; ++c) ++first[ends(c).first + 1];
  for(std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  struct Corner { Index high, corner; };
  std::vector<Corner> sorted(3 * nf);
  {
    std::vector<Index> fill(first.begin(), first.end() - 1);
    for(std::size_t c = 0; c < 3 * nf; ++c) {
      const auto e = ends(c);
      sorted[fill[e.first]++] = Corner{Index(e.second), Index(c)};
    }
  }
  std::vector<Index> across(3 * nf, none);
  for(std::size_t v = 0; v < nv; ++v) {
    Corner* begin = sorted.data() + first[v];
    Corner* end = sorted.data() + first[v + 1];
    std::sort(begin, end, [](const Corner& x, const Corner& y) { return x.high < y.high; });
    for(Corner* c = begin; c + 1 < end; ++c)
      if(c[0].high == c[1].high) {
        across[c[0].corner] = c[1].corner;
        across[c[1].corner] = c[0].corner;
      }
  }
  return across;
}

/// Fills the empty `tm` with a triangle soup that check_manifold() accepted, as
/// `Polygon_mesh_processing::polygon_soup_to_polygon_mesh()` does: the same vertices, faces, edges
/// and halfedges, created in the same order, with the same `next()`, `target()`, `face()` and the
/// same halfedge of each vertex and face (the test compares them). It runs the steps of CGAL's
/// `Euler::add_face()` face after face, but each face finds the halfedges of its edges at its own
/// corners (set when the edge was created, by it or by the face across: `corners_across()`),
/// where `add_face()` searches around the vertex, and the checks that the soup passed already
/// (vertices on the border, halfedges free, no repeated vertex) are not made again: a soup that
/// check_manifold() refuses must not be given. Written by hand because CGAL's conversion spends
/// most of its time in those searches and checks, and in allocations per face (`bench_read_mesh`,
/// the whole `read_triangle_mesh()` of 75K faces 28.7 -> 23.9 ms, of 1.2M faces 462 -> 388 ms).
template <typename Index, typename TriangleMesh, typename Point, typename VertexPointMap>
void build_checked_triangle_mesh_with(const std::vector<Point>& points,
                                      const std::vector<std::array<std::size_t, 3> >& triangles,
                                      TriangleMesh& g, VertexPointMap vpm)
{
  using GT = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using PM_point = typename boost::property_traits<VertexPointMap>::value_type;
  constexpr Index none = (std::numeric_limits<Index>::max)();
  const halfedge_descriptor null_h = GT::null_halfedge();
  const std::size_t nv = points.size(), nf = triangles.size();
  reserve(g, static_cast<typename GT::vertices_size_type>(nv), static_cast<typename GT::edges_size_type>(2 * nf),
          static_cast<typename GT::faces_size_type>(nf));
  std::vector<vertex_descriptor> vd(nv);
  for(std::size_t i = 0; i < nv; ++i) {
    vd[i] = add_vertex(g);
    put(vpm, vd[i], PM_point(points[i][0], points[i][1], points[i][2]));
  }
  const std::vector<Index> across = corners_across<Index>(triangles, nv);
  std::vector<halfedge_descriptor> corner_halfedge(3 * nf, null_h);
  using Next = std::pair<halfedge_descriptor, halfedge_descriptor>;
  std::array<Next, 18> next_cache; // Euler::add_face()'s (at most 3 relinks of 3, 3 times 3 links)
  for(std::size_t f = 0; f < nf; ++f) {
    const std::array<vertex_descriptor, 3> v = {vd[triangles[f][0]], vd[triangles[f][1]], vd[triangles[f][2]]};
    std::array<halfedge_descriptor, 3> h;
    std::array<bool, 3> is_new;
    for(int i = 0; i < 3; ++i) {
      h[i] = corner_halfedge[3 * f + i];
      is_new[i] = h[i] == null_h;
    }
    std::size_t cached = 0;
    // re-link patches if necessary (Euler::add_face())
    for(int i = 0, ii = 1; i < 3; ++i, ii = (ii + 1) % 3) {
      if(is_new[i] || is_new[ii]) continue;
      const halfedge_descriptor inner_prev = h[i], inner_next = h[ii];
      if(next(inner_prev, g) == inner_next) continue;
      const halfedge_descriptor outer_prev = opposite(inner_next, g);
      halfedge_descriptor border_prev = outer_prev;
      do border_prev = opposite(next(border_prev, g), g);
      while(!is_border(border_prev, g) || border_prev == inner_prev);
      const halfedge_descriptor border_next = next(border_prev, g);
      const halfedge_descriptor patch_start = next(inner_prev, g), patch_end = prev(inner_next, g);
      next_cache[cached++] = Next(border_prev, patch_start);
      next_cache[cached++] = Next(patch_end, border_next);
      next_cache[cached++] = Next(inner_prev, inner_next);
    }
    // create the missing edges
    for(int i = 0, ii = 1; i < 3; ++i, ii = (ii + 1) % 3) {
      if(!is_new[i]) continue;
      h[i] = halfedge(Euler::add_edge(v[i], v[ii], g), g);
      set_face(opposite(h[i], g), GT::null_face(), g);
      corner_halfedge[3 * f + i] = h[i];
      if(across[3 * f + i] != none) corner_halfedge[across[3 * f + i]] = opposite(h[i], g);
    }
    const face_descriptor fd = add_face(g);
    set_halfedge(fd, h[2], g);
    // set up the halfedges
    for(int i = 0, ii = 1; i < 3; ++i, ii = (ii + 1) % 3) {
      const vertex_descriptor vv = v[ii];
      const halfedge_descriptor inner_prev = h[i], inner_next = h[ii];
      const int id = (is_new[i] ? 1 : 0) | (is_new[ii] ? 2 : 0);
      if(id) {
        const halfedge_descriptor outer_prev = opposite(inner_next, g), outer_next = opposite(inner_prev, g);
        if(id == 1) { // prev is new, next is old
          const halfedge_descriptor border_prev = prev(inner_next, g);
          next_cache[cached++] = Next(border_prev, outer_next);
          set_halfedge(vv, border_prev, g);
        } else if(id == 2) { // next is new, prev is old
          const halfedge_descriptor border_next = next(inner_prev, g);
          next_cache[cached++] = Next(outer_prev, border_next);
          set_halfedge(vv, outer_prev, g);
        } else { // both are new: a border halfedge with vv as target, if any
          halfedge_descriptor hv = halfedge(vv, g);
          if(hv != null_h && !is_border(hv, g)) {
            for(halfedge_descriptor around : halfedges_around_target(hv, g))
              if(is_border(around, g)) { hv = around; break; }
            if(!is_border(hv, g)) hv = null_h;
          }
          if(hv == null_h) {
            set_halfedge(vv, outer_prev, g);
            next_cache[cached++] = Next(outer_prev, outer_next);
          } else {
            const halfedge_descriptor border_next = next(hv, g);
            next_cache[cached++] = Next(hv, outer_next);
            next_cache[cached++] = Next(outer_prev, border_next);
          }
        }
        next_cache[cached++] = Next(inner_prev, inner_next);
      }
      set_face(h[i], fd, g);
    }
    for(std::size_t k = 0; k < cached; ++k) set_next(next_cache[k].first, next_cache[k].second, g);
    for(int i = 0; i < 3; ++i) CGAL::internal::adjust_incoming_halfedge(v[i], g);
  }
}

/// `build_checked_triangle_mesh()` with 32-bit corner indices where they fit
template <typename TriangleMesh, typename Point, typename VertexPointMap>
void build_checked_triangle_mesh(const std::vector<Point>& points,
                                 const std::vector<std::array<std::size_t, 3> >& triangles,
                                 TriangleMesh& tm, VertexPointMap vpm)
{
  if(3 * triangles.size() < (std::numeric_limits<std::uint32_t>::max)())
    build_checked_triangle_mesh_with<std::uint32_t>(points, triangles, tm, vpm);
  else
    build_checked_triangle_mesh_with<std::size_t>(points, triangles, tm, vpm);
}

} // namespace internal
#endif

/// \ingroup PkgPoissonMeshMergingRef
/// reads the triangles of an OFF (ASCII), OBJ or PLY (ASCII or binary) file, as a validated
/// triangle soup: `points[i]` is the file's vertex `i`, `triangles[f]` its face `f` (vertex
/// indices, 0-based, in the file's orientation).
///
/// Checked, in this order, with the element and its line named in the message:
/// - the file exists, is not a directory, is not empty, and its extension is `.off`, `.obj` or
///   `.ply` (any case);
/// - its syntax, and every count of its header against the bytes that the file can hold (before
///   anything is reserved);
/// - every coordinate is a finite number of magnitude at most 1e50;
/// - every face is a triangle whose indices name vertices of the file;
/// - the vertices' bounding box has a diagonal of at least 1e-50 and of at least 1e-9 times their
///   largest absolute coordinate (enough significant digits for the shape);
/// - the triangles form an oriented 2-manifold (with or without border): no triangle uses a vertex
///   twice, an edge has at most two triangles, which run through it in opposite directions, and
///   the triangles around each vertex form one fan.
/// Vertices that no face uses are kept (so that indices stay the file's).
///
/// \throws Invalid_input with `IO_ERROR` (a file that cannot be read, a syntax error or a count
///         that the file cannot hold), `NOT_A_TRIANGLE_MESH` (a face that is not a triangle),
///         `INVALID_MESH` (a coordinate, an index, a non-manifold edge or vertex, an inconsistent
///         orientation) or `DEGENERATE_INPUT` (the extent); `index()` is the vertex or face number.
///         `points` and `triangles` are not modified then.
template <typename Point>
void read_triangle_soup(const std::string& filename, std::vector<Point>& points,
                        std::vector<std::array<std::size_t, 3> >& triangles)
{
  const internal::Mesh_file_context file(filename);
  const std::string ext = internal::extension(filename);
  internal::Triangle_soup soup;
  if(ext != "off" && ext != "obj" && ext != "ply") // fails before the file is read
    internal::read_triangle_soup_from_text(std::string_view(), ext, soup, file);
  internal::read_triangle_soup_from_text(internal::read_file_content(filename), ext, soup, file);
  std::vector<Point> p;
  p.reserve(soup.points.size());
  for(const auto& x : soup.points) p.emplace_back(x[0], x[1], x[2]);
  points.swap(p);
  triangles.swap(soup.triangles);
}

/// \ingroup PkgPoissonMeshMergingRef
/// reads a triangle mesh from an OFF, OBJ or PLY file with the checks of
/// `read_triangle_soup()`, into `tm`: vertex `i` and face `f` of the file are the `i`-th vertex
/// and the `f`-th face of `vertices(tm)` and `faces(tm)` when `tm` was empty.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \param filename the path of the file; its extension (`.off`, `.obj`, `.ply`, any case) gives
///        the format
/// \param tm receives the mesh (its previous content is replaced)
/// \param np an optional sequence of named parameters: `vertex_point_map` (the point map of `tm`
///        that receives the points; default `boost::get(CGAL::vertex_point, tm)`)
/// \throws Invalid_input as `read_triangle_soup()`; `tm` is not modified then.
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
void read_triangle_mesh(const std::string& filename, TriangleMesh& tm,
                        const NamedParameters& np = parameters::default_values())
{
  using VPM = typename GetVertexPointMap<TriangleMesh, NamedParameters>::type;
  using Point = typename boost::property_traits<VPM>::value_type;
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3> > triangles;
  read_triangle_soup(filename, points, triangles);
  TriangleMesh local;
  // the point map as Polygon_mesh_processing::polygon_soup_to_polygon_mesh() chooses it
  internal::build_checked_triangle_mesh(
    points, triangles, local,
    CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                       get_property_map(CGAL::vertex_point, local)));
  tm = std::move(local);
}

} // namespace IO
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_IO_MESH_FILE_H
