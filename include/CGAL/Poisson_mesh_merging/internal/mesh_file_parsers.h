// Copyright (c) 2026 Poisson_mesh_merging contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): Poisson_mesh_merging founding engineers
//
// Parsers of OFF (ASCII), OBJ and PLY (ASCII and binary) into a triangle soup that remembers the
// line of every element. Written by hand because CGAL 5.5's readers cannot be used on files that a
// user did not make with care: a header that promises more elements than the file holds makes them
// reserve that much (bad_alloc, or gigabytes and seconds before failing), a truncated file throws
// from inside std::vector, and every failure, from a NaN coordinate to a negative face index,
// comes out as the same `false` with no position. These parsers check each count against the bytes
// the file has before anything is reserved, and say which element on which line is wrong.

#ifndef CGAL_POISSON_MESH_MERGING_INTERNAL_MESH_FILE_PARSERS_H
#define CGAL_POISSON_MESH_MERGING_INTERNAL_MESH_FILE_PARSERS_H

#include <CGAL/Poisson_mesh_merging/Error.h>
#include <CGAL/Poisson_mesh_merging/internal/input_checks.h>

#include <array>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Poisson_mesh_merging {
namespace internal {

/// Points and triangles as read from a file, in file order, with the line of each element
/// (0 where the format has no lines: binary PLY).
struct Triangle_soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<std::size_t> point_line, triangle_line;
};

/// The file being read, for the messages: "mesh file 'a.off', line 12: ..."
class Mesh_file_context
{
public:
  explicit Mesh_file_context(const std::string& filename) : m_filename(filename) {}

  const std::string& filename() const { return m_filename; }

  std::string where(std::size_t line) const
  {
    return "mesh file '" + m_filename + "'" + (line ? ", line " + std::to_string(line) : std::string());
  }

  [[noreturn]] void fail(Error_code code, std::size_t line, const std::string& what,
                         std::size_t index = Invalid_input::no_index) const
  {
    throw Invalid_input(code, where(line) + ": " + what, index);
  }

private:
  std::string m_filename;
};

/// the file's content split into lines, with their numbers; `#` starts a comment when asked
class Line_reader
{
public:
  Line_reader(std::string_view text, bool hash_comments) : m_text(text), m_comments(hash_comments) {}

  /// the next line (without its end of line) in `line`, its number in `number()`; false at the end
  bool next(std::string_view& line)
  {
    if(m_pos >= m_text.size()) return false;
    const std::size_t end = m_text.find('\n', m_pos);
    const std::size_t stop = end == std::string_view::npos ? m_text.size() : end;
    line = m_text.substr(m_pos, stop - m_pos);
    if(!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if(m_comments) {
      const std::size_t hash = line.find('#');
      if(hash != std::string_view::npos) line = line.substr(0, hash);
    }
    m_pos = end == std::string_view::npos ? m_text.size() : end + 1;
    ++m_line;
    return true;
  }

  /// the next line that has a token; false at the end
  bool next_significant(std::string_view& line, std::vector<std::string_view>& tokens)
  {
    while(next(line)) {
      split(line, tokens);
      if(!tokens.empty()) return true;
    }
    return false;
  }

  std::size_t number() const { return m_line; }
  /// the number of bytes after the current line
  std::size_t remaining() const { return m_text.size() - m_pos; }
  std::size_t position() const { return m_pos; }

  static void split(std::string_view line, std::vector<std::string_view>& tokens)
  {
    tokens.clear();
    std::size_t i = 0;
    while(i < line.size()) {
      while(i < line.size() && is_space(line[i])) ++i;
      const std::size_t start = i;
      while(i < line.size() && !is_space(line[i])) ++i;
      if(i > start) tokens.push_back(line.substr(start, i - start));
    }
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

private:
  std::string_view m_text;
  bool m_comments;
  std::size_t m_pos = 0, m_line = 0;
};

inline std::string quoted(std::string_view token)
{
  const std::size_t shown = 40; // a token longer than that is cut in the message
  std::string s(token.substr(0, shown));
  return "'" + s + (token.size() > shown ? "...'" : "'");
}

/// parses a whole token as a double (`inf`, `nan` and out-of-range values are parsed, to be
/// reported by `coordinate_defect()`); false if the token is not a number
inline bool parse_double(std::string_view token, double& x)
{
  const char* b = token.data();
  const char* e = b + token.size();
  if(b != e && *b == '+') ++b;
  const std::from_chars_result r = std::from_chars(b, e, x);
  if(r.ec == std::errc::result_out_of_range && r.ptr == e) {
    // too large or too small for a double: the sign and the exponent say which
    const bool negative = *b == '-';
    const char* exp = b;
    while(exp != e && *exp != 'e' && *exp != 'E') ++exp;
    const bool tiny = exp != e && exp + 1 != e && exp[1] == '-';
    x = tiny ? 0. : (negative ? -HUGE_VAL : HUGE_VAL);
    return true;
  }
  return r.ec == std::errc() && r.ptr == e;
}

/// parses a whole token as a signed integer; false if it is not one (or does not fit 64 bits)
inline bool parse_integer(std::string_view token, long long& x)
{
  const char* b = token.data();
  const char* e = b + token.size();
  if(b != e && *b == '+') ++b;
  const std::from_chars_result r = std::from_chars(b, e, x);
  return r.ec == std::errc() && r.ptr == e;
}

/// the three coordinates of vertex `index` from `tokens[first..first+3)`
inline std::array<double, 3> parse_point(const std::vector<std::string_view>& tokens, std::size_t first,
                                         std::size_t index, std::size_t line, const Mesh_file_context& file)
{
  if(tokens.size() < first + 3)
    file.fail(Error_code::IO_ERROR, line, "vertex " + std::to_string(index) + " has " +
              std::to_string(tokens.size() - first) + " coordinates; 3 are needed (x y z)", index);
  std::array<double, 3> p;
  for(int i = 0; i < 3; ++i) {
    if(!parse_double(tokens[first + i], p[i]))
      file.fail(Error_code::IO_ERROR, line, "vertex " + std::to_string(index) + ": " +
                quoted(tokens[first + i]) + " is not a number", index);
    const std::string d = coordinate_defect(p[i]);
    if(!d.empty())
      file.fail(Error_code::INVALID_MESH, line, "vertex " + std::to_string(index) + ": its " + "xyz"[i] +
                " coordinate " + d, index);
  }
  return p;
}

[[noreturn]] inline void fail_not_a_triangle(const Mesh_file_context& file, std::size_t line, std::size_t face,
                                             long long degree)
{
  if(degree < 3)
    file.fail(Error_code::INVALID_MESH, line, "face " + std::to_string(face) + " has " + std::to_string(degree) +
              " vertices; a face needs 3", face);
  file.fail(Error_code::NOT_A_TRIANGLE_MESH, line,
            "face " + std::to_string(face) + " has " + std::to_string(degree) +
              " vertices; the package works on triangle meshes: triangulate it first (for example "
              "with CGAL::Polygon_mesh_processing::triangulate_faces() or MeshLab)",
            face);
}

/// checks a vertex index of face `face`; `count` is the number of vertices in the file
inline std::size_t checked_vertex_index(long long id, std::size_t count, std::size_t face, std::size_t line,
                                        const Mesh_file_context& file)
{
  if(id < 0)
    file.fail(Error_code::INVALID_MESH, line, "face " + std::to_string(face) + ": vertex index " +
              std::to_string(id) + " is negative (indices start at 0)", face);
  if(static_cast<unsigned long long>(id) >= count)
    file.fail(Error_code::INVALID_MESH, line, "face " + std::to_string(face) + ": vertex index " +
              std::to_string(id) + " is out of range: the file has " + std::to_string(count) +
              " vertices" + (count ? " (0 to " + std::to_string(count - 1) + ")" : std::string()), face);
  return static_cast<std::size_t>(id);
}

/// fails unless `count` elements of at least `bytes_each` bytes fit in `available` bytes
inline void check_count_fits(unsigned long long count, double bytes_each, std::size_t available,
                             const char* what, std::size_t line, const Mesh_file_context& file)
{
  if(static_cast<double>(count) * bytes_each > static_cast<double>(available) + 1.)
    file.fail(Error_code::IO_ERROR, line, "the header promises " + std::to_string(count) + " " + what +
              ", but the " + std::to_string(available) + " bytes after it cannot hold them (at least " +
              number_to_string(bytes_each) + " bytes each): the file is truncated or its header is wrong");
}

// ---------------------------------------------------------------------------------------------
// OFF (ASCII): [ST][C][N]OFF, then `#vertices #faces #edges`, one vertex a line (x y z and
// optional colours, normals, texture coordinates), one face a line (n i1 ... in and an optional
// colour); `#` starts a comment.

inline void parse_off(std::string_view text, Triangle_soup& soup, const Mesh_file_context& file)
{
  Line_reader lines(text, true);
  std::string_view line;
  std::vector<std::string_view> t;
  if(!lines.next_significant(line, t))
    file.fail(Error_code::IO_ERROR, 0, "the file has no OFF header (it is empty or only comments)");
  std::size_t first_count = 0;
  const std::string_view key = t[0];
  long long dummy;
  if(key.size() >= 3 && key.substr(key.size() - 3) == "OFF") {
    const std::string_view prefix = key.substr(0, key.size() - 3);
    for(char c : prefix)
      if(c == '4' || c == 'n')
        file.fail(Error_code::IO_ERROR, lines.number(), "'" + std::string(key) +
                  "' (homogeneous or n-dimensional OFF) is not supported; write plain OFF (x y z)");
    if(prefix.find_first_not_of("STCN") != std::string_view::npos)
      file.fail(Error_code::IO_ERROR, lines.number(), "unknown OFF header keyword " + quoted(key));
    if(t.size() > 1 && t[1] == "BINARY")
      file.fail(Error_code::IO_ERROR, lines.number(), "binary OFF is not supported; write ASCII OFF or PLY");
    first_count = 1;
    if(t.size() == 1) { // the counts on the next line
      if(!lines.next_significant(line, t))
        file.fail(Error_code::IO_ERROR, lines.number(), "the OFF header has no vertex and face counts");
      first_count = 0;
    }
  } else if(!parse_integer(key, dummy)) {
    file.fail(Error_code::IO_ERROR, lines.number(), "not an OFF file: it starts with " + quoted(key) +
              " instead of 'OFF'");
  }
  if(t.size() < first_count + 2)
    file.fail(Error_code::IO_ERROR, lines.number(), "the OFF header needs the counts '#vertices #faces #edges'");
  long long counts[2];
  for(int i = 0; i < 2; ++i)
    if(!parse_integer(t[first_count + i], counts[i]) || counts[i] < 0)
      file.fail(Error_code::IO_ERROR, lines.number(), "the OFF header's " +
                std::string(i ? "face" : "vertex") + " count " + quoted(t[first_count + i]) +
                " is not a non-negative integer");
  const std::size_t header_line = lines.number();
  // a vertex line has at least 6 bytes ("0 0 0\n"), a face line at least 8 ("3 0 1 2\n")
  if(6. * static_cast<double>(counts[0]) + 8. * static_cast<double>(counts[1]) >
     static_cast<double>(lines.remaining()) + 1.)
    file.fail(Error_code::IO_ERROR, header_line, "the header promises " + std::to_string(counts[0]) +
              " vertices and " + std::to_string(counts[1]) + " faces, but the " +
              std::to_string(lines.remaining()) + " bytes after it cannot hold them (at least 6 bytes a "
              "vertex and 8 a face): the file is truncated or its header is wrong");
  const std::size_t nv = static_cast<std::size_t>(counts[0]), nf = static_cast<std::size_t>(counts[1]);
  soup.points.reserve(nv);
  soup.point_line.reserve(nv);
  for(std::size_t i = 0; i < nv; ++i) {
    if(!lines.next_significant(line, t))
      file.fail(Error_code::IO_ERROR, lines.number(), "the file ends after " + std::to_string(i) + " of the " +
                std::to_string(nv) + " vertices that its header promises (truncated?)");
    soup.points.push_back(parse_point(t, 0, i, lines.number(), file));
    soup.point_line.push_back(lines.number());
  }
  soup.triangles.reserve(nf);
  soup.triangle_line.reserve(nf);
  for(std::size_t f = 0; f < nf; ++f) {
    if(!lines.next_significant(line, t))
      file.fail(Error_code::IO_ERROR, lines.number(), "the file ends after " + std::to_string(f) + " of the " +
                std::to_string(nf) + " faces that its header promises (truncated?)");
    long long degree;
    if(!parse_integer(t[0], degree) || degree < 0)
      file.fail(Error_code::IO_ERROR, lines.number(), "face " + std::to_string(f) + ": its vertex count " +
                quoted(t[0]) + " is not a non-negative integer", f);
    if(degree != 3) fail_not_a_triangle(file, lines.number(), f, degree);
    if(t.size() < 4)
      file.fail(Error_code::IO_ERROR, lines.number(), "face " + std::to_string(f) + " lists " +
                std::to_string(t.size() - 1) + " of its 3 vertex indices", f);
    std::array<std::size_t, 3> tri;
    for(int j = 0; j < 3; ++j) {
      long long id;
      if(!parse_integer(t[1 + j], id))
        file.fail(Error_code::IO_ERROR, lines.number(), "face " + std::to_string(f) + ": vertex index " +
                  quoted(t[1 + j]) + " is not an integer", f);
      tri[j] = checked_vertex_index(id, nv, f, lines.number(), file);
    }
    soup.triangles.push_back(tri);
    soup.triangle_line.push_back(lines.number());
  }
}

// ---------------------------------------------------------------------------------------------
// OBJ: `v x y z [w] [r g b]` and `f a b c` (each a vertex reference `i`, `i/t`, `i//n` or
// `i/t/n`, 1-based, negative: relative to the last vertex); other statements are ignored.

inline void parse_obj(std::string_view text, Triangle_soup& soup, const Mesh_file_context& file)
{
  Line_reader lines(text, true);
  std::string_view line;
  std::vector<std::string_view> t;
  while(lines.next_significant(line, t)) {
    if(t[0] == "v") {
      soup.points.push_back(parse_point(t, 1, soup.points.size(), lines.number(), file));
      soup.point_line.push_back(lines.number());
    } else if(t[0] == "f") {
      const std::size_t f = soup.triangles.size();
      if(t.size() != 4) fail_not_a_triangle(file, lines.number(), f, static_cast<long long>(t.size()) - 1);
      std::array<std::size_t, 3> tri;
      for(int j = 0; j < 3; ++j) {
        const std::string_view ref = t[1 + j].substr(0, t[1 + j].find('/'));
        long long id;
        if(!parse_integer(ref, id) || id == 0)
          file.fail(Error_code::IO_ERROR, lines.number(), "face " + std::to_string(f) + ": vertex reference " +
                    quoted(t[1 + j]) + " is not a non-zero integer (OBJ indices start at 1)", f);
        if(id < 0) { // relative to the vertices read so far
          const long long absolute = static_cast<long long>(soup.points.size()) + id;
          if(absolute < 0)
            file.fail(Error_code::INVALID_MESH, lines.number(), "face " + std::to_string(f) +
                      ": relative vertex reference " + std::to_string(id) + " goes before the first vertex (only " +
                      std::to_string(soup.points.size()) + " vertices precede it)", f);
          tri[j] = static_cast<std::size_t>(absolute);
        } else {
          tri[j] = static_cast<std::size_t>(id - 1);
        }
      }
      soup.triangles.push_back(tri);
      soup.triangle_line.push_back(lines.number());
    }
  }
  // positive references may point to vertices defined later in the file
  const std::size_t n = soup.points.size();
  for(std::size_t f = 0; f < soup.triangles.size(); ++f)
    for(std::size_t id : soup.triangles[f])
      if(id >= n)
        file.fail(Error_code::INVALID_MESH, soup.triangle_line[f], "face " + std::to_string(f) +
                  ": vertex reference " + std::to_string(id + 1) + " is out of range: the file has " +
                  std::to_string(n) + " vertices (1 to " + std::to_string(n) + ")", f);
}

// ---------------------------------------------------------------------------------------------
// PLY: ASCII, binary_little_endian or binary_big_endian 1.0; the element `vertex` with scalar
// properties x, y, z and the element `face` with a list `vertex_indices` (or `vertex_index`);
// other elements and properties are skipped.

struct Ply_property
{
  std::string name;
  int type = 0;       // size in bytes of the value, negative for floating point; see ply_type()
  bool is_signed = false;
  bool is_list = false;
  int count_type = 0; // for lists: the size of the count
  bool count_signed = false;
};

struct Ply_element
{
  std::string name;
  unsigned long long count = 0;
  std::vector<Ply_property> properties;
  std::size_t line = 0;
};

/// a PLY type name: its size in bytes (negative for floating point) and signedness; 0 if unknown
inline int ply_type(std::string_view name, bool& is_signed)
{
  struct Type { const char* a; const char* b; int size; bool is_signed; };
  static const Type types[] = {{"char", "int8", 1, true},     {"uchar", "uint8", 1, false},
                               {"short", "int16", 2, true},   {"ushort", "uint16", 2, false},
                               {"int", "int32", 4, true},     {"uint", "uint32", 4, false},
                               {"float", "float32", -4, true}, {"double", "float64", -8, true}};
  for(const Type& t : types)
    if(name == t.a || name == t.b) { is_signed = t.is_signed; return t.size; }
  return 0;
}

/// The name of one value of the PLY body, for a message: made only when the value is bad.
struct Ply_value_name
{
  const std::string& element;
  unsigned long long index;
  const std::string& property;
  long long item = -1; // the position in a list, -2 for the count of a list, -1 for a scalar

  std::string str() const
  {
    const std::string of = "'" + property + "' of " + element + " " + std::to_string(index);
    if(item == -1) return "property " + of;
    if(item == -2) return "the count of list " + of;
    return "value " + std::to_string(item) + " of list " + of;
  }
};

/// Reads the values of the PLY body, in ASCII or binary, one at a time.
class Ply_body
{
public:
  Ply_body(std::string_view data, int format, std::size_t first_line, const Mesh_file_context& file)
    : m_data(data), m_format(format), m_line(first_line), m_file(file)
  {}

  /// reads one value of type (size, signedness) as a double; `what` names it in a message
  double value(int size, bool is_signed, const Ply_value_name& what)
  {
    return m_format == 0 ? ascii_value(size, what) : binary_value(size, is_signed, what);
  }

  std::size_t line() const { return m_format == 0 ? m_line : 0; }
  /// the bytes not read yet
  std::size_t remaining() const { return m_data.size() - m_pos; }
  bool binary() const { return m_format != 0; }

  /// for the line of an element: skips the white space before the next ASCII token
  void skip_space()
  {
    if(m_format != 0) return;
    while(m_pos < m_data.size() && (Line_reader::is_space(m_data[m_pos]) || m_data[m_pos] == '\n'))
      if(m_data[m_pos++] == '\n') ++m_line;
  }

private:
  double ascii_value(int size, const Ply_value_name& what)
  {
    skip_space();
    if(m_pos >= m_data.size())
      m_file.fail(Error_code::IO_ERROR, m_line, "the file ends before " + what.str() + " (truncated?)");
    const std::size_t start = m_pos;
    while(m_pos < m_data.size() && !Line_reader::is_space(m_data[m_pos]) && m_data[m_pos] != '\n') ++m_pos;
    const std::string_view token = m_data.substr(start, m_pos - start);
    double x;
    if(size > 0) { // an integer type
      long long i;
      if(!parse_integer(token, i))
        m_file.fail(Error_code::IO_ERROR, m_line, what.str() + ": " + quoted(token) + " is not an integer");
      x = static_cast<double>(i);
    } else if(!parse_double(token, x)) {
      m_file.fail(Error_code::IO_ERROR, m_line, what.str() + ": " + quoted(token) + " is not a number");
    }
    return x;
  }

  double binary_value(int size, bool is_signed, const Ply_value_name& what)
  {
    const std::size_t n = static_cast<std::size_t>(size < 0 ? -size : size);
    if(remaining() < n)
      m_file.fail(Error_code::IO_ERROR, 0, "the file ends before " + what.str() + " (truncated?)");
    unsigned char b[8];
    std::memcpy(b, m_data.data() + m_pos, n);
    m_pos += n;
    const bool big = m_format == 2;
    std::uint64_t u = 0;
    for(std::size_t i = 0; i < n; ++i) u |= std::uint64_t(b[big ? i : n - 1 - i]) << (8 * (n - 1 - i));
    if(size == -4) { float f; std::uint32_t w = std::uint32_t(u); std::memcpy(&f, &w, 4); return f; }
    if(size == -8) { double d; std::memcpy(&d, &u, 8); return d; }
    if(!is_signed) return static_cast<double>(u);
    const std::uint64_t sign = std::uint64_t(1) << (8 * n - 1);
    return (u & sign) ? static_cast<double>(static_cast<long long>(u) - static_cast<long long>(sign << 1))
                      : static_cast<double>(u);
  }

  std::string_view m_data;
  int m_format; // 0 ascii, 1 little endian, 2 big endian
  std::size_t m_pos = 0, m_line;
  const Mesh_file_context& m_file;
};

/// the header of a PLY file; returns the format (0 ascii, 1 little, 2 big endian) and sets
/// `body` to the offset of the data and `body_line` to the line after `end_header`
inline int parse_ply_header(std::string_view text, std::vector<Ply_element>& elements, std::size_t& body,
                            std::size_t& body_line, const Mesh_file_context& file)
{
  Line_reader lines(text, false);
  std::string_view line;
  std::vector<std::string_view> t;
  int format = -1;
  if(!lines.next(line) || line != "ply")
    file.fail(Error_code::IO_ERROR, 1, "not a PLY file: it does not start with the line 'ply'");
  while(true) {
    if(!lines.next(line)) file.fail(Error_code::IO_ERROR, lines.number(), "the PLY header has no 'end_header'");
    Line_reader::split(line, t);
    if(t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    const std::size_t ln = lines.number();
    if(t[0] == "end_header") break;
    if(t[0] == "format") {
      if(t.size() < 3 || t[2] != "1.0")
        file.fail(Error_code::IO_ERROR, ln, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      format = t[1] == "ascii" ? 0 : t[1] == "binary_little_endian" ? 1 : t[1] == "binary_big_endian" ? 2 : -2;
      if(format == -2) file.fail(Error_code::IO_ERROR, ln, "unknown PLY format " + quoted(t[1]));
    } else if(t[0] == "element") {
      long long count;
      if(t.size() != 3 || !parse_integer(t[2], count) || count < 0)
        file.fail(Error_code::IO_ERROR, ln, "expected 'element NAME COUNT' with a non-negative COUNT");
      elements.push_back(Ply_element{std::string(t[1]), static_cast<unsigned long long>(count), {}, ln});
    } else if(t[0] == "property") {
      if(elements.empty()) file.fail(Error_code::IO_ERROR, ln, "a property before any element");
      Ply_property p;
      const bool list = t.size() == 5 && t[1] == "list";
      if(!list && t.size() != 3)
        file.fail(Error_code::IO_ERROR, ln, "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      p.is_list = list;
      p.name = std::string(t.back());
      p.type = ply_type(t[list ? 3 : 1], p.is_signed);
      if(p.type == 0) file.fail(Error_code::IO_ERROR, ln, "unknown PLY type " + quoted(t[list ? 3 : 1]));
      if(list) {
        p.count_type = ply_type(t[2], p.count_signed);
        if(p.count_type <= 0)
          file.fail(Error_code::IO_ERROR, ln, "the count type of a list must be an integer type, not " + quoted(t[2]));
      }
      elements.back().properties.push_back(p);
    } else {
      file.fail(Error_code::IO_ERROR, ln, "unknown PLY header line " + quoted(line));
    }
  }
  if(format < 0) file.fail(Error_code::IO_ERROR, lines.number(), "the PLY header has no 'format' line");
  body = lines.position();
  body_line = lines.number() + 1;
  return format;
}

inline void parse_ply(std::string_view text, Triangle_soup& soup, const Mesh_file_context& file)
{
  std::vector<Ply_element> elements;
  std::size_t body_offset = 0, body_line = 0;
  const int format = parse_ply_header(text, elements, body_offset, body_line, file);
  Ply_body body(text.substr(body_offset), format, body_line, file);
  // counts against the bytes: an ASCII value takes at least 2 bytes (digit and separator)
  double bytes = 0.;
  for(const Ply_element& e : elements) {
    if(e.count > 0 && e.properties.empty()) // it would take no bytes: any count would "fit"
      file.fail(Error_code::IO_ERROR, e.line, "the element '" + e.name + "' has " + std::to_string(e.count) +
                " instances but no property");
    double each = 0.;
    for(const Ply_property& p : e.properties)
      each += format == 0 ? 2. : static_cast<double>(std::abs(p.is_list ? p.count_type : p.type));
    check_count_fits(e.count, each, body.remaining(), ("'" + e.name + "' elements").c_str(), e.line, file);
    bytes += static_cast<double>(e.count) * each;
  }
  if(bytes > static_cast<double>(body.remaining()) + 1.)
    file.fail(Error_code::IO_ERROR, 0, "the elements that the header promises need more bytes than the file has "
              "after the header: the file is truncated or its header is wrong");
  bool has_vertices = false;
  for(const Ply_element& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int xyz[3] = {-1, -1, -1}, indices = -1;
    for(std::size_t i = 0; i < e.properties.size(); ++i) {
      const Ply_property& p = e.properties[i];
      if(is_vertex && !p.is_list && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z')
        xyz[p.name[0] - 'x'] = static_cast<int>(i);
      if(is_face && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if(p.type < 0)
          file.fail(Error_code::IO_ERROR, e.line, "the face list '" + p.name + "' must have an integer type");
        indices = static_cast<int>(i);
      }
    }
    if((is_vertex && has_vertices) || (is_face && !soup.triangles.empty()))
      file.fail(Error_code::IO_ERROR, e.line, "a second element '" + e.name + "'");
    if(is_vertex) {
      if(xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
        file.fail(Error_code::IO_ERROR, e.line, "the element 'vertex' needs the scalar properties x, y and z");
      has_vertices = true;
      soup.points.reserve(static_cast<std::size_t>(e.count));
      soup.point_line.reserve(static_cast<std::size_t>(e.count));
    }
    if(is_face && indices < 0)
      file.fail(Error_code::IO_ERROR, e.line, "the element 'face' has no list property 'vertex_indices'");
    if(is_face) {
      if(!has_vertices) file.fail(Error_code::IO_ERROR, e.line, "the element 'face' comes before 'vertex'");
      soup.triangles.reserve(static_cast<std::size_t>(e.count));
      soup.triangle_line.reserve(static_cast<std::size_t>(e.count));
    }
    for(unsigned long long k = 0; k < e.count; ++k) {
      body.skip_space();
      const std::size_t line = body.line();
      const std::size_t id = static_cast<std::size_t>(k);
      std::array<double, 3> p = {{0., 0., 0.}};
      std::array<std::size_t, 3> tri = {{0, 0, 0}};
      for(std::size_t i = 0; i < e.properties.size(); ++i) {
        const Ply_property& prop = e.properties[i];
        if(!prop.is_list) {
          const double x = body.value(prop.type, prop.is_signed, Ply_value_name{e.name, k, prop.name});
          for(int c = 0; c < 3; ++c)
            if(is_vertex && xyz[c] == static_cast<int>(i)) {
              const std::string d = coordinate_defect(x);
              if(!d.empty())
                file.fail(Error_code::INVALID_MESH, line, "vertex " + std::to_string(k) + ": its " + "xyz"[c] +
                          " coordinate " + d, id);
              p[c] = x;
            }
          continue;
        }
        const Ply_value_name count_name{e.name, k, prop.name, -2};
        const double count = body.value(prop.count_type, prop.count_signed, count_name);
        if(count < 0) file.fail(Error_code::IO_ERROR, line, count_name.str() + " is negative");
        const bool face_list = static_cast<int>(i) == indices;
        if(face_list && count != 3) fail_not_a_triangle(file, line, id, static_cast<long long>(count));
        const double item_bytes = format == 0 ? 2. : static_cast<double>(std::abs(prop.type));
        if(count * item_bytes > static_cast<double>(body.remaining()) + 1.)
          file.fail(Error_code::IO_ERROR, line, count_name.str() + " is " + number_to_string(count) +
                    ", more values than the rest of the file holds (truncated?)");
        for(std::size_t j = 0; j < static_cast<std::size_t>(count); ++j) {
          const double x = body.value(prop.type, prop.is_signed,
                                      Ply_value_name{e.name, k, prop.name, static_cast<long long>(j)});
          if(face_list) // an integer type of at most 4 bytes: exact in a double and in a long long
            tri[j] = checked_vertex_index(static_cast<long long>(x), soup.points.size(), id, line, file);
        }
      }
      if(is_vertex) { soup.points.push_back(p); soup.point_line.push_back(line); }
      if(is_face) { soup.triangles.push_back(tri); soup.triangle_line.push_back(line); }
    }
  }
}

} // namespace internal
} // namespace Poisson_mesh_merging
} // namespace CGAL

#endif // CGAL_POISSON_MESH_MERGING_INTERNAL_MESH_FILE_PARSERS_H
