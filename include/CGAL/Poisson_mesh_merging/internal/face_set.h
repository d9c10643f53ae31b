// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// Topology of a set of faces of a mesh: membership, border cycles, Euler characteristic,
// connectivity. Shared by the region validation, the loop search, the correspondence and the
// stitching.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_FACE_SET_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_FACE_SET_H

#include <CGAL/Poisson_mesh_merging/Error.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Surface_mesh/Surface_mesh.h>

#include <algorithm>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// A set of descriptors of a mesh: a hash set, so that it works for every FaceGraph
/// (Surface_mesh, Polyhedron_3, OpenMesh) without an index map; for Surface_mesh's indices, the
/// specialisations below.
template <typename Key>
class Descriptor_set
{
public:
  Descriptor_set() = default;
  template <typename Range>
  explicit Descriptor_set(const Range& keys)
  {
    for(const Key& k : keys) insert(k);
  }
  /// false if `k` was already there
  bool insert(const Key& k) { return m_set.insert(k).second; }
  bool contains(const Key& k) const { return m_set.count(k) != 0; }
  std::size_t size() const { return m_set.size(); }

private:
  std::unordered_set<Key> m_set;
};

/// The set of Surface_mesh indices: a flag per index in a vector grown to the largest index
/// inserted (the same membership without hashing: the checks of a 1M-face region spent most of
/// their time in hash tables). The null index is kept apart.
template <typename Index>
class Surface_mesh_index_set
{
public:
  Surface_mesh_index_set() = default;
  template <typename Range>
  explicit Surface_mesh_index_set(const Range& keys)
  {
    for(const Index& k : keys) insert(k);
  }
  bool insert(const Index& k)
  {
    if(k == Index()) {
      if(m_null) return false;
      m_null = true;
      ++m_size;
      return true;
    }
    const std::size_t i = std::size_t(k.idx());
    if(i >= m_flags.size()) m_flags.resize((std::max)(i + 1, 2 * m_flags.size()), 0);
    if(m_flags[i]) return false;
    m_flags[i] = 1;
    ++m_size;
    return true;
  }
  bool contains(const Index& k) const
  {
    if(k == Index()) return m_null;
    const std::size_t i = std::size_t(k.idx());
    return i < m_flags.size() && m_flags[i] != 0;
  }
  std::size_t size() const { return m_size; }

private:
  std::vector<char> m_flags;
  std::size_t m_size = 0;
  bool m_null = false;
};

template <>
class Descriptor_set<SM_Vertex_index> : public Surface_mesh_index_set<SM_Vertex_index>
{
public:
  using Surface_mesh_index_set<SM_Vertex_index>::Surface_mesh_index_set;
};
template <>
class Descriptor_set<SM_Halfedge_index> : public Surface_mesh_index_set<SM_Halfedge_index>
{
public:
  using Surface_mesh_index_set<SM_Halfedge_index>::Surface_mesh_index_set;
};
template <>
class Descriptor_set<SM_Edge_index> : public Surface_mesh_index_set<SM_Edge_index>
{
public:
  using Surface_mesh_index_set<SM_Edge_index>::Surface_mesh_index_set;
};
template <>
class Descriptor_set<SM_Face_index> : public Surface_mesh_index_set<SM_Face_index>
{
public:
  using Surface_mesh_index_set<SM_Face_index>::Surface_mesh_index_set;
};

/// Membership of faces, vertices and edges in a face set.
template <typename TriangleMesh>
class Face_set
{
  using GT = boost::graph_traits<TriangleMesh>;

public:
  using face_descriptor = typename GT::face_descriptor;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;

  Face_set(const TriangleMesh& tm) : m_tm(tm) {}

  template <typename FaceRange>
  Face_set(const TriangleMesh& tm, const FaceRange& faces) : m_tm(tm)
  {
    for(face_descriptor f : faces) insert(f);
  }

  /// returns false if `f` was already there
  bool insert(face_descriptor f)
  {
    if(!m_faces.insert(f)) return false;
    m_face_list.push_back(f);
    return true;
  }

  bool contains(face_descriptor f) const
  {
    return f != GT::null_face() && m_faces.contains(f);
  }
  /// `h` is inside the set and its opposite is not (or is a mesh border halfedge)
  bool is_border_halfedge(halfedge_descriptor h) const
  {
    return contains(face(h, m_tm)) && !contains(face(opposite(h, m_tm), m_tm));
  }

  const std::vector<face_descriptor>& faces() const { return m_face_list; }
  std::size_t size() const { return m_face_list.size(); }
  const TriangleMesh& mesh() const { return m_tm; }

  /// the distinct vertices of the faces, in first-seen order
  std::vector<vertex_descriptor> vertices() const
  {
    return distinct([this](halfedge_descriptor h) { return target(h, m_tm); });
  }

  /// the distinct edges of the faces, in first-seen order
  std::vector<edge_descriptor> edges() const
  {
    return distinct([this](halfedge_descriptor h) { return edge(h, m_tm); });
  }

  /// the border halfedge of the set that follows `h` (a border halfedge) around the set,
  /// keeping the set on its left
  halfedge_descriptor next_border_halfedge(halfedge_descriptor h) const
  {
    halfedge_descriptor n = next(h, m_tm);
    while(contains(face(opposite(n, m_tm), m_tm))) n = next(opposite(n, m_tm), m_tm);
    return n;
  }

  /// the border cycles of the set, each as the ordered halfedges inside the set
  /// (`face(h)` in the set, the face of `opposite(h)` not), the set on their left
  std::vector<std::vector<halfedge_descriptor> > border_cycles() const
  {
    std::vector<std::vector<halfedge_descriptor> > cycles;
    Descriptor_set<halfedge_descriptor> done;
    for(face_descriptor f : m_face_list)
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, m_tm), m_tm)) {
        if(!is_border_halfedge(h) || done.contains(h)) continue;
        std::vector<halfedge_descriptor> cycle;
        halfedge_descriptor c = h;
        do {
          done.insert(c);
          cycle.push_back(c);
          c = next_border_halfedge(c);
        } while(c != h && cycle.size() <= 3 * m_face_list.size());
        cycles.push_back(std::move(cycle));
      }
    return cycles;
  }

  /// number of connected components (faces connected through shared edges)
  std::size_t number_of_edge_connected_components() const
  {
    Descriptor_set<face_descriptor> seen;
    std::size_t nc = 0;
    std::vector<face_descriptor> stack;
    for(face_descriptor f0 : m_face_list) {
      if(!seen.insert(f0)) continue;
      ++nc;
      stack.push_back(f0);
      while(!stack.empty()) {
        face_descriptor f = stack.back();
        stack.pop_back();
        for(halfedge_descriptor h : halfedges_around_face(halfedge(f, m_tm), m_tm)) {
          face_descriptor g = face(opposite(h, m_tm), m_tm);
          if(contains(g) && seen.insert(g)) stack.push_back(g);
        }
      }
    }
    return nc;
  }

  /// V - E + F of the set
  long euler_characteristic() const
  {
    return static_cast<long>(vertices().size()) - static_cast<long>(edges().size()) +
           static_cast<long>(m_face_list.size());
  }

private:
  // the distinct values of `key` over the halfedges of the faces, in first-seen order
  template <typename Key>
  auto distinct(Key key) const -> std::vector<decltype(key(std::declval<halfedge_descriptor>()))>
  {
    using T = decltype(key(std::declval<halfedge_descriptor>()));
    std::vector<T> out;
    Descriptor_set<T> seen;
    for(face_descriptor f : m_face_list)
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, m_tm), m_tm))
        if(seen.insert(key(h))) out.push_back(key(h));
    return out;
  }

  const TriangleMesh& m_tm;
  Descriptor_set<face_descriptor> m_faces;
  std::vector<face_descriptor> m_face_list;
};

/// the faces of `region` in order, checked: each a face of `tm` (through the face index map of
/// `np`), a triangle, listed once, and at least one; `what` names the region in the messages.
/// \throws Invalid_input with `INVALID_FACE`, `NOT_A_TRIANGLE_MESH` or `EMPTY_REGION`
template <typename TriangleMesh, typename FaceRange, typename NamedParameters>
std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>
checked_region_faces(const TriangleMesh& tm, const FaceRange& region, const NamedParameters& np,
                     const std::string& what)
{
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  std::size_t face_index_bound = 0; // indices need not be contiguous (e.g. Surface_mesh with garbage)
  for(face_descriptor f : faces(tm))
    face_index_bound = (std::max)(face_index_bound, std::size_t(get(fim, f)) + 1);
  std::vector<char> seen(face_index_bound, 0); // by face index: a flag, not a hash set (1M-face regions)
  std::vector<face_descriptor> out;
  for(face_descriptor f : region) {
    if(f == boost::graph_traits<TriangleMesh>::null_face())
      throw Invalid_input(Error_code::INVALID_FACE, what + " contains a null face");
    const std::size_t id = std::size_t(get(fim, f));
    if(id >= face_index_bound)
      throw Invalid_input(Error_code::INVALID_FACE, "a face of " + what + " is not a face of the mesh", id);
    if(seen[id])
      throw Invalid_input(Error_code::INVALID_FACE, "face " + std::to_string(id) + " appears twice in " + what, id);
    seen[id] = 1;
    if(degree(f, tm) != 3)
      throw Invalid_input(Error_code::NOT_A_TRIANGLE_MESH, "face " + std::to_string(id) + " of " + what +
                          " is not a triangle", id);
    out.push_back(f);
  }
  if(out.empty()) throw Invalid_input(Error_code::EMPTY_REGION, what + " has no face");
  return out;
}

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_FACE_SET_H
