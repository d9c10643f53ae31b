// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging contributors
//
// Selection files (`*.selection.txt`) of CGAL's Polyhedron demo: line 1 the selected vertex
// indices, line 2 the selected face indices, line 3 the selected edges as pairs of vertex
// indices; indices are the positions of the elements in the iteration order of `vertices(tm)` and
// `faces(tm)`, which for a mesh just read from a file is the order of the file.

#ifndef CGAL_POISSON_MESH_MERGING_IO_SELECTION_FILE_H
#define CGAL_POISSON_MESH_MERGING_IO_SELECTION_FILE_H

#include <CGAL/Poisson_mesh_merging/Error.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace IO {

/// \ingroup PkgPoissonMeshMergingRef
/// The content of a selection file: indices in file order (see `read_selection_file()`).
struct Selection
{
  std::vector<std::size_t> vertices; ///< line 1: selected vertex indices
  std::vector<std::size_t> faces;    ///< line 2: selected face indices
  std::vector<std::pair<std::size_t, std::size_t> > edges; ///< line 3: edges as vertex-index pairs
};

#ifndef DOXYGEN_RUNNING
namespace internal {

inline std::vector<std::size_t> parse_selection_line(const std::string& line,
                                                     const std::string& filename, int line_number)
{
  std::vector<std::size_t> out;
  std::istringstream is(line);
  std::string token;
  std::size_t position = 0;
  while(is >> token) {
    ++position;
    auto fail = [&](const std::string& why) {
      throw Invalid_input(Error_code::IO_ERROR,
                          "selection file '" + filename + "', line " + std::to_string(line_number) +
                            ", token " + std::to_string(position) + " ('" + token + "'): " + why);
    };
    std::size_t begin = (token[0] == '+') ? 1 : 0;
    if(token[0] == '-') fail("negative index (indices are non-negative integers)");
    if(begin == token.size()) fail("not an integer");
    std::size_t value = 0;
    const std::size_t max_value = (std::numeric_limits<std::size_t>::max)();
    for(std::size_t i = begin; i < token.size(); ++i) {
      const char c = token[i];
      if(c < '0' || c > '9') fail("not a non-negative integer");
      const std::size_t d = static_cast<std::size_t>(c - '0');
      if(value > (max_value - d) / 10) fail("index too large");
      value = 10 * value + d;
    }
    out.push_back(value);
  }
  return out;
}

/// a shared map descriptor -> position in an iteration range; a ReadablePropertyMap
template <typename Descriptor>
class File_order_index_map
{
public:
  using key_type = Descriptor;
  using value_type = std::size_t;
  using reference = std::size_t;
  using category = boost::readable_property_map_tag;

  File_order_index_map() : m_map(std::make_shared<std::unordered_map<Descriptor, std::size_t> >()) {}

  template <typename Range>
  explicit File_order_index_map(const Range& range) : File_order_index_map()
  {
    std::size_t i = 0;
    for(const Descriptor& d : range) (*m_map)[d] = i++;
  }

  /// the index of `d`, or `Invalid_input::no_index` if `d` is not an element of the range
  friend std::size_t get(const File_order_index_map& m, const Descriptor& d)
  {
    auto it = m.m_map->find(d);
    return it == m.m_map->end() ? Invalid_input::no_index : it->second;
  }

  std::size_t size() const { return m_map->size(); }

private:
  std::shared_ptr<std::unordered_map<Descriptor, std::size_t> > m_map;
};

} // namespace internal
#endif

/// \ingroup PkgPoissonMeshMergingRef
/// A readable property map from a descriptor (vertex or face) to its index in the iteration
/// order of the mesh (the file order for a mesh just read); `Invalid_input::no_index` for a
/// descriptor that is not an element of the mesh. Cheap to copy (shared).
template <typename Descriptor>
using File_order_index_map = internal::File_order_index_map<Descriptor>;

#ifndef DOXYGEN_RUNNING
namespace internal {
/// the selection in the stream `in`, read as `read_selection_file()` reads a file (named
/// `filename` in the messages)
inline Selection read_selection(std::istream& in, const std::string& filename)
{
  Selection s;
  std::string line;
  for(int line_number = 1; line_number <= 3; ++line_number) {
    if(!std::getline(in, line)) break;
    std::vector<std::size_t> ids = internal::parse_selection_line(line, filename, line_number);
    if(line_number == 1) s.vertices = std::move(ids);
    else if(line_number == 2) s.faces = std::move(ids);
    else {
      if(ids.size() % 2 != 0)
        throw Invalid_input(Error_code::IO_ERROR,
                            "selection file '" + filename + "', line 3: " +
                              std::to_string(ids.size()) +
                              " indices, but edges are pairs of vertex indices (an even number is"
                              " needed)");
      for(std::size_t i = 0; i < ids.size(); i += 2) s.edges.emplace_back(ids[i], ids[i + 1]);
    }
  }
  if(in.bad())
    throw Invalid_input(Error_code::IO_ERROR, "error while reading selection file '" + filename + "'");
  return s;
}
} // namespace internal
#endif

/// \ingroup PkgPoissonMeshMergingRef
/// reads a selection file of CGAL's Polyhedron demo (`*.selection.txt`).
///
/// Line 1 holds the selected vertex indices, line 2 the selected face indices, line 3 the
/// selected edges as pairs of vertex indices, all separated by white space (as written by
/// `Scene_polyhedron_selection_item::save()`). Lines may be empty, and missing lines at the end
/// of the file mean empty lines; lines after the third are ignored (as the demo does). Unlike
/// the demo, which silently stops at the first token that is not a number, every token must be a
/// non-negative decimal integer. Indices are not checked against a mesh here
/// (see `faces_from_indices()`), and repeated indices are kept as they are.
///
/// \param filename the path of the file
/// \returns the three lists, in file order
/// \throws Invalid_input with `Error_code::IO_ERROR` if the file cannot be opened, or naming the
///         file, line and token if a token is not a non-negative integer, or if line 3 holds an
///         odd number of indices.
inline Selection read_selection_file(const std::string& filename)
{
  std::error_code ec;
  if(std::filesystem::is_directory(filename, ec))
    throw Invalid_input(Error_code::IO_ERROR, "'" + filename + "' is a directory, not a selection file");
  std::ifstream in(filename);
  if(!in)
    throw Invalid_input(Error_code::IO_ERROR, "cannot open selection file '" + filename + "'");
  return internal::read_selection(in, filename);
}

/// \ingroup PkgPoissonMeshMergingRef
/// writes `s` as a selection file of CGAL's Polyhedron demo: vertex indices on line 1, face
/// indices on line 2, edge vertex-index pairs on line 3, separated by single spaces.
/// \throws Invalid_input with `Error_code::IO_ERROR` if the file cannot be written.
inline void write_selection_file(const std::string& filename, const Selection& s)
{
  std::ofstream out(filename);
  if(!out)
    throw Invalid_input(Error_code::IO_ERROR,
                        "cannot open selection file '" + filename + "' for writing");
  auto write_line = [&out](const std::vector<std::size_t>& ids) {
    for(std::size_t i = 0; i < ids.size(); ++i) out << (i ? " " : "") << ids[i];
    out << '\n';
  };
  write_line(s.vertices);
  write_line(s.faces);
  for(std::size_t i = 0; i < s.edges.size(); ++i)
    out << (i ? " " : "") << s.edges[i].first << ' ' << s.edges[i].second;
  out << '\n';
  out.close();
  if(!out)
    throw Invalid_input(Error_code::IO_ERROR, "error while writing selection file '" + filename + "'");
}

/// \ingroup PkgPoissonMeshMergingRef
/// returns a map from each face of `tm` to its index in the iteration order of `faces(tm)`
/// (the file order for a mesh just read from a file).
template <typename TriangleMesh>
File_order_index_map<typename boost::graph_traits<TriangleMesh>::face_descriptor>
face_file_order_map(const TriangleMesh& tm)
{
  return File_order_index_map<typename boost::graph_traits<TriangleMesh>::face_descriptor>(faces(tm));
}

/// \ingroup PkgPoissonMeshMergingRef
/// returns a map from each vertex of `tm` to its index in the iteration order of `vertices(tm)`
/// (the file order for a mesh just read from a file); usable as the named parameter
/// `vertex_index_map`.
template <typename TriangleMesh>
File_order_index_map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
vertex_file_order_map(const TriangleMesh& tm)
{
  return File_order_index_map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>(
    vertices(tm));
}

#ifndef DOXYGEN_RUNNING
namespace internal {
template <typename Descriptor, typename Range>
std::vector<Descriptor> descriptors_from_indices(const Range& all, std::size_t n,
                                                 const std::vector<std::size_t>& indices,
                                                 Error_code code, const char* what,
                                                 const char* whats)
{
  std::vector<Descriptor> by_index;
  by_index.reserve(n);
  for(const Descriptor& d : all) by_index.push_back(d);
  std::vector<Descriptor> out;
  out.reserve(indices.size());
  std::unordered_set<std::size_t> seen;
  for(std::size_t id : indices) {
    if(id >= by_index.size())
      throw Invalid_input(code,
                          std::string(what) + " index " + std::to_string(id) +
                            " is out of range: the mesh has " + std::to_string(by_index.size()) +
                            " " + whats + " (indices start at 0); was the selection made on this mesh?",
                          id);
    if(!seen.insert(id).second)
      throw Invalid_input(code,
                          std::string(what) + " index " + std::to_string(id) +
                            " appears twice in the selection; list each " + what + " once",
                          id);
    out.push_back(by_index[id]);
  }
  return out;
}
} // namespace internal
#endif

/// \ingroup PkgPoissonMeshMergingRef
/// converts face indices (positions in the iteration order of `faces(tm)`, that is the file order
/// for a mesh just read from a file) into face descriptors, in the order of `indices`.
/// \throws Invalid_input with `Error_code::INVALID_FACE` and the index if an index is out of range
///         or repeated.
template <typename TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>
faces_from_indices(const TriangleMesh& tm, const std::vector<std::size_t>& indices)
{
  using fd = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  return internal::descriptors_from_indices<fd>(faces(tm), num_faces(tm), indices,
                                                Error_code::INVALID_FACE, "face", "faces");
}

/// \ingroup PkgPoissonMeshMergingRef
/// converts vertex indices (positions in the iteration order of `vertices(tm)`) into vertex
/// descriptors, in the order of `indices`.
/// \throws Invalid_input with `Error_code::INVALID_PARAMETER` and the index if an index is out of
///         range or repeated.
template <typename TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
vertices_from_indices(const TriangleMesh& tm, const std::vector<std::size_t>& indices)
{
  using vd = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  return internal::descriptors_from_indices<vd>(vertices(tm), num_vertices(tm), indices,
                                                Error_code::INVALID_PARAMETER, "vertex",
                                                "vertices");
}

/// \ingroup PkgPoissonMeshMergingRef
/// returns the indices (positions in the iteration order of `faces(tm)`) of `faces`, in the
/// order of the range: the inverse of `faces_from_indices()`.
/// \tparam FaceRange a range of `boost::graph_traits<TriangleMesh>::face_descriptor`
/// \throws Invalid_input with `Error_code::INVALID_FACE` if a face is not a face of `tm`
///         (index: its position in `faces`).
template <typename TriangleMesh, typename FaceRange>
std::vector<std::size_t> face_indices(const TriangleMesh& tm, const FaceRange& faces)
{
  File_order_index_map<typename boost::graph_traits<TriangleMesh>::face_descriptor> map =
    face_file_order_map(tm);
  std::vector<std::size_t> out;
  std::size_t position = 0;
  for(const auto& f : faces) {
    const std::size_t id = get(map, f);
    if(id == Invalid_input::no_index)
      throw Invalid_input(Error_code::INVALID_FACE,
                          "face number " + std::to_string(position) +
                            " of the range is not a face of the mesh",
                          position);
    out.push_back(id);
    ++position;
  }
  return out;
}

/// \ingroup PkgPoissonMeshMergingRef
/// returns the indices (positions in the iteration order of `vertices(tm)`) of `vertices`, in the
/// order of the range: the inverse of `vertices_from_indices()`.
/// \throws Invalid_input with `Error_code::INVALID_PARAMETER` if a vertex is not a vertex of
///         `tm` (index: its position in `vertices`).
template <typename TriangleMesh, typename VertexRange>
std::vector<std::size_t> vertex_indices(const TriangleMesh& tm, const VertexRange& vertices)
{
  File_order_index_map<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> map =
    vertex_file_order_map(tm);
  std::vector<std::size_t> out;
  std::size_t position = 0;
  for(const auto& v : vertices) {
    const std::size_t id = get(map, v);
    if(id == Invalid_input::no_index)
      throw Invalid_input(Error_code::INVALID_PARAMETER,
                          "vertex number " + std::to_string(position) +
                            " of the range is not a vertex of the mesh",
                          position);
    out.push_back(id);
    ++position;
  }
  return out;
}

} // namespace IO
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_IO_SELECTION_FILE_H
